#!/usr/bin/env python3
"""Run an `ascendo ... --json` command and compare values of its JSON with expected ones.

    cli_json_check.py [--rc N] --expect PATH=VALUE~TOL ... [--expect PATH==TEXT] [--expect PATH>VALUE] -- CMD ARG...

PATH is a dotted path into the document, with [i] for list elements
(`stages[1].impact.t_s`, `stage_burn_s[1]`). `PATH=VALUE~TOL` requires a number within
TOL of VALUE; `PATH==TEXT` requires that exact string (or true/false/null); `PATH>VALUE`
and `PATH<VALUE` a number above or below VALUE. Every
failed comparison is listed, with the value found; the exit status is 1 if any fails.
The tolerances are chosen by the caller (tests/apps/tests.cmake says where each comes
from); this script only compares.
"""
import argparse
import json
import re
import subprocess
import sys


def lookup(doc, path):
    """The value at a dotted path such as `a.b[2].c` (or `[0].a` into a list)."""
    value = doc
    for part in path.split("."):
        m = re.fullmatch(r"([^\[\]]*)((?:\[\d+\])*)", part)
        if not m:
            raise KeyError(f"bad path element '{part}' in '{path}'")
        if m.group(1):
            value = value[m.group(1)]
        for index in re.findall(r"\[(\d+)\]", m.group(2)):
            value = value[int(index)]
    return value


def parse_expectation(text):
    if "==" in text:
        path, want = text.split("==", 1)
        return path, "text", want, None
    m = re.fullmatch(r"([^=<>]+)([<>])([-+0-9.eE]+)", text)
    if m:
        return m.group(1), m.group(2), float(m.group(3)), None
    m = re.fullmatch(r"([^=]+)=([-+0-9.eE]+)~([0-9.eE+-]+)", text)
    if not m:
        raise ValueError(f"expected PATH=VALUE~TOL, PATH==TEXT, PATH>VALUE or PATH<VALUE, got '{text}'")
    return m.group(1), "number", float(m.group(2)), float(m.group(3))


def check(doc, expectations):
    """A list of failure messages (empty when every expectation holds)."""
    failures = []
    for path, kind, want, tol in expectations:
        try:
            got = lookup(doc, path)
        except (KeyError, IndexError, TypeError) as e:
            failures.append(f"{path}: not in the output ({e})")
            continue
        if kind == "text":
            shown = json.dumps(got) if not isinstance(got, str) else got
            if shown != want:
                failures.append(f"{path}: expected '{want}', found '{shown}'")
        elif not isinstance(got, (int, float)) or isinstance(got, bool):
            failures.append(f"{path}: expected a number, found {json.dumps(got)}")
        elif kind in "<>":
            if not (got > want if kind == ">" else got < want):
                failures.append(f"{path}: {got!r} is not {kind} {want!r}")
        elif not abs(got - want) <= tol:
            failures.append(f"{path}: {got!r} is {got - want:+.3g} from {want!r} (tolerance {tol:g})")
    return failures


def report(failures, summary):
    """Prints the failures and a summary line; the exit status."""
    for f in failures:
        print("FAIL " + f)
    print(summary)
    return 1 if failures else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rc", type=int, default=0, help="expected exit status")
    parser.add_argument("--expect", action="append", default=[], help="PATH=VALUE~TOL, PATH==TEXT, PATH>VALUE or PATH<VALUE")
    parser.add_argument("cmd", nargs=argparse.REMAINDER)
    args = parser.parse_args()
    cmd = args.cmd[1:] if args.cmd and args.cmd[0] == "--" else args.cmd
    if not cmd or not args.expect:
        parser.error("a command after -- and at least one --expect are needed")
    expectations = [parse_expectation(e) for e in args.expect]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != args.rc:
        print(f"expected exit status {args.rc}, got {run.returncode}\nstderr:\n{run.stderr}")
        return 1
    try:
        doc = json.loads(run.stdout)
    except json.JSONDecodeError as e:
        print(f"stdout is not one JSON document: {e}\n{run.stdout[:2000]}")
        return 1
    failures = check(doc, expectations)
    return report(failures, f"{len(expectations) - len(failures)} of {len(expectations)} values as expected")


if __name__ == "__main__":
    sys.exit(main())
