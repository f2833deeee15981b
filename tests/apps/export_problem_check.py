"""`ascendo optimize --export-guess` (format ascendo-ascent-problem/2) against the case
files it describes, so that a peer written from the export (bench/peers/casadi_ascent.py)
solves the problem ascendo solves.

Checks, each against a value computed here from the case file (data/cases/*.toml):
  - the boosters case from lift-off to five elements, maximum payload: five burn phases
    (ground-lit boosters with stage 1, air-lit boosters with stage 1, stage 1 alone,
    stages 2 and 3) whose mass flows and thrusts are the sums of the motors burning in
    each, whose durations are the boosters' and the stages' burn times, whose burnt
    propellant adds up to each stage's with its boosters', and whose dropped masses are
    the booster pairs' cases and the stages' structures; the start on the pad (radius
    of the sphere, the site's geocentric latitude, velocity ω ẑ × r, the lift-off mass
    of every stage, booster and the payload); the five elements in SI; the objective's
    weights and payload bounds; one guess phase per burn phase spanning its times;
  - the paper case after the kick: three burns, the first shortened by the rise and
    the kick, the start time rise + kick, the injection target of the case;
  - with --guess DIR the export carries the guess read from DIR (the solve's start),
    not the simulated one;
  - a request the format cannot describe (the paper's maximum payload after the kick,
    whose start depends on the payload) exits 2 naming --export-guess and leaves no file.

Usage: export_problem_check.py ASCENDO SOURCE_DIR OUTDIR. Exit status 1 with a message
on a failure.
"""
import json
import math
import os
import subprocess
import sys
import tomllib


def fail(msg):
    print("FAILED: " + msg)
    sys.exit(1)


def close(name, got, want, tol):
    if not (abs(got - want) <= tol * max(1.0, abs(want))):
        fail("%s: %.12g, expected %.12g (relative tolerance %g)" % (name, got, want, tol))


def export(ascendo, args, path, cwd):
    if os.path.exists(path):
        os.remove(path)
    p = subprocess.run([ascendo, "optimize", *args, "--export-guess", path], capture_output=True, text=True, cwd=cwd)
    if p.returncode != 0:
        fail("%s exited %d:\n%s" % (" ".join(args), p.returncode, p.stderr))
    with open(path) as f:
        j = json.load(f)
    if j.get("format") != "ascendo-ascent-problem/2":
        fail("%s: format %r" % (path, j.get("format")))
    return j


