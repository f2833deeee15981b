#!/usr/bin/env python3
"""Runs `ascendo simulate` and the independent reference (ascent_reference.py) on a
case and reports the largest relative difference per group of quantities.

Relative difference of a value a (ascendo) against b (reference): |a - b| / s, with
the scale s of its kind (docs/testing.md, "Independent reference simulation"):

- times: max(|b|, 1 s);
- positions, altitudes, radii, downrange: the geocentric radius of the point (the
  scale of the state the integrators control); semi-major axis, perigee and apogee
  altitudes: the semi-major axis;
- speeds, velocity components: the inertial speed of the point;
- angles (latitude, longitude, flight angles, inclination, node, perigee, anomaly):
  radians over 1 rad (an angle times the radius is a distance on the same scale);
- mass, dynamic pressure, Mach, eccentricity, period: the value itself.

Usage: compare_with_ascendo.py ASCENDO CASE... [--default] [--workdir DIR]
"""

import csv
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import ascent_reference as ref  # noqa: E402

# Tight tolerances for ascendo: `--rtol` alone leaves the case's absolute tolerances
# (1 mm, 1 um/s, 10 mg), which then limit the answer to ~1e-9 of the converged one.
TIGHT = {"rtol": 1e-14, "atol_position_m": 1e-9, "atol_velocity_mps": 1e-12, "atol_mass_kg": 1e-11}
REFERENCE_RTOL = 1e-13


def case_copy(src, dst, tolerances=None):
    """Copies a case file with its file paths made absolute and, if given, its
    [tolerances] table replaced."""
    base = os.path.dirname(os.path.abspath(src))
    out, skip = [], False
    for line in open(src):
        s = line.strip()
        if s.startswith("["):
            skip = tolerances is not None and s.split("#")[0].strip() == "[tolerances]"
        if skip:
            continue
        key = s.split("=")[0].strip()
        if key in ("cd_table", "cd_fit", "atmosphere_fit"):
            rel = s.split("=", 1)[1].split("#")[0].strip().strip('"')
            line = f'{key} = "{os.path.normpath(os.path.join(base, rel))}"\n'
        out.append(line)
    if tolerances is not None:
        out.append("\n[tolerances]\n")
        out += [f"{k} = {v!r}\n" for k, v in tolerances.items()]
    with open(dst, "w") as f:
        f.writelines(out)
    return dst


def run_ascendo(exe, case, workdir, tight):
    name = os.path.splitext(os.path.basename(case))[0] + ("_tight" if tight else "_default")
    os.makedirs(workdir, exist_ok=True)
    path = case_copy(case, os.path.join(workdir, name + ".toml"), TIGHT if tight else None)
    csvdir = os.path.join(workdir, name)
    t0 = time.perf_counter()
    p = subprocess.run([exe, "simulate", path, "--json", "--csv", csvdir], capture_output=True, text=True)
    dt = time.perf_counter() - t0
    if p.returncode != 0:
        raise RuntimeError(f"ascendo failed on {path}: {p.stderr}")
    with open(csvdir + ".json", "w") as f:
        f.write(p.stdout)
    return json.loads(p.stdout), csvdir, dt


def read_csv(path):
    with open(path) as f:
        rows = [l for l in f if not l.startswith("#")]
    return list(csv.DictReader(rows))


class Diff:
    """Largest relative difference per group, with where it occurred."""

    def __init__(self):
        self.worst = {}

    def add(self, group, what, a, b, scale, resolution=0.0):
        """|a - b| / scale, less half the last printed digit `resolution` of a."""
        d = max(abs(float(a) - float(b)) - 0.5 * resolution, 0.0) / scale
        if group not in self.worst or d > self.worst[group][0] or math.isnan(d):
            self.worst[group] = (d, what, float(a), float(b))

    def max(self):
        return max(v[0] for v in self.worst.values())


ANGLES = ("latitude_deg", "longitude_deg", "flight_angle_deg", "inertial_flight_angle_deg",
          "inclination_deg", "raan_deg", "arg_perigee_deg", "true_anomaly_deg")
