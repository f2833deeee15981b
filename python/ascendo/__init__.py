"""ascendo from Python: case files and missions, simulation, optimisation, sizing, fits.

    import ascendo
    flight = ascendo.simulate()                 # the embedded paper case
    flight.injection.r_km, flight.orbit.perigee_alt_km
    v = flight.trajectory("vehicle")            # NumPy columns with units
    report = ascendo.optimize()                 # the case's [target], verified by a re-flight

Every function calls the C++ library (the same code as the `ascendo` command line);
simulate, optimize and fit release the GIL while they run, so threads run flights in
parallel. Bad input raises InputError (file, key, problem, value), a failed solve
SolveError, an optimum whose re-flight misses its target VerificationError.
Units are SI with the unit in each name (`_m`, `_km`, `_deg`, `_mps`, `_kg`, `_s`).
"""
from __future__ import annotations

import json as _json
import math as _math
import os as _os
from pathlib import Path as _Path
from typing import Any, Iterable, Mapping, Sequence, Union

import numpy as _np

from . import _ascendo as _core
from ._ascendo import (  # noqa: F401  (the bound C++ types, re-exported)
    AeroModel,
    AtmosphereFit,
    BoosterGroup,
    Case,
    CdFit,
    EarthModel,
    Event,
    FlightPoint,
    InjectionConditions,
    InjectionTarget,
    InputError,
    LaunchSite,
    Mission,
    Orbit,
    PitchProgram,
    ReflightCheck,
    SimOptions,
    SolveError,
    Stage,
    StagePropulsion,
    StageSizing,
    StagingPlan,
    VerificationError,
    Vehicle,
)

__all__ = [
    "load_case", "default_case", "parse_case", "simulate", "optimize", "size", "fit", "disperse", "data_file",
    "DispersionResult",
    "SimulationResult", "Trajectory", "OptimizeReport", "SizingResult", "FitResult",
    "InputError", "SolveError", "VerificationError",
    "Case", "Mission", "Vehicle", "Stage", "BoosterGroup", "AeroModel", "EarthModel", "LaunchSite",
    "PitchProgram", "StagingPlan", "SimOptions", "FlightPoint", "Event", "Orbit", "ReflightCheck",
    "G0_MPS2",
]

#: Standard gravity, m/s^2 (relates Isp and exhaust velocity).
G0_MPS2 = 9.80665

MissionLike = Union[None, Case, Mission, str, _os.PathLike]


def _array(data: bytes, columns: int = 0) -> _np.ndarray:
    """A float64 array from the bytes the extension module hands over (n, or n x columns)."""
    a = _np.frombuffer(data, dtype=_np.float64).copy()
    return a.reshape(-1, columns) if columns else a


def _input_error(file: str, key: str, problem: str) -> InputError:
    """An InputError raised from Python, with the fields of the C++ one."""
    text = ": ".join(p for p in (file, key) if p)
    err = InputError(f"{text}: {problem}" if text else problem)
    err.file, err.key, err.problem = file, key, problem
    at = problem.rfind("got ")
    err.value = problem[at + 4:].rstrip(").") if at >= 0 else None
    return err


# ---------------------------------------------------------------------------------
# Case files and missions


def load_case(path: Union[str, _os.PathLike]) -> Case:
    """Reads and validates a case file (TOML). InputError naming the file and the key."""
    return _core.load_case_file(_os.fspath(path))


def default_case() -> Case:
    """The embedded default case: the paper's rocket from La Guajira (paper_guajira.toml)."""
    return _core.load_default_case()


def parse_case(text: str, source: str = "<string>", base_dir: str = "") -> Case:
    """A case from TOML text; `source` names it in messages, `base_dir` resolves paths in it."""
    return _core.parse_case_text(text, source, base_dir)


def _resolve(mission: MissionLike):
    """(mission, simulator options, [target] or None, case name) of a mission argument."""
    if mission is None:
        case = default_case()
    elif isinstance(mission, Case):
        case = mission
    elif isinstance(mission, Mission):
        return mission, SimOptions(), None
    elif isinstance(mission, (str, _os.PathLike)):
        case = load_case(mission)
    else:
        raise TypeError(f"expected None, a Case, a Mission or a case file path, got {type(mission).__name__}")
    return case.mission, case.sim, case.target


# ---------------------------------------------------------------------------------
# Simulation

