#!/usr/bin/python3
"""Figures of the cylinder-wake verification (docs/gas.md sec. 8.7).

Usage: /usr/bin/python3 scripts/gas_wake_plots.py DIR

DIR holds what build/tests/gas/gas_wake_tool writes:
  wake_re40_fields.csv  the cell fields of a run (7th argument of the tool), e.g. the
      test's case: WAKE_CFL=4 WAKE_STEADY=3e-4 gas_wake_tool 40 16 60 20 15 auto DIR/wake_re40_fields.csv
  convergence.txt       the RESULT lines of the convergence study (stdout of the tool), at
      Re = 20 and 40 and D/dx = 10, 20, 40 in one domain:
      WAKE_CFL=4 WAKE_STEADY=3e-4 gas_wake_tool RE N 15 5 10 auto
  test_domain.txt       RESULT lines in the test's domain at D/dx = 10 and 16:
      WAKE_CFL=4 WAKE_STEADY=3e-4 gas_wake_tool RE N 60 20 15 auto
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
    # the CSV has 6 digits: rebuild the uniform cell centres
    xs, ys = np.linspace(xs[0], xs[-1], len(xs)), np.linspace(ys[0], ys[-1], len(ys))
    if grid["inside"][:, 0].any():  # the half channel x >= 0 of the tests: mirror about the axis x = 0
        sign = {"ux": -1.0, "uy": 1.0, "vorticity": -1.0, "inside": 1.0}
        grid = {k: np.hstack([sign[k] * a[:, ::-1], a]) for k, a in grid.items()}
        xs = np.concatenate([-xs[::-1], xs])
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


def convergence_figure(path, test_path):
    rows, test = results(path), results(test_path)
    fig, axes = plt.subplots(1, 2, figsize=(9.5, 3.9))
    ax = axes[0]  # discretisation error against the Richardson limit, log-log
    for key, label, marker in (("CD", "C_D", "o"), ("L", "L/D", "s")):
        for re_, colour in ((20, "C0"), (40, "C3")):
            n, f = map(np.array, zip(*sorted((r["n"], r[key]) for r in rows if r["re"] == re_)))
            p, f_inf = richardson(n, f)
            ax.loglog(n, np.abs(f - f_inf) / f_inf, marker + "-", color=colour,
                      label=f"{label}, Re = {re_} (p = {p:.1f})", mfc="none" if key == "L" else colour)
    n_ref = np.array([10.0, 40.0])
    ax.loglog(n_ref, 0.05 * (n_ref / 10.0) ** -1, "k:", lw=1, label="first order")
    ax.loglog(n_ref, 0.02 * (n_ref / 10.0) ** -2, "k--", lw=1, label="second order")
    ax.set_xlabel("D / Δx")
    ax.set_ylabel("|f − f_Richardson| / f")
    w = rows[0]
    ax.set_title(f"grid convergence (channel {w['width']:g} D, inflow {w['up']:g} D)", fontsize=9)
    ax.legend(fontsize=7)
    ax = axes[1]  # the test's domain against Dennis & Chang
    for key, index, marker in (("CD", 0, "o"), ("L", 1, "s")):
        for re_, colour in ((20, "C0"), (40, "C3")):
            n, f = map(np.array, zip(*sorted((r["n"], r[key]) for r in test if r["re"] == re_)))
            ax.plot(n, f / DENNIS_CHANG[re_][index], marker + "-", color=colour,
                    mfc="none" if key == "L" else colour, label=f"{'C_D' if key == 'CD' else 'L/D'}, Re = {re_}")
    ax.axhspan(0.95, 1.05, color="0.85", label="±5 % (the test)")
    ax.axhline(1.0, color="k", lw=0.8)
    ax.set_xlabel("D / Δx")
    ax.set_ylabel("value / Dennis & Chang (1970)")
    t = test[0]
    ax.set_title(f"test domain (channel {t['width']:g} D, inflow {t['up']:g} D, outflow {t['down']:g} D)", fontsize=9)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(FIG, "gas_wake_convergence.png"), dpi=130)


if __name__ == "__main__":
    directory = sys.argv[1]
    wake_figure(os.path.join(directory, "wake_re40_fields.csv"))
    convergence_figure(os.path.join(directory, "convergence.txt"), os.path.join(directory, "test_domain.txt"))