# Last printed digit of each column of events.csv and the trajectory CSVs
# (src/io/trajectory_csv.cpp); 0 for JSON numbers (full double precision).
CSV_RESOLUTION = {"t_s": 1e-6, "altitude_km": 1e-6, "r_km": 1e-6, "downrange_km": 1e-6, "speed_mps": 1e-6,
                  "inertial_speed_mps": 1e-6, "flight_angle_deg": 1e-6, "inertial_flight_angle_deg": 1e-6,
                  "latitude_deg": 1e-9, "longitude_deg": 1e-9, "mass_kg": 1e-6,
                  "x_eci_m": 1e-3, "y_eci_m": 1e-3, "z_eci_m": 1e-3,
                  "vx_eci_mps": 1e-6, "vy_eci_mps": 1e-6, "vz_eci_mps": 1e-6}


def angle_diff_deg(a, b):
    return (float(a) - float(b) + 180.0) % 360.0 - 180.0


def add_point(diff, group, what, a, b, r_km, v_mps, printed=False):
    """Compares the fields both points have (a from ascendo, b from the reference)."""
    for k, bv in b.items():
        if k not in a or bv is None or a[k] is None:
            continue
        if printed and k in ("q_pa", "mach"):
            continue  # printed to 3 and 5 decimals: too coarse where q and Mach are small
        av = a[k]
        res = CSV_RESOLUTION.get(k, 0.0) if printed else 0.0
        label = f"{what}.{k}"
        if k in ANGLES:
            diff.add(group, label, angle_diff_deg(av, bv), 0.0, 180.0 / math.pi, res)
        elif k == "t_s":
            diff.add(group, label, av, bv, max(abs(bv), 1.0), res)
        elif k in ("r_km", "altitude_km", "downrange_km"):
            diff.add(group, label, av, bv, r_km, res)
        elif k in ("speed_mps", "inertial_speed_mps"):
            diff.add(group, label, av, bv, v_mps, res)
        elif k in ("mass_kg", "q_pa", "mach"):
            diff.add(group, label, av, bv, abs(bv), res)


