#!/usr/bin/python3
"""Fraction of first-step DSMC collisions that agglomerate under iwadate_horio (seed 000
Eqs. 14-16) in a Maxwellian box, against 1 - exp(-v_cr^2/(4 theta)), as a function of
v_cr/sqrt(theta). Writes docs/figures/dsmc_agglomeration_fraction.png (~40 s)."""
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from dsmc_common import FIGURES, run_case

V_CR = 0.052096  # m/s, seed 000 Eq. (14) at Table 1 (printed by the case)
ratios = [0.25, 0.5, 0.75, 1.0, 1.5, 2.0, 3.0]
measured = []
for x in ratios:
    m, t, desc, _ = run_case("agglomeration_fraction", f"box.granular_temperature={(V_CR / x) ** 2:.6g}")
    measured.append(m)
    print(f"v_cr/sqrt(theta) = {x}: measured {m:.5f}, theory {t:.5f}  ({desc})")
fig, ax = plt.subplots(figsize=(6, 4.2))
xx = [0.02 * k for k in range(1, 201)]
ax.plot(xx, [1 - math.exp(-x * x / 4) for x in xx], "k-", lw=1, label="1 − exp(−v_cr²/4θ)")
ax.plot(ratios, measured, "o", mfc="none", label="DSMC first step (1e5 events per point)")
ax.set_xlabel("v_cr / √θ")
ax.set_ylabel("agglomerating fraction of collisions")
ax.set_title("iwadate_horio in a Maxwellian DSMC box")
ax.legend(fontsize=8)
fig.tight_layout()
fig.savefig(os.path.join(FIGURES, "dsmc_agglomeration_fraction.png"), dpi=130)
