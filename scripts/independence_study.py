#!/usr/bin/env python3
"""Time-step and sub-cell independence study of the coupled riser (issue #7).

Every particle-step and sub-cell variant continues the *same* developed state (a checkpoint
of the base input at t_dev) for a short window with one numerical parameter changed, so that
the differences come from the parameter and not from the filling transient or a different
random history. The gas step cannot change on a restart (the clock counts gas steps), so
the gas-step pair are two runs from the start, compared over a longer window
[t_dev - 0.4 s, t_dev + window]. The headline statistics are compared in a table and a figure.

  scripts/independence_study.py [--input inputs/quickstart.yaml] [--develop 1.0]
      [--window 0.02] [--out runs/independence] [-j 2] [--fresh-only] [--fresh-lead 0.4]

--fresh-only runs just the gas-step pair (no developed state), for a longer window:
e.g. --develop 1.0 --window 1.6 --fresh-lead 0.4 compares them over 0.6-2.6 s.

Writes OUT/independence.{csv,md,png}. Uses /usr/bin/python3 (h5py, matplotlib).
"""
import argparse
import concurrent.futures as cf
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (label, overrides): particle time steps 1e-4 ... 1e-7 s at the default 2 x 2 sub-cells,
# then the sub-cell count at the largest step.
VARIANTS = [
    ("dt_p=1e-4, 2x2", {"particles.time_step": "1e-4 s"}),
    ("dt_p=1e-5, 2x2", {"particles.time_step": "1e-5 s"}),
    ("dt_p=1e-6, 2x2", {"particles.time_step": "1e-6 s"}),
    ("dt_p=1e-7, 2x2", {"particles.time_step": "1e-7 s"}),
    ("dt_p=1e-4, 1x1", {"particles.time_step": "1e-4 s", "collision.subcells": "[1, 1]"}),
    ("dt_p=1e-4, 4x4", {"particles.time_step": "1e-4 s", "collision.subcells": "[4, 4]"}),
    # From the start (fresh): gas and particle steps together, 1e-5, 1e-4 and 5e-4 s.
    ("fresh: dt_g=dt_p=1e-5", {"gas.time_step": "1e-5 s", "particles.time_step": "1e-5 s"}),
    ("fresh: dt_g=dt_p=1e-4", {"gas.time_step": "1e-4 s", "particles.time_step": "1e-4 s"}),
    ("fresh: dt_g=dt_p=5e-4", {"gas.time_step": "5e-4 s", "particles.time_step": "5e-4 s",
                               "run.series_interval": "5e-4 s"}),
]


def is_fresh(label):
    return label.startswith("fresh")


def window_of(args, label):
    t1 = args.develop + args.window
    return (args.develop - args.fresh_lead if is_fresh(label) else args.develop), t1


def run(cmd, log):
    with open(log, "w") as f:
        subprocess.run(cmd, check=True, stdout=f, stderr=subprocess.STDOUT)


def develop(args):
    base = os.path.join(args.out, "developed")
    if os.path.exists(os.path.join(base, "checkpoint.h5")):
        return base
    os.makedirs(args.out, exist_ok=True)
    run([args.riser, "run", args.input, "--out", base, "--overwrite", "--no-post", "--threads", str(args.threads),
         "--set", f"run.end_time={args.develop} s"], os.path.join(args.out, "developed.log"))
    return base


def variant(args, base, label, overrides):
    name = label.replace(": ", "_").replace(", ", "_").replace("=", "").replace(" ", "")
    d = os.path.join(args.out, name)
    if not os.path.exists(os.path.join(d, "post", "summary.json")):
        shutil.rmtree(d, ignore_errors=True)
        t0, t1 = window_of(args, label)
        sample = 5e-3 if is_fresh(label) else 1e-3   # restarts: 20 frames per window
        timing = ["--set", f"run.end_time={t1:.6g} s", "--set", f"run.sample_interval={sample:.6g} s"]
        if is_fresh(label):
            cmd = [args.riser, "run", args.input, "--out", d, "--no-post", "--threads", str(args.threads)] + timing
        else:
            shutil.copytree(base, d)
            cmd = [args.riser, "run", "--restart", d, "--no-post", "--threads", str(args.threads)] + timing
        for k, v in overrides.items():
            cmd += ["--set", f"{k}={v}"]
        run(cmd, d + ".log")
        run([args.riser, "post", d, "--window", f"{t0 + 1e-9:.9g}", f"{t1:.9g}", "--no-figures"],
            os.path.join(d, "post.log"))
    return label, d