def check_boosters(ascendo, src, out):
    case_path = os.path.join(src, "data", "cases", "boosters_andoya.toml")
    with open(case_path, "rb") as f:
        case = tomllib.load(f)
    elements = {"perigee_km": 250.0, "apogee_km": 800.0, "inclination_deg": 89.8, "raan_deg": 15.2,
                "arg_perigee_deg": 120.0}
    args = [case_path, "--fits", os.path.join(src, "data", "fits"), "--steer-from", "liftoff", "--segments", "40",
            "--allow-yaw", "--guess-from", "interpolate", "--maximize", "payload"]
    for k, v in elements.items():
        args += ["--target", "%s=%g" % (k, v)]
    j = export(ascendo, args, os.path.join(out, "boosters.json"), out)

    stages = case["vehicle"]["stages"]
    boosters = case["vehicle"]["boosters"]
    mdot = [s["propellant_kg"] / s["burn_time_s"] for s in stages]
    thrust = [m * s["exhaust_velocity_mps"] for m, s in zip(mdot, stages)]
    pair = [b["count"] * b["propellant_kg"] / b["burn_time_s"] for b in boosters]
    pair_thrust = [p * b["exhaust_velocity_mps"] for p, b in zip(pair, boosters)]
    b0, b1 = boosters
    if not (b0["ignition_delay_s"] == 0.0 and b1["ignition_delay_s"] == b0["burn_time_s"]):
        fail("the case's boosters are no longer lit one pair after the other")
    want = [  # (stage, mass flow, thrust, duration, dropped)
        (1, mdot[0] + pair[0], thrust[0] + pair_thrust[0], b0["burn_time_s"], b0["count"] * b0["structure_kg"]),
        (1, mdot[0] + pair[1], thrust[0] + pair_thrust[1], b1["burn_time_s"], b1["count"] * b1["structure_kg"]),
        (1, mdot[0], thrust[0], stages[0]["burn_time_s"] - b0["burn_time_s"] - b1["burn_time_s"],
         stages[0]["structure_kg"]),
        (2, mdot[1], thrust[1], stages[1]["burn_time_s"], stages[1]["structure_kg"]),
        (3, mdot[2], thrust[2], stages[2]["burn_time_s"], 0.0),
    ]
    burns = j["burns"]
    if len(burns) != len(want):
        fail("boosters: %d burn phases exported, expected %d" % (len(burns), len(want)))
    for k, (b, w) in enumerate(zip(burns, want)):
        if b["stage"] != w[0] or b["segments"] != 40:
            fail("boosters burn %d: stage %s, %s segments" % (k + 1, b["stage"], b["segments"]))
        close("boosters burn %d mass flow" % (k + 1), b["mass_flow_kgps"], w[1], 1e-12)
        close("boosters burn %d thrust" % (k + 1), b["thrust_N"], w[2], 1e-12)
        close("boosters burn %d duration" % (k + 1), b["duration_s"], w[3], 1e-12)
        close("boosters burn %d dropped mass" % (k + 1), b["dropped_kg"], w[4], 1e-12)
    burnt = sum(b["mass_flow_kgps"] * b["duration_s"] for b in burns if b["stage"] == 1)
    close("stage 1 and its boosters' propellant", burnt,
          stages[0]["propellant_kg"] + sum(b["count"] * b["propellant_kg"] for b in boosters), 1e-12)

    e = case["earth"]
    x = j["start_state"]
    r = math.sqrt(x[0] ** 2 + x[1] ** 2 + x[2] ** 2)
    close("start radius (on the pad)", r, e["radius_m"], 1e-12)
    close("start latitude", math.degrees(math.asin(x[2] / r)), case["site"]["latitude_deg"], 1e-12)
    w = e["omega_radps"]
    for i, v in enumerate((-w * x[1], w * x[0], 0.0)):
        close("start velocity %d (the pad's, w z x r)" % i, x[3 + i], v, 1e-12)
    liftoff = case["vehicle"]["payload_kg"] + sum(s["propellant_kg"] + s["structure_kg"] for s in stages) + \
        sum(b["count"] * (b["propellant_kg"] + b["structure_kg"]) for b in boosters)
    close("lift-off mass", x[6], liftoff, 1e-12)
    if j["start_time_s"] != 0.0 or j["steer_from"] != "liftoff" or j["liftoff_reference_speed_mps"] != 1.0:
        fail("boosters: start %s at %s s, v_ref %s" % (j["steer_from"], j["start_time_s"],
                                                     j["liftoff_reference_speed_mps"]))
    if j["allow_yaw"] is not True:
        fail("boosters: yaw not allowed in the export")
    tg = j["target"]
    si = {"perigee_km": ("perigee_altitude_m", 1e3), "apogee_km": ("apogee_altitude_m", 1e3),
          "inclination_deg": ("inclination_deg", 1.0), "raan_deg": ("raan_deg", 1.0),
          "arg_perigee_deg": ("arg_perigee_deg", 1.0)}
    if tg["kind"] != "orbit" or sorted(tg["elements"]) != sorted(v[0] for v in si.values()):
        fail("boosters: target %s" % tg)
    for k, (key, unit) in si.items():
        close("target " + key, tg["elements"][key], elements[k] * unit, 1e-15)
    o = j["objective"]
    if o["kind"] != "maximum-payload":
        fail("boosters: objective %s" % o["kind"])
    close("steering regularisation", o["steering_weight"], 1e-4, 0.0)
    close("mass cost per kg", o["mass_cost_per_kg"], 1e-2, 0.0)
    if not (o["payload_lower_kg"] <= case["vehicle"]["payload_kg"] <= o["payload_upper_kg"]):
        fail("boosters: the case payload lies outside the exported bounds")
    t0 = 0.0
    if len(j["guess"]) != len(burns):
        fail("boosters: %d guess phases for %d burns" % (len(j["guess"]), len(burns)))
    for k, (g, b) in enumerate(zip(j["guess"], burns)):
        t = g["time_s"]
        if any(t2 < t1 for t1, t2 in zip(t, t[1:])) or abs(t[0] - t0) > 1e-6 or \
                abs(t[-1] - (t0 + b["duration_s"])) > 1e-6:
            fail("boosters guess phase %d spans %.6f..%.6f s, the burn %.6f..%.6f s" %
                 (k + 1, t[0], t[-1], t0, t0 + b["duration_s"]))
        if len(g["state"]) != len(t) or len(g["control"]) != len(t) or any(len(s) != 7 for s in g["state"]):
            fail("boosters guess phase %d: samples of the wrong shape" % (k + 1))
        t0 += b["duration_s"]
    print("boosters: 5 burn phases, start, target, objective and guess agree with the case file")


