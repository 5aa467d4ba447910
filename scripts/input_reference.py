#!/usr/bin/env python3
"""Generate docs/input-reference.md from what the code reads.

Every key the code reads is recorded with its unit, default, allowed range and meaning
(core/Config.hpp); `riser config CONFIG --reference` prints those records as a Markdown
table. This script merges the tables of the shipped inputs (plus variants that select the
other models) into one reference, so the document cannot drift from the code.

  scripts/input_reference.py RISER_BINARY [--check]   # --check: fail if the file is stale
"""
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "docs" / "input-reference.md"

# (input, overrides): the shipped inputs and variants that select the other models.
VARIANTS = [
    ("inputs/base_case.yaml", []),
    ("inputs/li_caco3.yaml", []),
    ("inputs/quickstart.yaml", []),
    ("inputs/base_case.yaml", ["particles.drag.model=beetstra"]),
    ("inputs/base_case.yaml", ["particles.drag.model=wen_yu"]),
    ("inputs/base_case.yaml", ["particles.drag.model=stokes"]),
    ("inputs/base_case.yaml", ["collision.scheme=probability"]),
    ("inputs/base_case.yaml", ["agglomeration.model=energy"]),
    ("inputs/base_case.yaml", ["particles.inlet.mass_flux=", "particles.inlet.number_flux=1e6"]),
    ("inputs/base_case.yaml", ["gas.subgrid.model=none", "gas.subgrid.c_t="]),
    ("inputs/base_case.yaml", ["boundaries.left.type=periodic", "boundaries.right.type=periodic"]),
    ("inputs/cylinder_wake_re40.yaml", []),
    ("inputs/cylinder_wake_re40.yaml",
     ["geometry.obstacles=[{shape: rectangle, centre: [30.1 mm, 40 mm], size: [2 mm, 1 mm]}]"]),
    ("inputs/cylinder_wake.yaml", []),  # DEM: hertz_mindlin with JKR, the Rayleigh step, the inlet at the gas velocity
]

HEADER = """# Input reference

Every key of a riser-dsmc configuration, generated from the code by
`scripts/input_reference.py` (it runs `riser config CONFIG --reference`, which prints what
the code read, on the shipped inputs and on variants that select the other models). A test
fails when this file is out of date. Quantities may be written with units (`1 um`,
`46 cm/s`, `1.5e-5 Pa s`); a bare number is SI. Model-specific keys of models not
selected by the shipped inputs are listed in the module documents (`docs/gas.md`,
`docs/dsmc.md`, `docs/agglomeration.md`, `docs/postproc.md`).

Sections: `run`, `geometry`, `boundaries`, `gas`, `particles`, `cohesion`, `collision`,
`agglomeration`, `postproc`. Verification cases (`inputs/verification/`) add `box` and
`verification`; see docs/dsmc.md ("YAML keys read here"), where `box.shear_rate` (1/s, default
0: no shear) shears a periodic box with Lees–Edwards images ("Simple shear"). Sweep files are
described in the README ("Sweeps").

"""


def table(riser, config, overrides):
    cmd = [riser, "config", str(ROOT / config), "--reference"]
    for o in overrides:
        cmd += ["--set", o]
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    rows = [line for line in out.splitlines() if line.startswith("| `")]
    return {row.split("|")[1].strip(): row for row in rows}


def main():
    riser = sys.argv[1]
    rows = {}
    for config, overrides in VARIANTS:
        for key, row in table(riser, config, overrides).items():
            rows.setdefault(key, row)
    sections = {}
    for key in sorted(rows, key=lambda k: k.strip("`")):
        sections.setdefault(key.strip("`").split(".")[0], []).append(rows[key])
    text = HEADER
    for section, lines in sections.items():
        text += f"## `{section}`\n\n| key | unit | default | allowed | meaning |\n|---|---|---|---|---|\n"
        text += "\n".join(lines) + "\n\n"
    if "--check" in sys.argv:
        if not OUT.exists() or OUT.read_text() != text:
            sys.exit(f"{OUT} is out of date: run scripts/input_reference.py {riser}")
        return
    OUT.write_text(text)
    print(f"wrote {OUT} ({len(rows)} keys)")


if __name__ == "__main__":
    main()
