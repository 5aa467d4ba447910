#!/usr/bin/python3
"""Critical sticking velocity: Iwadate-Horio (seed 000 Eq. 14) vs the energy rule (seed 004
Eq. 2) with the smooth van der Waals law (seed 000 Eq. 11), at the seed 000 Table 1 values.

The energy rule uses W = A R*/6 (1/x_min - 1/x_max), the closed form of the integral of
Eq. (11) that tests/agglomeration/test_energy_criterion.cpp checks against the code's GSL
quadrature (agreement 1e-9), with R* = d/4 and the reduced mass m/2 of two equal spheres.

Usage: /usr/bin/python3 scripts/agglomeration_vcrit.py [output.png]
"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

A = 1.0e-19      # Hamaker constant, J (Table 1)
Z0 = 0.4e-9      # contact distance, m (Table 1)
PP = 5.0e9       # limiting contact pressure, Pa (Table 1)
RHO = 1600.0     # particle density, kg/m^3 (Table 1)
S_CUT = 0.4e-9   # vdW cut-off x_min, m (seed 000, erratum: 4e-10 m = 0.4 nm)
X_MAX = 400e-9   # upper limit of W, m (seed 004)


def v_iwadate_horio(e, d):
    """seed 000 Eq. (14)."""
    return math.sqrt(1 - e * e) / (e * e) * A / (math.pi * Z0 ** 2 * math.sqrt(9 * PP * RHO)) / d


def v_energy(e, d, x_min=S_CUT):
    """seed 004 Eq. (2) with W of seed 000 Eq. (11) and the reduced mass of equal spheres."""
    w = A * (d / 4) / 6 * (1 / x_min - 1 / X_MAX)
    mu = RHO * math.pi * d ** 3 / 6 / 2
    return math.sqrt(2 * w * (1 - e * e) / (mu * e * e))


def main(out):
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    es = np.linspace(0.3, 0.98, 200)
    d0 = 1e-6
    ax1.plot(es, [v_iwadate_horio(e, d0) for e in es], label="Iwadate-Horio, seed 000 Eq. (14)")
    ax1.plot(es, [v_energy(e, d0) for e in es], label="energy rule, seed 004 Eq. (2), vdW Eq. (11)")
    pts = [(0.5, 0.0812), (0.6, 0.0521), (0.8, 0.0220)]
    ax1.plot([p[0] for p in pts], [p[1] for p in pts], "ko", mfc="none", label="test values (Table 1)")
    ax1.set_yscale("log")
    ax1.set_xlabel("restitution coefficient e")
    ax1.set_ylabel("critical velocity (m/s)")
    ax1.set_title("d = 1 µm, A = 1e-19 J, ρ = 1600 kg/m³")
    ax1.legend(fontsize=8)
    ax1.grid(True, which="both", alpha=0.3)

    ds = np.logspace(-7, -4, 200)
    for e, ls in ((0.6, "-"), (0.8, "--")):
        ax2.loglog(ds * 1e6, [v_iwadate_horio(e, d) for d in ds], "C0" + ls, label=f"Eq. (14), e = {e}")
        ax2.loglog(ds * 1e6, [v_energy(e, d) for d in ds], "C1" + ls, label=f"Eq. (2) + vdW, e = {e}")
    ax2.set_xlabel("particle diameter d (µm)")
    ax2.set_ylabel("critical velocity (m/s)")
    ax2.set_title("both ∝ 1/d; ratio Eq.2/Eq.14 ∝ e")
    ax2.legend(fontsize=8)
    ax2.grid(True, which="both", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print(f"wrote {out}")
    for e in (0.5, 0.6, 0.8):
        print(f"e = {e}: Eq14 {v_iwadate_horio(e, d0):.4f} m/s, energy {v_energy(e, d0):.4f} m/s")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "docs/figures/agglomeration_vcrit.png")