_SIM_OPTIONS = ("integrator", "rtol", "atol_position_m", "atol_velocity_mps", "atol_mass_kg", "output_step_s",
                "max_coast_s", "max_steps", "propagate_stages")


def _unit(column: str) -> str:
    for suffix, unit in (("_s", "s"), ("_km", "km"), ("_deg", "deg"), ("_mps", "m/s"), ("_kg", "kg"),
                         ("_pa", "Pa"), ("_m", "m")):
        if column.endswith(suffix):
            return unit
    return {"mach": "1", "event": ""}.get(column, "")


class Trajectory(dict):
    """The samples of one body: column name -> 1-D NumPy array, in the units of its name.

    Columns (those of `ascendo simulate --csv`): t_s, altitude_km, r_km, downrange_km,
    latitude_deg, longitude_deg (geocentric, Earth-fixed), speed_mps, flight_angle_deg,
    azimuth_deg (Earth-relative), inertial_speed_mps, inertial_flight_angle_deg, mass_kg,
    q_pa, mach, x_eci_m, y_eci_m, z_eci_m, vx_eci_mps, vy_eci_mps, vz_eci_mps, and event
    (the event a sample was recorded at, "" for a regular sample).
    """

    def __init__(self, name: str, columns: Mapping[str, Any]):
        super().__init__()
        self.name = name
        for k, v in columns.items():
            self[k] = _np.array(v, dtype=object) if k == "event" else _array(v)
        #: column -> unit
        self.units = {k: _unit(k) for k in self}

    @property
    def samples(self) -> int:
        """The number of samples (each column's length)."""
        return len(self["t_s"])

    @property
    def columns(self) -> list[str]:
        return list(self.keys())

    def structured(self) -> _np.ndarray:
        """The samples as one structured array (one field per column)."""
        names = self.columns
        dtype = [(n, "U16" if n == "event" else "f8") for n in names]
        out = _np.empty(self.samples, dtype=dtype)
        for n in names:
            out[n] = self[n]
        return out

    def __repr__(self) -> str:
        return f"Trajectory({self.name!r}, {self.samples} samples, columns {self.columns})"


class SimulationResult:
    """A simulated flight. Attributes: outcome, termination, reached_orbit, injection
    (FlightPoint at the last burnout, or None), orbit (osculating elements there, or
    None), impact (the vehicle's, for a suborbital flight), max_q, events and impacts
    (lists of Event), bodies (names), stats, mission. trajectory(body) gives NumPy columns.
    """

    def __init__(self, flight: "_core.Flight"):
        self._flight = flight

    def __getattr__(self, name: str):
        return getattr(self._flight, name)

    def __dir__(self):
        return sorted(set(super().__dir__()) | {n for n in dir(self._flight) if not n.startswith("_")})

    def _body_index(self, body: Union[int, str]) -> int:
        names = self._flight.bodies
        if isinstance(body, int):
            if not 0 <= body < len(names):
                raise IndexError(f"body {body}: the flight has bodies 0 to {len(names) - 1}")
            return body
        for i, n in enumerate(names):
            if body in (n, n.replace(" ", "_"), self.body_stem(i)):
                return i
        raise KeyError(f"no body {body!r}: the flight has {', '.join(names)}")

    def body_stem(self, index: int) -> str:
        """The file stem of body `index` as `ascendo simulate --csv` names it: vehicle,
        stage_<k> (a spent core stage), booster_<g> (a dropped booster group) or
        jettison_<k> (a followed jettisoned mass)."""
        info = self._flight.body_info(index)
        if index == 0:
            return "vehicle"
        if info["jettison"]:
            return f"jettison_{info['jettison']}"
        return f"booster_{info['booster']}" if info["booster"] else f"stage_{info['stage']}"

    def trajectory(self, body: Union[int, str] = "vehicle") -> Trajectory:
        """The samples of a body: "vehicle", "stage 1" (or "stage_1"), "booster_1", a body
        name from `bodies`, or its index. A Trajectory: column -> NumPy array (units in
        `.units`)."""
        i = self._body_index(body)
        return Trajectory(self._flight.bodies[i], self._flight.trajectory_columns(i))

    def json(self) -> dict:
        """The `ascendo simulate --json` document of this flight."""
        return _json.loads(self._flight.json_text())

    def __repr__(self) -> str:
        inj = self._flight.injection
        where = f", injection r_km={inj.r_km:.6g}" if inj is not None else ""
        return f"SimulationResult(outcome={self._flight.outcome!r}{where})"


