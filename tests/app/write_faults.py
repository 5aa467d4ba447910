#!/usr/bin/python3
"""Faults while writing (issue #24), made the way they happen to users:

  * a file-size limit (RLIMIT_FSIZE, `ulimit -f`) reached by run.h5;
  * a full disk (a small tmpfs, mounted in a private user and mount namespace) reached by
    run.h5, and by checkpoint.h5;
  * a full disk on a file system that cannot reserve space ahead (fallocate fails: an
    LD_PRELOAD shim, tests/app/no_fallocate.c), so that the write fails inside HDF5;
  * an output directory that cannot be created, or exists read-only.

Each run must stop with exit status 1, `status = failed` and a message naming the file;
nothing corrupt may appear under a final name (run.h5 is complete, or only run.h5.partial is
left); no temporary is left behind; the last checkpoint must be valid: continued on a disk with
room, the run ends bit-identical to one that never met the fault. A directory that cannot be
used is refused with exit status 2 before anything is computed.

  write_faults.py RISER_BINARY SOURCE_DIR WORK_DIR NO_FALLOCATE_LIBRARY
Exit 0 on success, 1 on a failure, 77 (skipped) without h5py.
"""
import json
import os
import resource
import shutil
import subprocess
import sys

try:
    import h5py
    import numpy as np
except ImportError:
    print("h5py or numpy missing: skipped")
    sys.exit(77)

# The tiny riser for 40 ms: run.h5 grows to about 2.6 MB (snapshots every 10 ms), the
# checkpoint to 0.3 MB.
OUTPUT_FULL = ["--no-post", "--threads", "1", "--set", "run.end_time=0.04", "--set", "run.checkpoint_interval=5ms"]
# Ten times the parcels and no snapshots: the checkpoint (1 MB) outgrows run.h5 (0.3 MB).
CHECKPOINT_FULL = ["--no-post", "--threads", "1", "--set", "run.end_time=0.1", "--set",
                   "run.checkpoint_interval=5ms", "--set", "particles.real_per_parcel=2", "--set",
                   "run.parcel_snapshot_interval=0", "--set", "run.series_interval=5ms", "--set",
                   "run.sample_interval=5ms"]


# Runs "$@" with OUT on a tmpfs of SIZE at MNT (read-only if MODE=ro, with LD_PRELOAD=PRELOAD if
# set), then copies OUT to COPY: the tmpfs goes with the namespace.
SMALL_DISK = """
mount -t tmpfs -o size="$SIZE" tmpfs "$MNT" || exit 90
mkdir -p "$OUT"
if [ "$MODE" = ro ]; then mount -o remount,ro "$MNT" || exit 91; fi
if [ -n "$PRELOAD" ]; then LD_PRELOAD="$PRELOAD" "$@"; else "$@"; fi
status=$?
cp -a "$OUT" "$COPY"
exit $status
"""


