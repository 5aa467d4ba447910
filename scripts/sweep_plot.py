#!/usr/bin/env python3
"""Overlay figures across the cases of a sweep (cf. seed 000 Figs. 17-21).

  sweep_plot.py SWEEP_OUTPUT_DIR

Reads each finished case's run.h5 (docs/output-format.md) and draws, time-averaged over the
last 60 % of the frames: the lateral solids-fraction profile and the lateral granular-
temperature profile (both averaged over the middle third of the height), and the axial
solids-fraction profile. Writes SWEEP_OUTPUT_DIR/overlay.png.
"""
import json
import sys
from pathlib import Path

import h5py
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def profiles(run_h5):
    with h5py.File(run_h5, "r", locking=False) as f:
        x = f["grid/x"][:] * 1e3
        y = f["grid/y"][:]
        eps = f["fields/solids_fraction"]
        theta = f["fields/granular_temperature"]
        n = eps.shape[0]
        first = int(0.4 * n)
        e = eps[first:].mean(axis=0)
        t = theta[first:].mean(axis=0)
    ny = len(y)
    band = slice(ny // 3, 2 * ny // 3)
    return x, y, e[band].mean(axis=0), t[band].mean(axis=0), e.mean(axis=1)


def main():
    out = Path(sys.argv[1])
    manifest = json.loads((out / "manifest.json").read_text())
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    drawn = 0
    for name, case in sorted(manifest["cases"].items()):
        run = Path(case["dir"]) / "run.h5"
        if case.get("state") != "done" or not run.exists():
            continue
        x, y, e, t, axial = profiles(run)
        ax[0].plot(x, e, label=name)
        ax[1].plot(x, t, label=name)
        ax[2].plot(axial, y, label=name)
        drawn += 1
    if drawn == 0:
        sys.exit("no finished case to plot")
    ax[0].set(xlabel="x [mm]", ylabel="time-averaged solids fraction [-]",
              title="lateral profile, middle third (cf. Figs. 17, 20)")
    ax[1].set(xlabel="x [mm]", ylabel="granular temperature [m²/s²]",
              title="lateral profile, middle third (cf. Figs. 18, 21)")
    ax[2].set(xlabel="time-averaged solids fraction [-]", ylabel="height y [m]", title="axial profile")
    for a in ax:
        a.grid(alpha=0.3)
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "overlay.png", dpi=110)
    print(f"wrote {out / 'overlay.png'}")


if __name__ == "__main__":
    main()
