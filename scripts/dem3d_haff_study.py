#!/usr/bin/python3
"""What makes the 3D DEM cube depart from Haff's law (docs/dem.md, "3D Haff"): replica means
of theta/theta_Haff - 1 from tests/dem/haff3d_study/*.txt (tests/dem/haff3d_study.cpp `cool`
runs), the theory with the phase-averaged restitution of each run's step and the a2 factor.

Usage: scripts/dem3d_haff_study.py   (reads tests/dem/haff3d_study, writes
docs/figures/dem3d_haff_study.png)"""
import glob
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")
DATA = os.path.join(ROOT, "tests", "dem", "haff3d_study")
# Phase-averaged pair restitution (dem_haff3d_study restitution E STEPS; cube_box.hpp
# phaseAveragedRestitution): depends on e and the steps per contact only.
E_GAS = {(0.9, 30): 0.899869, (0.7, 30): 0.698720, (0.7, 100): 0.699560}


def a2(e, d=3):
    """van Noije & Ernst 1998, first Sonine approximation (as dsmc::sonineA2)."""
    return 16 * (1 - e) * (1 - 2 * e * e) / (9 + 24 * d + (8 * d - 41) * e + 30 * e * e * (1 - e))


def load(tag, key="theta_l"):
    runs = []
    for path in sorted(glob.glob(os.path.join(DATA, f"{tag}_s*.txt"))):
        lines = open(path).read().splitlines()
        head = lines[0].split()
        meta = {head[i]: head[i + 1] for i in range(1, len(head) - 1, 2)}
        rows = [l for l in lines if not l.startswith("#")]
        cols = rows[0].split()
        data = np.array([[float(x) for x in l.split()] for l in rows[1:] if len(l.split()) == len(cols)])
        runs.append((meta, {c: data[:, i] for i, c in enumerate(cols)}))
    full = max(len(d["t_tau0"]) for _, d in runs)
    runs = [r for r in runs if len(r[1]["t_tau0"]) == full]
    meta = runs[0][0]
    e, e_int = float(meta["e"]), float(meta["e_int"])
    e_th = E_GAS[(e, int(float(meta["steps"])))]
    t = runs[0][1]["t_tau0"] * (1 - e_th ** 2) / (1 - e_int ** 2)  # in units of the theory's tau0
    haff = 1 / (1 + t * (1 + 3 * a2(e_th) / 16)) ** 2
    r = np.array([d[key] / haff for _, d in runs])
    sem = r.std(axis=0, ddof=1) / math.sqrt(len(r)) if len(r) > 1 else np.zeros(len(t))
    return t, r.mean(axis=0), sem, len(r), meta


def critical_length(e, phi=0.05):
    """Shear-mode critical box side L_c/d of the homogeneous cooling state: the transverse
    velocity mode grows when (eta/rho) k^2 < zeta/2 (Goldhirsch & Zanetti 1993; Brey, Ruiz-Montero
    & Cubero 1999), so k_c^2 = zeta rho/(2 eta). Enskog shear viscosity of inelastic spheres in the
    first Sonine approximation (Garzo & Dufty 1999, d = 3): eta = eta0 eta*, eta0 = (5/(16 d^2))
    sqrt(m theta/pi), eta* = eta_k* (1 + (4/5) phi g0 (1 + e)) + (3/5) kappa*, eta_k* = (1 - (2/5)(1 +
    e)(1 - 3e) phi g0)/(nu_eta* - zeta*/2), nu_eta* = g0 (3 - e)(1 + e)/4, kappa* = (128/(5 pi))
    phi^2 g0 (1 + e)(1 - a2/16), zeta* = (5/12) g0 (1 - e^2)(1 + 3 a2/16), all in units of p/eta0.
    Then k_c d = n d^3 sqrt(256 pi zeta*/(50 eta*)) and L_c = 2 pi/k_c."""
    g0 = (1 - phi / 2) / (1 - phi) ** 3
    zeta = 5 / 12 * g0 * (1 - e * e) * (1 + 3 * a2(e) / 16)
    nu_eta = g0 * (3 - e) * (1 + e) / 4
    eta_k = (1 - 0.4 * (1 + e) * (1 - 3 * e) * phi * g0) / (nu_eta - zeta / 2)
    kappa = 128 / (5 * math.pi) * phi ** 2 * g0 * (1 + e) * (1 - a2(e) / 16)
    eta = eta_k * (1 + 0.8 * phi * g0 * (1 + e)) + 0.6 * kappa
    nd3 = 6 * phi / math.pi
    k_c = nd3 * math.sqrt(256 * math.pi / 25 * zeta / (2 * eta))
    return 2 * math.pi / k_c


for e in (0.9, 0.7):
    lc = critical_length(e)
    print(f"e = {e}: L_c = {lc:.1f} d; N = 1000 / 1728 / 8000 cubes are "
          + " / ".join(f"{(n / (6 * 0.05 / math.pi)) ** (1 / 3) / lc:.2f}" for n in (1000, 1728, 8000)) + " L_c")

CASES = [
    ("e09n12", "e = 0.9, N = 1728, t_c ν0 = 0.01", "C0"),
    ("e07n12", "e = 0.7, N = 1728 (0.73 L_c), t_c ν0 = 0.01", "C1"),
    ("e07n10", "e = 0.7, N = 1000 (0.61 L_c)", "C2"),
    ("e07st100", "e = 0.7, N = 1728, 100 steps/contact", "C4"),
    ("e07cf001", "e = 0.7, N = 1728, t_c ν0 = 0.001", "C6"),
    ("e07n20", "e = 0.7, N = 8000 (1.22 L_c, unstable)", "C7"),
]
fig, axes = plt.subplots(2, 1, figsize=(7, 7.5), sharex=True)
for tag, label, color in CASES:
    if not glob.glob(os.path.join(DATA, f"{tag}_s*.txt")):
        continue
    t, mean, sem, n, meta = load(tag)
    ax = axes[0] if meta["e"] == "0.9" else axes[1]
    ax.errorbar(t, 100 * (mean - 1), yerr=100 * sem, fmt="o-", ms=3, lw=1, color=color, capsize=0,
                label=f"{label}, {n} replica{'s' if n > 1 else ''}")
    if tag == "e07n20":
        t, mean, sem, n, meta = load(tag, "theta_g")
        ax.plot(t, 100 * (mean - 1), "--", color=color, lw=1, label="   the same, global θ (flow counted)")
for ax, e in zip(axes, ("0.9", "0.7")):
    ax.axhspan(-3, 3, color="0.92", zorder=0)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_ylabel("θ_local / θ_Haff − 1, %")
    ax.set_title(f"3D DEM cube, φ = 0.05, e = {e}: replica mean ± standard error", fontsize=9)
    ax.legend(fontsize=7, loc="lower right")
axes[1].set_xlabel("t / τ0")
fig.tight_layout()
out = os.path.join(ROOT, "docs", "figures", "dem3d_haff_study.png")
fig.savefig(out, dpi=120)
print("wrote", os.path.normpath(out))
