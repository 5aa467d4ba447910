#!/usr/bin/python3
"""Figures of the gas verification (docs/gas.md).

Usage: /usr/bin/python3 scripts/gas_plots.py CSV_DIR

CSV_DIR holds what the tests and tools write:
  gas_cavity_re100.csv (and optionally gas_cavity_re100_upwind.csv, _re400, _re1000)
      from build-gas/tests/gas/gas_cavity_tool RE 129 FILE [scheme]
  gas_convergence_central.csv, gas_convergence_van_leer.csv
      from RISER_GAS_CSV_DIR=CSV_DIR build-gas/tests/gas/gas_verification_tests --gtest_filter=*TaylorGreen*
Writes docs/figures/gas_cavity_re100.png, gas_cavity_re400_1000.png and gas_convergence.png.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, "tests", "data")
FIG = os.path.join(ROOT, "docs", "figures")


def read_rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def ghia(name, re):
    rows = read_rows(os.path.join(DATA, name))
    key = "y" if "y" in rows[0] else "x"
    return np.array([float(r[key]) for r in rows]), np.array([float(r[f"re{re}"]) for r in rows])


def profiles(path):
    rows = read_rows(path)
    out = {}
    for line in ("u_vertical", "v_horizontal"):
        sel = [r for r in rows if r["line"] == line]
        out[line] = (np.array([float(r["coordinate"]) for r in sel]), np.array([float(r["velocity"]) for r in sel]))
    return out


def cavity_figure(csv_dir, res, out_name):
    fig, axes = plt.subplots(1, len(res), figsize=(5.2 * len(res), 4.6), squeeze=False)
    for ax, re in zip(axes[0], res):
        path = os.path.join(csv_dir, f"gas_cavity_re{re}.csv")
        if not os.path.exists(path):
            continue
        p = profiles(path)
        yg, ug = ghia("ghia1982_u_vertical_centreline.csv", re)
        xg, vg = ghia("ghia1982_v_horizontal_centreline.csv", re)
        ax.plot(p["u_vertical"][1], p["u_vertical"][0], "C0-", label="u(x=0.5, y), van Leer")
        ax.plot(ug, yg, "C0o", mfc="none", label="u, Ghia et al. (1982)")
        ax.plot(p["v_horizontal"][0], p["v_horizontal"][1], "C3-", label="v(x, y=0.5), van Leer")
        ax.plot(xg, vg, "C3s", mfc="none", label="v, Ghia et al. (1982)")
        up = os.path.join(csv_dir, f"gas_cavity_re{re}_upwind.csv")
        if os.path.exists(up):
            q = profiles(up)
            ax.plot(q["u_vertical"][1], q["u_vertical"][0], "C0:", label="u, first-order upwind")
            ax.plot(q["v_horizontal"][0], q["v_horizontal"][1], "C3:", label="v, first-order upwind")
        ax.set_title(f"lid-driven cavity, Re = {re}, 129 x 129 cells")
        ax.set_xlabel("u/U (blue) or x/L (red)")
        ax.set_ylabel("y/L (blue) or v/U (red)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="center right")
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, out_name), dpi=130)
    plt.close(fig)


def convergence_figure(csv_dir):
    fig, ax = plt.subplots(figsize=(5.4, 4.4))
    for name, style in (("central", "C0o-"), ("van_leer", "C1s-")):
        path = os.path.join(csv_dir, f"gas_convergence_{name}.csv")
        if not os.path.exists(path):
            continue
        rows = read_rows(path)
        dx = np.array([float(r["dx"]) for r in rows])
        e = np.array([float(r["l2_u"]) for r in rows])
        orders = np.log2(e[:-1] / e[1:])
        ax.loglog(dx, e, style, label=f"{name.replace('_', ' ')}: orders " + ", ".join(f"{o:.2f}" for o in orders))
    dx = np.array([1 / 16, 1 / 64])
    ax.loglog(dx, 1.5e-3 * (dx / dx[0]) ** 2, "k--", label="slope 2")
    ax.set_xlabel("Δx / L")
    ax.set_ylabel("L2 error of u at t = 0.25 (U = 1)")
    ax.set_title("decaying Taylor–Green vortex, Δt ∝ Δx²")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "gas_convergence.png"), dpi=130)
    plt.close(fig)


def main():
    csv_dir = sys.argv[1] if len(sys.argv) > 1 else "."
    os.makedirs(FIG, exist_ok=True)
    cavity_figure(csv_dir, [100], "gas_cavity_re100.png")
    cavity_figure(csv_dir, [400, 1000], "gas_cavity_re400_1000.png")
    convergence_figure(csv_dir)


if __name__ == "__main__":
    main()
