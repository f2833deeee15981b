"""The throttle as an optimisation control on the Kourou example
(data/cases/liquid_kourou.toml): the maximum-payload ascent to a 400 km circular
orbit with --max-aoa-deg 5: with stage 1 throttleable in [0.6, 1]
(`--throttle 1=0.6:1`, 40 segments per burn) under a dynamic-pressure limit of
35 kPa, and with the case's fixed throttle bucket under 45 kPa (below about 42 kPa
the fixed bucket has no solution: Ipopt reports the problem infeasible at 40 and
35 kPa, docs/liquid-launcher.md); then the throttled program re-flown by
`ascendo simulate --pitch-table`; and bad throttle input refused.

Checks, each from the files the commands write and not from their summaries:
  - both solves exit 0 with status "solved" (the CVODE re-flight verified);
  - the free throttle's payload under 35 kPa is at least the fixed bucket's under
    45 kPa (the optimiser may choose a deeper bucket where q peaks);
  - the re-flown dynamic pressure (column q_pa of resimulated_vehicle.csv) stays
    below each run's limit (0.5 % allowed between collocation points);
  - the re-flown throttle, -dm/dt / mdot_full between consecutive rows of
    resimulated_vehicle.csv in stage 1 (mdot_full = 9 x 25.5 kN / (g0 x 311 s), the
    engines' full-throttle mass flow), and the throttle column of pitch_program.csv
    stay within [0.6, 1];
  - `ascendo simulate CASE --pitch-table DIR/pitch_program.csv` flies the table's
    throttle and payload and reaches perigee and apogee within 2 km of the re-flight
    (see TABLE_TOL_KM);
  - bounds that are reversed, out of (0, 1], NaN, on a stage the vehicle lacks or
    on a solid stage (the paper's case), on the command line or as the case keys
    throttle_min/throttle_max, exit 2 naming the file and the key, with no output.

Usage: throttle_bucket_check.py ASCENDO CASE PAPER_CASE OUTDIR. Exit status 1 with a
message on a failure; the measured figures are printed.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

# pitch_program.csv states `# interpolation = collocation` and the throttle bounds: the
# pitch-table flight flies through each segment the quadratic through its node, midpoint
# and node, the control the re-flight flies, the throttle held within the bounds as the
# re-flight holds it. Interpolated by PCHIP instead (a midpoint at 0.6 between nodes at
# 0.97 and 0.76 is another throttle) the orbit moved by 3.1 km in perigee and 4.5 km in
# apogee; the check is the 2 km of the fixed-schedule case (docs/liquid-launcher.md).
TARGET_KM, TABLE_TOL_KM = 400.0, 2.0
MAX_Q_PA, FIXED_Q_PA, Q_SLACK = 35000.0, 45000.0, 0.005
TAU_MIN, TAU_MAX, TAU_SLACK = 0.6, 1.0, 2e-3
MDOT_FULL = 9 * 25500.0 / (9.80665 * 311.0)


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def optimize(cli, case, out, q_pa, extra):
    return subprocess.run([cli, "optimize", case, "--target", "circular_km=%g" % TARGET_KM, "--maximize", "payload",
                           "--max-aoa-deg", "5", "--max-q-kpa", "%g" % (q_pa / 1e3), "--json", "--csv", out] + extra,
                          capture_output=True, text=True)


def main():
    cli, case, paper, out = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    failures = []
    results = {}
    for name, q_pa, extra in (("fixed", FIXED_Q_PA, []),
                              ("throttled", MAX_Q_PA, ["--throttle", "1=0.6:1", "--segments", "40"])):
        d = os.path.join(out, name)
        p = optimize(cli, case, d, q_pa, extra)
        if p.returncode != 0:
            print("%s: optimize exited %d: %s" % (name, p.returncode, p.stderr.strip()))
            return 1
        j = json.loads(p.stdout)
        o = j["resimulated"]["orbit"]
        print("%s: status %s, payload %.3f kg, %d iterations, re-flight perigee %.3f km, apogee %.3f km" %
              (name, j["status"], j["payload_kg"], j["iterations"], o["perigee_alt_km"], o["apogee_alt_km"]))
        if j["status"] != "solved":
            failures.append("%s: status %s, expected solved" % (name, j["status"]))
        flown = rows(os.path.join(d, "resimulated_vehicle.csv"))
        q = max((float(r["q_pa"]), float(r["t_s"])) for r in flown)
        print("%s: re-flown max q %.1f Pa at %.1f s" % (name, q[0], q[1]))
        if not q[0] <= q_pa * (1.0 + Q_SLACK):
            failures.append("%s: re-flown max q %.1f Pa above %g Pa" % (name, q[0], q_pa))
        results[name] = (j, flown, d)

    if results["throttled"][0]["payload_kg"] < results["fixed"][0]["payload_kg"] - 0.01:
        failures.append("free throttle payload %.3f kg below the fixed bucket's %.3f kg" %
                        (results["throttled"][0]["payload_kg"], results["fixed"][0]["payload_kg"]))

    j, flown, d = results["throttled"]
    events = rows(os.path.join(d, "resimulated_events.csv"))
    sep1 = next(float(e["t_s"]) for e in events if e["body"] == "vehicle" and e["event"] == "separation"
                and e["stage"] == "1")
    taus = []
    for a, b in zip(flown, flown[1:]):
        ta, tb = float(a["t_s"]), float(b["t_s"])
        if tb > sep1 or tb - ta < 1e-3 or b["event"] or a["event"] in ("burnout", "separation"):
            continue
        taus.append(((float(a["mass_kg"]) - float(b["mass_kg"])) / (tb - ta) / MDOT_FULL, 0.5 * (ta + tb)))
    low = min(taus)
    print("re-flown stage-1 throttle from the mass flow: min %.4f at %.1f s, max %.4f (%d intervals)" %
          (low[0], low[1], max(taus)[0], len(taus)))
    if len(taus) < 20:
        failures.append("only %d re-flown intervals in stage 1" % len(taus))
    if not (low[0] >= TAU_MIN - TAU_SLACK and max(taus)[0] <= TAU_MAX + TAU_SLACK):
        failures.append("re-flown throttle outside [%g, %g]" % (TAU_MIN, TAU_MAX))
    table = rows(os.path.join(d, "pitch_program.csv"))
    col = [(float(r["throttle"]), float(r["t_s"])) for r in table if r["burn"] == "1"]
    print("pitch_program.csv throttle of stage 1: min %.4f at %.2f s" % min(col))
    if not all(TAU_MIN - 1e-9 <= c <= TAU_MAX + 1e-9 for c, _ in col):
        failures.append("pitch_program.csv throttle outside [%g, %g]" % (TAU_MIN, TAU_MAX))

    sim = subprocess.run([cli, "simulate", case, "--json", "--pitch-table", os.path.join(d, "pitch_program.csv")],
                         capture_output=True, text=True)
    if sim.returncode != 0:
        failures.append("simulate --pitch-table exited %d: %s" % (sim.returncode, sim.stderr.strip()))
    else:
        s = json.loads(sim.stdout)
        o, ref = s["orbit"], j["resimulated"]["orbit"]
        print("simulate --pitch-table: perigee %.3f km, apogee %.3f km" % (o["perigee_alt_km"], o["apogee_alt_km"]))
        for k in ("perigee_alt_km", "apogee_alt_km"):
            if not abs(o[k] - ref[k]) <= TABLE_TOL_KM:
                failures.append("pitch-table flight %s %.3f km, more than %g km from the re-flight's %.3f km" %
                                (k, o[k], TABLE_TOL_KM, ref[k]))

    # Bad input: exit 2, the file and the key named, no files written.
    text = open(case).read()
    base = os.path.dirname(os.path.abspath(case))
    text = text.replace('"example_winds.csv"', '"%s/example_winds.csv"' % base)
    text = text.replace('"../aero/cd_paper.csv"', '"%s/../aero/cd_paper.csv"' % base)
    stage1 = 'thrust_vac_n = 25500.0'
    bad = []
    for i, (lo, hi, key, what) in enumerate(((0.9, 0.6, "throttle_max", "must not exceed"),
                                             ("nan", 1.0, "throttle_min", "finite"),
                                             (0.0, 1.0, "throttle_min", "positive"),
                                             (0.6, 1.5, "throttle_max", "at most 1"))):
        path = os.path.join(out, "bad_%d.toml" % i)
        with open(path, "w") as f:
            f.write(text.replace(stage1, stage1 + "\nthrottle_min = %s\nthrottle_max = %s" % (lo, hi), 1))
        bad.append(([cli, "optimize", path, "--target", "circular_km=400"], [path, "vehicle.stages[0]." + key, what]))
    bad.append(([cli, "optimize", case, "--target", "circular_km=400", "--throttle", "1=0.9:0.6"],
                ["command line", "--throttle 1", "must not exceed"]))
    bad.append(([cli, "optimize", case, "--target", "circular_km=400", "--throttle", "3=0.6:1"],
                ["command line", "--throttle", "no stage 3"]))
    bad.append(([cli, "optimize", case, "--target", "circular_km=400", "--throttle", "1=0.6"],
                ["command line", "--throttle", "STAGE=MIN:MAX"]))
    bad.append(([cli, "optimize", paper, "--throttle", "1=0.6:1"], ["command line", "--throttle 1", "not liquid"]))
    for args, words in bad:
        d = os.path.join(out, "bad_out")
        p = subprocess.run(args + ["--csv", d], capture_output=True, text=True)
        if p.returncode != 2 or not all(w in p.stderr for w in words) or os.path.exists(d):
            failures.append("%s: exit %d, stderr %r (expected 2 naming %s, no output)" %
                            (" ".join(args[1:]), p.returncode, p.stderr.strip(), words))
    print("%d bad inputs refused" % len(bad))

    for f in failures:
        print("FAIL: " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
