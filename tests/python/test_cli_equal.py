"""The package against the command line: the same case gives the same numbers, to the
last digit of the JSON the command prints (a double printed shortest-round-trip and
read back by Python's json is that double, so equality of floats is equality of the
printed text). The package's attributes are read field by field, not from its own JSON."""
from __future__ import annotations

import math

import ascendo
import pytest

from conftest import cli_json

POINT = {"t_s": "t_s", "r_km": "r_km", "altitude_km": "altitude_km", "speed_mps": "speed_mps",
         "inertial_speed_mps": "inertial_speed_mps", "flight_angle_deg": "flight_angle_deg",
         "inertial_flight_angle_deg": "inertial_flight_angle_deg", "latitude_deg": "latitude_deg",
         "longitude_deg": "longitude_deg", "mass_kg": "mass_kg"}
ORBIT = ("a_km", "e", "perigee_alt_km", "apogee_alt_km", "period_min", "inclination_deg", "raan_deg",
         "arg_perigee_deg", "true_anomaly_deg")


def same(a: float, b: float, what: str) -> None:
    assert isinstance(a, float) and isinstance(b, float), what
    assert repr(a) == repr(b), f"{what}: package {a!r}, command line {b!r}"


# The optimiser's answer is compared to the last digit when the module runs the command
# line's own libraries (a build tree, library_type SHARED). A module that `pip install .`
# built holds its own static copy of them, compiled separately; its Ipopt iterates end
# within 1e-13 (relative) of the command line's (seen: the objective 1.7555706534323878
# against 1.755570653432328), so that copy is held to 1e-12. Its open-loop CVODE
# re-flight amplifies that difference in the steering (seen: 3 cm in the injection
# radius and altitude), so the re-flight is held to 1e-6 (0.3 m in altitude, 7 m in
# radius, against the re-flight's own 1 km tolerance). The simulator is exact in both.
SHARED = ascendo._core.library_type == "SHARED"


def close(a: float, b: float, what: str, rtol: float = 1e-12) -> None:
    if SHARED:
        same(a, b, what)
    else:
        assert a == pytest.approx(b, rel=rtol, abs=1e-12), f"{what}: package {a!r}, command line {b!r}"


def close_reflight(a: float, b: float, what: str) -> None:
    close(a, b, what, rtol=1e-6)


def check_point(point, doc: dict, what: str, cmp=same) -> None:
    for attr, key in POINT.items():
        cmp(getattr(point, attr), doc[key], f"{what}.{key}")


def check_orbit(orbit, doc: dict, what: str, cmp=same) -> None:
    for key in ORBIT:
        cmp(getattr(orbit, key), doc[key], f"{what}.{key}")


def check_flight(flight, doc: dict) -> None:
    assert flight.outcome == doc["outcome"]
    assert flight.termination == doc["termination"]
    assert flight.reached_orbit == doc["reached_orbit"]
    check_point(flight.injection, doc["injection"], "injection")
    check_orbit(flight.orbit, doc["orbit"], "orbit")
    q = flight.max_q
    for attr, key in (("t_s", "t_s"), ("dynamic_pressure_pa", "q_pa"), ("altitude_km", "altitude_km"),
                      ("speed_mps", "speed_mps"), ("mach", "mach")):
        same(getattr(q.at, attr), doc["max_q"][key], f"max_q.{key}")
    impacts = {e.stage: e for e in flight.impacts if e.body != "vehicle" and e.booster == 0}
    for stage in doc["stages"]:
        if stage["impact"] is None:
            assert stage["stage"] not in impacts
            continue
        e = impacts[stage["stage"]]
        for key in ("t_s", "latitude_deg", "longitude_deg", "downrange_km"):
            same(getattr(e, key), stage["impact"][key], f"stage {stage['stage']} impact.{key}")
    assert flight.stats["steps"] == doc["integrator"]["steps"]
    assert flight.stats["rhs_evaluations"] == doc["integrator"]["rhs_evaluations"]


def test_embedded_case_simulate_equals_cli(cli):
    doc = cli_json(cli, "simulate", "--json")
    flight = ascendo.simulate()
    check_flight(flight, doc)
    assert len(doc["stages"]) == 3 and sum(s["impact"] is not None for s in doc["stages"]) == 2
    # The package's own document is the command's, whole.
    assert flight.json() == doc


def test_case_file_with_azimuth_equals_cli(cli, repo):
    case = repo / "data" / "cases" / "mahia_two_stage.toml"
    doc = cli_json(cli, "simulate", str(case), "--azimuth", "80", "--json")
    check_flight(ascendo.simulate(str(case), azimuth_deg=80.0), doc)


