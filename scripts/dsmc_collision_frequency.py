#!/usr/bin/python3
"""Collision frequency per particle in an elastic periodic DSMC box against kinetic theory,
nu = 2 f_c = 2 (12/sqrt(pi)) (eps_s/d) g0 sqrt(theta) (seed 000 Eq. 19), with g0 = 1 and
with the Carnahan-Starling g0. Writes docs/figures/dsmc_collision_frequency.png (~40 s)."""
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from dsmc_common import FIGURES, run_case

fractions = [0.001, 0.002, 0.005, 0.01, 0.02, 0.05]
d, theta = 1e-6, 1e-4
fig, ax = plt.subplots(figsize=(6, 4.2))
for enskog, marker, label in [(False, "o", "DSMC, g0 = 1"), (True, "s", "DSMC, Enskog (Carnahan-Starling g0)")]:
    measured = []
    for phi in fractions:
        m, t, desc, _ = run_case("collision_frequency", f"box.solids_fraction={phi}", f"collision.enskog={'true' if enskog else 'false'}")
        measured.append(m / t)
        print(f"phi {phi} enskog {enskog}: nu/nu_theory = {m / t:.4f}  ({desc})")
    ax.plot(fractions, measured, marker, label=label, mfc="none" if enskog else None)
ax.axhline(1.0, color="k", lw=1, label="kinetic theory (Eq. 19, x2 per particle)")
ax.axhspan(0.98, 1.02, color="0.9", label="±2 % (Poisson sd 0.3 % per point)")
ax.set_xscale("log")
ax.set_ylim(0.97, 1.03)
ax.set_xlabel("solids fraction ε_s")
ax.set_ylabel("ν_DSMC / ν_theory")
ax.set_title("Elastic box: collisions per particle per second")
ax.legend(fontsize=8, loc="lower left")
fig.tight_layout()
fig.savefig(os.path.join(FIGURES, "dsmc_collision_frequency.png"), dpi=130)
