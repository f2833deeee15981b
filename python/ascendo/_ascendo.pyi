"""Type stubs of ascendo._ascendo, the C++ extension module (python/src/*.cpp)."""
from typing import Any, Optional, Sequence

library_type: str

class InputError(ValueError):
    file: str
    key: str
    problem: str
    value: Optional[str]

class SolveError(RuntimeError): ...
class VerificationError(RuntimeError): ...

class EarthModel:
    radius_m: float
    mu_m3ps2: float
    j2: float
    omega_radps: float
    liftoff_rotation_angle_rad: float
    def __init__(self, radius_m: float = ..., mu_m3ps2: float = ..., j2: float = ..., omega_radps: float = ...) -> None: ...
    @staticmethod
    def paper() -> EarthModel: ...
    def is_valid(self) -> bool: ...

class LaunchSite:
    latitude_deg: float
    longitude_deg: float
    def __init__(self, latitude_deg: float = ..., longitude_deg: float = ...) -> None: ...

class PitchProgram:
    rise_duration_s: float
    kick_angle_deg: float
    kick_duration_s: float
    initial_speed_mps: float
    initial_flight_angle_deg: float
    def __init__(self) -> None: ...

class StagingPlan:
    separation_offset_s: float
    coast_before_s: list[float]
    def __init__(self) -> None: ...

class Stage:
    name: str
    propellant_kg: float
    structure_kg: float
    exhaust_velocity_mps: float
    burn_time_s: float
    def __init__(self, name: str = ..., propellant_kg: float = ..., structure_kg: float = ...,
                 exhaust_velocity_mps: float = ..., burn_time_s: float = ...) -> None: ...
    @property
    def mdot_kgps(self) -> float: ...
    @property
    def thrust_N(self) -> float: ...
    @property
    def isp_s(self) -> float: ...
    @property
    def mass_kg(self) -> float: ...

class BoosterGroup:
    name: str
    count: int
    propellant_kg: float
    structure_kg: float
    exhaust_velocity_mps: float
    burn_time_s: float
    stage: int
    ignition_delay_s: float
    def __init__(self) -> None: ...
    @property
    def thrust_N(self) -> float: ...
    @property
    def mass_kg(self) -> float: ...

class AeroModel:
    reference_area_m2: float
    cl: float
    def __init__(self) -> None: ...
    def cd(self, mach: float) -> float: ...
    @property
    def cd_source(self) -> str: ...
    def set_cd_table(self, mach: Sequence[float], cd: Sequence[float], source: str = ...) -> None: ...
    @property
    def cd_table(self) -> Optional[tuple[list[float], list[float]]]: ...

class Vehicle:
    stages: list[Stage]
    boosters: list[BoosterGroup]
    payload_kg: float
    aero: AeroModel
    def __init__(self) -> None: ...
    @property
    def liftoff_mass_kg(self) -> float: ...
    @property
    def ideal_delta_v_mps(self) -> float: ...
    def validate(self, file: str = ...) -> None: ...

class Mission:
    name: str
    source: str
    earth: EarthModel
    site: LaunchSite
    azimuth_deg: float
    vehicle: Vehicle
    pitch: PitchProgram
    staging: StagingPlan
    atmosphere: Optional[str]
    def __init__(self) -> None: ...
    def validate(self) -> None: ...
    def copy(self) -> Mission: ...

class SimOptions:
    integrator: str
    rtol: float
    atol_position_m: float
    atol_velocity_mps: float
    atol_mass_kg: float
    output_step_s: float
    max_coast_s: float
    max_steps: int
    propagate_stages: bool
    def __init__(self) -> None: ...
    def validate(self, file: str = ...) -> None: ...

class InjectionConditions:
    radius_m: float
    inertial_speed_mps: float
    inertial_flight_angle_deg: float
    def __init__(self) -> None: ...

class Case:
    mission: Mission
    sim: SimOptions
    target: Optional[InjectionConditions]
    @property
    def launch_epoch_utc(self) -> Optional[str]: ...
    def copy(self) -> Case: ...

def load_case_file(path: str) -> Case: ...
def load_default_case() -> Case: ...
def load_case_with_vehicle(case_path: str, vehicle_path: str) -> Case: ...
def parse_case_text(text: str, source: str, base_dir: str = ...) -> Case: ...
def default_case_name() -> str: ...

class FlightPoint:
    t_s: float
    r_m: float
    altitude_m: float
    r_km: float
    altitude_km: float
    latitude_deg: float
    longitude_deg: float
    speed_mps: float
    flight_angle_deg: float
    azimuth_deg: float
    inertial_speed_mps: float
    inertial_flight_angle_deg: float
    dynamic_pressure_pa: float
    mach: float
    mass_kg: float
    downrange_km: float
    x_eci: list[float]
    event: Optional[str]

class Event:
    kind: str
    body: str
    body_index: int
    stage: int
    booster: int
    at: FlightPoint
    t_s: float
    latitude_deg: float
    longitude_deg: float
    downrange_km: float