def simulate(mission: MissionLike = None, *, azimuth_deg: float | None = None, **options) -> SimulationResult:
    """Simulates one ascent and the fall of the spent stages.

    mission: None (the embedded paper case), a Case (its mission and simulator options),
    a case file path, or a Mission (with default simulator options). azimuth_deg
    overrides the mission's launch azimuth. options set SimOptions fields: integrator
    ("adams", "bdf", "ida"), rtol, atol_position_m, atol_velocity_mps, atol_mass_kg,
    output_step_s, max_coast_s, max_steps, propagate_stages.
    """
    m, sim, _ = _resolve(mission)
    sim = _copy_sim(sim)
    for key, value in options.items():
        if key not in _SIM_OPTIONS:
            raise _input_error("simulate()", key, f"unknown option (expected one of {', '.join(_SIM_OPTIONS)})")
        setattr(sim, key, value)
    sim.validate("simulate()")
    if azimuth_deg is not None:
        m = m.copy()
        m.azimuth_deg = float(azimuth_deg)
    return SimulationResult(_core.simulate(m, sim))


def _copy_sim(sim: SimOptions) -> SimOptions:
    out = SimOptions()
    for key in _SIM_OPTIONS:
        setattr(out, key, getattr(sim, key))
    return out


# ---------------------------------------------------------------------------------
# Optimisation


class OptimizeReport:
    """The report of opt::optimize: status ("solved" only when the CVODE re-flight meets
    the target), converged, verified, iterations, objective, payload_kg, final_mass_kg,
    stage_burn_s, orbit, injection (the collocation's), resimulated (a SimulationResult),
    verification (ReflightCheck list), failures, mission (as re-flown)."""

    def __init__(self, optimization: "_core.Optimization"):
        self._opt = optimization

    def __getattr__(self, name: str):
        return getattr(self._opt, name)

    @property
    def resimulated(self) -> SimulationResult | None:
        f = self._opt.resimulated
        return SimulationResult(f) if f is not None else None

    def steering(self) -> list[dict]:
        """The collocation points of every phase: name, t_s (n), state (n x 7: ECI position
        [m], velocity [m/s], mass [kg]) and thrust_direction_eci (n x 3 unit vectors; n x 0
        on a coast)."""
        out = []
        for ph in self._opt.steering():
            n, nu = ph["points"], ph["controls"]
            out.append({"name": ph["name"], "t_s": _array(ph["t_s"]), "state": _array(ph["state"], 7).reshape(n, 7),
                        "thrust_direction_eci": _array(ph["thrust_direction_eci"]).reshape(n, nu)})
        return out

    @property
    def solved(self) -> bool:
        return self._opt.status == "solved"

    def json(self) -> dict:
        """The `ascendo optimize --json` document of this report."""
        return _json.loads(self._opt.json_text())

    def __repr__(self) -> str:
        return f"OptimizeReport(status={self._opt.status!r}, iterations={self._opt.iterations})"


