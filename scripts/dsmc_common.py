"""Shared helper of the dsmc figure scripts: runs one verification case through the
dsmc_verify helper (built in build-dsmc) and parses its output."""
import os
import re
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BINARY = os.environ.get("DSMC_VERIFY", os.path.join(ROOT, "build-dsmc", "tests", "dsmc", "dsmc_verify"))
FIGURES = os.path.join(ROOT, "docs", "figures")


def run_case(name, *sets):
    """Returns (measured, theory, description, series) of one verification case."""
    path = os.path.join(ROOT, "inputs", "verification", name + ".yaml")
    out = subprocess.run([BINARY, name, path, *sets], capture_output=True, text=True, env={**os.environ, "OMP_NUM_THREADS": "1"})
    head = re.search(r"measured (\S+) theory (\S+)", out.stdout)
    if head is None:
        raise RuntimeError(out.stdout + out.stderr)
    lines = out.stdout.splitlines()
    series = [tuple(float(v) for v in line.split()[1:]) for line in lines if line.startswith("series ")]
    return float(head.group(1)), float(head.group(2)), lines[1].strip(), series
