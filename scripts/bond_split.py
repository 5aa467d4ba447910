#!/usr/bin/python3
"""What the sticking collisions of a run were (issue #18 item 6): new bonds (the agglomerating
collisions) and re-collisions of bonded pairs, over the whole run and per window, with the
bonded fraction eta at the window's end. Reads run.h5's cumulative time series
(docs/output-format.md); needs a run that counted the split (new_bond_collisions present).

    scripts/bond_split.py RUN_DIR [RUN_DIR ...] [--windows 5]
"""
import argparse
import os

import h5py
import numpy as np


def split(run_dir, windows):
    with h5py.File(os.path.join(run_dir, "run.h5"), "r") as h:
        ts = h["time_series"]
        if "new_bond_collisions" not in ts:
            raise SystemExit(f"{run_dir}: no new_bond_collisions (run without bond tracking, or before issue #18 item 6)")
        t = ts["time"][:]
        series = {k: ts[k][:] for k in ("collisions", "agglomerating_collisions", "new_bond_collisions",
                                        "bonded_recollisions", "agglomerated_fraction")}
    edges = np.linspace(t[0], t[-1], windows + 1)
    rows = [(t[0], t[-1])] + list(zip(edges[:-1], edges[1:]))
    print(f"{run_dir}")
    print("  window [s]     collisions  sticking  new bonds  re-collisions  eta at end")
    for t0, t1 in rows:
        i0, i1 = np.searchsorted(t, t0), np.searchsorted(t, t1)
        d = {k: v[i1] - v[i0] for k, v in series.items() if k != "agglomerated_fraction"}
        n = d["collisions"]
        frac = {k: d[k] / n if n else float("nan") for k in d}
        print(f"  {t0:5.3f}-{t1:5.3f}  {n:12.0f}  {frac['agglomerating_collisions']:8.4f}  "
              f"{frac['new_bond_collisions']:9.4f}  {frac['bonded_recollisions']:13.4f}  "
              f"{series['agglomerated_fraction'][i1]:10.3f}")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--windows", type=int, default=5, help="equal windows after the whole-run line")
    a = ap.parse_args()
    for d in a.runs:
        split(d, a.windows)


if __name__ == "__main__":
    main()
