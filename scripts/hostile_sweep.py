#!/usr/bin/env python3
"""Hostile-input sweep for the `ascendo` executable (docs/reliability.md).

Every numeric key of the paper's case file is replaced in turn by hostile values
(overflowing, subnormal, negative, zero, huge, nan/inf), each mutated file is run
through `ascendo simulate`, and the outcome is tallied by exit status. A run
passes when it exits 0 or 2 (bad input, with a message naming the file and the
key) within the time limit; a crash, a hang, exit 1 or 3 (a solver failure for
an input that should have been refused) is reported.

    scripts/hostile_sweep.py build/bin/ascendo [--work DIR]

Prints one line per failure and a summary; exit status 1 when anything failed.
"""
import argparse
import collections
import pathlib
import re
import subprocess
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
CASE = ROOT / "data" / "cases" / "paper_guajira.toml"
VALUES = ["1e308", "-1e308", "5e-324", "-5e-324", "0.0", "-1.0", "1e18", "9.2e18", "1e-300",
          "nan", "inf", "-inf", "1e6", "-1e6"]
NUMBER_LINE = re.compile(r"^(\s*)([a-z_0-9]+)(\s*=\s*)([-+0-9.eE]+)(.*)$")


def variants(text):
    lines = text.splitlines()
    table = ""
    for i, line in enumerate(lines):
        header = re.match(r"^\s*\[+([^\]]+)\]+", line)
        if header:
            table = header.group(1)
            continue
        m = NUMBER_LINE.match(line)
        if not m:
            continue
        key = f"{table}.{m.group(2)}"
        for v in VALUES:
            mutated = list(lines)
            mutated[i] = f"{m.group(1)}{m.group(2)}{m.group(3)}{v}"
            yield key, v, "\n".join(mutated) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("ascendo")
    ap.add_argument("--work", default=None, help="directory for the mutated files (default: a temporary one)")
    ap.add_argument("--timeout", type=float, default=60.0)
    ap.add_argument("--show-accepted", action="store_true", help="also list the variants that ran (exit 0)")
    a = ap.parse_args()
    work = pathlib.Path(a.work or tempfile.mkdtemp(prefix="ascendo-hostile-"))
    work.mkdir(parents=True, exist_ok=True)
    text = CASE.read_text().replace('"../aero/cd_paper.csv"', f'"{ROOT / "data" / "aero" / "cd_paper.csv"}"')
    tally = collections.Counter()
    failures = 0
    for n, (key, value, body) in enumerate(variants(text)):
        path = work / f"mut_{n:04d}.toml"
        path.write_text(body)
        try:
            p = subprocess.run([a.ascendo, "simulate", str(path)], capture_output=True, text=True, timeout=a.timeout)
            rc = p.returncode
            msg = (p.stderr.strip().splitlines() or [""])[-1]
        except subprocess.TimeoutExpired:
            rc, msg = "timeout", ""
        tally[rc] += 1
        if rc == 0 and a.show_accepted:
            print(f"accepted {key} = {value}")
        named = rc != 2 or (path.name in msg)
        if rc not in (0, 2) or not named:
            failures += 1
            print(f"FAIL {key} = {value}: exit {rc}: {msg}")
    total = sum(tally.values())
    print(f"{total} runs: " + ", ".join(f"exit {k}: {v}" for k, v in sorted(tally.items(), key=str)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
