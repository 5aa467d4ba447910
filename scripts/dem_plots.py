#!/usr/bin/python3
"""Figures of docs/dem.md from the DEM verification data.

    /usr/bin/python3 scripts/dem_plots.py [--build build-dem] [--data DIR]

Runs BUILD/tests/dem/dem_verify (restitution, vcrit) into DIR (default: a temporary
directory) unless the CSV files are already there, then writes
docs/figures/dem_restitution.png and docs/figures/dem_vcrit.png.
"""
import argparse
import csv
import math
import os
import subprocess
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ensure(data, build, case):
    path = os.path.join(data, f"dem_{case}.csv")
    if not os.path.exists(path):
        subprocess.run([os.path.join(build, "tests", "dem", "dem_verify"), case, path], check=True)
    return path


def seed002_alpha(e):
    """alpha = sqrt(5) beta(e) of seed 002 Eqs. (14)-(15)."""
    l = math.log(e)
    return math.sqrt(5.0) * (-l / math.sqrt(l * l + math.pi * math.pi))


def restitution_figure(rows, out):
    fig, (ax, ax2) = plt.subplots(1, 2, figsize=(10, 4.2))
    styles = {"linear_spring_dashpot": ("C0", "linear spring-dashpot"), "hertz_mindlin": ("C1", "Hertz-Mindlin, exact damping"),
              "hertz_mindlin_seed002": ("C2", "Hertz-Mindlin, seed 002 Eq. (14)")}
    for law, (colour, label) in styles.items():
        sel = [r for r in rows if r["law"] == law and float(r["steps_per_contact"]) == 200.0]
        e_in = [float(r["e_input"]) for r in sel]
        e_out = [float(r["e_measured"]) for r in sel]
        ax.plot(e_in, e_out, "o-", color=colour, ms=4, label=label)
        for steps, marker in ((25.0, ":"), (50.0, "--"), (200.0, "-")):
            s = [r for r in rows if r["law"] == law and float(r["steps_per_contact"]) == steps]
            if law == "hertz_mindlin_seed002":
                continue
            ax2.plot([float(r["e_input"]) for r in s],
                     [100.0 * (float(r["e_measured"]) / float(r["e_input"]) - 1.0) for r in s], marker, color=colour,
                     label=f"{label.split(',')[0]}, {int(steps)} steps/contact")
    ax.plot([0, 1], [0, 1], "k-", lw=0.8, label="measured = input")
    ax.set_xlabel("input restitution e")
    ax.set_ylabel("measured restitution (head-on, 200 steps per contact)")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    ax2.axhspan(-1, 1, color="0.9", label="required +-1%")
    ax2.set_xlabel("input restitution e")
    ax2.set_ylabel("measured / input - 1  (%)")
    ax2.set_ylim(-8, 3)
    ax2.legend(fontsize=7)
    ax2.grid(alpha=0.3)
    fig.suptitle("DEM two-particle restitution (d = 0.85 mm, rho = 2500 kg/m^3, g = 0.5 m/s)")
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def vcrit_figure(rows, out):
    fig, ax = plt.subplots(figsize=(6, 4.2))
    es = sorted({float(r["e"]) for r in rows})
    e_fine = [0.25 + 0.74 * k / 200 for k in range(201)]
    ref = [r for r in rows if float(r["steps_per_contact"]) == 200.0]
    # Eq. (2) scales as sqrt(1 - e^2)/e; normalise with one computed point.
    scale = float(ref[0]["vcrit_eq2"]) / (math.sqrt(1 - float(ref[0]["e"]) ** 2) / float(ref[0]["e"]))
    ax.plot(e_fine, [scale * math.sqrt(1 - e * e) / e for e in e_fine], "k-", label="seed 004 Eq. (2)")
    for steps, marker in ((50.0, "s"), (200.0, "o")):
        s = [r for r in rows if float(r["steps_per_contact"]) == steps]
        ax.plot([float(r["e"]) for r in s], [float(r["vcrit_dem"]) for r in s], marker, mfc="none",
                label=f"DEM bisection, {int(steps)} steps/contact")
    ax.set_xlabel("restitution e")
    ax.set_ylabel("critical sticking velocity (m/s)")
    ax.set_title("Square-force cohesion: F_max = 5.12 uN, x_max = 100 um")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    _ = es
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--build", default=os.path.join(ROOT, "build-dem"))
    p.add_argument("--data", default=None)
    a = p.parse_args()
    data = a.data or tempfile.mkdtemp(prefix="dem_plots_")
    os.makedirs(data, exist_ok=True)
    figs = os.path.join(ROOT, "docs", "figures")
    restitution_figure(read(ensure(data, a.build, "restitution")), os.path.join(figs, "dem_restitution.png"))
    vcrit_figure(read(ensure(data, a.build, "vcrit")), os.path.join(figs, "dem_vcrit.png"))
    print("wrote", os.path.join(figs, "dem_restitution.png"), os.path.join(figs, "dem_vcrit.png"))


if __name__ == "__main__":
    main()
