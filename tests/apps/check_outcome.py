#!/usr/bin/env python3
"""Flights that do not reach orbit, through the command line.

    check_outcome.py simulate ASCENDO CASE WORKDIR
    check_outcome.py sweep ASCENDO CASE AZIMUTHS ROWS
    check_outcome.py escape ASCENDO CASE

simulate: `ascendo simulate CASE --json --csv DIR` exits 0 with outcome "suborbital";
its impact is where the trajectory CSV ends: the last row of vehicle.csv is the impact
event, at the impact's time and place, 1 cm below the sphere of the Earth's radius
(read from the case file), and the events CSV and the summary text say the same.

sweep: `ascendo sweep CASE --azimuths AZIMUTHS --json` and its text table keep ROWS
rows, one per azimuth, whatever their outcome: an orbit where the outcome is "orbit"
and only there, an impact where it is "suborbital", and no NaN anywhere.

escape: `ascendo simulate CASE --json` exits 0 with outcome "escape": no orbit, no
impact, and a hyperbola whose e > 1, a < 0 and C3 = v^2 - 2 mu / r (recomputed here
from the injection's inertial speed and radius and the case's mu) agree with each
other: C3 = -mu / a and v_inf = sqrt(C3).
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
import tomllib


def run(argv):
    p = subprocess.run(argv, capture_output=True, text=True, timeout=300)
    if p.returncode != 0:
        raise SystemExit(f"{' '.join(argv)}: exit {p.returncode}\n{p.stderr}")
    if "nan" in p.stdout.lower():
        raise SystemExit(f"{' '.join(argv)}: NaN in the output\n{p.stdout}")
    return p.stdout


def near(what, a, b, tol):
    if not abs(a - b) <= tol:
        raise SystemExit(f"{what}: {a!r} and {b!r} differ by more than {tol}")


def rows_of(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def check_simulate(exe, case, workdir):
    with open(case, "rb") as f:
        re_km = tomllib.load(f)["earth"]["radius_m"] / 1e3
    out = os.path.join(workdir, "suborbital")
    shutil.rmtree(out, ignore_errors=True)
    doc = json.loads(run([exe, "simulate", case, "--json", "--csv", out]))
    if doc["outcome"] != "suborbital" or doc["reached_orbit"] is not False:
        raise SystemExit(f"outcome {doc['outcome']!r}, reached_orbit {doc['reached_orbit']!r}")
    if doc["orbit"] is not None or doc["escape"] is not None:
        raise SystemExit("a suborbital flight with an orbit or an escape")
    hit, inj = doc["impact"], doc["injection"]
    if hit is None or inj is None:
        raise SystemExit("no impact or no injection")
    if not hit["t_s"] > inj["t_s"]:
        raise SystemExit("the impact is not after the last burnout")
    # The trajectory CSV runs to the impact: its last row is the impact event.
    with open(os.path.join(out, "vehicle.csv")) as f:
        head = [next(f) for _ in range(2)]
    if not head[1].startswith("# outcome: suborbital: "):
        raise SystemExit(f"vehicle.csv does not say the outcome: {head[1]!r}")
    last = rows_of(os.path.join(out, "vehicle.csv"))[-1]
    if last["event"] != "impact":
        raise SystemExit(f"vehicle.csv ends with {last['event']!r}, not the impact")
    # CSV resolution: 1e-6 s and km, 1e-9 deg; the impact root lies 1 cm below the sphere.
    near("last row t_s", float(last["t_s"]), hit["t_s"], 1e-6)
    near("last row latitude_deg", float(last["latitude_deg"]), hit["latitude_deg"], 1e-9)
    near("last row longitude_deg", float(last["longitude_deg"]), hit["longitude_deg"], 1e-9)
    near("last row downrange_km", float(last["downrange_km"]), hit["downrange_km"], 1e-6)
    near("last row r_km", float(last["r_km"]), re_km - 1e-5, 1.5e-6)
    near("the end state", doc["end"]["t_s"], hit["t_s"], 0.0)
    # The radius from the ECI position of the last row (3 decimals of a metre).
    r_eci = math.sqrt(sum(float(last[k]) ** 2 for k in ("x_eci_m", "y_eci_m", "z_eci_m")))
    near("last row |r_eci| [km]", r_eci / 1e3, re_km - 1e-5, 1e-6)
    samples = rows_of(os.path.join(out, "vehicle.csv"))
    times = [float(r["t_s"]) for r in samples]
    if times != sorted(times) or not any(t > inj["t_s"] for t in times[:-1]):
        raise SystemExit("vehicle.csv does not hold the fall between the burnout and the impact")
    ev = [r for r in rows_of(os.path.join(out, "events.csv")) if r["body"] == "vehicle"]
    if ev[-1]["event"] != "impact":
        raise SystemExit(f"the vehicle's last event is {ev[-1]['event']!r}")
    near("events.csv impact t_s", float(ev[-1]["t_s"]), hit["t_s"], 1e-6)
    # The last stage falls with the payload: its entry carries the same impact.
    if doc["stages"][-1]["impact"] != hit:
        raise SystemExit("the last stage's impact is not the vehicle's")
    text = run([exe, "simulate", case])
    if "outcome: suborbital" not in text or "impact of the vehicle" not in text:
        raise SystemExit(f"the summary does not say what happened:\n{text}")
    print(f"suborbital: impact at t = {hit['t_s']:.3f} s, {hit['latitude_deg']:.4f} N "
          f"{hit['longitude_deg']:.4f} E, {hit['downrange_km']:.1f} km; CSV ends there")


def check_sweep(exe, case, azimuths, rows):
    args = [exe, "sweep"] + ([case] if case != "-" else []) + ["--azimuths", azimuths]
    docs = json.loads(run(args + ["--json"]))
    if len(docs) != rows:
        raise SystemExit(f"{len(docs)} JSON rows, expected {rows}")
    seen = {}
    for d in docs:
        o = d["outcome"]
        seen[o] = seen.get(o, 0) + 1
        if (d["orbit"] is not None) != (o == "orbit") or d["reached_orbit"] != (o == "orbit"):
            raise SystemExit(f"azimuth {d['azimuth_deg']}: outcome {o} with orbit {d['orbit']!r}")
        if (d["impact"] is not None) != (o == "suborbital"):
            raise SystemExit(f"azimuth {d['azimuth_deg']}: outcome {o} with impact {d['impact']!r}")
    lines = run(args).splitlines()
    table = [line for line in lines[3:] if line.strip()]
    if len(table) != rows:
        raise SystemExit(f"{len(table)} text rows, expected {rows}:\n" + "\n".join(lines))
    for line, d in zip(table, docs):
        cols = line.split()
        if float(cols[0]) != d["azimuth_deg"] or cols[1] != d["outcome"]:
            raise SystemExit(f"text row {line!r} is not azimuth {d['azimuth_deg']}, {d['outcome']}")
        if d["outcome"] != "orbit" and cols[7] != "-":
            raise SystemExit(f"text row {line!r} prints an eccentricity without an orbit")
    print(f"sweep {azimuths}: {rows} rows, outcomes {seen}")


def check_escape(exe, case):
    with open(case, "rb") as f:
        mu = tomllib.load(f)["earth"]["mu_m3ps2"]
    doc = json.loads(run([exe, "simulate", case, "--json"]))
    if doc["outcome"] != "escape" or doc["orbit"] is not None or doc["impact"] is not None:
        raise SystemExit(f"outcome {doc['outcome']!r}, orbit {doc['orbit']!r}, impact {doc['impact']!r}")
    esc, inj = doc["escape"], doc["injection"]
    if not (esc["e"] > 1.0 and esc["a_km"] < 0.0):
        raise SystemExit(f"not a hyperbola: {esc}")
    v, r = inj["inertial_speed_mps"], inj["r_km"] * 1e3
    c3 = v * v - 2.0 * mu / r  # m^2/s^2
    near("C3 from the injection [km^2/s^2]", esc["c3_km2ps2"], c3 / 1e6, 1e-9 * c3 / 1e6)
    near("C3 = -mu / a [km^2/s^2]", esc["c3_km2ps2"], -mu / (esc["a_km"] * 1e3) / 1e6, 1e-9 * c3 / 1e6)
    near("v_inf", esc["v_infinity_mps"], math.sqrt(c3), 1e-9 * math.sqrt(c3))
    near("the end state", doc["end"]["t_s"], inj["t_s"], 0.0)
    text = run([exe, "simulate", case])
    if "outcome: escape" not in text or "hyperbolic" not in text:
        raise SystemExit(f"the summary does not say what happened:\n{text}")
    print(f"escape: e = {esc['e']:.5f}, C3 = {esc['c3_km2ps2']:.3f} km^2/s^2, v_inf = {esc['v_infinity_mps']:.1f} m/s")


def main(argv):
    if argv[0] == "simulate":
        check_simulate(*argv[1:4])
    elif argv[0] == "sweep":
        check_sweep(argv[1], argv[2], argv[3], int(argv[4]))
    elif argv[0] == "escape":
        check_escape(argv[1], argv[2])
    else:
        raise SystemExit(__doc__)


if __name__ == "__main__":
    main(sys.argv[1:])
