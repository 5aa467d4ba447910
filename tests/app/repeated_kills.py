#!/usr/bin/python3
"""Repeated kills (issue #24): the quickstart killed with SIGKILL at three random moments and
restarted each time ends bit-identical to an uninterrupted run: every dataset of the final
checkpoint.h5 and of run.h5 (time series, fields, parcel snapshots).

The moments are random but reproducible: a seed (printed; RISER_KILL_SEED sets it) draws three
simulated times in increasing order and, for each, a delay of 0-0.5 s after the run has passed
it, so that the kill lands anywhere in a step: while particles move, while a sample, a
checkpoint or run.xmf is written, or while a restart reopens the run. Progress is read from
run.h5.partial as an SWMR reader, so a loaded machine only makes the test slower. The
uninterrupted reference runs at the same time, on one thread as the killed run does (results
do not depend on the thread count).

  repeated_kills.py RISER_BINARY SOURCE_DIR WORK_DIR
Exit 0 on success, 1 on a failure, 77 (skipped) without h5py.
"""
import os
import random
import shutil
import signal
import subprocess
import sys
import time

try:
    import h5py
    import numpy as np
except ImportError:
    print("h5py or numpy missing: skipped")
    sys.exit(77)

END_TIME = 0.8  # the quickstart's own end time
# The quickstart checkpoints only at its end; a run that can be killed checkpoints every 20 ms.
ARGS = ["--no-post", "--threads", "1", "--set", "run.checkpoint_interval=20ms"]
TIMEOUT = 1800  # s, for everything: the machine may be shared


def simulated_time(run_dir):
    """The time of the last sample in run.h5.partial, or -1 while there is none to read."""
    try:
        with h5py.File(os.path.join(run_dir, "run.h5.partial"), "r", swmr=True) as f:
            t = f["time_series/time"]
            return float(t[len(t) - 1]) if len(t) else -1.0
    except (OSError, KeyError):
        return -1.0  # not there yet, or the writer is reopening it


def kill_after(proc, run_dir, target, delay, deadline):
    """SIGKILLs `proc` `delay` s after its simulated time passed `target` (and it has a
    checkpoint to continue from); returns the time it had reached."""
    while time.time() < deadline:
        if proc.poll() is not None:
            raise AssertionError(f"the run ended (exit {proc.returncode}) before t = {target:.3f} s")
        if simulated_time(run_dir) >= target and os.path.exists(os.path.join(run_dir, "checkpoint.h5")):
            time.sleep(delay)
            reached = simulated_time(run_dir)
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            return reached
        time.sleep(0.1)
    raise AssertionError("timed out")


def datasets(f):
    names = []
    f.visititems(lambda name, obj: names.append(name) if isinstance(obj, h5py.Dataset) else None)
    return sorted(names)


def expect_same(reference, other):
    with h5py.File(reference, "r") as a, h5py.File(other, "r") as b:
        names = datasets(a)
        assert names == datasets(b), f"{other} has other datasets than {reference}"
        for name in names:
            x, y = a[name][()], b[name][()]
            assert x.dtype == y.dtype and np.array_equal(x, y), f"{other}: {name} differs"
        for key, value in a.attrs.items():
            if key not in ("wall_time", "created", "code_version"):
                assert np.array_equal(value, b.attrs[key]), f"{other}: attribute {key} differs"
        return len(names)


def main(riser, source, work):
    seed = int(os.environ.get("RISER_KILL_SEED", random.SystemRandom().randrange(1 << 32)))
    rng = random.Random(seed)
    moments = sorted(rng.uniform(0.05, 0.95 * END_TIME) for _ in range(3))
    delays = [rng.uniform(0.0, 0.5) for _ in moments]
    print(f"seed {seed} (RISER_KILL_SEED={seed} repeats it): kills after t = "
          + ", ".join(f"{t:.3f} s + {d:.2f} s" for t, d in zip(moments, delays)))
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    config = os.path.join(source, "inputs", "quickstart.yaml")
    reference, killed = os.path.join(work, "reference"), os.path.join(work, "killed")
    quiet = {"stdout": subprocess.DEVNULL, "stderr": subprocess.DEVNULL}
    deadline = time.time() + TIMEOUT
    uninterrupted = subprocess.Popen([riser, "run", config, "--out", reference] + ARGS, **quiet)
    command = [riser, "run", config, "--out", killed] + ARGS
    for target, delay in zip(moments, delays):
        reached = kill_after(subprocess.Popen(command, **quiet), killed, target, delay, deadline)
        with h5py.File(os.path.join(killed, "checkpoint.h5"), "r") as f:
            resumes = f.attrs["time"]
        print(f"killed at t = {reached:.4f} s; continues from the checkpoint at t = {resumes:.4f} s")
        command = [riser, "run", "--restart", killed] + ARGS
    last = subprocess.run(command, capture_output=True, text=True, timeout=max(1, deadline - time.time()))
    assert last.returncode == 0, f"the last restart failed:\n{last.stderr}"
    assert uninterrupted.wait(timeout=max(1, deadline - time.time())) == 0, "the uninterrupted run failed"
    n = expect_same(os.path.join(reference, "checkpoint.h5"), os.path.join(killed, "checkpoint.h5"))
    m = expect_same(os.path.join(reference, "run.h5"), os.path.join(killed, "run.h5"))
    print(f"after 3 kills: checkpoint.h5 ({n} datasets) and run.h5 ({m} datasets: time series, fields, "
          "parcel snapshots) equal the uninterrupted run's bit for bit")
    return 0


if __name__ == "__main__":
    sys.exit(main(*sys.argv[1:4]))
