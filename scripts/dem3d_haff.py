#!/usr/bin/python3
"""Haff's law in the 3D DEM cube (tests/dem/test_haff3d.cpp): theta(t)/theta0 against
1/(1 + t/tau)^2, tau = tau0/(1 + 3 a2/16), tau0 = 6/((1 - e^2) nu0) with e the phase-averaged
restitution the test records. Reads the test's gtest XML (ratio_at_k = replica mean of
measured/theory at t = k tau0/2, sd_at_k = replica s.d.) and writes docs/figures/dem3d_haff.png.

Usage: build/tests/dem/dem_haff3d_tests --gtest_output=xml:haff3d.xml   (~4 min CPU for the
       registered e = 0.9 case; add --gtest_filter=Haff3dLong.* for the e = 0.7 one by hand)
       scripts/dem3d_haff.py haff3d.xml [more.xml ...]"""
import math
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

SAMPLES = 20


def sonine_a2(e, d=3):
    """van Noije & Ernst 1998, first Sonine approximation (as dsmc::sonineA2)."""
    return 16 * (1 - e) * (1 - 2 * e * e) / (9 + 24 * d + (8 * d - 41) * e + 30 * e * e * (1 - e))


LABELS = {"CubeE09": "e = 0.9, t_c ν0 = 0.005 (CTest)", "CubeE07ExcessByHand": "e = 0.7, t_c ν0 = 0.01 (by hand)"}
fig, (ax, ax_err) = plt.subplots(2, 1, figsize=(6, 6.5), sharex=True, gridspec_kw={"height_ratios": [3, 1.5]})
n = 0
for path in sys.argv[1:]:
    for case in ET.parse(path).getroot().iter("testcase"):
        props = {p.get("name"): float(p.get("value")) for p in case.iter("property")}
        if "integrated_restitution" not in props:
            continue
        e = props["integrated_restitution"]
        factor = 1 + 3 * sonine_a2(e) / 16
        t = [10.0 * k / SAMPLES for k in range(1, SAMPLES + 1)]
        theory = [1 / (1 + x * factor) ** 2 for x in t]
        ratio = [props[f"ratio_at_{k}"] for k in range(1, SAMPLES + 1)]
        reps = props.get("replicas", 1)
        sem = [props.get(f"sd_at_{k}", 0.0) / math.sqrt(reps) for k in range(1, SAMPLES + 1)]
        color = f"C{n}"
        n += 1
        label = LABELS.get(case.get("name"), case.get("name")) + f", {int(reps)} × {int(props.get('particles', 1728))}"
        ax.plot(t, [r * th for r, th in zip(ratio, theory)], "o", color=color, ms=4, mfc="none", label=f"DEM, {label}")
        ax.plot([0] + t, [1] + theory, "-", color=color, lw=1)
        ax_err.errorbar(t, [100 * (r - 1) for r in ratio], yerr=[100 * x for x in sem], fmt="o-", color=color, ms=3,
                        capsize=0)
ax.set_yscale("log")
ax.set_ylabel("θ(t)/θ(0)")
ax.plot([], [], "k-", lw=1, label="Haff: 1/(1 + t/τ)², τ = τ0/(1 + 3a2/16)")
ax.legend(fontsize=8)
ax.set_title("3D DEM cube, φ = 0.05, frictionless, replica means", fontsize=10)
ax_err.axhspan(-3, 3, color="0.9", label="±3 %")
ax_err.axhline(0, color="k", lw=0.8)
ax_err.set_ylabel("DEM / Haff − 1, % (± s.e.)")
ax_err.set_xlabel("t / τ0")
ax_err.legend(fontsize=8)
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "figures", "dem3d_haff.png")
fig.tight_layout()
fig.savefig(out, dpi=120)
print("wrote", os.path.normpath(out))