class Faults:
    def __init__(self, riser, source, work, no_fallocate):
        self.riser, self.work, self.no_fallocate = riser, work, no_fallocate
        self.config = os.path.join(source, "tests", "data", "tiny_riser.yaml")
        self.mount = os.path.join(work, "mnt")
        os.makedirs(self.mount)
        self.namespaces = self.can_mount()
        self.references = {}

    def can_mount(self):
        """A private user and mount namespace lets any user mount a tmpfs (Linux >= 3.8)."""
        try:
            return subprocess.run(["unshare", "-Urm", "mount", "-t", "tmpfs", "tmpfs", self.mount],
                                  capture_output=True).returncode == 0
        except FileNotFoundError:
            return False

    def riser_run(self, out, args, limit=None, env=None):
        def set_limit():
            resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))
        return subprocess.run([self.riser, "run", self.config, "--out", out] + args, capture_output=True,
                              text=True, preexec_fn=set_limit if limit else None, env=env)

    def in_small_disk(self, size, name, args, preload=None, read_only=False):
        """`riser run` into a tmpfs of `size`; afterwards the run directory is copied to WORK/name."""
        out = os.path.join(self.mount, "run")
        copy = os.path.join(self.work, name)
        env = dict(os.environ, SIZE=size, MNT=self.mount, OUT=out, COPY=copy, MODE="ro" if read_only else "rw",
                   PRELOAD=preload or "")
        r = subprocess.run(["unshare", "-Urm", "sh", "-c", SMALL_DISK, "sh", self.riser, "run", self.config,
                            "--out", out] + args, capture_output=True, text=True, env=env)
        assert r.returncode not in (90, 91), f"could not set up the small disk:\n{r.stderr}"
        return r, copy

    def reference(self, args):
        key = tuple(args)
        if key not in self.references:
            out = os.path.join(self.work, f"reference_{len(self.references)}")
            r = self.riser_run(out, args)
            assert r.returncode == 0, r.stderr
            self.references[key] = out
        return self.references[key]

    # ---- the checks -------------------------------------------------------------------------

    def stopped_cleanly(self, r, run_dir, shown_dir, file, reason, args):
        """Exit 1, the message, a complete run.h5 marked failed, no litter, a valid checkpoint."""
        named = os.path.join(shown_dir, file)
        assert r.returncode == 1, f"exit {r.returncode}, not 1:\n{r.stderr}"
        assert f"run stopped: cannot write {named}" in r.stderr and reason in r.stderr, r.stderr
        assert not os.path.exists(os.path.join(run_dir, "run.h5.partial")), "run.h5.partial left beside run.h5"
        with h5py.File(os.path.join(run_dir, "run.h5"), "r") as f:
            assert f.attrs["status"] == b"failed" or f.attrs["status"] == "failed", f.attrs["status"]
            message = f.attrs["status_message"]
            message = message.decode() if isinstance(message, bytes) else message
            assert named in message and reason in message, message
            for group in ("time_series", "fields"):
                lengths = {len(f[group][name]) for name in f[group]}
                assert len(lengths) == 1, f"{group}: datasets of different lengths {lengths}"
        with open(os.path.join(run_dir, "summary.json")) as s:
            summary = json.load(s)
        assert summary["status"] == "failed" and named in summary["status_message"], summary
        litter = [n for n in os.listdir(run_dir) if ".tmp" in n]
        assert not litter, f"temporaries left: {litter}"
        self.continues_bit_identically(run_dir, args)

    def continues_bit_identically(self, run_dir, args):
        """The checkpoint left is valid: continued on a disk with room, the run equals one that
        never stopped, dataset by dataset (run.h5 and checkpoint.h5)."""
        r = subprocess.run([self.riser, "run", "--restart", run_dir, "--no-post"], capture_output=True, text=True)
        assert r.returncode == 0, f"the restart failed:\n{r.stderr}"
        reference = self.reference(args)
        for name in ("run.h5", "checkpoint.h5"):
            expect_same(os.path.join(reference, name), os.path.join(run_dir, name))

    # ---- the faults -------------------------------------------------------------------------

    def file_size_limit(self):
        out = os.path.join(self.work, "limit")
        r = self.riser_run(out, OUTPUT_FULL, limit=1500 * 1024)
        self.stopped_cleanly(r, out, out, "run.h5.partial", "File too large", OUTPUT_FULL)
        print("file-size limit on run.h5: stopped as failed, run.h5 complete, continued bit-identically")

    def disk_full(self):
        # Field frames every 1 ms and checkpoints every 10 ms: run.h5 grows 70-90 kB per ms
        # (0.79 MB at 10 ms, 1.41 MB at 20 ms), the checkpoint is 0.14 MB at 10 ms and 0.26 MB
        # at 20 ms, and run.h5 reserves room ahead of its writes. Measured: a disk of 1300k fills
        # at the first checkpoint, 2200k at the second; 1600k and 1900k fill in a write of
        # run.h5 between them, so 1750k sits in the middle of that window.
        args = OUTPUT_FULL + ["--set", "run.checkpoint_interval=10ms", "--set", "run.sample_interval=1ms"]
        r, copy = self.in_small_disk("1750k", "disk_full", args)
        self.stopped_cleanly(r, copy, os.path.join(self.mount, "run"), "run.h5.partial", "No space left on device",
                             args)
        print("disk full on run.h5: stopped as failed, run.h5 complete, continued bit-identically")

    def disk_full_at_checkpoint(self):
        r, copy = self.in_small_disk("2500k", "checkpoint_full", CHECKPOINT_FULL)
        self.stopped_cleanly(r, copy, os.path.join(self.mount, "run"), "checkpoint.h5", "No space left on device",
                             CHECKPOINT_FULL)
        assert "the previous checkpoint is kept" in r.stderr, r.stderr
        print("disk full on checkpoint.h5: previous checkpoint kept, no temporary, continued bit-identically")

    def disk_full_without_reservation(self):
        # No checkpoints, so that the disk fills in a write of run.h5, not of a checkpoint.
        args = OUTPUT_FULL + ["--set", "run.checkpoint_interval=0"]
        r, copy = self.in_small_disk("1500k", "no_reservation", args, preload=self.no_fallocate)
        named = os.path.join(self.mount, "run", "run.h5.partial")
        assert r.returncode == 1, f"exit {r.returncode}, not 1 (a crash is negative or > 128):\n{r.stderr}"
        assert f"run stopped: cannot write {named}" in r.stderr and "No space left on device" in r.stderr, r.stderr
        assert "no run.h5 was made from it" in r.stderr, r.stderr
        assert not os.path.exists(os.path.join(copy, "run.h5")), "a run.h5 was made from a file whose write failed"
        assert os.path.exists(os.path.join(copy, "run.h5.partial"))
        with open(os.path.join(copy, "summary.json")) as s:
            assert json.load(s)["status"] == "failed"
        assert not [n for n in os.listdir(copy) if ".tmp" in n]
        print("disk full inside HDF5 (no space reserved ahead): exit 1, no run.h5 under the final name")

    def unusable_directories(self):
        blocker = os.path.join(self.work, "a_file")
        open(blocker, "w").close()
        for args, what in ((["run", self.config, "--out", os.path.join(blocker, "run")], "run"),
                           (["sweep", self.sweep_file(os.path.join(blocker, "sweep"))], "sweep")):
            r = subprocess.run([self.riser] + args, capture_output=True, text=True)
            assert r.returncode == 2, f"{what}: exit {r.returncode}:\n{r.stderr}"
            assert f"cannot create the output directory {os.path.join(blocker, what)}: Not a directory" in r.stderr, \
                r.stderr
            assert "grid " not in r.stderr, f"{what}: computed before refusing:\n{r.stderr}"
        print("an output directory that cannot be created: exit 2 before any computing")
        if not self.namespaces:
            return
        r, _ = self.in_small_disk("1m", "read_only", OUTPUT_FULL, read_only=True)
        assert r.returncode == 2, f"exit {r.returncode}:\n{r.stderr}"
        expected = f"cannot write in the output directory {os.path.join(self.mount, 'run')}: Read-only file system"
        assert expected in r.stderr and "grid " not in r.stderr, r.stderr
        print("a read-only output directory: exit 2 before any computing")

    def sweep_file(self, output):
        path = os.path.join(self.work, "sweep.yaml")
        with open(path, "w") as f:
            f.write(f"base: {self.config}\noutput: {output}\naxes:\n  cohesion.hamaker: [1e-19]\n")
        return path


def expect_same(a, b):
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        names = datasets(fa)
        assert names == datasets(fb), f"{b}: other datasets than {a}"
        for name in names:
            assert np.array_equal(fa[name][()], fb[name][()]), f"{b}: {name} differs from the uninterrupted run"


def datasets(f):
    names = []
    f.visititems(lambda name, obj: names.append(name) if isinstance(obj, h5py.Dataset) else None)
    return sorted(names)


def main(riser, source, work, no_fallocate):
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    faults = Faults(riser, source, work, no_fallocate)
    faults.file_size_limit()
    faults.unusable_directories()
    if not faults.namespaces:
        print("SKIPPED the full-disk cases: no tmpfs can be mounted here (unshare -Urm failed)")
        return 0
    faults.disk_full()
    faults.disk_full_at_checkpoint()
    faults.disk_full_without_reservation()
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:5]))