class Orbit:
    a_m: float
    a_km: float
    e: float
    bound: bool
    perigee_alt_km: float
    apogee_alt_km: Optional[float]
    period_min: Optional[float]
    inclination_deg: float
    raan_deg: float
    arg_perigee_deg: float
    true_anomaly_deg: float

class Flight:
    mission: Mission
    outcome: str
    termination: str
    reached_orbit: bool
    injection: Optional[FlightPoint]
    orbit: Optional[Orbit]
    impact: Optional[FlightPoint]
    max_q: Optional[Event]
    events: list[Event]
    impacts: list[Event]
    bodies: list[str]
    stats: dict[str, int]
    def body_info(self, index: int) -> dict[str, Any]: ...
    def trajectory_columns(self, index: int) -> dict[str, Any]: ...
    def json_text(self) -> str: ...

def simulate(mission: Mission, options: SimOptions) -> Flight: ...

class InjectionTarget:
    radius_m: float
    speed_mps: float
    flight_angle_deg: float
    def __init__(self, radius_m: float, speed_mps: float, flight_angle_deg: float) -> None: ...

class OptimizeRequest:
    injection: Optional[InjectionTarget]
    objective: str
    steer_from: str
    segments_per_burn: int
    collocation: str
    radau_points: int
    allow_yaw: bool
    coast_max_s: list[float]
    cutoff_min_s: list[float]
    hessian: str
    max_iterations: int
    max_dynamic_pressure_pa: float
    max_q_alpha_pa_rad: float
    max_angle_of_attack_deg: float
    aoa_stages: int
    max_pitch_rate_dps: float
    max_backoff_solves: int
    sim: SimOptions
    def __init__(self) -> None: ...
    def set_orbit_element(self, key: str, value: float) -> None: ...
    @property
    def has_orbit_target(self) -> bool: ...
    def set_reflight_tolerance(self, key: str, value: float) -> None: ...
    def validate(self, mission: Mission) -> None: ...

class ReflightCheck:
    name: str
    target: float
    reflown: float
    difference: float
    tolerance: float
    passed: bool

class Optimization:
    status: str
    converged: bool
    verified: bool
    ipopt_status: str
    solver: str
    iterations: int
    objective: float
    max_constraint_violation: float
    payload_kg: float
    final_mass_kg: float
    stage_burn_s: list[float]
    coast_before_stage_s: list[float]
    last_burn_s: float
    start_time_s: float
    solves: int
    total_wall_s: float
    orbit: Orbit
    injection: Optional[FlightPoint]
    guess_injection: FlightPoint
    mission: Mission
    resimulated: Optional[Flight]
    verification: list[ReflightCheck]
    failures: str
    path_limits_passed: bool
    path_limit_failures: str
    backoff_solves: int
    reflight_error: str
    def steering(self) -> list[dict[str, Any]]: ...
    def summary(self) -> str: ...
    def json_text(self) -> str: ...

def optimize(mission: Mission, request: OptimizeRequest, fits_dir: str = ...) -> Optimization: ...

class StageSizing:
    exhaust_velocity_mps: float
    structural_ratio: float
    propellant_kg: float
    structure_kg: float
    total_kg: float
    payload_ratio: float
    mass_ratio: float
    delta_v_mps: float

class StagePropulsion:
    thrust_to_weight: float
    ignition_mass_kg: float
    thrust_N: float
    mdot_kgps: float
    burn_time_s: float

class Sizing:
    stages: list[StageSizing]
    motors: list[StagePropulsion]
    payload_kg: float
    liftoff_mass_kg: float
    requested_delta_v_mps: float
    delta_v_mps: float
    lagrange_multiplier_spm: float
    def vehicle_stages(self) -> list[Stage]: ...
    def json_text(self, diameter_m: float) -> str: ...
    def toml(self, diameter_m: float) -> str: ...

def size(delta_v_mps: float, payload_kg: float, exhaust_velocity_mps: Sequence[float],
         structural_ratio: Sequence[float], thrust_to_weight: Sequence[float], g0_mps2: float) -> Sizing: ...

class CdFit:
    source: str
    content_hash: str
    converged: bool
    def cd(self, mach: float) -> float: ...
    def statistics_text(self) -> str: ...
    def file_text(self, command: str = ...) -> str: ...

class AtmosphereFit:
    source: str
    content_hash: str
    converged: bool
    def at(self, altitude_m: float) -> dict[str, float]: ...
    def statistics_text(self) -> str: ...
    def file_text(self, command: str = ...) -> str: ...

def fit_cd(path: Optional[str] = ...) -> CdFit: ...
def fit_cd_nodes(mach: Sequence[float], cd: Sequence[float], source: str = ...) -> CdFit: ...
def fit_atmosphere(model: str) -> AtmosphereFit: ...
def fit_cache_dir() -> str: ...

class DisperseOutput:
    statistics_json: str
    columns: str
    record_length: int
    outcomes: list[str]
    @property
    def records(self) -> bytes: ...

def find_data_file(relative: str) -> str: ...
def disperse(case: Case, dispersions_path: Optional[str], samples: int, seed: int, threads: int,
             min_perigee_km: float, territories: Optional[str]) -> DisperseOutput: ...
