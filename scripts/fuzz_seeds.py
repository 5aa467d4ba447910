#!/usr/bin/env python3
"""Write the seed corpus of the fuzz targets (tests/fuzz/seeds/) from the inputs and the
malformed-input cases, so the fuzzer starts from every shape of input the project knows.

  scripts/fuzz_seeds.py          # rewrites tests/fuzz/seeds/{config,units}/

config: every YAML file of inputs/ and tests/data/; every case of tests/core/MalformedInputTest.cpp
(the C++ string expressions evaluated); every override list of tests/app/CaseTest.cpp's
MalformedCase table applied to tests/data/tiny_riser.yaml (as "#--set" lines, the format of
tests/fuzz/FuzzInputs.hpp).
units: every "<number> <unit>" value of those YAML files, every unit of the input reference,
and the unit and number cases of the malformed tests.
"""
import ast
import re
import shutil
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SEEDS = ROOT / "tests" / "fuzz" / "seeds"


def cpp_string(expr, constants):
    """Value of a C++ expression of string literals, named constants and std::string(n, 'c')."""
    out = ""
    for token in re.findall(r'"(?:[^"\\]|\\.)*"|std::string\(\d+, \'.\'\)|\w+', expr):
        if token.startswith('"'):
            out += ast.literal_eval(token)
        elif token.startswith("std::string("):
            count, char = re.match(r"std::string\((\d+), '(.)'\)", token).groups()
            out += char * int(count)
        elif token in constants:
            out += constants[token]
        elif token != "std":
            raise ValueError(f"cannot evaluate {token!r} in {expr!r}")
    return out


def malformed_core_cases():
    text = (ROOT / "tests/core/MalformedInputTest.cpp").read_text()
    constants = {}
    for name, expr in re.findall(r"const std::string ([A-Z_]+) = (.*?);\n", text):
        constants[name] = cpp_string(expr, constants)
    body = text[text.index("const std::vector<Case> CASES = {"):text.index("INSTANTIATE_TEST_SUITE_P")]
    # {"name", EXPRESSION, {expected...}}: the expression ends at the expected list.
    for name, expr in re.findall(r'\{"(\w+)", (.*?), \{"', body, re.S):
        yield name, cpp_string(expr, constants)


def malformed_case_overrides():
    text = (ROOT / "tests/app/CaseTest.cpp").read_text()
    for overrides in re.findall(r"Bad\{\{(.*?)\},\s*\{", text, re.S):
        yield [ast.literal_eval(s) for s in re.findall(r'"(?:[^"\\]|\\.)*"', overrides)]


def write(kind, name, content):
    path = SEEDS / kind / re.sub(r"[^A-Za-z0-9_.-]", "_", name)
    path.write_text(content)


def main():
    for kind in ("config", "units"):
        shutil.rmtree(SEEDS / kind, ignore_errors=True)
        (SEEDS / kind).mkdir(parents=True)
    yamls = sorted((ROOT / "inputs").rglob("*.yaml")) + sorted((ROOT / "tests/data").glob("*.yaml"))
    units = set()
    for path in yamls:
        text = path.read_text()
        write("config", f"file_{path.parent.name}_{path.name}", text)
        units.update(m.strip() for m in re.findall(r":\s*([-+0-9.eE]+ +[A-Za-z][^,}\]#\n]*)", text))
    for name, text in malformed_core_cases():
        write("config", f"malformed_{name}", text)
        units.update(re.findall(r"[-0-9.e]+ [A-Za-z^0-9]+", text))
    tiny = (ROOT / "tests/data/tiny_riser.yaml").read_text()
    for k, overrides in enumerate(malformed_case_overrides()):
        write("config", f"case_{k:02d}_{overrides[0]}", tiny + "#--set\n" + "\n".join(overrides) + "\n")
        units.update(o.split("=", 1)[1] for o in overrides if "=" in o)
    reference = (ROOT / "docs/input-reference.md").read_text()
    units.update("1 " + u for u in re.findall(r"^\| `[^`]+` \| ([^|–]+?) \|", reference, re.M))
    for k, u in enumerate(sorted(units)):
        write("units", f"unit_{k:03d}", u)
    print(f"wrote {len(list((SEEDS / 'config').iterdir()))} config and {len(units)} units seeds to {SEEDS}")


if __name__ == "__main__":
    main()