def optimize(mission: MissionLike = None, *, target: Mapping[str, float] | None = None,
             maximize: str | None = None, steer_from: str = "kick", segments: int = 20,
             hessian: str = "exact", max_iterations: int = 500, allow_yaw: bool = False,
             coast_max_s: float = 0.0, cutoff: Mapping[int, float] | None = None,
             max_q_kpa: float = 0.0, max_q_alpha_kpa_deg: float = 0.0, max_aoa_deg: float = 0.0,
             aoa_stages: int = 0, max_pitch_rate_dps: float = 0.0, limit_backoff: int = 3,
             reflight_tol: Mapping[str, float] | None = None, fits_dir: str = "",
             collocation: str = "hermite-simpson", radau_points: int = 3,
             check: bool = True) -> OptimizeReport:
    """Optimal ascent by direct collocation (Ipopt), re-flown by CVODE and judged.

    The arguments are those of `ascendo optimize`: target (orbit elements by their
    --target keys: circular_km, a_km, e, perigee_km, apogee_km, inclination_deg, raan_deg,
    arg_perigee_deg; None: the case's [target] injection state), maximize ("payload",
    "final-mass", None: minimum steering), steer_from ("kick", "liftoff"), segments per
    burn, hessian ("exact", "lbfgs"), coast_max_s (a free coast before the last stage),
    cutoff ({stage: min burn s}: early cut-off), path limits (max_q_kpa,
    max_q_alpha_kpa_deg, max_aoa_deg, aoa_stages: the angle-of-attack bound in stages
    1..N only, 0: every stage; max_pitch_rate_dps; limit_backoff: re-solves with a
    tightened bound when the re-flight exceeds a limit), reflight_tol ({key: value} by
    the --reflight-tol keys), fits_dir (searched first for the smooth fits), collocation
    ("hermite-simpson", "radau") and radau_points (per Radau segment, 1 to 12).

    check=True raises SolveError when Ipopt did not converge and VerificationError when
    the re-flight misses the target or exceeds a path limit (the report is the
    exception's `report`);
    check=False returns the report whatever its status.
    """
    m, sim, case_target = _resolve(mission)
    rq = _core.OptimizeRequest()
    for key, value in (target or {}).items():
        try:
            rq.set_orbit_element(key, float(value))
        except InputError as e:
            raise _input_error("optimize()", f"target {key}", e.problem) from None
    if not rq.has_orbit_target:
        if case_target is None:
            raise _input_error("optimize()", "target",
                               f"{m.source or 'the mission'} has no [target]: give orbit elements with target=")
        rq.injection = InjectionTarget(case_target.radius_m, case_target.inertial_speed_mps,
                                       case_target.inertial_flight_angle_deg)
    if maximize is not None:
        rq.objective = maximize
    rq.hessian = hessian
    rq.max_iterations = int(max_iterations)
    rq.steer_from = steer_from
    rq.segments_per_burn = int(segments)
    rq.collocation = collocation
    if not isinstance(radau_points, int):
        raise _input_error("optimize()", "radau_points", f"must be an integer, got {radau_points!r}")
    rq.radau_points = radau_points
    rq.allow_yaw = bool(allow_yaw)
    stages = len(m.vehicle.stages)
    if cutoff:
        mins = [0.0] * stages
        for stage, min_s in cutoff.items():
            if not (isinstance(stage, int) and 1 <= stage <= stages):
                raise _input_error("optimize()", "cutoff", f"no stage {stage!r} (the vehicle has {stages})")
            mins[stage - 1] = float(min_s)
        rq.cutoff_min_s = mins
    if not (0.0 <= coast_max_s <= 1e6):
        raise _input_error("optimize()", "coast_max_s", f"must lie in [0, 1e6] s, got {coast_max_s}")
    if coast_max_s > 0.0:
        if stages < 2:
            raise _input_error("optimize()", "coast_max_s", "needs at least two stages")
        rq.coast_max_s = [0.0] * (stages - 1) + [float(coast_max_s)]
    rq.max_dynamic_pressure_pa = max_q_kpa * 1e3
    rq.max_q_alpha_pa_rad = max_q_alpha_kpa_deg * 1e3 * (_math.pi / 180.0)
    rq.max_angle_of_attack_deg = max_aoa_deg
    if aoa_stages and not max_aoa_deg > 0.0:
        raise _input_error("optimize()", "aoa_stages", "restricts the max_aoa_deg bound, which is not given")
    rq.aoa_stages = int(aoa_stages)
    rq.max_pitch_rate_dps = float(max_pitch_rate_dps)
    if not (isinstance(limit_backoff, int) and 0 <= limit_backoff <= 10):
        raise _input_error("optimize()", "limit_backoff", f"must be an integer in [0, 10], got {limit_backoff!r}")
    rq.max_backoff_solves = limit_backoff
    for key, value in (reflight_tol or {}).items():
        rq.set_reflight_tolerance(key, float(value))
    rq.sim = sim
    rq.validate(m)
    report = OptimizeReport(_core.optimize(m, rq, _os.fspath(fits_dir)))
    if check and not report.converged:
        err = SolveError(f"the collocation problem was not solved: {report.status} ({report.ipopt_status})")
        err.report = report
        raise err
    if check and report.status == "path_limit_exceeded":
        err = VerificationError(f"the CVODE re-flight exceeds a path limit (status {report.status}): "
                                f"{report.path_limit_failures}")
        err.report = report
        raise err
    if check and not report.verified:
        err = VerificationError(f"the CVODE re-flight misses the target (status {report.status}): {report.failures}")
        err.report = report
        raise err
    return report


