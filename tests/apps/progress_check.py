#!/usr/bin/env python3
"""Run an `ascendo` command and check its progress lines on stderr against its output.

    progress_check.py --kind optimize|sweep|calibrate|none [--rc N] [--count N] -- CMD ARG...

stdout must be one JSON document (the command is run with --json) that parses; the
progress lines (`ascendo COMMAND: ...` on stderr, one per line since stderr is a pipe)
are compared with it:
  optimize   iterations numbered 0, 1, 2, ... within each solve, solves numbered
             1, 2, ...; the last solve's last iteration and objective equal the JSON's
             `iterations` and `objective`, the number of solves its `solves`
  sweep      `azimuth k of N (A deg)` for k = 1..N, N and the azimuths those of the
             JSON's rows (N = --count when given)
  calibrate  simulations numbered 1, 2, ...; at most the JSON's `simulations`
  none       no progress line at all
The exit status is 1 with every failure listed.
"""
import argparse
import json
import math
import re
import subprocess
import sys


def check_optimize(doc, lines, failures):
    pat = re.compile(r"ascendo optimize: solve (\d+), iteration (\d+), objective (\S+), violation (\S+)( \(restoration\))?")
    solves = []  # per solve: [(iteration, objective)]
    for line in lines:
        m = pat.fullmatch(line)
        if not m:
            failures.append(f"not a progress line of optimize: {line!r}")
            continue
        solve, it, obj = int(m.group(1)), int(m.group(2)), float(m.group(3))
        if not math.isfinite(obj) or not math.isfinite(float(m.group(4))):
            failures.append(f"non-finite value in {line!r}")
        if solve == len(solves) + 1:
            solves.append([])
        elif solve != len(solves):
            failures.append(f"solve {solve} after solve {len(solves)}")
            continue
        expected = len(solves[-1])
        if it != expected:
            failures.append(f"solve {solve}: iteration {it} where {expected} was expected")
        solves[-1].append((it, obj))
    if not solves:
        failures.append("no progress line on stderr")
        return
    if len(solves) != doc["solves"]:
        failures.append(f"{len(solves)} solves in the progress lines, {doc['solves']} in the JSON")
    last_it, last_obj = solves[-1][-1]
    if last_it != doc["iterations"]:
        failures.append(f"last iteration {last_it}, the JSON says {doc['iterations']} iterations")
    # Both are the objective of the same last iterate; the line prints 9 digits.
    if not abs(last_obj - doc["objective"]) <= 1e-8 * max(1.0, abs(doc["objective"])):
        failures.append(f"last objective {last_obj!r}, the JSON's is {doc['objective']!r}")


def check_sweep(doc, lines, failures, count):
    pat = re.compile(r"ascendo sweep: azimuth (\d+) of (\d+) \((\S+) deg\)")
    if count is not None and len(doc) != count:
        failures.append(f"{len(doc)} rows in the JSON, {count} expected")
    if len(lines) != len(doc):
        failures.append(f"{len(lines)} progress lines for {len(doc)} azimuths")
    for k, (line, row) in enumerate(zip(lines, doc), start=1):
        m = pat.fullmatch(line)
        if not m:
            failures.append(f"not a progress line of sweep: {line!r}")
            continue
        if (int(m.group(1)), int(m.group(2))) != (k, len(doc)):
            failures.append(f"line {k}: {line!r}, expected azimuth {k} of {len(doc)}")
        if not abs(float(m.group(3)) - row["azimuth_deg"]) <= 1e-9:
            failures.append(f"line {k}: azimuth {m.group(3)}, the JSON row's is {row['azimuth_deg']}")


def check_calibrate(doc, lines, failures):
    pat = re.compile(r"ascendo calibrate: simulation (\d+): kick (\S+) deg, (?:radius|altitude|perigee) error (\S+) m")
    for k, line in enumerate(lines, start=1):
        m = pat.fullmatch(line)
        if not m or int(m.group(1)) != k:
            failures.append(f"line {k}: {line!r}, expected simulation {k}")
    if not lines:
        failures.append("no progress line on stderr")
    if len(lines) > doc["simulations"]:
        failures.append(f"{len(lines)} progress lines, the JSON counts {doc['simulations']} simulations")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--kind", required=True, choices=["optimize", "sweep", "calibrate", "none"])
    ap.add_argument("--rc", type=int, default=0)
    ap.add_argument("--count", type=int)
    ap.add_argument("cmd", nargs=argparse.REMAINDER)
    a = ap.parse_args()
    cmd = a.cmd[1:] if a.cmd and a.cmd[0] == "--" else a.cmd
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    print("stderr:\n" + p.stderr)
    failures = []
    if p.returncode != a.rc:
        failures.append(f"exit status {p.returncode}, expected {a.rc}")
    try:
        doc = json.loads(p.stdout)
    except json.JSONDecodeError as e:
        print("stdout:\n" + p.stdout)
        failures.append(f"stdout is not one JSON document: {e}")
        doc = None
    # Progress lines only (stderr may also carry notes and the error message).
    starts = ("ascendo optimize: solve ", "ascendo sweep: azimuth ", "ascendo calibrate: simulation ")
    lines = [l for l in p.stderr.splitlines() if l.startswith(starts)]
    if "\r" in p.stderr or "\033" in p.stderr:
        failures.append("terminal control characters on stderr, which is not a terminal")
    if doc is not None:
        if a.kind == "optimize":
            check_optimize(doc, lines, failures)
        elif a.kind == "sweep":
            check_sweep(doc, lines, failures, a.count)
        elif a.kind == "calibrate":
            check_calibrate(doc, lines, failures)
        elif lines:
            failures.append(f"{len(lines)} progress lines where none were asked for")
    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
