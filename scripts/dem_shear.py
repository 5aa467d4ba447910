#!/usr/bin/python3
"""Simple shear of the 3D DEM cube with Lees-Edwards images (tests/dem/test_shear_long.cpp):
the steady theta/(gamma d)^2 against the Grad solution of the Boltzmann USF (what the DSMC box
solves) and against Grad x the Enskog transfer factor R_NS (tests/dem/shear_box.hpp, SB1-SB2),
the DSMC cube at phi = 0.01, and the mean-profile slip per y bin. Reads the test's gtest XML
and writes docs/figures/dem_shear.png.

Usage: build/tests/dem/dem_shear_long_tests --gtest_output=xml:shear.xml   (~3 min on one core)
       scripts/dem_shear.py shear.xml"""
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

LABELS = {"CubeE09Phi005AgainstEnskog": "e = 0.9, φ = 0.05",
          "CubeE097Phi005AgainstEnskog": "e = 0.97, φ = 0.05",
          "DemAndDsmcAgreeAtPhi001": "e = 0.9, φ = 0.01"}
cases = []
for path in sys.argv[1:]:
    for case in ET.parse(path).getroot().iter("testcase"):
        props = {p.get("name"): float(p.get("value")) for p in case.iter("property")}
        if "theta_reduced" in props:
            cases.append((LABELS.get(case.get("name"), case.get("name")), props))
if not cases:
    sys.exit("no DemShearLong results in " + " ".join(sys.argv[1:]))

fig, (ax, ax_slip) = plt.subplots(1, 2, figsize=(10, 4.2), gridspec_kw={"width_ratios": [1.2, 1]})
for k, (label, p) in enumerate(cases):
    grad, theory = p["theta_grad"], p["theta_theory"]
    dem, dem_err = p["theta_reduced"] / grad, 4 * p["theta_se_relative"] * p["theta_reduced"] / grad
    ax.errorbar(k - 0.1, dem, yerr=dem_err, fmt="o", color="C0", capsize=3, label="DEM (4 se)" if k == 0 else None)
    ax.plot([k - 0.3, k + 0.3], [theory / grad] * 2, "-", color="C3", label="Grad × R_NS (Enskog)" if k == 0 else None)
    ax.fill_between([k - 0.3, k + 0.3], [(1 - p["tolerance"]) * theory / grad] * 2,
                    [(1 + p["tolerance"]) * theory / grad] * 2, color="C3", alpha=0.12,
                    label="tolerance" if k == 0 else None)
    if "dsmc_theta_reduced" in p:
        d = p["dsmc_theta_reduced"] / grad
        ax.errorbar(k + 0.1, d, yerr=4 * p["dsmc_theta_se_relative"] * d, fmt="s", color="C2", capsize=3,
                    label="DSMC (4 se)")
    bins = sorted(int(name[5:]) for name in p if name.startswith("slip_") and not name.startswith("slip_se"))
    y = [(j + 0.5) / len(bins) for j in bins]
    ax_slip.errorbar([p[f"slip_{j}"] for j in bins], y, xerr=[4 * p[f"slip_se_{j}"] for j in bins], fmt="o-",
                     ms=3, capsize=2, label=label)
ax.axhline(1.0, color="k", lw=0.8, ls="--", label="Grad (Boltzmann, rate × χ)")
ax.set_xticks(range(len(cases)), [label for label, _ in cases], fontsize=8)
ax.set_ylabel("θ / θ_Grad  (θ/(γ̇d)² over the Grad value)")
ax.set_title("DEM cube in steady uniform shear (√θ t_c ≤ 0.015 d)", fontsize=10)
ax.set_ylim(top=ax.get_ylim()[1] + 0.1)
ax.legend(fontsize=7, loc="upper right", ncol=2)
ax_slip.axvline(0.0, color="k", lw=0.8)
ax_slip.set_xlabel("⟨u − γ̇(y − L/2)⟩ / √θ  per y bin (4 se)")
ax_slip.set_ylabel("y / L")
ax_slip.set_title("mean profile against LE1", fontsize=10)
ax_slip.legend(fontsize=7)
fig.tight_layout()
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "figures", "dem_shear.png")
fig.savefig(out, dpi=120)
print("wrote", os.path.normpath(out))
