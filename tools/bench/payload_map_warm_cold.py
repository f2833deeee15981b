#!/usr/bin/env python3
"""Warm against cold starts of `ascendo payload-map` on one case, alternating runs.

    tools/bench/payload_map_warm_cold.py ASCENDO [--runs N] [--json OUT] [--baseline OLD_ASCENDO] -- PAYLOAD_MAP_ARGS...

Runs `ascendo payload-map ARGS --json` and the same with `--cold`, alternately, N times
each (with --baseline, the other executable's warm and cold runs in the same rounds,
summarised under "baseline"), and prints per mode the median over runs of the per-point medians of Ipopt's wall
time (solve_s), of the point's whole wall time (wall_s: guesses, solves, re-flight) and
of the iterations. The first point of a warm map has no neighbour and starts cold: it is
left out of both modes' medians, so they compare the same points. A point without a
verified payload in either mode is reported and counts against nothing. Also records the
CPU model, the load average before and after, and the UTC time.
"""
from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time


def cpu_model() -> str:
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return "unknown"


def run_map(exe: str, args: list[str], cold: bool) -> dict:
    cmd = [exe, "payload-map", *args, "--json", "--no-progress"] + (["--cold"] if cold else [])
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=3600)
    if p.returncode not in (0, 3):
        sys.exit(f"{' '.join(cmd)}: exit status {p.returncode}\n{p.stderr}")
    return json.loads(p.stdout)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("ascendo")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--json", help="write the raw documents and the summary here")
    ap.add_argument("--baseline", help="another ascendo executable, run in the same rounds")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    a = ap.parse_args(argv[:split])
    args = argv[split + 1:]
    load0 = os.getloadavg()[0]
    t0 = time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime())
    exes = {"": a.ascendo}
    if a.baseline:
        exes["baseline "] = a.baseline
    docs = {f"{tag}{mode}": [] for tag in exes for mode in ("warm", "cold")}
    for _ in range(a.runs):
        for tag, exe in exes.items():
            for mode in ("warm", "cold"):
                docs[f"{tag}{mode}"].append(run_map(exe, args, mode == "cold"))
    load1 = os.getloadavg()[0]
    summary = {"command": f"ascendo payload-map {' '.join(args)} --json [--cold]", "runs": a.runs, "cpu": cpu_model(),
               "started": t0, "load_before": load0, "load_after": load1}
    for mode, runs in docs.items():
        per_run = {"solve_s": [], "wall_s": [], "iterations": []}
        failed = set()
        for d in runs:
            pts = d["points"][1:]
            failed |= {(p["altitude_km"], p["inclination_deg"], p["status"]) for p in d["points"] if p["payload_kg"] is None}
            for key in per_run:
                per_run[key].append(statistics.median(p[key] for p in pts) if pts else float("nan"))
        summary[mode] = {k: statistics.median(v) for k, v in per_run.items()}
        summary[mode]["points"] = len(runs[0]["points"])
        summary[mode]["failed"] = sorted(failed, key=str)
        summary[mode]["payload_kg"] = [p["payload_kg"] for p in runs[0]["points"]]
    for tag in exes:
        for key in ("solve_s", "wall_s", "iterations"):
            w, c = summary[f"{tag}warm"][key], summary[f"{tag}cold"][key]
            summary[f"{tag}ratio_{key}"] = c / w if w else float("nan")
    print(json.dumps(summary, indent=1))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"summary": summary, "documents": docs}, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
