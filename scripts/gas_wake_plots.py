#!/usr/bin/python3
"""Figures of the cylinder-wake verification (docs/gas.md sec. 8.7).

Usage: /usr/bin/python3 scripts/gas_wake_plots.py DIR

DIR holds what build/tests/gas/gas_wake_tool writes:
  wake_re40_fields.csv  the cell fields of a run (7th argument of the tool), e.g.
      gas_wake_tool 40 20 30 10 20 auto DIR/wake_re40_fields.csv
  convergence.txt       the RESULT lines of the convergence study (stdout of the tool), at
      Re = 20 and 40 and several D/dx in one domain
Writes docs/figures/gas_wake_re40.png and docs/figures/gas_wake_convergence.png.
"""
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG = os.path.join(ROOT, "docs", "figures")
# Dennis & Chang (1970), as listed by Taira & Colonius (2007) Table 3: C_D, L/D
DENNIS_CHANG = {20: (2.05, 0.94), 40: (1.52, 2.35)}


def wake_figure(path):
    data = np.genfromtxt(path, delimiter=",", names=True)
    xs, ys = np.unique(data["x"]), np.unique(data["y"])
    shape = (len(ys), len(xs))
    grid = {k: data[k].reshape(shape) for k in ("ux", "uy", "vorticity", "inside")}
    # the cylinder is the obstacle mask's centroid; D from its area
    inside = grid["inside"] > 0.5
    X, Y = np.meshgrid(xs, ys)
    xc, yc = X[inside].mean(), Y[inside].mean()
    d = 2.0 * np.sqrt(inside.sum() * (xs[1] - xs[0]) * (ys[1] - ys[0]) / np.pi)
    window = (np.abs(X[0] - xc) <= 3.0 * d), (Y[:, 0] - yc >= -2.0 * d) & (Y[:, 0] - yc <= 5.0 * d)
    sub = np.ix_(window[1], window[0])
    x, y = (xs[window[0]] - xc) / d, (ys[window[1]] - yc) / d
    u, v = grid["ux"][sub], grid["uy"][sub]
    w = np.ma.masked_where(inside[sub], grid["vorticity"][sub])
    fig, ax = plt.subplots(figsize=(5.0, 6.4))
    lim = 3.0
    cf = ax.contourf(x, y, np.clip(w, -lim, lim), levels=np.linspace(-lim, lim, 25), cmap="RdBu_r", extend="both")
    ax.contour(x, y, np.ma.masked_where(inside[sub], v), levels=[0.0], colors="k", linewidths=1.2)
    ax.streamplot(x, y, np.ma.masked_where(inside[sub], u), np.ma.masked_where(inside[sub], v), density=1.4,
                  color="0.25", linewidth=0.6, arrowsize=0.6)
    ax.add_patch(plt.Circle((0, 0), 0.5, color="0.6", zorder=3))
    l_dc = DENNIS_CHANG[40][1]
    ax.plot([0, 0], [0.5, 0.5 + l_dc], "g-", lw=2.5, label=f"Dennis & Chang L/D = {l_dc}", zorder=4)
    ax.set_aspect("equal")
    ax.set_xlabel("x / D")
    ax.set_ylabel("y / D (flow upwards)")
    ax.set_title("Re = 40: vorticity (ωD/U), streamlines,\nblack: v = 0 (recirculation boundary)")
    ax.legend(loc="lower right", fontsize=8)
    fig.colorbar(cf, ax=ax, shrink=0.8, label="ω D / U")
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "gas_wake_re40.png"), dpi=130)


def results(path):
    rows = []
    pattern = re.compile(r"(\w+)=([-+0-9.eE]+)")
    for line in open(path):
        if line.startswith("RESULT"):
            rows.append({k: float(v) for k, v in pattern.findall(line)})
    return rows


def richardson(n, f):
    """Order and extrapolated value from the three finest of resolutions n (ratio 2)."""
    (n1, f1), (n2, f2), (n3, f3) = sorted(zip(n, f))[-3:]
    p = np.log(abs((f1 - f2) / (f2 - f3))) / np.log(n2 / n1)
    return p, f3 + (f3 - f2) / ((n3 / n2) ** p - 1.0)


def convergence_figure(path):
    rows = results(path)
    fig, axes = plt.subplots(1, 2, figsize=(9.0, 3.8))
    for ax, key, label, index in ((axes[0], "CD", "C_D", 0), (axes[1], "L", "L / D", 1)):
        for re_, colour in ((20, "C0"), (40, "C3")):
            sel = sorted((r["n"], r[key]) for r in rows if r["re"] == re_)
            if not sel:
                continue
            n, f = map(np.array, zip(*sel))
            ax.plot(n, f, "o-", color=colour, label=f"Re = {re_}")
            if len(n) >= 3:
                p, f_inf = richardson(n, f)
                ax.axhline(f_inf, color=colour, ls=":", lw=1, label=f"Richardson (p = {p:.2f}): {f_inf:.3f}")
            ref = DENNIS_CHANG[re_][index]
            ax.axhspan(0.95 * ref, 1.05 * ref, color=colour, alpha=0.12)
            ax.axhline(ref, color=colour, ls="--", lw=1, label=f"Dennis & Chang {ref} (band ±5 %)")
        ax.set_xscale("log", base=2)
        ax.set_xlabel("D / Δx")
        ax.set_ylabel(label)
        ax.legend(fontsize=7)
    w = rows[0]
    fig.suptitle(f"Cylinder wake, free-slip channel {w['width']:g} D wide, inflow {w['up']:g} D, "
                 f"outflow {w['down']:g} D", fontsize=10)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "gas_wake_convergence.png"), dpi=130)


if __name__ == "__main__":
    directory = sys.argv[1]
    wake_figure(os.path.join(directory, "wake_re40_fields.csv"))
    convergence_figure(os.path.join(directory, "convergence.txt"))
