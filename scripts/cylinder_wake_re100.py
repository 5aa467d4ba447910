#!/usr/bin/python3
"""The Re = 100 shedding wake of inputs/cylinder_wake_re100.yaml (Schaefer & Turek 1996, 2D-2):
Strouhal number, drag and lift from run.h5, and the figure of docs/cylinder-wake.md sec. 6.

Usage:
  /usr/bin/python3 scripts/cylinder_wake_re100.py RUN_DIR [RUN_DIR ...]   # a table, one line per run
  /usr/bin/python3 scripts/cylinder_wake_re100.py --figure RUN_DIR [RUN_DIR ...]
      # docs/figures/cylinder_wake_re100.png: the first run's vorticity, forces and lift
      # spectrum; St against dt for every run given (the grid and time-step study)

Each RUN_DIR is a `riser run` of the input (any --set of nx, ny, time_step). The analysis
window is the last `--window` seconds (default 3 s, about 9 periods, after the growth of the
shedding). The coefficients are C = F / (0.5 rho U^2 D depth) with the benchmark's rho = 1,
U = 1 (the mean inflow), D = 0.1, depth = 1 (read from the run's config).
St = f D / U with f from the up-crossings of the lift through its mean (linear interpolation
between samples): f = (number of periods) / (time between the first and last up-crossing).
"""
import argparse
import os

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG = os.path.join(ROOT, "docs", "figures")
# Schaefer & Turek (1996) Table 4, benchmark 2D-2: the bands of the reference solutions.
ST_BAND = (0.2950, 0.3050)
CD_MAX_BAND = (3.2200, 3.2400)
CL_MAX_BAND = (0.9900, 1.0100)
RHO, U, D = 1.0, 1.0, 0.1


def load(run):
    with h5py.File(os.path.join(run, "run.h5"), "r") as f:
        ts = f["time_series"]
        t = ts["time"][:]
        depth = f["grid"].attrs["depth"]
        q = 0.5 * RHO * U * U * D * depth
        lift = ts["obstacle_0_force_x"][:] / q  # across the flow (the benchmark's y)
        drag = ts["obstacle_0_force_y"][:] / q  # along the flow (+y here)
        nx = int(f["grid"].attrs["nx"])
        dt = t[1] - t[0]
    return t, drag, lift, nx, dt


def up_crossings(t, s):
    """Times where s - mean(s) crosses zero upwards, interpolated linearly."""
    c = s - s.mean()
    k = np.nonzero((c[:-1] < 0.0) & (c[1:] >= 0.0))[0]
    return t[k] - c[k] * (t[k + 1] - t[k]) / (c[k + 1] - c[k])


def analyse(run, window):
    t, drag, lift, nx, dt = load(run)
    sel = t >= t[-1] - window
    tc = up_crossings(t[sel], lift[sel])
    res = {"run": run, "nx": nx, "D/dx": nx / 4.1, "dt": dt, "end": t[-1]}
    if len(tc) < 3:
        res.update(St=float("nan"), periods=len(tc) - 1)
        return res
    periods = np.diff(tc)
    f = (len(tc) - 1) / (tc[-1] - tc[0])
    whole = (t >= tc[0]) & (t <= tc[-1])
    res.update(St=f * D / U, periods=len(periods), period_spread=(periods.max() - periods.min()) / periods.mean(),
               cd_mean=drag[whole].mean(), cd_max=drag[whole].max(), cl_max=lift[whole].max(),
               cl_min=lift[whole].min(), cl_amp=0.5 * (lift[whole].max() - lift[whole].min()))
    # the amplitude in the first and the last period of the window: is the cycle steady?
    first = (t >= tc[0]) & (t < tc[1])
    last = (t >= tc[-2]) & (t <= tc[-1])
    res["amp_drift"] = (np.ptp(lift[last]) - np.ptp(lift[first])) / np.ptp(lift[last])
    return res


