"""The Kourou example launcher with a restartable second stage
(data/cases/liquid_kourou_restart.toml): the maximum-payload two-burn ascent to a
700 km circular orbit (burn into a low transfer orbit, coast, circularise; mesh
refined to 1e-7) against the direct single-burn ascent of
data/cases/liquid_kourou.toml to a lower orbit, 600 km (the direct ascent to 700 km
does not converge in Ipopt's 500 iterations), both with an angle-of-attack bound of
5 deg and a dynamic-pressure limit of 45 kPa.

Checks, from the files the commands write and not from their summaries:
  - `ascendo optimize` of the restart case exits 0 with status "solved";
  - the re-flown vehicle's last state (resimulated_vehicle.csv) is on an orbit whose
    perigee and apogee altitudes, computed here from its ECI position and velocity
    (two-body elements, mean-radius altitudes as the JSON's), lie within 1 km of 700 km;
  - resimulated_events.csv has a cut-off and a restart of stage 2, the vehicle's
    mass the same at both (nothing is dropped in the coast), the coast more than
    600 s long (a transfer, not a pause), ending at an apsis (radial speed within
    0.2 deg of horizontal) within 5 km of 700 km: the transfer's apoapsis;
  - the collocation's restarted burn starts where and when the re-flight restarts
    (states.csv against resimulated_vehicle.csv: within 1 ms, and within 5 km, the
    optimiser's re-flight tolerance on the orbit's altitudes);
  - the two-burn payload to 700 km exceeds the direct ascent's to 600 km, which
    must solve.

Usage: liquid_kourou_restart_check.py ASCENDO RESTART_CASE DIRECT_CASE FITS OUTDIR.
Exit status 1 with a message on a failure; the measured figures are printed.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys

MU = 3.986004418e14      # WGS 84 GM, m^3/s^2
TARGET_KM, DIRECT_KM, ORBIT_TOL_KM = 700.0, 600.0, 1.0
LIMITS = ["--max-aoa-deg", "5", "--max-q-kpa", "45"]


def rows(path):
    with open(path) as f:
        return list(csv.DictReader(line for line in f if not line.startswith("#")))


def state(r):
    x = [float(r[c]) for c in ("x_eci_m", "y_eci_m", "z_eci_m")]
    v = [float(r[c]) for c in ("vx_eci_mps", "vy_eci_mps", "vz_eci_mps")]
    return x, v


def elements(x, v):
    """Semi-major axis and eccentricity of the two-body orbit through (x, v)."""
    rn = math.sqrt(sum(c * c for c in x))
    v2 = sum(c * c for c in v)
    a = 1.0 / (2.0 / rn - v2 / MU)
    h = (x[1] * v[2] - x[2] * v[1], x[2] * v[0] - x[0] * v[2], x[0] * v[1] - x[1] * v[0])
    h2 = sum(c * c for c in h)
    e = math.sqrt(max(0.0, 1.0 - h2 / (MU * a)))
    return a, e


def optimize(cli, case, fits, km, out, extra):
    shutil.rmtree(out, ignore_errors=True)
    p = subprocess.run([cli, "optimize", case, "--fits", fits, "--target", "circular_km=%g" % km,
                        "--maximize", "payload"] + LIMITS + extra + ["--json", "--csv", out],
                       capture_output=True, text=True)
    return p, (json.loads(p.stdout) if p.returncode in (0, 1) and p.stdout.strip() else None)


def main():
    cli, restart_case, direct_case, fits, out = sys.argv[1:6]
    failures = []
    p, j = optimize(cli, restart_case, fits, TARGET_KM, os.path.join(out, "restart"), ["--mesh-tol", "1e-7"])
    if p.returncode != 0 or j is None:
        print("optimize (restart) exited %d: %s" % (p.returncode, p.stderr.strip()))
        return 1
    print("two-burn: status %s, payload %.3f kg, %d iterations" % (j["status"], j["payload_kg"], j["iterations"]))
    if j["status"] != "solved":
        failures.append("two-burn status %s, expected solved" % j["status"])
    # The re-flown orbit from the re-flown vehicle's last sample.
    flown = rows(os.path.join(out, "restart", "resimulated_vehicle.csv"))
    a, e = elements(*state(flown[-1]))
    json_orbit = j["resimulated"]["orbit"]
    # Altitudes above the mean radius the JSON reports them against (its a and perigee).
    re_m = json_orbit["a_km"] * 1e3 * (1.0 - json_orbit["e"]) - json_orbit["perigee_alt_km"] * 1e3
    hp, ha = (a * (1.0 - e) - re_m) / 1e3, (a * (1.0 + e) - re_m) / 1e3
    print("re-flown orbit from the CSV: %.4f x %.4f km (reference radius %.1f m)" % (hp, ha, re_m))
    for name, h in (("perigee", hp), ("apogee", ha)):
        if not abs(h - TARGET_KM) <= ORBIT_TOL_KM:
            failures.append("re-flown %s %.4f km, more than %g km from %g km" % (name, h, ORBIT_TOL_KM, TARGET_KM))
    # The restart in the re-flown events, and the re-flown vehicle's rows at them.
    events = rows(os.path.join(out, "restart", "resimulated_events.csv"))
    veh = [ev for ev in events if ev["body"] == "vehicle" and ev["stage"] == "2"]
    cut_ev = next((ev for ev in veh if ev["event"] == "cutoff"), None)
    on_ev = next((ev for ev in veh if ev["event"] == "restart"), None)
    cut = next((r for r in flown if r["event"] == "cutoff"), None)
    on = next((r for r in flown if r["event"] == "restart"), None)
    if cut_ev is None or on_ev is None or cut is None or on is None:
        failures.append("no cutoff and restart of stage 2 in resimulated_events.csv and resimulated_vehicle.csv")
    elif abs(float(cut["t_s"]) - float(cut_ev["t_s"])) > 1e-6 or abs(float(on["t_s"]) - float(on_ev["t_s"])) > 1e-6:
        failures.append("the cutoff and restart rows of resimulated_vehicle.csv are not at the events' times")
    else:
        coast = float(on["t_s"]) - float(cut["t_s"])
        dm = float(on["mass_kg"]) - float(cut["mass_kg"])
        xo, vo = state(on)
        r_on = math.sqrt(sum(c * c for c in xo))
        v_on = math.sqrt(sum(c * c for c in vo))
        radial = sum(p * q for p, q in zip(xo, vo)) / r_on
        print("cut-off at %.2f s, restart at %.2f s: coast %.1f s, mass change %.2e kg; restart at %.3f km above "
              "the reference radius, radial speed %.3f m/s of %.1f m/s" % (float(cut["t_s"]), float(on["t_s"]), coast,
                                                                        dm, (r_on - re_m) / 1e3, radial, v_on))
        if not coast > 600.0:
            failures.append("coast of %.1f s: not a transfer to the apoapsis" % coast)
        if not abs(dm) <= 1e-6 * float(cut["mass_kg"]):
            failures.append("mass changes by %.3g kg in the coast" % dm)
        # The transfer's apoapsis: the radial speed vanishes there (within 0.2 deg of
        # horizontal), at the target's height (the circularisation burn is seconds long).
        if not (abs(radial) <= math.sin(math.radians(0.2)) * v_on and abs((r_on - re_m) / 1e3 - TARGET_KM) <= 5.0):
            failures.append("the restart is not at the transfer's apoapsis near %g km: radial speed %.3f m/s, "
                            "%.3f km" % (TARGET_KM, radial, (r_on - re_m) / 1e3))
        # The collocation's restarted burn (its last burn in states.csv) against the re-flight.
        col = rows(os.path.join(out, "restart", "states.csv"))
        last = max(int(r["burn"]) for r in col)
        first = next(r for r in col if int(r["burn"]) == last)
        xc = [float(first[c]) for c in ("x_m", "y_m", "z_m")]
        dt = float(first["t_s"]) - float(on["t_s"])
        dx = math.sqrt(sum((p - q) ** 2 for p, q in zip(xc, state(on)[0])))
        print("collocation restart at %.3f s (%+.4f s from the re-flight's), %.3f km from the re-flown position"
              % (float(first["t_s"]), dt, dx / 1e3))
        # Within the optimiser's own re-flight tolerance on the orbit's altitudes (5 km).
        if not (abs(dt) <= 1e-3 and dx <= 5e3):
            failures.append("collocation and re-flight disagree at the restart: %+.4f s, %.3f km" % (dt, dx / 1e3))
    # The direct ascent to a lower orbit.
    pd, jd = optimize(cli, direct_case, fits, DIRECT_KM, os.path.join(out, "direct"), [])
    if jd is not None and jd["status"] == "solved":
        print("direct to %g km: status %s, payload %.3f kg" % (DIRECT_KM, jd["status"], jd["payload_kg"]))
        if not j["payload_kg"] > jd["payload_kg"]:
            failures.append("two-burn payload %.3f kg not above the direct ascent's %.3f kg" %
                            (j["payload_kg"], jd["payload_kg"]))
    else:
        failures.append("the direct ascent to %g km: exit %d, %s" %
                        (DIRECT_KM, pd.returncode, jd["status"] if jd else pd.stderr.strip()))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
