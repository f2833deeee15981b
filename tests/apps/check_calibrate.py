#!/usr/bin/env python3
"""`ascendo calibrate` checked by an independent re-flight: the kick it prints is
written into a copy of the case file, `ascendo simulate --json` flies that copy
(with the case's own output settings and spent-stage propagation, not the
calibration's shortened flights), and the injection must meet the target.

Usage: check_calibrate.py ASCENDO CASE --radius-km R | --altitude-km H | --perigee-km P
       [--tol-m M] [--outside-lo DEG --outside-hi DEG] [--branch lofted|depressed]
       [--vehicle FILE]

--outside-lo/--outside-hi: the kick found must lie outside that range (the fixed
bracket of earlier versions), so the test shows the automatic bracket at work.
--vehicle: passed to both commands (the vehicle file laid over the case)."""
from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import tempfile
from pathlib import Path


def run(cmd: list[str]) -> dict:
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        sys.exit(f"FAIL: {' '.join(cmd)} exited {proc.returncode}:\n{proc.stdout}\n{proc.stderr}")
    return json.loads(proc.stdout)


def main() -> int:
    p = argparse.ArgumentParser()
    p.add_argument("ascendo")
    p.add_argument("case")
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--radius-km", type=float)
    g.add_argument("--altitude-km", type=float)
    g.add_argument("--perigee-km", type=float)
    p.add_argument("--branch")
    p.add_argument("--vehicle")
    p.add_argument("--tol-m", type=float, default=1.0)
    p.add_argument("--outside-lo", type=float)
    p.add_argument("--outside-hi", type=float)
    a = p.parse_args()

    kind, value_km = next((k, v) for k, v in (("radius", a.radius_km), ("altitude", a.altitude_km),
                                              ("perigee", a.perigee_km)) if v is not None)
    cmd = [a.ascendo, "calibrate", a.case, f"--{kind}-km", repr(value_km), "--json"]
    if a.branch:
        cmd += ["--branch", a.branch]
    vehicle = ["--vehicle", a.vehicle] if a.vehicle else []
    cmd += vehicle
    cal = run(cmd)
    kick = cal["kick_angle_deg"]
    print(f"calibrate: kick {kick!r} deg, {cal['simulations']} simulations, target {cal['target']}")
    ok = True
    if not cal["converged"] or cal["target"]["kind"] != kind or cal["target"]["value_km"] != value_km:
        print(f"FAIL: calibration result {cal}")
        ok = False
    if a.outside_lo is not None and a.outside_lo <= kick <= a.outside_hi:
        print(f"FAIL: kick {kick} lies inside [{a.outside_lo}, {a.outside_hi}]")
        ok = False

    text = Path(a.case).read_text()
    line = re.compile(r"^(kick_angle_deg\s*=\s*)[-+0-9.eE]+", re.M)
    if len(line.findall(text)) != 1:
        sys.exit(f"FAIL: {a.case} has no single kick_angle_deg line")
    text = line.sub(lambda m: m.group(1) + repr(kick), text)
    # The copy lives elsewhere: the files the case names (Cd tables, fits) by their
    # paths relative to the case's own directory.
    here = Path(a.case).resolve().parent
    text = re.sub(r'^(\w+\s*=\s*")([^"/][^"]*\.(?:csv|json))"',
                  lambda m: f'{m.group(1)}{(here / m.group(2)).resolve()}"', text, flags=re.M)
    with tempfile.TemporaryDirectory() as d:
        copy = Path(d) / Path(a.case).name
        copy.write_text(text)
        sim = run([a.ascendo, "simulate", str(copy), "--json", *vehicle])
    if not sim["reached_orbit"]:
        print(f"FAIL: the re-flight does not reach orbit: {sim['termination']}")
        return 1
    inj = sim["injection"]
    re_km = inj["r_km"] - inj["altitude_km"]  # the case's Earth radius
    achieved_km = {"radius": inj["r_km"], "altitude": inj["altitude_km"],
                   "perigee": sim["orbit"]["perigee_alt_km"] + re_km}[kind]
    err_m = (achieved_km - value_km) * 1e3
    print(f"re-flight: {kind} {achieved_km!r} km, error {err_m:.4g} m (tolerance {a.tol_m} m)")
    if not abs(err_m) <= a.tol_m:
        print("FAIL: the re-flight misses the target")
        ok = False
    print("calibrate check ok" if ok else "calibrate check FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
