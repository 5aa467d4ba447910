#!/usr/bin/python3
"""Steady simple shear of inelastic hard spheres in the sheared DSMC cube (Lees-Edwards,
phi = 0.05, Enskog-rate chi): theta/(gamma d)^2 against e with the Grad solution of the
Boltzmann uniform shear flow and the Navier-Stokes (first-order Chapman-Enskog) value, both with
Garzo-Dufty's frequencies (docs/dsmc.md, Eqs. S1-S6). gamma is set per e so that theta ~ 1e-4
m^2/s^2. Writes docs/figures/shear_theta.png (~3-5 min on one core)."""
import math
import os
import re

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from dsmc_common import FIGURES, run_case

PHI, D = 0.05, 1e-6
CHI = (1 - PHI / 2) / (1 - PHI) ** 3


def theory(e):
    """(Grad, Navier-Stokes) theta/(gamma d)^2, Eqs. S1-S6."""
    zeta, nu = 5 / 12 * (1 - e * e), 0.25 * (3 - e) * (1 + e)
    k = 96 / (5 * math.sqrt(math.pi)) * PHI * CHI
    grad = 1.5 * zeta * nu * nu / (nu - zeta)
    ns = 1.5 * zeta * (nu - zeta / 2)
    return 1 / (grad * k * k), 1 / (ns * k * k)


points = []
for e in [0.7, 0.8, 0.9, 0.95, 0.97]:
    gamma = math.sqrt(1e-4 / theory(e)[0]) / D
    sets = [f"particles.restitution={e}", f"box.shear_rate={gamma:.6g} 1/s"]
    if e > 0.92:  # theta relaxes at ~zeta: longer transient and blocks
        sets += ["verification.transient_collisions=300", "verification.block_collisions=100", "verification.blocks=12"]
    measured, grad, desc, _ = run_case("simple_shear_3d", *sets)
    se = float(re.search(r"standard error (\S+)%", desc).group(1)) / 100
    points.append((e, measured, measured * se, grad))
    print(f"e = {e}: {measured:.4g} +- {measured * se:.2g} (Grad {grad:.4g}, {100 * (measured / grad - 1):+.2f} %)")

es = [0.6 + 0.4 * i / 200 for i in range(1, 200)]
fig, (ax, ax_err) = plt.subplots(2, 1, figsize=(6, 6), sharex=True, gridspec_kw={"height_ratios": [3, 1.3]})
ax.plot(es, [theory(e)[0] for e in es], "k-", lw=1, label="Grad (13 moments), GD99 frequencies")
ax.plot(es, [theory(e)[1] for e in es], "k--", lw=1, label="Navier-Stokes order")
ax.errorbar([p[0] for p in points], [p[1] for p in points], yerr=[p[2] for p in points], fmt="o", color="C3",
            mfc="none", label="DSMC, Lees-Edwards cube, 2e4 parcels")
ax.set_yscale("log")
ax.set_ylabel("θ / (γ̇ d)²")
ax.set_title("Uniform shear flow, φ = 0.05, Enskog-rate χ = %.3f" % CHI)
ax.legend(fontsize=8)
ax_err.axhline(0, color="k", lw=0.8)
ax_err.plot(es, [100 * (theory(e)[1] / theory(e)[0] - 1) for e in es], "k--", lw=1)
ax_err.errorbar([p[0] for p in points], [100 * (p[1] / p[3] - 1) for p in points],
                yerr=[100 * p[2] / p[3] for p in points], fmt="o", color="C3", mfc="none")
ax_err.set_ylabel("vs Grad, %")
ax_err.set_xlabel("coefficient of restitution e")
fig.tight_layout()
fig.savefig(os.path.join(FIGURES, "shear_theta.png"), dpi=130)