def test_mission_built_in_python_equals_case_file(cli, repo):
    # The paper's case rebuilt field by field from an empty Mission flies the same flight.
    src = ascendo.default_case()
    m = ascendo.Mission()
    m.name = src.mission.name
    m.earth = ascendo.EarthModel(src.mission.earth.radius_m, src.mission.earth.mu_m3ps2, src.mission.earth.j2,
                                 src.mission.earth.omega_radps)
    m.site = ascendo.LaunchSite(src.mission.site.latitude_deg, src.mission.site.longitude_deg)
    m.azimuth_deg = src.mission.azimuth_deg
    m.atmosphere = src.mission.atmosphere
    stages = []
    for s in src.mission.vehicle.stages:
        stages.append(ascendo.Stage(s.name, s.propellant_kg, s.structure_kg, s.exhaust_velocity_mps, s.burn_time_s))
    m.vehicle.stages = stages
    m.vehicle.payload_kg = src.mission.vehicle.payload_kg
    m.vehicle.aero.reference_area_m2 = src.mission.vehicle.aero.reference_area_m2
    mach, cd = src.mission.vehicle.aero.cd_table
    m.vehicle.aero.set_cd_table(list(mach), list(cd))
    for field in ("rise_duration_s", "kick_angle_deg", "kick_duration_s", "initial_speed_mps",
                  "initial_flight_angle_deg"):
        setattr(m.pitch, field, getattr(src.mission.pitch, field))
    m.staging.separation_offset_s = src.mission.staging.separation_offset_s
    m.staging.coast_before_s = src.mission.staging.coast_before_s
    options = {k: getattr(src.sim, k) for k in ("integrator", "rtol", "atol_position_m", "atol_velocity_mps",
                                                 "atol_mass_kg", "output_step_s", "max_coast_s", "max_steps")}
    check_flight(ascendo.simulate(m, **options), cli_json(cli, "simulate", "--json"))


def test_optimize_solved_and_equal_to_cli(cli):
    doc = cli_json(cli, "optimize", "--json")
    assert doc["status"] == "solved"
    rep = ascendo.optimize()
    assert rep.status == "solved" and rep.solved and rep.verified
    assert rep.iterations == doc["iterations"]
    assert rep.ipopt_status == doc["ipopt_status"]
    for attr, key in (("objective", "objective"), ("max_constraint_violation", "max_constraint_violation"),
                      ("payload_kg", "payload_kg"), ("final_mass_kg", "final_mass_kg"),
                      ("start_time_s", "start_time_s"), ("last_burn_s", "last_burn_s")):
        close(getattr(rep, attr), doc[key], key)
    check_orbit(rep.orbit, doc["orbit"], "orbit", close)
    check_point(rep.injection, doc["injection"], "injection", close)
    re = rep.resimulated
    assert re.outcome == doc["resimulated"]["outcome"]
    check_point(re.injection, doc["resimulated"]["injection"], "resimulated.injection", close_reflight)
    checks = {c["name"]: c for c in doc["verification"]["checks"]}
    assert [c.name for c in rep.verification] == list(checks)
    for c in rep.verification:
        assert c.passed == checks[c.name]["passed"]
        close_reflight(c.reflown, float(checks[c.name]["reflown"]), f"verification {c.name}")
    # The collocation's thrust directions are unit vectors.
    for phase in rep.steering():
        n = phase["thrust_direction_eci"]
        assert n.shape == (len(phase["t_s"]), 3)
        assert max(abs(math.sqrt(sum(x * x for x in row)) - 1.0) for row in n) < 1e-9


def test_optimize_orbit_target_equals_cli(cli):
    doc = cli_json(cli, "optimize", "--target", "circular_km=300", "--maximize", "payload", "--json")
    rep = ascendo.optimize(target={"circular_km": 300}, maximize="payload", check=False)
    assert rep.status == doc["status"]
    assert rep.iterations == doc["iterations"]
    close(rep.payload_kg, doc["payload_kg"], "payload_kg")
    check_orbit(rep.orbit, doc["orbit"], "orbit", close)