# ---------------------------------------------------------------------------------
# Sizing and fits


class SizingResult:
    """Optimal staging for an ideal Delta-V (Lagrange multiplier) and motors from T/W:
    stages (StageSizing), motors (StagePropulsion), liftoff_mass_kg, delta_v_mps,
    lagrange_multiplier_spm; vehicle_stages() gives Stage objects for a Vehicle."""

    def __init__(self, sizing: "_core.Sizing"):
        self._sizing = sizing

    def __getattr__(self, name: str):
        return getattr(self._sizing, name)

    def json(self, diameter_m: float) -> dict:
        """The `ascendo size --json` document (the diameter is the vehicle's, not sized)."""
        return _json.loads(self._sizing.json_text(float(diameter_m)))

    def __repr__(self) -> str:
        return f"SizingResult({len(self._sizing.stages)} stages, liftoff_mass_kg={self._sizing.liftoff_mass_kg:.6g})"


def _per_stage(name: str, value, n: int | None) -> list[float]:
    values = [float(value)] if isinstance(value, (int, float)) else [float(v) for v in value]
    if not values:
        raise _input_error("size()", name, "needs at least one value")
    if len(values) == 1 and n is not None:
        values = values * n
    if n is not None and len(values) != n:
        raise _input_error("size()", name, f"has {len(values)} values for {n} stages")
    return values


def size(*, delta_v_mps: float, payload_kg: float, structural_ratio, thrust_to_weight,
         exhaust_velocity_mps=None, isp_s=None, stages: int | None = None,
         g0_mps2: float = G0_MPS2) -> SizingResult:
    """Stage masses that give the ideal Delta-V with the least lift-off mass (`ascendo
    size`), then each motor's thrust, mass flow and burn time from its T/W at ignition.

    Per-stage arguments (structural_ratio, exhaust_velocity_mps or isp_s,
    thrust_to_weight) take one number for every stage or one per stage (stage 1 first).
    """
    if (exhaust_velocity_mps is None) == (isp_s is None):
        raise _input_error("size()", "exhaust_velocity_mps", "give exactly one of exhaust_velocity_mps and isp_s")
    lists = {"structural_ratio": structural_ratio, "thrust_to_weight": thrust_to_weight,
             "exhaust_velocity_mps" if isp_s is None else "isp_s": exhaust_velocity_mps if isp_s is None else isp_s}
    n = stages
    if n is None:
        lengths = [len(v) for v in lists.values() if not isinstance(v, (int, float)) and len(v) > 1]
        n = lengths[0] if lengths else 1
    per = {k: _per_stage(k, v, n) for k, v in lists.items()}
    ve = per["exhaust_velocity_mps"] if isp_s is None else [i * g0_mps2 for i in per["isp_s"]]
    return SizingResult(_core.size(float(delta_v_mps), float(payload_kg), ve, per["structural_ratio"],
                                   per["thrust_to_weight"], float(g0_mps2)))


class FitResult:
    """Smooth C2 fits (Ceres): `cd` (a CdFit, or None) and `atmosphere` (an
    AtmosphereFit, or None); statistics() as `ascendo fit --json` reports them."""

    def __init__(self, cd: CdFit | None, atmosphere: AtmosphereFit | None, density_model: str | None):
        self.cd, self.atmosphere, self.density_model = cd, atmosphere, density_model

    def statistics(self) -> dict:
        out = {}
        if self.cd is not None:
            out["cd"] = _json.loads(self.cd.statistics_text())
        if self.atmosphere is not None:
            out["density"] = _json.loads(self.atmosphere.statistics_text())
        return out

    def write(self, directory: Union[str, _os.PathLike]) -> list[_Path]:
        """Writes the fit files as `ascendo fit --out DIR` names them; returns their paths."""
        d = _Path(directory)
        d.mkdir(parents=True, exist_ok=True)
        written = []
        if self.cd is not None:
            p = d / f"{_Path(self.cd.source).stem}.json"
            p.write_text(self.cd.file_text(f"ascendo.fit(out={str(d)!r})"))
            written.append(p)
        if self.atmosphere is not None:
            p = d / f"atmosphere_{self.density_model}.json"
            p.write_text(self.atmosphere.file_text(f"ascendo.fit(out={str(d)!r})"))
            written.append(p)
        return written