def compare(result, csvdir, reference):
    """Relative differences between ascendo's output (JSON `result`, CSV files in
    `csvdir`) and the reference run `reference` (ascent_reference.Reference)."""
    d = Diff()
    s = reference.summary()
    # Injection, orbit and max q: the JSON's full-precision numbers.
    inj = s["injection"]
    add_point(d, "injection", "injection", result["injection"], inj, inj["r_km"], inj["inertial_speed_mps"])
    # The outcome, then the orbit where there is one, or the vehicle's impact.
    d.add("outcome", f"outcome {result['outcome']} / {s['outcome']}", float(result["outcome"] != s["outcome"]),
          0.0, 1.0)
    if (result["impact"] is None) != (s["impact"] is None):
        d.add("outcome", "vehicle impact present in only one", 1.0, 0.0, 1.0)
    elif s["impact"] is not None:
        add_point(d, "outcome", "impact", result["impact"], s["impact"], reference.c.re / 1e3,
                  inj["inertial_speed_mps"])
    orbit = s["orbit"] or {}
    if (result["orbit"] is None) != (s["orbit"] is None):
        d.add("orbit", "orbit present in only one", 1.0, 0.0, 1.0)
        orbit = {}
    a_km = orbit.get("a_km", 1.0)
    for k, bv in orbit.items():
        av = result["orbit"][k]
        if k in ANGLES:
            d.add("orbit", "orbit." + k, angle_diff_deg(av, bv), 0.0, 180.0 / math.pi)
        elif k in ("a_km", "perigee_alt_km", "apogee_alt_km"):
            d.add("orbit", "orbit." + k, av, bv, a_km)
        else:
            d.add("orbit", "orbit." + k, av, bv, abs(bv))
    q = reference.max_q_event()["at"]
    add_point(d, "max_q", "max_q", result["max_q"], s["max_q"], q["r_km"], q["inertial_speed_mps"])
    # Staging events, apogees and impacts: the JSON's stages and boosters (full
    # precision), then every event of events.csv (printed digits).
    for kind, key in (("stages", "stage"), ("boosters", "booster")):
        if len(result[kind]) != len(s[kind]):
            d.add("staging events", f"number of {kind}", len(result[kind]), len(s[kind]), 1.0)
            continue
        for a, b in zip(result[kind], s[kind]):
            what = f"{key} {b[key]}"
            for part, group in (("burnout", "staging events"), ("apogee", "spent-body events"),
                                ("impact", "spent-body events")):
                if (a[part] is None) != (b[part] is None):
                    d.add(group, f"{what} {part} present in only one", 1.0, 0.0, 1.0)
                elif b[part] is not None:
                    r_km = reference.c.re / 1e3 + b[part].get("altitude_km", 0.0)
                    v_mps = b[part].get("inertial_speed_mps", 0.0)
                    add_point(d, group, f"{what} {part}", a[part], b[part], r_km, v_mps)
            if kind == "boosters":
                d.add("staging events", f"{what} ignition_t_s", a["ignition_t_s"], b["ignition_t_s"],
                      max(b["ignition_t_s"], 1.0))
    ref_events = {}
    for e in reference.events:
        ref_events.setdefault((reference.bodies[e["body"]].name, e["kind"], e["stage"], e["booster"]),
                              []).append(e["at"])
    seen = {}
    for row in read_csv(os.path.join(csvdir, "events.csv")):
        key = (row["body"], row["event"], int(row["stage"]), int(row["booster"]))
        n = seen.get(key, 0)
        seen[key] = n + 1
        group = "staging events" if row["body"] == "vehicle" else "spent-body events"
        if n >= len(ref_events.get(key, [])):
            d.add(group, f"{key} missing in the reference", 1.0, 0.0, 1.0)
            continue
        b = ref_events[key][n]
        add_point(d, group, f"{row['body']}:{row['event']}", row, b, b["r_km"], b["inertial_speed_mps"],
                  printed=True)
    for key, pts in ref_events.items():
        if seen.get(key, 0) != len(pts):
            d.add("staging events" if key[0] == "vehicle" else "spent-body events",
                  f"{key}: {len(pts)} in the reference, {seen.get(key, 0)} in ascendo", 1.0, 0.0, 1.0)
    # Trajectory samples: the ECI state of every body at every sample time.
    names = {b.name: b for b in reference.bodies}
    files = [f for f in sorted(os.listdir(csvdir)) if f.endswith(".csv") and f != "events.csv"]
    if len(files) != len(reference.bodies):
        d.add("samples", "number of bodies", len(files), len(reference.bodies), 1.0)
    for fname in files:
        with open(os.path.join(csvdir, fname)) as f:
            body_name = f.readline().split(":", 1)[1].strip()
        body = names.get(body_name)
        if body is None:
            d.add("samples", f"body {body_name} missing in the reference", 1.0, 0.0, 1.0)
            continue
        rows = [r for r in read_csv(os.path.join(csvdir, fname)) if not r["event"]]
        for r in rows:
            t = float(r["t_s"])
            try:
                x = body.state(t)
            except ValueError:
                d.add("samples", f"{body_name} t={t}: outside the reference's flight", 1.0, 0.0, 1.0)
                continue
            rn = math.sqrt(x[0] ** 2 + x[1] ** 2 + x[2] ** 2)
            vn = math.sqrt(x[3] ** 2 + x[4] ** 2 + x[5] ** 2)
            for i, k in enumerate(("x_eci_m", "y_eci_m", "z_eci_m", "vx_eci_mps", "vy_eci_mps", "vz_eci_mps",
                                   "mass_kg")):
                d.add("samples", f"{body_name} t={t} {k}", r[k], x[i], (rn, rn, rn, vn, vn, vn, x[6])[i],
                      CSV_RESOLUTION[k])
    return d


def main(argv):
    import argparse
    p = argparse.ArgumentParser(description="Compare ascendo simulate with the independent reference")
    p.add_argument("ascendo")
    p.add_argument("cases", nargs="+")
    p.add_argument("--workdir", default="/tmp/ascendo-reference")
    a = p.parse_args(argv)
    for case in a.cases:
        t0 = time.perf_counter()
        reference = ref.Reference(ref.Case(case), rtol=REFERENCE_RTOL).run()
        t_ref = time.perf_counter() - t0
        print(f"\n{case}: reference {t_ref:.2f} s ({reference.nsteps} steps, {reference.nfev} evaluations)")
        for tight in (True, False):
            result, csvdir, t_asc = run_ascendo(a.ascendo, case, a.workdir, tight)
            d = compare(result, csvdir, reference)
            print(f"  ascendo {'tight  ' if tight else 'default'} ({t_asc * 1e3:.0f} ms wall incl. start-up, "
                  f"{result['integrator']['steps']} steps): max relative difference {d.max():.2e}")
            for g, (v, what, av, bv) in d.worst.items():
                print(f"    {g:22s} {v:9.2e}  at {what} (ascendo {av:.12g}, reference {bv:.12g})")


if __name__ == "__main__":
    main(sys.argv[1:])
