"""Checks the orbit that `ascendo simulate --json` reports against the injection state
it reports, by two-body relations that do not go through ascendo's element code:

  mu from the period:      mu = 4 pi^2 a^3 / T^2
  vis-viva:                1/a = 2/r - v^2/mu
  angular momentum:        p = (r v sin gamma)^2 / mu = a (1 - e^2)   (gamma from the vertical)
  apsides:                 r_p = a (1 - e), r_a = a (1 + e)
  a point at latitude phi lies only on orbits with |phi| <= i <= 180 deg - |phi|.

Usage: check_orbit_json.py ASCENDO [CASE]. Exit status 1 with a message on a mismatch.
The JSON carries doubles at full precision; the tolerances are 1e-9 relative for the
vis-viva and apsides identities (a few roundings of 1e3-scaled values) and 1e-7 for e,
which is recovered from 1 - e^2 (e ~ 0.1 loses two digits).
"""
import json
import math
import subprocess
import sys


def main():
    cmd = [sys.argv[1], "simulate", "--json"] + sys.argv[2:]
    j = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    inj, orb = j["injection"], j["orbit"]
    r = inj["r_km"] * 1e3
    v = inj["inertial_speed_mps"]
    gamma = math.radians(inj["inertial_flight_angle_deg"])
    a = orb["a_km"] * 1e3
    e = orb["e"]
    mu = 4.0 * math.pi ** 2 * a ** 3 / (orb["period_min"] * 60.0) ** 2
    re = r - inj["altitude_km"] * 1e3
    failures = []

    def near(name, got, want, rel):
        if not abs(got - want) <= rel * abs(want):
            failures.append("%s: %.12g, expected %.12g (relative tolerance %g)" % (name, got, want, rel))

    near("1/a (vis-viva)", 1.0 / a, 2.0 / r - v * v / mu, 1e-9)
    p = (r * v * math.sin(gamma)) ** 2 / mu
    near("e (from p = h^2/mu)", e, math.sqrt(max(0.0, 1.0 - p / a)), 1e-7)
    near("perigee radius", orb["perigee_alt_km"] * 1e3 + re, a * (1.0 - e), 1e-9)
    near("apogee radius", orb["apogee_alt_km"] * 1e3 + re, a * (1.0 + e), 1e-9)
    lat = abs(inj["latitude_deg"])
    i = orb["inclination_deg"]
    if not (lat <= i <= 180.0 - lat):
        failures.append("inclination %.6g deg cannot pass through latitude %.6g deg" % (i, inj["latitude_deg"]))
    for f in failures:
        print("check_orbit_json:", " ".join(cmd[1:]), ":", f)
    if not failures:
        print("orbit consistent with the injection state: a = %.1f km, e = %.6f, i = %.3f deg" % (a / 1e3, e, i))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