def check_paper(ascendo, src, out):
    with open(os.path.join(src, "data", "cases", "paper_guajira.toml"), "rb") as f:
        case = tomllib.load(f)
    j = export(ascendo, ["--fits", os.path.join(src, "data", "fits")], os.path.join(out, "paper.json"), out)
    pp = case["pitch_program"]
    start = pp["rise_duration_s"] + pp["kick_duration_s"]
    close("paper start time (rise + kick)", j["start_time_s"], start, 1e-12)
    stages = case["vehicle"]["stages"]
    burns = j["burns"]
    if len(burns) != 3:
        fail("paper: %d burns" % len(burns))
    for k, (b, s) in enumerate(zip(burns, stages)):
        close("paper burn %d duration" % (k + 1), b["duration_s"], s["burn_time_s"] - (start if k == 0 else 0.0), 1e-12)
        close("paper burn %d mass flow" % (k + 1), b["mass_flow_kgps"], s["propellant_kg"] / s["burn_time_s"], 1e-12)
        close("paper burn %d dropped" % (k + 1), b["dropped_kg"], s["structure_kg"] if k < 2 else 0.0, 1e-12)
    tg, want = j["target"], case["target"]
    if tg["kind"] != "injection" or j["objective"]["kind"] != "minimum-steering":
        fail("paper: target %s, objective %s" % (tg["kind"], j["objective"]["kind"]))
    close("paper target radius", tg["radius_m"], want["radius_km"] * 1e3, 1e-15)
    close("paper target speed", tg["speed_mps"], want["inertial_speed_mps"], 1e-15)
    close("paper target flight angle", tg["flight_angle_deg"], want["inertial_flight_angle_deg"], 1e-15)
    print("paper: 3 burns after the kick and the injection target agree with the case file")


def check_guess_file(ascendo, src, out):
    """--guess DIR: the export carries the guess the solve starts from, the files' samples."""
    fits = os.path.join(src, "data", "fits")
    csv_dir = os.path.join(out, "solved")
    p = subprocess.run([ascendo, "optimize", "--fits", fits, "--segments", "8", "--csv", csv_dir],
                       capture_output=True, text=True, cwd=out)
    if p.returncode != 0:
        fail("optimize --csv exited %d:\n%s" % (p.returncode, p.stderr))
    j = export(ascendo, ["--fits", fits, "--guess", csv_dir], os.path.join(out, "from_file.json"), out)
    if j["guess_generator"] != "file":
        fail("--guess: the export says its guess came from %r" % j["guess_generator"])
    with open(os.path.join(csv_dir, "states.csv")) as f:
        rows = [line.strip() for line in f if line.strip() and not line.startswith("#")]
    first = dict(zip(rows[0].split(","), rows[1].split(",")))
    x0 = j["guess"][0]["state"][0]
    for i, key in enumerate(("x_m", "y_m", "z_m", "vx_mps", "vy_mps", "vz_mps", "mass_kg")):
        close("--guess: the first guess state's " + key, x0[i], float(first[key]), 1e-9)
    close("--guess: the first guess time", j["guess"][0]["time_s"][0], float(first["t_s"]), 1e-9)
    print("--guess: the export carries the guess read from %s" % csv_dir)


def check_refusal(ascendo, src, out):
    path = os.path.join(out, "never.json")
    if os.path.exists(path):
        os.remove(path)
    p = subprocess.run([ascendo, "optimize", "--fits", os.path.join(src, "data", "fits"), "--target",
                        "circular_km=300", "--maximize", "payload", "--export-guess", path],
                       capture_output=True, text=True, cwd=out)
    if p.returncode != 2 or "--export-guess" not in p.stderr or "after the kick" not in p.stderr:
        fail("the paper's maximum payload after the kick: exit %d, %s" % (p.returncode, p.stderr))
    if os.path.exists(path):
        fail("a refused export left %s" % path)
    print("refused: " + p.stderr.strip().splitlines()[-1][:160])


def main():
    if len(sys.argv) != 4:
        fail("usage: export_problem_check.py ASCENDO SOURCE_DIR OUTDIR")
    ascendo, src, out = (os.path.abspath(a) for a in sys.argv[1:])
    os.makedirs(out, exist_ok=True)
    check_boosters(ascendo, src, out)
    check_paper(ascendo, src, out)
    check_guess_file(ascendo, src, out)
    check_refusal(ascendo, src, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