def test_optimize_path_limit_options_equal_cli(cli):
    # The stage-1-only angle-of-attack bound and the turn-rate limit reach the request:
    # the same answer as the command line's options, and not the unlimited one.
    doc = cli_json(cli, "optimize", "--target", "circular_km=400", "--maximize", "payload", "--max-aoa-deg", "3",
                   "--aoa-stages", "1", "--json")
    rep = ascendo.optimize(target={"circular_km": 400}, maximize="payload", max_aoa_deg=3, aoa_stages=1, check=False)
    assert rep.status == doc["status"] and doc["limits"]["aoa_stages"] == 1
    assert rep.iterations == doc["iterations"]
    close(rep.payload_kg, doc["payload_kg"], "payload_kg (aoa_stages=1)")
    every = cli_json(cli, "optimize", "--target", "circular_km=400", "--maximize", "payload", "--max-aoa-deg", "3",
                     "--json")
    assert rep.payload_kg != every["payload_kg"]  # the bound of every stage is another problem
    doc = cli_json(cli, "optimize", "--max-pitch-rate-dps", "0.6", "--json")
    rep = ascendo.optimize(max_pitch_rate_dps=0.6, check=False)
    assert rep.status == doc["status"] == "solved"
    assert doc["max_turn_rate_dps"] <= 0.6 + 1e-6
    close(rep.objective, doc["objective"], "objective (max_pitch_rate_dps=0.6)")
    with pytest.raises(ascendo.InputError):
        ascendo.optimize(aoa_stages=1)  # without a bound to restrict


def test_optimize_radau_equals_cli(cli):
    # The Radau transcription reaches the request: the command line's answer, and not the
    # Hermite–Simpson one.
    doc = cli_json(cli, "optimize", "--collocation", "radau", "--segments", "10", "--json")
    rep = ascendo.optimize(collocation="radau", segments=10)
    assert rep.status == doc["status"] == "solved" and doc["collocation"] == "radau"
    assert rep.iterations == doc["iterations"]
    close(rep.objective, doc["objective"], "objective (radau)")
    assert abs(rep.objective - ascendo.optimize().objective) > 1e-4  # another transcription
    with pytest.raises(ascendo.InputError):
        ascendo.optimize(collocation="gauss")
    with pytest.raises(ascendo.InputError):
        ascendo.optimize(collocation="radau", radau_points=0)


def test_size_equals_cli(cli):
    doc = cli_json(cli, "size", "--dv", "9000", "--payload", "150", "--sigma", "0.08,0.1,0.12",
                   "--isp", "270,280,290", "--tw", "1.4,1,1", "--json")
    s = ascendo.size(delta_v_mps=9000, payload_kg=150, structural_ratio=[0.08, 0.1, 0.12], isp_s=[270, 280, 290],
                     thrust_to_weight=[1.4, 1, 1])
    same(s.liftoff_mass_kg, doc["liftoff_mass_kg"], "liftoff_mass_kg")
    same(s.lagrange_multiplier_spm, doc["lagrange_multiplier_spm"], "lagrange_multiplier_spm")
    for k, st in enumerate(doc["stages"]):
        same(s.stages[k].propellant_kg, st["propellant_kg"], f"stage {k + 1} propellant")
        same(s.stages[k].structure_kg, st["structure_kg"], f"stage {k + 1} structure")
        same(s.motors[k].burn_time_s, st["burn_time_s"], f"stage {k + 1} burn time")
    # The sized masses reach the requested ideal Delta-V (Tsiolkovsky, stage by stage).
    m = s.payload_kg
    dv = 0.0
    for st in reversed(s.stages):
        m0 = m + st.propellant_kg + st.structure_kg
        dv += st.exhaust_velocity_mps * math.log(m0 / (m0 - st.propellant_kg))
        m = m0
    assert dv == pytest.approx(9000.0, rel=1e-12)
    assert m == pytest.approx(s.liftoff_mass_kg, rel=1e-12)


def test_fit_equals_cli(cli, repo, tmp_path):
    table = repo / "data" / "aero" / "cd_paper.csv"
    doc = cli_json(cli, "fit", "--cd", str(table), "--out", str(tmp_path), "--json")
    f = ascendo.fit(cd=table)
    stats = f.statistics()["cd"]
    assert f.atmosphere is None and f.cd.converged
    same(stats["rms"], doc["cd"]["rms"], "cd rms")
    same(stats["max_abs"], doc["cd"]["max_abs"], "cd max_abs")
    # The smooth model passes close to the table's nodes (its rms misfit).
    rows = [line.split(",") for line in table.read_text().splitlines() if line and line[0].isdigit()]
    errors = [f.cd.cd(float(mach)) - float(cd) for mach, cd in rows]
    assert math.sqrt(sum(e * e for e in errors) / len(errors)) == pytest.approx(stats["rms"], rel=1e-6)
