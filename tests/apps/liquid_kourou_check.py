"""The example liquid launcher from Kourou (data/cases/liquid_kourou.toml): the
maximum-payload ascent to a 400 km circular orbit with an angle-of-attack bound of
5 deg and a dynamic-pressure limit of 45 kPa, then its pitch program re-flown by
`ascendo simulate --pitch-table`.

Checks, each from the files the commands write and not from their summaries:
  - `ascendo optimize` exits 0 with status "solved" (the CVODE re-flight verified);
  - the re-flight's perigee and apogee altitudes lie within 1 km of 400 km;
  - the re-flown dynamic pressure (column q_pa of resimulated_vehicle.csv) stays
    within 45 kPa (+0.2 %, the verification's tolerance) on every phase, burns and coasts;
  - the re-flown angle of attack stays within 5 deg (+0.01 deg, the verification's
    tolerance) wherever q exceeds 1 kPa under the optimiser's steering, on every burn
    phase (the bound applies to every stage; above 1 kPa its fade relaxes it by less
    than 1e-8 deg): it is recomputed here from the re-flown ECI states and the thrust
    direction of pitch_program.csv (pitch from the geodetic vertical and heading, the
    quadratic through each segment's nodes and midpoint), against the velocity
    relative to the air (Earth rotation and the case's wind profile,
    data/cases/example_winds.csv, with its quintic smoothstep);
  - the JSON's path_limits verdict passed, and the back-off re-solves it reports;
  - `ascendo simulate CASE --pitch-table DIR/pitch_program.csv` flies the table's
    payload and reaches perigee and apogee within 2 km of the optimiser's re-flight.

The limits are imposed at the collocation points (nodes and midpoints); between them
the quadratic control overshoots the bound at the end of the bounded arc (5.127 deg
where the points hold 5.000). The pipeline re-flies the answer, tightens the bound by
the excess and re-solves (docs/liquid-launcher.md), so the re-flight holds the limits
within the tolerances checked here.

Usage: liquid_kourou_check.py ASCENDO CASE OUTDIR. Exit status 1 with a message on a
failure; the measured figures are printed.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

OMEGA = 7.292115e-5  # WGS 84 rotation rate, rad/s
TARGET_KM, ORBIT_TOL_KM, TABLE_TOL_KM = 400.0, 1.0, 2.0
MAX_Q_PA, MAX_AOA_DEG = 45000.0, 5.0
Q_SLACK, AOA_SLACK_DEG, LOADED_Q_PA = 0.002, 0.01, 1000.0


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def wind_profile(path):
    r = rows(path)
    return ([float(x["altitude_m"]) for x in r], [float(x["east_mps"]) for x in r],
            [float(x["north_mps"]) for x in r])


def wind_at(profile, h):
    alt, east, north = profile
    if h <= alt[0]:
        return east[0], north[0]
    if h >= alt[-1]:
        return east[-1], north[-1]
    k = max(i for i in range(len(alt) - 1) if alt[i] <= h)
    tau = (h - alt[k]) / (alt[k + 1] - alt[k])
    s = tau ** 3 * (10.0 - 15.0 * tau + 6.0 * tau * tau)
    return east[k] + (east[k + 1] - east[k]) * s, north[k] + (north[k + 1] - north[k]) * s


def axes(lat_deg, x, y):
    """Geodetic up, east and north at an ECI position of geodetic latitude lat_deg."""
    lam, phi = math.atan2(y, x), math.radians(lat_deg)
    up = (math.cos(phi) * math.cos(lam), math.cos(phi) * math.sin(lam), math.sin(phi))
    east = (-math.sin(lam), math.cos(lam), 0.0)
    north = (-math.sin(phi) * math.cos(lam), -math.sin(phi) * math.sin(lam), math.cos(phi))
    return up, east, north


def angle_deg(a, b):
    dot = sum(p * q for p, q in zip(a, b))
    na = math.sqrt(sum(p * p for p in a))
    nb = math.sqrt(sum(q * q for q in b))
    return math.degrees(math.acos(max(-1.0, min(1.0, dot / (na * nb)))))


def main():
    cli, case, out = sys.argv[1], sys.argv[2], sys.argv[3]
    shutil.rmtree(out, ignore_errors=True)
    failures = []
    opt = subprocess.run([cli, "optimize", case, "--target", "circular_km=%g" % TARGET_KM, "--maximize", "payload",
                          "--max-aoa-deg", "%g" % MAX_AOA_DEG, "--max-q-kpa", "%g" % (MAX_Q_PA / 1e3), "--json",
                          "--csv", out], capture_output=True, text=True)
    if opt.returncode != 0:
        print("optimize exited %d: %s" % (opt.returncode, opt.stderr.strip()))
        return 1
    j = json.loads(opt.stdout)
    print("status %s, payload %.3f kg, %d iterations in the last of %d solves, %.2f s total wall" %
          (j["status"], j["payload_kg"], j["iterations"], j["solves"], j.get("total_wall_s", float("nan"))))
    pl = j.get("path_limits")
    if not pl:
        failures.append("no path_limits verdict in the JSON")
    else:
        print("path limits %s after %d back-off re-solves; imposed angle-of-attack bounds %s deg" %
              ("passed" if pl["passed"] else "EXCEEDED", pl["backoff"]["solves"],
               ", ".join("%.4f" % b["max_angle_of_attack_deg"] for b in pl["backoff"]["imposed"])))
        if not pl["passed"]:
            failures.append("the JSON's path_limits verdict failed")
    if j["status"] != "solved":
        failures.append("status %s, expected solved" % j["status"])
    orbit = j["resimulated"]["orbit"]
    for k in ("perigee_alt_km", "apogee_alt_km"):
        print("re-flight %s: %.4f km" % (k, orbit[k]))
        if not abs(orbit[k] - TARGET_KM) <= ORBIT_TOL_KM:
            failures.append("re-flight %s %.4f km, more than %g km from %g km" % (k, orbit[k], ORBIT_TOL_KM, TARGET_KM))

    flown = rows(os.path.join(out, "resimulated_vehicle.csv"))
    q_max = max(float(r["q_pa"]) for r in flown)
    q_at = next(float(r["t_s"]) for r in flown if float(r["q_pa"]) == q_max)
    print("re-flown max q: %.1f Pa at t = %.1f s (%d samples, every phase)" % (q_max, q_at, len(flown)))
    if not q_max <= MAX_Q_PA * (1.0 + Q_SLACK):
        failures.append("re-flown max q %.1f Pa above %g Pa" % (q_max, MAX_Q_PA))

    # The thrust direction of the optimised program, burn by burn.
    pitch = rows(os.path.join(out, "pitch_program.csv"))
    burns = {}
    for r in pitch:
        burns.setdefault(int(r["burn"]), []).append((float(r["t_s"]), float(r["pitch_deg"]), float(r["yaw_deg"])))
    events = rows(os.path.join(out, "resimulated_events.csv"))
    wind = wind_profile(os.path.join(os.path.dirname(case), "example_winds.csv"))
    steer_from = burns[1][0][0]
    steer_to = max(b[-1][0] for b in burns.values())
    aoa_max, samples = {}, 0
    for r in flown:
        t = float(r["t_s"])
        if not (steer_from <= t <= steer_to) or r["event"] or float(r["q_pa"]) <= LOADED_Q_PA:
            continue  # under load and the optimiser's steering (event rows sit on phase boundaries)
        burn, rows_b = next((k, b) for k, b in sorted(burns.items()) if b[0][0] <= t <= b[-1][0])
        # Rows 2i, 2i+1, 2i+2 of a burn are the nodes and the midpoint of segment i:
        # the quadratic through them, as the optimiser's control interpolant.
        i = min(max(k for k in range(0, len(rows_b) - 1, 2) if rows_b[k][0] <= t), len(rows_b) - 3)
        seg = rows_b[i:i + 3]
        lag = [math.prod((t - seg[m][0]) / (seg[k][0] - seg[m][0]) for m in range(3) if m != k) for k in range(3)]
        yaw = [seg[0][2] + ((y - seg[0][2] + 180.0) % 360.0 - 180.0) for (_, _, y) in seg]
        th = math.radians(sum(lag[k] * seg[k][1] for k in range(3)))
        ps = math.radians(sum(lag[k] * yaw[k] for k in range(3)))
        x = [float(r[c]) for c in ("x_eci_m", "y_eci_m", "z_eci_m")]
        v = [float(r[c]) for c in ("vx_eci_mps", "vy_eci_mps", "vz_eci_mps")]
        up, east, north = axes(float(r["latitude_deg"]), x[0], x[1])
        u = [math.cos(th) * up[k] + math.sin(th) * (math.sin(ps) * east[k] + math.cos(ps) * north[k]) for k in range(3)]
        we, wn = wind_at(wind, float(r["altitude_km"]) * 1e3)
        rot = (-OMEGA * x[1], OMEGA * x[0], 0.0)
        vrel = [v[k] - rot[k] - we * east[k] - wn * north[k] for k in range(3)]
        a = angle_deg(u, vrel)
        samples += 1
        if a > aoa_max.get(burn, (0.0, 0.0))[0]:
            aoa_max[burn] = (a, t)
    for burn, (a, t) in sorted(aoa_max.items()):
        print("re-flown max angle of attack where q > %g kPa, burn phase %d: %.4f deg at t = %.1f s"
              % (LOADED_Q_PA / 1e3, burn, a, t))
        if not a <= MAX_AOA_DEG + AOA_SLACK_DEG:
            failures.append("re-flown angle of attack %.4f deg in burn phase %d above %g deg" % (a, burn, MAX_AOA_DEG))
    if samples < 20:
        failures.append("only %d re-flown samples under load" % samples)

    sim = subprocess.run([cli, "simulate", case, "--json", "--pitch-table", os.path.join(out, "pitch_program.csv")],
                         capture_output=True, text=True)
    if sim.returncode != 0:
        failures.append("simulate --pitch-table exited %d: %s" % (sim.returncode, sim.stderr.strip()))
    else:
        s = json.loads(sim.stdout)
        for k in ("perigee_alt_km", "apogee_alt_km"):
            d = s["orbit"][k] - orbit[k]
            print("pitch-table flight %s: %.4f km (%+.4f km from the optimiser's re-flight)" % (k, s["orbit"][k], d))
            if not abs(d) <= TABLE_TOL_KM:
                failures.append("pitch-table flight %s %.4f km, %.4f km from the re-flight" % (k, s["orbit"][k], d))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