def window_stats(d, t0, t1):
    """Headline statistics of one window from run.h5 and post/summary.json."""
    with open(os.path.join(d, "post", "summary.json")) as f:
        s = json.load(f)
    with h5py.File(os.path.join(d, "run.h5"), "r") as h:
        r = profile_stats(h, t0, t1)
    c = s["collisions"]
    return {
        "collisions": r["collisions"],
        "sticking_fraction": r["sticking_fraction"],
        "dsmc_rate": c["dsmc_rate_per_particle"],
        "kt_rate_cell": c["kt_rate_per_particle"],
        "kt_rate_subcell": c.get("kt_rate_per_particle_subcell", math.nan),
        "mean_solids_fraction": s["profiles"]["mean_solids_fraction"],
        "wall_over_centre": r["wall_over_centre"],
        "theta_subcell_mean": r["theta_subcell_mean"],
        "axial_velocity_wall": r["axial_velocity_wall"],
        "axial_velocity_centre": r["axial_velocity_centre"],
    }


def profile_stats(h, t0, t1):
    """The statistics over (t0, t1] that come from run.h5 alone (h an open run.h5)."""
    ts, f = h["time_series"], h["fields"]
    t = ts["time"][:]
    i0 = np.searchsorted(t, t0 + 1e-12) - 1
    i1 = np.nonzero((t > t0) & (t <= t1 + 1e-12))[0][-1]
    n_col = ts["collisions"][i1] - ts["collisions"][i0]
    # agglomerating_collisions counts every sticking collision, re-collisions of bonded pairs
    # included (docs/output-format.md, issue #18 item 6): a sticking fraction.
    n_agg = ts["agglomerating_collisions"][i1] - ts["agglomerating_collisions"][i0]
    ft = f["time"][:]
    fs = (ft > t0) & (ft <= t1 + 1e-12)
    eps = f["solids_fraction"][fs].mean(axis=0)      # (ny, nx)
    theta = f["granular_temperature_subcell"][fs].mean(axis=0)
    vy = f["solids_velocity_y"][fs].mean(axis=0)
    ny, nx = eps.shape
    mid = slice(ny // 4, 3 * ny // 4)                    # away from inlet and outlet
    c = slice(nx // 2 - 1, nx // 2 + 1)
    return {
        "collisions": int(n_col),
        "sticking_fraction": n_agg / n_col if n_col else math.nan,
        "wall_over_centre": 0.5 * (eps[mid, 0].mean() + eps[mid, -1].mean()) / eps[mid, c].mean(),
        "theta_subcell_mean": float(np.nanmean(theta[mid])),
        "axial_velocity_wall": float(0.5 * (vy[mid, 0].mean() + vy[mid, -1].mean())),
        "axial_velocity_centre": float(vy[mid, c].mean()),
    }


BATCHES = 6  # sub-windows of a fresh run, for batch-mean standard errors
BATCHED = ("sticking_fraction", "wall_over_centre", "axial_velocity_wall", "axial_velocity_centre")


def batch_errors(d, t0, t1):
    """Standard error of each BATCHED statistic from BATCHES equal sub-windows (batch means:
    the flow's memory is far shorter than a sub-window, so they are nearly independent)."""
    edges = np.linspace(t0, t1, BATCHES + 1)
    with h5py.File(os.path.join(d, "run.h5"), "r") as h:
        b = [profile_stats(h, a, z) for a, z in zip(edges[:-1], edges[1:])]
    return {k + "_se": float(np.std([x[k] for x in b], ddof=1) / math.sqrt(BATCHES)) for k in BATCHED}


def write(args, rows):
    keys = list(rows[0][1].keys())
    with open(os.path.join(args.out, "independence.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["variant"] + keys)
        for label, r in rows:
            w.writerow([label] + [f"{r[k]:.5g}" for k in keys])
    with open(os.path.join(args.out, "independence.md"), "w") as f:
        f.write(f"Window {args.develop} - {args.develop + args.window} s of `{os.path.relpath(args.input, ROOT)}`, "
                f"continued from one checkpoint at {args.develop} s; the fresh runs start from rest and are "
                f"averaged over {args.develop - args.fresh_lead:.2g} - {args.develop + args.window:.3g} s.\n\n")
        f.write("| variant | " + " | ".join(keys) + " |\n|" + "---|" * (len(keys) + 1) + "\n")
        for label, r in rows:
            f.write(f"| {label} | " + " | ".join(f"{r[k]:.4g}" for k in keys) + " |\n")
    if args.fresh_only:
        figure_gas_step(args, rows)
    else:
        figure(args, rows)


def figure_gas_step(args, rows):
    """The fresh gas-step runs: each batched statistic against the gas step, +-1 standard error."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dt = [float(l.split("=")[-1]) for l, _ in rows]
    fig, ax = plt.subplots(1, 4, figsize=(15, 3.6))
    titles = {"sticking_fraction": "sticking fraction", "wall_over_centre": "ε_s wall / centre",
              "axial_velocity_wall": "v_s wall [m/s]", "axial_velocity_centre": "v_s centre [m/s]"}
    for a, k in zip(ax, BATCHED):
        a.errorbar(dt, [r[k] for _, r in rows], [r[k + "_se"] for _, r in rows], fmt="o-", capsize=3)
        a.set(xscale="log", xlabel="gas and particle step [s]", title=titles[k])
    t0, t1 = window_of(args, rows[0][0])
    fig.suptitle(f"gas-step runs from rest, averaged over {t0:.2g}-{t1:.3g} s (±1 s.e., {BATCHES} batch means)")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "independence.png"), dpi=110)


def figure(args, rows):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    dts = [r for l, r in rows if l.endswith("2x2")]
    dt = [1e-4, 1e-5, 1e-6, 1e-7][:len(dts)]
    fig, ax = plt.subplots(1, 3, figsize=(13, 3.8))
    # Error bars: Poisson on the collision count, binomial on the sticking fraction.
    ax[0].errorbar(dt, [r["dsmc_rate"] for r in dts], [r["dsmc_rate"] / math.sqrt(r["collisions"]) for r in dts],
                   fmt="o-", capsize=3, label="DSMC (±1σ Poisson)")
    ax[0].plot(dt, [r["kt_rate_subcell"] for r in dts], "s--", label="kinetic theory, sub-cell θ")
    ax[0].set_ylim(0, None)
    ax[0].set(xscale="log", xlabel="particle time step [s]", ylabel="collisions per particle per s",
              title="collision frequency (2x2 sub-cells)")
    ax[0].legend()
    ax[1].errorbar(dt, [r["sticking_fraction"] for r in dts],
                   [math.sqrt(r["sticking_fraction"] * (1 - r["sticking_fraction"]) / r["collisions"])
                    for r in dts], fmt="o-", capsize=3, label="sticking fraction (±1σ)")
    ax[1].plot(dt, [r["wall_over_centre"] for r in dts], "s-", label="ε_s wall / centre")
    ax[1].set(xscale="log", xlabel="particle time step [s]", title="outcome and profile")
    ax[1].legend()
    sub = [(l, r) for l, r in rows if l.startswith("dt_p=1e-4")]
    n = [{"1x1": 1, "2x2": 2, "4x4": 4}[l.split(", ")[1]] for l, _ in sub]
    order = np.argsort(n)
    ax[2].plot(np.array(n)[order], [sub[i][1]["dsmc_rate"] for i in order], "o-", label="DSMC")
    ax[2].plot(np.array(n)[order], [sub[i][1]["kt_rate_subcell"] for i in order], "s--",
               label="kinetic theory, sub-cell θ")
    ax[2].set(xscale="log", yscale="log", xlabel="sub-cells per cell side", ylabel="collisions per particle per s",
              title="sub-cell dependence (dt_p = 1e-4 s)")
    ax[2].set_xticks([1, 2, 4], ["1", "2", "4"])
    ax[2].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "independence.png"), dpi=110)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--input", default=os.path.join(ROOT, "inputs", "quickstart.yaml"))
    p.add_argument("--riser", default=os.path.join(ROOT, "build", "app", "riser"))
    p.add_argument("--develop", type=float, default=1.0, help="time of the developed state [s]")
    p.add_argument("--window", type=float, default=0.02, help="length of each variant's window [s]")
    p.add_argument("--out", default=os.path.join(ROOT, "runs", "independence"))
    p.add_argument("-j", type=int, default=2, help="variants run side by side")
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--fresh-only", action="store_true", help="only the gas-step variants (runs from rest)")
    p.add_argument("--fresh-lead", type=float, default=0.4,
                   help="the fresh runs' window starts this long before --develop [s]")
    args = p.parse_args()
    variants = [v for v in VARIANTS if is_fresh(v[0])] if args.fresh_only else VARIANTS
    base = None if args.fresh_only else develop(args)
    with cf.ThreadPoolExecutor(args.j) as ex:
        done = list(ex.map(lambda v: variant(args, base, *v), variants))
    rows = []
    for label, d in done:
        r = window_stats(d, *window_of(args, label))
        if args.fresh_only:
            r.update(batch_errors(d, *window_of(args, label)))
        rows.append((label, r))
    write(args, rows)
    print(open(os.path.join(args.out, "independence.md")).read())
    return 0


if __name__ == "__main__":
    sys.exit(main())
