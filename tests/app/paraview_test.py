#!/usr/bin/python3
"""ParaView for real (issue #24): run.xmf of a DSMC run (the quickstart, 0.2 s) and of a DEM
run (the DEM small riser, 50 ms) opened in ParaView with its default reader for .xmf, as a user
does (tests/app/paraview_view.py, under pvpython, in an Xvfb of its own when there is no display).

At the last time step ParaView must give every cell field of run.h5 and the last parcel snapshot (its
points at (x, y, 0) and its six per-parcel arrays) with the same values and ranges as run.h5,
and a PNG of the solids fraction that is not blank: the riser's part of the picture has many
colours, not one.

  paraview_test.py RISER_BINARY SOURCE_DIR WORK_DIR
Exit 0 on success, 1 on a failure, 77 (skipped) when ParaView or Xvfb is not installed, unless
RISER_WITH_PARAVIEW=1 (set by .ci/run, for which scripts/setup.sh installs them): then their
absence is a failure.
"""
import os
import shutil
import subprocess
import sys

import h5py
import matplotlib.image
import numpy as np

CASES = [("DSMC quickstart", "inputs/quickstart.yaml", "0.2"),
         ("DEM small riser", "inputs/dem_small_riser.yaml", "0.05")]
PARCEL_ARRAYS = ["u", "v", "w", "diameter", "id", "agglomerate"]


class Display:
    """The display ParaView renders on: $DISPLAY, or an Xvfb of our own (one for the whole test:
    an xvfb-run per picture raced the X server of the one before, "bad X server connection")."""

    def __init__(self):
        self.server = None
        if os.environ.get("DISPLAY"):
            self.env = dict(os.environ)
            return
        read, write = os.pipe()
        # -displayfd: the server picks a free display and writes its number once it accepts clients.
        # -noreset: an X server resets when its last client leaves, and refused the next one then.
        self.server = subprocess.Popen(["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x1024x24",
                                        "-nolisten", "tcp", "-noreset"], pass_fds=(write,),
                                       stderr=subprocess.DEVNULL)
        os.close(write)
        with os.fdopen(read) as f:
            number = f.readline().strip()
        assert number, "Xvfb did not start"
        self.env = dict(os.environ, DISPLAY=":" + number)

    def close(self):
        if self.server:
            self.server.terminate()
            self.server.wait()


def missing_tools():
    tools = ["pvpython"] + ([] if os.environ.get("DISPLAY") else ["Xvfb"])
    return [t for t in tools if shutil.which(t) is None]


def view_in_paraview(display, source, run_dir):
    npz, png = os.path.join(run_dir, "paraview.npz"), os.path.join(run_dir, "solids_fraction.png")
    script = os.path.join(source, "tests", "app", "paraview_view.py")
    r = subprocess.run(["pvpython", script, os.path.join(run_dir, "run.xmf"), npz, png], capture_output=True,
                       text=True, timeout=600, env=display.env)
    assert r.returncode == 0 and os.path.exists(npz), f"ParaView failed ({r.returncode}):\n{r.stdout}\n{r.stderr}"
    print("  " + r.stdout.strip().splitlines()[-1])
    return dict(np.load(npz)), png


def same(name, paraview, h5):
    assert paraview.shape == h5.shape, f"{name}: {paraview.shape} values in ParaView, {h5.shape} in run.h5"
    assert np.array_equal(paraview, h5), f"{name}: ParaView's values differ from run.h5's"
    assert (paraview.min(), paraview.max()) == (h5.min(), h5.max()), f"{name}: ranges differ"


def check_arrays(seen, run_h5):
    with h5py.File(run_h5, "r") as f:
        frames, snapshots = f["fields/time"][()], f["parcels/time"][()]
        assert float(seen["time"]) == frames[-1] == snapshots[-1], "the last time step is not the run's last"
        fields = [k for k in seen if k.startswith("field/")]
        # Every cell field of run.h5 (all but fields/time) reaches ParaView.
        assert len(fields) == len(f["fields"]) - 1, f"ParaView read {len(fields)} of {len(f['fields']) - 1} fields"
        for key in fields:
            same(key, seen[key], f["fields"][key[6:]][-1].ravel())
        frame = f[f"parcels/frame_{len(snapshots) - 1}"]
        points = seen["points"]
        assert int(seen["parcel_cells"]) == len(points) == len(frame["x"]), "one vertex per parcel"
        same("parcel x", points[:, 0], frame["x"][()])
        same("parcel y", points[:, 1], frame["y"][()])
        same("parcel z", points[:, 2], frame["z"][()])
        for name in PARCEL_ARRAYS:
            same("parcel " + name, seen["parcel/" + name], frame[name][()])
        print(f"  {len(fields)} fields of {int(seen['cells'])} cells and {len(points)} parcels equal run.h5's at "
              f"t = {float(seen['time'])} s")


def check_picture(png):
    """The riser's part of the picture (left of the colour bar) shows a field, not one colour."""
    image = matplotlib.image.imread(png)[:, :300, :3]
    colours = np.unique((image.reshape(-1, 3) * 255).round().astype(int), axis=0)
    painted = np.any(image < 0.98, axis=2).mean()
    assert len(colours) >= 20 and painted > 0.2, f"{png} looks blank: {len(colours)} colours, {painted:.0%} painted"
    print(f"  {png}: {len(colours)} colours over {painted:.0%} of the riser's part")


def main(riser, source, work):
    missing = missing_tools()
    if missing:
        if os.environ.get("RISER_WITH_PARAVIEW") == "1":
            print(f"RISER_WITH_PARAVIEW=1 but {', '.join(missing)} is missing (scripts/setup.sh installs it)")
            return 1
        print(f"{', '.join(missing)} not installed: skipped")
        return 77
    shutil.rmtree(work, ignore_errors=True)
    display = Display()
    try:
        for name, config, end in CASES:
            run_dir = os.path.join(work, os.path.basename(config).split(".")[0])
            subprocess.run([riser, "run", os.path.join(source, config), "--out", run_dir, "--no-post", "--threads",
                            "1", "--set", f"run.end_time={end}"], check=True, capture_output=True)
            print(name + ":")
            seen, png = view_in_paraview(display, source, run_dir)
            check_arrays(seen, os.path.join(run_dir, "run.h5"))
            check_picture(png)
    finally:
        display.close()
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
