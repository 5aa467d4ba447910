#!/usr/bin/python3
"""Watching a run while it runs (issue #25), as a user would.

Runs the tiny riser twice: once with nobody looking (the reference), once while this script
opens run.h5.partial with h5py again and again, runs `riser post` and `riser status` on it
(the C++ reader of postproc/), and reads the fields run.xmf points ParaView to. Everything
read while the run goes on must equal the reference's first samples, bit for bit: the readers
saw a consistent file. The watched run's finished run.h5 must be identical, dataset by
dataset, to the reference: the readers did not disturb the writer. If ParaView's Python
module is installed, run.xmf of the running run is also opened in ParaView.

  watch_running_run.py RISER_BINARY SOURCE_DIR WORK_DIR
Exit 0 on success, 1 on a failure, 77 (skipped) without h5py.
"""
import os
import re
import shutil
import subprocess
import sys
import time

try:
    import h5py
    import numpy as np
except ImportError:
    print("h5py or numpy missing: skipped")
    sys.exit(77)

RUN_ARGS = ["--no-post", "--threads", "1", "--set", "run.end_time=0.3"]


def run_reference(riser, config, out):
    subprocess.run([riser, "run", config, "--out", out, "--overwrite"] + RUN_ARGS, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    with h5py.File(os.path.join(out, "run.h5"), "r") as f:
        return {name: f[name][()] for name in datasets(f)}


def datasets(f):
    names = []
    f.visititems(lambda name, obj: names.append(name) if isinstance(obj, h5py.Dataset) else None)
    return names


class Watcher:
    """Checks every view of the running run against the reference and counts the views."""

    def __init__(self, riser, run_dir, reference):
        self.riser, self.dir, self.ref = riser, run_dir, reference
        self.h5_reads = self.refused = self.interrupted = self.posts_in_progress = self.statuses_running = 0
        self.xmf_frames_checked = 0
        self.paraview = None  # ParaView opening run.xmf of the running run, in the background

    def check_prefix(self, name, data, count):
        ref = self.ref[name]
        assert count <= len(ref), f"{name}: {count} samples read, the run wrote {len(ref)}"
        assert np.array_equal(data[:count], ref[:count]), f"{name}: first {count} differ from the reference"

    def read_h5(self):
        path = os.path.join(self.dir, "run.h5.partial")
        try:
            f = h5py.File(path, "r", swmr=True)
        except OSError:
            self.refused += 1  # not created yet, just renamed, or a moment the writer took it back
            return
        try:
            with f:
                self.compare(f)
        except (OSError, KeyError, RuntimeError):
            # The writer takes the file back for a moment as the run ends (to record its
            # status): HDF5 may then fail a read, never return wrong values.
            self.interrupted += 1
            return
        self.h5_reads += 1

    def compare(self, f):
        """Each dataset grows on its own: the samples in every series (fields, snapshots listed
        in /parcels/time) are complete, and must be the reference's."""
        n = min(len(f["time_series"][name]) for name in f["time_series"])
        for name in f["time_series"]:
            self.check_prefix("time_series/" + name, f["time_series"][name][()], n)
        m = min(len(f["fields"][name]) for name in f["fields"])
        for name in ("fields/time", "fields/solids_fraction", "fields/gas_velocity_y", "fields/parcel_count"):
            self.check_prefix(name, f[name][()], m)
        if "parcels" in f:
            for k in range(len(f["parcels/time"])):
                for column in ("x", "v", "agglomerate", "size_distribution"):
                    name = f"parcels/frame_{k}/{column}"
                    assert np.array_equal(f[name][()], self.ref[name]), name

    def post(self):
        r = subprocess.run([self.riser, "post", self.dir, "--no-figures"], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        m = re.search(r"run still in progress, up to t = (\S+) s", r.stdout)
        if m:
            assert float(m.group(1)) <= self.ref["fields/time"][-1] + 1e-12, r.stdout
            self.posts_in_progress += 1

    def status(self):
        r = subprocess.run([self.riser, "status", self.dir], capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        if ": running (process " in r.stdout:
            assert "simulated time: " in r.stdout, r.stdout
            self.statuses_running += 1

    def xmf(self):
        """The fields run.xmf names, read the way ParaView reads them (raw bytes of run.h5.partial
        while running, of run.h5 once finished)."""
        path = os.path.join(self.dir, "run.xmf")
        if not os.path.exists(path):
            return
        with open(path) as x:
            text = x.read()
        items = re.findall(r'<Attribute Name="(\w+)".*?Seek="(\d+)" Dimensions="(\d+) (\d+)">([^<]+)</DataItem>',
                           text, re.S)
        if not items:
            return  # no frame yet
        frames = text.count('<Grid Name="frame_')  # the field frames (a finished run.xmf also has snapshots)
        view = self.view("xmf_raw", items[0][4])
        if view is None:
            return  # renamed to run.h5 since run.xmf was read
        for k, (name, seek, ny, nx, file) in enumerate(items):
            frame = k // (len(items) // frames)
            values = np.fromfile(os.path.join(view, file), dtype="<f8", count=int(ny) * int(nx), offset=int(seek))
            assert np.array_equal(values, self.ref["fields/" + name][frame].ravel()), f"run.xmf {name} frame {frame}"
        self.xmf_frames_checked = max(self.xmf_frames_checked, frames)
        if self.paraview is None:
            view = self.view("xmf_paraview", items[0][4])
            if view is not None:
                with open(os.path.join(view, "run.xmf"), "w") as x:
                    x.write(text)
                self.paraview = ParaViewCheck(os.path.join(view, "run.xmf"))

    def view(self, name, file):
        """A directory with a second name (hard link) for the run's file, so that the run's
        final rename cannot pull it away from a reader; None if it is already renamed."""
        view = os.path.join(os.path.dirname(self.dir), name)
        shutil.rmtree(view, ignore_errors=True)
        os.makedirs(view)
        try:
            os.link(os.path.join(self.dir, file), os.path.join(view, file))
        except FileNotFoundError:
            return None
        return view


class ParaViewCheck:
    """Opens run.xmf in ParaView (if installed), in the background, and saves the last frame's
    solids fraction for result() to compare."""

    SCRIPT = (
        "import sys, numpy as np\n"
        "from paraview.simple import OpenDataFile\n"
        "from paraview import servermanager as sm\n"
        "from vtk.numpy_interface import dataset_adapter as dsa\n"
        "r = OpenDataFile(sys.argv[1]); t = r.TimestepValues\n"
        "t = list(t) if hasattr(t, '__len__') else [t]\n"
        "r.UpdatePipeline(t[-1])\n"
        "a = dsa.WrapDataObject(sm.Fetch(r)).CellData['solids_fraction']\n"
        "np.save(sys.argv[2], np.asarray(a).ravel()); print(len(t))\n")

    def __init__(self, xmf):
        self.out = xmf + ".paraview.npy"
        self.proc = subprocess.Popen([sys.executable, "-c", self.SCRIPT, xmf, self.out], stdout=subprocess.PIPE,
                                     stderr=subprocess.PIPE, text=True)

    def result(self, ref):
        stdout, stderr = self.proc.communicate(timeout=300)
        if self.proc.returncode != 0:
            if "No module named 'paraview'" in stderr:
                print("no ParaView here: run.xmf checked by reading its raw bytes only")
                return
            raise AssertionError("ParaView could not read run.xmf:\n" + stderr)
        frames = int(stdout.split()[-1])
        assert np.array_equal(np.load(self.out), ref["fields/solids_fraction"][frames - 1].ravel()), \
            "ParaView's values differ"
        print(f"ParaView read run.xmf of the running run: {frames} time steps")


def main(riser, source, work):
    config = os.path.join(source, "tests", "data", "tiny_riser.yaml")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    reference = run_reference(riser, config, os.path.join(work, "reference"))
    watched = os.path.join(work, "watched")
    w = Watcher(riser, watched, reference)
    proc = subprocess.Popen([riser, "run", config, "--out", watched] + RUN_ARGS, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    rounds = 0
    while proc.poll() is None:
        w.read_h5()
        w.xmf()
        if w.h5_reads > 0 and rounds % 4 == 0:  # once there is a frame to post-process
            w.post()
            w.status()
        rounds += 1
        time.sleep(0.05)
    assert proc.returncode == 0, f"the watched run failed ({proc.returncode})"
    print(f"while it ran: {w.h5_reads} h5py reads ({w.refused} opens refused, {w.interrupted} reads interrupted), "
          f"{w.posts_in_progress} riser post and "
          f"{w.statuses_running} riser status on the running run, run.xmf with {w.xmf_frames_checked} frames")
    assert w.h5_reads >= 3 and w.posts_in_progress >= 1 and w.statuses_running >= 1, "too few looks at the run"
    assert w.xmf_frames_checked >= 1 and w.paraview is not None, "run.xmf of the running run was not checked"
    w.paraview.result(reference)
    with h5py.File(os.path.join(watched, "run.h5"), "r") as f:
        names = datasets(f)
        assert sorted(names) == sorted(reference), "the watched run.h5 has other datasets than the reference"
        for name in names:
            data = f[name][()]
            assert data.dtype == reference[name].dtype and np.array_equal(data, reference[name]), name + " differs"
    print(f"the watched run.h5 equals the unwatched one: {len(names)} datasets")
    return 0


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    try:
        sys.exit(main(*sys.argv[1:]))
    except AssertionError as e:
        print("FAILED:", e)
        sys.exit(1)