def fit(cd: Union[None, str, _os.PathLike, tuple[Sequence[float], Sequence[float]]] = None,
        density: str | None = None, *, out: Union[None, str, _os.PathLike] = None) -> FitResult:
    """Fits smooth C2 models (`ascendo fit`): cd, a Cd table (a CSV file 'mach,cd', or a
    (mach, cd) pair of sequences); density, an atmosphere model ("ardc1959", "us1976").
    With neither, fits the paper's Cd table and the ARDC 1959 atmosphere. out: a
    directory to write the fit files into (as `ascendo fit --out`)."""
    do_cd = cd is not None or density is None
    do_density = density is not None or cd is None
    cd_fit = None
    if do_cd:
        if cd is None:
            cd_fit = _core.fit_cd(None)
        elif isinstance(cd, (str, _os.PathLike)):
            cd_fit = _core.fit_cd(_os.fspath(cd))
        else:
            mach, values = cd
            cd_fit = _core.fit_cd_nodes([float(x) for x in mach], [float(x) for x in values], "Python")
    model = density or "ardc1959"
    atm_fit = _core.fit_atmosphere(model) if do_density else None
    result = FitResult(cd_fit, atm_fit, model if do_density else None)
    if out is not None:
        result.write(out)
    return result


def __getattr__(name: str):
    # ascendo.plot imports matplotlib: loaded on first use only.
    if name == "plot":
        import importlib
        return importlib.import_module(".plot", __name__)
    raise AttributeError(f"module 'ascendo' has no attribute {name!r}")


# ---------------------------------------------------------------------------------
# Dispersions


class DispersionResult:
    """A Monte Carlo run (`ascendo disperse`): `statistics` is the --json document as a
    dict (orbit_probability, injection statistics, impacts with their ellipses and land
    fractions); `samples` the per-sample records as NumPy columns named as samples.csv
    names them (NaN where a body does not impact), with `outcome` as strings."""

    def __init__(self, out: "_core.DisperseOutput"):
        self._json = out.statistics_json
        self.statistics = _json.loads(out.statistics_json)
        names = out.columns.split(",")
        table = _array(out.records, out.record_length)
        self.samples = {"sample": _np.arange(table.shape[0])}
        self.samples["outcome"] = _np.array(out.outcomes)
        for k, name in enumerate(names[2:], start=1):
            self.samples[name] = table[:, k]

    @property
    def orbit_probability(self) -> float:
        return self.statistics["orbit_probability"]

    @property
    def impacts(self) -> list[dict]:
        return self.statistics["impacts"]

    def json(self) -> str:
        """The statistics exactly as `ascendo disperse --json` prints them."""
        return self._json


def data_file(relative: str) -> _Path:
    """The path of one of ascendo's data files (data/ of the repository, installed with
    the package), e.g. "dispersions/paper_guajira.toml", found on the search path the
    command line uses (docs/data-files.md). InputError when it is not there."""
    path = _core.find_data_file(str(relative))
    if not path:
        raise _input_error(str(relative), "", "is not on the data search path (docs/data-files.md)")
    return _Path(path)


def disperse(case: Union[None, str, _os.PathLike, Case] = None, *, samples: int, seed: int = 1, threads: int = 0,
             dispersions: Union[None, str, _os.PathLike] = None, min_perigee_km: float = 150.0,
             territories: Union[None, str, _os.PathLike] = None) -> DispersionResult:
    """Monte Carlo dispersions of a case (`ascendo disperse`): `samples` flights with the
    case's [dispersions] (or those of the file `dispersions`) drawn from the generator
    keyed by (seed, sample), on `threads` threads (0: every core; the result does not
    depend on it). territories: a territory polygon file for land fractions, "none" for
    none (default the Caribbean extract of data/geo)."""
    if case is None:
        c = default_case()
    elif isinstance(case, Case):
        c = case
    else:
        c = load_case(case)
    if isinstance(samples, bool) or not isinstance(samples, int) or samples < 1:
        raise _input_error("disperse()", "samples", f"must be a positive integer, got {samples!r}")
    out = _core.disperse(c, None if dispersions is None else _os.fspath(dispersions), samples, int(seed),
                         int(threads), float(min_perigee_km), None if territories is None else _os.fspath(territories))
    return DispersionResult(out)
