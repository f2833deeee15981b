#!/usr/bin/env python3
"""`ascendo payload-map --json --csv DIR`: the JSON document's schema, and the CSV file
read back with Python's csv module agreeing with it point by point.

usage: payload_map_check.py ASCENDO OUT_DIR ARGS...
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys


def main():
    exe, out_dir, args = sys.argv[1], sys.argv[2], sys.argv[3:]
    shutil.rmtree(out_dir, ignore_errors=True)
    run = subprocess.run([exe, "payload-map", *args, "--json", "--csv", out_dir],
                         capture_output=True, text=True, timeout=600)
    sys.stderr.write(run.stderr)
    if run.returncode != 0:
        sys.exit(f"exit status {run.returncode}")
    doc = json.loads(run.stdout)
    for key, kind in (("case", str), ("warm_start", bool), ("secant_predictor", bool), ("total_wall_s", float),
                      ("points", list)):
        if not isinstance(doc.get(key), kind):
            sys.exit(f"'{key}' missing or not a {kind.__name__}")
    if doc["secant_predictor"] != (doc["warm_start"] and "--no-secant" not in args):
        sys.exit(f"secant_predictor {doc['secant_predictor']} for the arguments {args}")
    points = doc["points"]
    if not points:
        sys.exit("no points")
    schema = {"altitude_km": (int, float), "inclination_deg": (int, float), "payload_kg": (int, float),
              "status": str, "iterations": int, "solves": int, "warm_started": bool, "solve_s": (int, float),
              "wall_s": (int, float), "reflown": dict}
    for p in points:
        for key, kind in schema.items():
            if key not in p or not isinstance(p[key], kind) or isinstance(p[key], bool) != (kind is bool):
                sys.exit(f"point {p.get('altitude_km')}: '{key}' missing or of the wrong type: {p.get(key)!r}")
        if p["status"] != "solved":
            sys.exit(f"point {p['altitude_km']}: status {p['status']}")
        if not (0.0 < p["payload_kg"] < 1e4) or p["iterations"] < 1 or p["solves"] < 1:
            sys.exit(f"point {p['altitude_km']}: implausible values {p}")
        # The re-flown orbit is the circular target (optimize's default altitude tolerance, 5 km).
        for k in ("perigee_alt_km", "apogee_alt_km"):
            if abs(p["reflown"][k] - p["altitude_km"]) > 5.0:
                sys.exit(f"point {p['altitude_km']}: re-flown {k} {p['reflown'][k]}")
        if abs(p["inclination_deg"] - p["reflown"]["inclination_deg"]) > 1e-9:
            sys.exit("without an inclination list the point's inclination is the re-flown one")
    if not points[0]["warm_started"] is False or not all(p["warm_started"] for p in points[1:]):
        sys.exit("the first point starts cold, every later one from its neighbour")
    with open(os.path.join(out_dir, "payload_map.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    if len(rows) != len(points):
        sys.exit(f"{len(rows)} CSV rows for {len(points)} points")
    for r, p in zip(rows, points):
        for key in ("altitude_km", "inclination_deg", "payload_kg", "solve_s"):
            if not math.isclose(float(r[key]), p[key], rel_tol=1e-12, abs_tol=1e-12):
                sys.exit(f"CSV {key} {r[key]} against JSON {p[key]}")
        if r["status"] != p["status"] or int(r["iterations"]) != p["iterations"]:
            sys.exit(f"CSV row {r} against JSON {p}")
    print(f"{len(points)} points, payloads {[round(p['payload_kg'], 3) for p in points]}")


if __name__ == "__main__":
    main()
