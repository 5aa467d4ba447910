#!/usr/bin/env python3
"""docs/figures/dem_vs_dsmc.png from `dem_verify dsmc OUT.csv` (tests/dem/run_verification.cpp).

Each path's elastic-box collision frequency over its own kinetic theory (DEM: 2D disks with
Henderson g0 at areal fraction phi; DSMC: 3D spheres with Carnahan-Starling g0 at
eps_s = 2/3 phi), and their ratio, which is the DEM frequency times the dimensional
correction nu_3D/nu_2D = 2 g0_CS/g0_H over the DSMC frequency (docs/dem.md).

  /usr/bin/python3 tests/dem/plot_dem_vs_dsmc.py OUT.csv docs/figures/dem_vs_dsmc.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def main(src, dst):
    rows = list(csv.DictReader(open(src)))
    phi = [float(r["phi"]) for r in rows]
    dem = [float(r["dem_ratio"]) for r in rows]
    dsmc = [float(r["dsmc_ratio"]) for r in rows]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(phi, dem, "o", label="DEM / 2D disk theory (Henderson g0)")
    ax.plot(phi, dsmc, "s", mfc="none", label="DSMC / 3D theory (Carnahan-Starling g0)")
    ax.plot(phi, [a / b for a, b in zip(dem, dsmc)], "x", color="k",
            label="DEM x (nu_3D/nu_2D) / DSMC")
    ax.axhspan(0.97, 1.03, color="0.9", zorder=0, label="+-3%")
    ax.axhline(1.0, color="0.5", lw=0.8)
    ax.set_xscale("log")
    ax.set_xlabel("areal solids fraction phi (DEM); DSMC at eps_s = 2/3 phi")
    ax.set_ylabel("collision frequency / theory")
    ax.set_ylim(0.9, 1.1)
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title("Elastic periodic box: DEM N = 1024, DSMC 5e4 parcels, 2 seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(dst, dpi=120)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