def table(runs, window):
    print("| run | D/dx | dt (s) | periods | St | C_D mean | C_D max | C_L max | C_L min | period spread | amplitude drift |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for run in runs:
        r = analyse(run, window)
        if np.isnan(r["St"]):
            print(f"| {os.path.basename(run)} | {r['D/dx']:.0f} | {r['dt']:.4g} | no shedding | | | | | | | |")
            continue
        print(f"| {os.path.basename(run)} | {r['D/dx']:.0f} | {r['dt']:.4g} | {r['periods']} | {r['St']:.4f} | "
              f"{r['cd_mean']:.4f} | {r['cd_max']:.4f} | {r['cl_max']:.4f} | {r['cl_min']:.4f} | "
              f"{r['period_spread']:.1e} | {r['amp_drift']:+.1e} |")


def figure(run, window, study):
    t, drag, lift, nx, dt = load(run)
    r = analyse(run, window)
    with h5py.File(os.path.join(run, "run.h5"), "r") as f:
        x, y = f["grid/x"][:], f["grid/y"][:]
        w = f["fields/gas_vorticity"][-1]
        mask = f["fields/obstacle_mask"][-1]
        tf = f["fields/time"][-1]
    fig = plt.figure(figsize=(13, 7.5))
    gs = fig.add_gridspec(2, 3, height_ratios=[1.0, 1.25])
    ax = fig.add_subplot(gs[0, :])
    # the benchmark's orientation: flow to the right (our y), across the channel up (our x)
    # transposed, the picture is mirrored: -w is the vorticity in the benchmark's (x along, y across) frame
    wm = np.ma.masked_where(mask > 0.5, -w).T
    lim = 30.0
    im = ax.pcolormesh(y, x, wm, cmap="RdBu_r", vmin=-lim, vmax=lim, shading="auto")
    ax.add_patch(plt.Circle((0.2, 0.2), 0.05, color="0.4"))
    ax.set_aspect("equal")
    ax.set_xlabel("streamwise (m; riser y)")
    ax.set_ylabel("across (m; riser x)")
    ax.set_title(f"vorticity in the benchmark frame (1/s, clipped at ±{lim:g}) at t = {tf:.2f} s, D/dx = {nx / 4.1:.0f}, dt = {dt * 1e3:.2g} ms")
    fig.colorbar(im, ax=ax, fraction=0.02, pad=0.01)
    ax1 = fig.add_subplot(gs[1, 0])
    ax1.plot(t, lift, lw=0.7, color="tab:blue")
    ax1.set_ylim(-1.3, 1.3)
    ax1.set_ylabel("C_L (lift)", color="tab:blue")
    ax1.axvspan(t[-1] - window, t[-1], color="0.92", zorder=0)
    ax1.set_xlabel("t (s); grey: analysis window")
    axd = ax1.twinx()
    axd.plot(t, drag, lw=0.7, color="tab:red")
    axd.set_ylim(3.0, 3.9)
    axd.axhspan(*CD_MAX_BAND, color="tab:red", alpha=0.25)
    axd.set_ylabel("C_D (drag); band: S&T C_D,max", color="tab:red")
    ax1.set_title(f"St = {r['St']:.4f}, C_D,max = {r['cd_max']:.3f}, C_L,max = {r['cl_max']:.3f}", fontsize=10)
    ax2 = fig.add_subplot(gs[1, 1])
    sel = t >= t[-1] - window
    s = lift[sel] - lift[sel].mean()
    n = 16 * len(s)  # zero-padded: a smooth peak between the 1/window bins
    spec = np.abs(np.fft.rfft(s * np.hanning(len(s)), n)) ** 2
    st = np.fft.rfftfreq(n, dt) * D / U
    ax2.semilogy(st, spec / spec.max(), lw=0.9)
    ax2.axvspan(*ST_BAND, color="tab:orange", alpha=0.4, label="Schäfer & Turek: 0.295–0.305")
    ax2.set_xlim(0, 1.0)
    ax2.set_ylim(1e-6, 2)
    ax2.set_xlabel("St = f D / U")
    ax2.set_ylabel("lift power (normalised)")
    ax2.legend(fontsize=8, loc="upper right")
    ax3 = fig.add_subplot(gs[1, 2])
    rows = [analyse(d, window) for d in study]
    for n_cells, marker in ((10, "o"), (20, "s")):
        pts = sorted((q["dt"] * 1e3, q["St"]) for q in rows if round(q["D/dx"]) == n_cells)
        if pts:
            ax3.plot(*zip(*pts), marker=marker, label=f"D/dx = {n_cells}")
    # The estimate of docs/cylinder-wake.md sec. 6: D/dx = 20 Richardson-corrected in space (p = 2,
    # from D/dx = 10 and 20 at one dt) and in time (p = 1, the D/dx = 10 runs at the two smallest dt).
    by = {(round(q["D/dx"]), round(q["dt"] * 1e4)): q["St"] for q in rows}
    if {(10, 20), (20, 20), (10, 10), (10, 5)} <= by.keys():
        est = by[20, 20] + (by[20, 20] - by[10, 20]) / 3.0 + (2.0 * by[10, 5] - by[10, 10] - by[10, 20])
        ax3.plot([0.0], [est], "k*", ms=11, label=f"estimate dx, dt → 0: {est:.4f}")
    ax3.axhspan(*ST_BAND, color="tab:orange", alpha=0.4, label="Schäfer & Turek")
    ax3.set_xlim(left=-0.15)
    ax3.set_xlabel("dt (ms)")
    ax3.set_ylabel("St")
    ax3.set_title("grid and time-step study", fontsize=10)
    ax3.legend(fontsize=8)
    fig.tight_layout()
    os.makedirs(FIG, exist_ok=True)
    out = os.path.join(FIG, "cylinder_wake_re100.png")
    fig.savefig(out, dpi=110)
    print("wrote", out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--figure", action="store_true")
    ap.add_argument("--window", type=float, default=3.0)
    a = ap.parse_args()
    if a.figure:  # the first run's field and series; all runs in the study panel
        figure(a.runs[0], a.window, a.runs)
    else:
        table(a.runs, a.window)


if __name__ == "__main__":
    main()
