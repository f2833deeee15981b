#pragma once
/// \file
/// The ascent of a Mission as a multi-phase direct-collocation program
/// (Hermite–Simpson, opt/problem.hpp), built from the mission's vehicle, site and
/// staging; goals add their own pieces to it.
///
/// `AscentProgram<Atmosphere, Cd>` lays out one collocation phase per burn phase of
/// the vehicle (Vehicle::burn_phases: one per stage without boosters, one per
/// interval of constant thrust with them) and one per free coast, linked by the
/// mass dropped at each staging (a burn is also cut where an altitude- or
/// pressure-triggered jettison falls, at a boundary of free time on the trigger:
/// ProgramStart::event_jettisons), with:
///  - the dynamics of the one force model (opt/ascent_dynamics.hpp), with the
///    smooth `Atmosphere` and drag coefficient `Cd` given to the constructor and
///    the vehicle's reference area and CL;
///  - the path constraints every steered burn needs: |u|² = 1; unless yaw is
///    allowed, the thrust in the vertical plane of the Earth-relative velocity,
///    u·(r × w) = 0 (the paper's bank σ = 0: the launch azimuth is kept); the
///    thrust downrange, u·ĥ_A >= 0 (ĥ_A the horizontal unit vector at the launch
///    azimuth at the current position; without it the vehicle may tip back over the
///    vertical and fly the mirror trajectory at A + 180°, a second local minimum);
///  - the start (ProgramStart): position and velocity fixed; the mass through the
///    payload, a static variable fixed unless `free_payload`;
///  - canonical units Re, sqrt(μ/Re), the start mass and sqrt(Re³/μ).
/// The shape of the program — where it starts, free coasts, early cut-offs, a free
/// payload, the mesh — is set by ProgramOptions, because it decides the phases and
/// their links. Everything else is added afterwards, each by its own method and
/// nothing rewriting what is there: the steering cost, the injection or orbit
/// target, path limits (q, q·α, α), a mass objective. Users add their own pieces to
/// `problem()` with the handles of `burns()`, `coasts()` and `payload()`
/// (docs/architecture.md).
///
/// Where the steering starts (SteerFrom):
///  - kKick: after the mission's vertical rise and pitch kick (the simulated state
///    there), as the paper does; the kick sets the azimuth and costs payload;
///  - kLiftoff: from the pad at t = 0, steering free. The Earth-relative velocity is
///    zero there, so the steering angle and the vertical plane of the velocity are
///    not defined. The program measures the steering angle from
///    w = v_rel + v_ref r̂ and takes the plane of r and v_rel + v_ref ĥ_A, with v_ref
///    = ProgramOptions::liftoff_reference_speed_mps (1 m/s): on the pad w is the
///    vertical and the plane the launch azimuth's; above a few tens of m/s both are
///    those of v_rel to within v_ref/|v_rel| rad. The dynamics need nothing: the
///    Cartesian form is regular at rest and the drag of zero speed is zero.

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/orbit.hpp"
#include "ascendo/core/types.hpp"
#include "ascendo/dynamics/ascent.hpp"
#include "ascendo/opt/ascent_dynamics.hpp"
#include "ascendo/opt/orbit_target.hpp"
#include "ascendo/opt/path_limits.hpp"
#include "ascendo/opt/problem.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/sim/mission.hpp"

namespace ascendo::opt {

/// Where the optimised steering starts.
enum class SteerFrom {
  kKick,     ///< after the mission's vertical rise and pitch kick (the paper's start)
  kLiftoff,  ///< at lift-off, steering free from t = 0
};
const char* to_string(SteerFrom s);
/// "kick" or "liftoff"; throws InputError(file, key, ...) otherwise.
SteerFrom steer_from_string(const std::string& s, const std::string& file, const std::string& key);

/// The shape of the program: start, mesh, and the freedoms that decide its phases.
/// Per-stage vectors are indexed by stage − 1 and may be empty (no such freedom).
struct ProgramOptions {
  SteerFrom steer_from = SteerFrom::kKick;
  int segments_per_burn = 20;     ///< collocation segments of each burn phase
  int coast_segments = 10;        ///< of each coast phase
  /// The transcription of every phase: Hermite–Simpson, or Radau with radau_points
  /// collocation points per segment (PhaseSpec::collocation).
  Collocation collocation = Collocation::kHermiteSimpson;
  int radau_points = 3;
  /// Per phase of the program, in its order (a free coast before its burn): the node
  /// fractions of a non-uniform mesh (PhaseSpec::mesh, the segments follow from it);
  /// empty, or an empty entry: the uniform mesh of segments_per_burn / coast_segments.
  std::vector<std::vector<double>> phase_mesh;
  bool allow_yaw = false;         ///< out-of-plane steering (no vertical-plane constraint)
  bool free_payload = false;      ///< the payload as a decision variable
  double payload_lower_kg = 0.0, payload_upper_kg = 1e4;
  /// Per stage: an unpowered coast of free duration in (0, coast_max_s[k]] before
  /// stage k + 1 ignites (after stage k separates). Entry 0 must be 0.
  std::vector<double> coast_max_s;
  /// Per stage: > 0 lets the stage cut off early (a liquid stage) after at least
  /// this much burn from its ignition (lift-off for stage 1); its unburnt propellant
  /// separates with it (or, for the last stage, stays in the final mass). A stage
  /// with strap-on boosters burns in several phases and cannot cut off.
  std::vector<double> cutoff_min_s;
  /// v_ref of the lift-off start (see the file comment).
  double liftoff_reference_speed_mps = 1.0;
  /// The upper bound of every restart coast (Stage::restart_coast_s), whose duration
  /// the program chooses in (0, bound]; 0: twice the mission's coast. The cut-offs
  /// of a restarting stage are free too (the propellant split between its burns).
  double restart_coast_max_s = 0.0;

  /// Segments per burn accepted: one Hermite–Simpson segment cannot follow a burn
  /// (the re-flight misses by tens of km), and the NLP and its Hessian grow with
  /// them; 20 reproduce the paper's injection (docs/reproduction.md).
  static constexpr int kMinSegmentsPerBurn = 2;
  static constexpr int kMaxSegmentsPerBurn = 400;

  double coast_max_of(std::size_t stage_index) const {
    return stage_index < coast_max_s.size() ? coast_max_s[stage_index] : 0.0;
  }
  double cutoff_min_of(std::size_t stage_index) const {
    return stage_index < cutoff_min_s.size() ? cutoff_min_s[stage_index] : 0.0;
  }
  /// Throws InputError (file "program options", key naming the field) for values
  /// out of range or that the mission's vehicle cannot have (sizes, a coast before
  /// stage 1, a cut-off of a stage with boosters or not within its burn).
  void validate(const Mission& mission) const;
};

/// Where an altitude- or pressure-triggered jettison (Vehicle::jettisons) falls: the
/// core stage burning then and the burning seconds since its ignition (the clock of
/// a timed jettison), and the time of the flight, s.
struct JettisonTiming {
  int jettison = 0;  ///< 0-based Vehicle::jettisons entry
  int stage = 1;     ///< 1-based core stage
  double after_ignition_s = 0.0;
  double t_s = 0.0;
};

/// Where the program starts: the time and ECI state there (the mass includes the
/// mission's payload).
struct ProgramStart {
  double time_s = 0.0;
  Vec7<double> state = Vec7<double>::Zero();
  /// Every altitude- or pressure-triggered jettison as the flight the start comes from
  /// met it (in Vehicle::jettisons order). The program drops it at a phase boundary of
  /// free time, this one nominal, where the state meets the trigger.
  std::vector<JettisonTiming> event_jettisons;
};

/// A burn phase as the program flies it (Vehicle::burn_phases).
struct ProgramBurn {
  int stage = 1;              ///< 1-based core stage
  double thrust_N = 0.0;
  double mass_flow_kgps = 0.0;
  double nominal_duration_s = 0.0;  ///< burning to its end (the first burn from the start)
  double dropped_kg = 0.0;    ///< mass dropped at its end (boosters, or the stage structure)
  bool starts_stage = false, ends_stage = false;
  double coast_max_s = 0.0;   ///< free coast before it (0: none)
  double min_duration_s = 0.0;  ///< > 0: may cut off after this long (from the phase start)
  BurnPhase engine;           ///< the vehicle's phase: exit area, throttle schedule
  double ignition_time_s = 0.0;  ///< its stage's ignition (fixed when the stage is throttled)
  /// The throttle bounds of a stage whose throttle the program chooses (0, 0: the
  /// schedule is fixed). Such a burn is its stage's only phase, has a fourth control
  /// (the throttle) and a free duration: it ends when `propellant_kg` is burnt.
  double throttle_min = 0.0, throttle_max = 0.0;
  double propellant_kg = 0.0;  ///< a throttled burn's propellant, from the phase's start
  bool throttled() const { return throttle_max > 0.0; }
  /// A restart: the burn starts after a free coast of its stage (coast_max_s its
  /// bound), without a separation. cutoff_begin / cutoff_end: the entry of the stage's
  /// Stage::restart_cutoff_s at the burn's start / end, whose time the program
  /// chooses (−1: a fixed boundary); begin_burn_s and end_burn_s: the burn's nominal
  /// boundaries in burning seconds of the stage (the first from the program's start).
  bool restart = false;
  int cutoff_begin = -1, cutoff_end = -1;
  double begin_burn_s = 0.0, end_burn_s = 0.0;
  /// The entry of ProgramStart::event_jettisons dropped at the burn's start / end: a
  /// boundary whose time the program chooses where the trigger is met (−1: none).
  int event_begin = -1, event_end = -1;
  /// Hermite–Simpson segments: ProgramOptions::segments_per_burn, shared by duration
  /// (at least kMinSegmentsPerBurn each) among the phases that only a throttle corner
  /// separates, so that the corners become mesh nodes without enlarging the mesh.
  int segments = 0;
};

/// What a solution of the program says, in the mission's terms.
struct ProgramSolution {
  double payload_kg = 0.0;           ///< the (free or fixed) payload
  double final_mass_kg = 0.0;        ///< at the end of the last burn
  std::vector<double> coast_s;       ///< per stage: the coast before its ignition (0: none)
  std::vector<double> stage_burn_s;  ///< per stage: its burn from ignition to cut-off or burnout
  double last_burn_s = 0.0;          ///< the last stage's burn
  PathExtremes path;                 ///< q, q·α, α extremes over the collocation points
  /// Per stage: the chosen cut-offs (burning seconds) and coasts of its restarts
  /// (Stage::restart_cutoff_s, restart_coast_s; empty without restarts).
  std::vector<std::vector<double>> restart_cutoff_s, restart_coast_s;
  OrbitalElements orbit;             ///< osculating elements of the final state
  /// The boundaries chosen for ProgramStart::event_jettisons, in its order.
  std::vector<JettisonTiming> event_jettisons;
};

template <class Atmosphere, class DragCoefficient>
class AscentProgram {
 public:
  using Burn = BurnDynamics<Atmosphere, DragCoefficient>;
  using Coast = CoastDynamics<Atmosphere, DragCoefficient>;
  using ThrottledBurn = ThrottledBurnDynamics<Atmosphere, DragCoefficient>;

  /// Builds the phases of `mission` from `start` with `guess` (one sampled phase per
  /// burn phase; coasts optional). Throws InputError for invalid options, start or
  /// guess (file: the mission's source).
  AscentProgram(const Mission& mission, Atmosphere atmosphere, DragCoefficient cd, const ProgramOptions& options,
                const ProgramStart& start, const AscentGuess& guess);

  Problem& problem() { return problem_; }
  const Problem& problem() const { return problem_; }
  const Mission& mission() const { return mission_; }
  const ProgramOptions& options() const { return options_; }
  const ProgramStart& start() const { return start_; }
  const std::vector<ProgramBurn>& burn_data() const { return burns_data_; }
  /// One handle per burn phase, addressing its state and thrust direction u[0..2]. A
  /// throttled burn (ProgramBurn::throttled) has a fourth control after these, its
  /// throttle: pieces added through these handles see the direction only.
  const std::vector<PhaseHandle<7, 3, 0>>& burns() const { return burns_; }
  const std::vector<PhaseHandle<7, 0, 0>>& coasts() const { return coasts_; }  ///< in firing order
  VarBlock payload() const { return payload_; }
  const Atmosphere& atmosphere() const { return atmosphere_; }
  const EarthModel& earth() const { return mission_.earth; }

  /// The direction the steering angle is measured from at ECI state x: the
  /// Earth-relative velocity, plus v_ref r̂ when steering from lift-off.
  template <class T>
  Vec3<T> steering_reference(const T* x) const {
    const Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
    const Vec3<T> w = relative_velocity(mission_.earth, r, v);
    if (v_ref_ == 0.0) return w;
    using std::sqrt;
    return Vec3<T>(w + (v_ref_ / sqrt(r.squaredNorm())) * r);
  }

  /// weight × ∫ ε² dt over every burn, ε the angle between the thrust and
  /// steering_reference (ε ≡ 0 is the gravity turn).
  void add_steering_cost(double weight);
  /// Radius, speed and flight angle at the end of the last burn.
  void add_injection_target(const InjectionTarget& target);
  /// Orbital elements at the end of the last burn (opt/orbit_target.hpp). A plane
  /// element (inclination, node) needs `allow_yaw`.
  void add_orbit_target(const OrbitTarget& target);
  /// The limits of `limits` (opt/path_limits.hpp) at every collocation point: q in
  /// every burn and coast, q·α in every burn, α in the burns of the stages it
  /// bounds, the turn rate of the thrust direction between consecutive points.
  void add_path_limits(const AscentPathLimits& limits);
  /// A mass objective (kMaximumPayload needs `free_payload`); kMinimumSteering adds
  /// nothing (the steering cost is add_steering_cost's).
  void add_objective(AscentObjective objective);

  /// The mission's reading of a solution of problem().
  ProgramSolution read(const SolveResult& result) const;
  /// The largest q, q·α and α over the collocation points, per phase: q in the
  /// burns and coasts, α and q·α in the burns.
  PathExtremes path_extremes(const SolveResult& result) const;

 private:
  void link_after_burn(std::size_t k, int next_phase_index);
  void add_turn_rate_limit(double rate_radps);

  Mission mission_;
  Atmosphere atmosphere_;
  DragCoefficient cd_;
  ProgramOptions options_;
  ProgramStart start_;
  double v_ref_ = 0.0;
  Problem problem_;
  std::vector<ProgramBurn> burns_data_;
  std::vector<PhaseHandle<7, 3, 0>> burns_;
  std::vector<PhaseHandle<7, 0, 0>> coasts_;
  std::vector<int> coast_before_;  ///< per burn: index into coasts_, −1 without
  VarBlock payload_;
  /// Per stage, per restart: the cut-off time variable (burning seconds).
  std::vector<std::vector<VarBlock>> restart_cutoffs_;
  void add_restart_cutoffs(double margin_s);
  /// Per entry of ProgramStart::event_jettisons: its time variable (burning seconds of
  /// its stage), and the trigger constraints at its boundary.
  std::vector<VarBlock> event_times_;
  void add_event_times(double margin_s, const AscentGuess& guess);
  void add_event_triggers();
};

/// The burn phases of `mission` as the program flies them from `start_time_s`,
/// with the coasts and cut-offs of `options`; an altitude- or pressure-triggered
/// jettison is cut where `event_jettisons` places it (ProgramStart), which must hold
/// every such jettison (InputError otherwise).
std::vector<ProgramBurn> program_burns(const Mission& mission, const ProgramOptions& options, double start_time_s,
                                       const std::vector<JettisonTiming>& event_jettisons = {});

/// `vehicle` with each jettison of `event_jettisons` made a timed one (its stage, its
/// burning seconds after the ignition): the burn phases of the program.
Vehicle with_timed_jettisons(const Vehicle& vehicle, const std::vector<JettisonTiming>& event_jettisons);

// ---- implementation --------------------------------------------------------------

namespace detail {
/// The mass objectives' cost per kilogram: a few hundred kilograms make an objective
/// of order one in the solver's units (the objective scale is Tu × 1e-3).
inline constexpr double kMassCostPerKg = 1e-2;
}  // namespace detail

template <class A, class C>
AscentProgram<A, C>::AscentProgram(const Mission& mission, A atmosphere, C cd, const ProgramOptions& options,
                                   const ProgramStart& start, const AscentGuess& guess)
    : mission_(mission), atmosphere_(std::move(atmosphere)), cd_(std::move(cd)), options_(options), start_(start) {
  const std::string& f = mission_.source;
  mission_.validate_required();
  mission_.vehicle.validate(f);
  options_.validate(mission_);
  const EarthModel& earth = mission_.earth;
  burns_data_ = program_burns(mission_, options_, start_.time_s, start_.event_jettisons);
  if (!(start_.state.allFinite() && start_.state.head<3>().norm() >= earth.polar_radius_m() * 0.999))
    throw InputError(f, "start", "the start position is below the surface or not finite");
  if (!(start_.state(6) > 0.0)) throw InputError(f, "start", "the start mass must be positive");
  if (guess.phases.size() != burns_data_.size())
    throw InputError(f, "guess", "one sampled phase per burn phase is needed (" +
                                     std::to_string(burns_data_.size()) + "), got " +
                                     std::to_string(guess.phases.size()));
  v_ref_ = options_.steer_from == SteerFrom::kLiftoff ? options_.liftoff_reference_speed_mps : 0.0;
  const double payload = mission_.vehicle.payload_kg;
  const double Lu = earth.radius_m, Vu = std::sqrt(earth.mu_m3ps2 / earth.radius_m), Tu = Lu / Vu;
  const double M = start_.state(6);
  Problem& p = problem_;
  payload_ = p.add_variables("payload_kg", {options_.free_payload ? options_.payload_lower_kg : payload},
                             {options_.free_payload ? options_.payload_upper_kg : payload},
                             {std::max(payload, 1.0)}, {payload});
  const SmoothAero<C> aero{cd_, mission_.vehicle.aero.cl, mission_.vehicle.aero.reference_area_m2};
  const std::vector<double> xlo = {-2 * Lu, -2 * Lu, -2 * Lu, -2 * Vu, -2 * Vu, -2 * Vu, 1.0};
  const std::vector<double> xhi = {2 * Lu, 2 * Lu, 2 * Lu, 2 * Vu, 2 * Vu, 2 * Vu, 2 * M};
  const std::vector<double> xsc = {Lu, Lu, Lu, Vu, Vu, Vu, M};
  double t0 = start_.time_s;
  double coast_total = 0.0;   // the latest ignition is t0 + the sum of the coasts so far
  double cutoff_total = 0.0;  // the earliest is t0 − the sum of the cut-off margins so far
  coast_before_.assign(burns_data_.size(), -1);
  add_restart_cutoffs(1.0);
  add_event_times(1.0, guess);
  // The mesh of the next phase: options_.phase_mesh when given, else uniform.
  std::size_t phase_count = 0;
  const auto set_mesh = [this, &phase_count](PhaseSpec& spec) {
    spec.collocation = options_.collocation;
    spec.radau_points = options_.radau_points;
    if (phase_count < options_.phase_mesh.size() && !options_.phase_mesh[phase_count].empty()) {
      spec.mesh = options_.phase_mesh[phase_count];
      spec.segments = static_cast<int>(spec.mesh.size()) - 1;
    }
    ++phase_count;
  };
  for (std::size_t k = 0; k < burns_data_.size(); ++k) {
    const ProgramBurn& b = burns_data_[k];
    if (k > 0 && b.coast_max_s > 0.0) {
      PhaseSpec cs;
      cs.name = "coast before burn " + std::to_string(k + 1);
      cs.segments = options_.coast_segments;
      cs.start_time_lower_s = t0 - cutoff_total;
      cs.start_time_upper_s = t0 + coast_total;
      cs.duration_lower_s = 1e-3;
      cs.duration_upper_s = b.coast_max_s;
      cs.time_scale_s = Tu;
      cs.state_lower = xlo;
      cs.state_upper = xhi;
      cs.state_scale = xsc;
      set_mesh(cs);
      const auto c = p.add_phase(cs, Coast{earth, atmosphere_, aero, mission_.wind_copy()});
      coast_before_[k] = static_cast<int>(coasts_.size());
      coasts_.push_back(c);
      PhaseGuess cg;
      if (k < guess.coasts.size() && !guess.coasts[k].time_s.empty()) {
        cg = guess.coasts[k];
      } else {
        const PhaseGuess& prev = guess.phases[k - 1];
        Eigen::VectorXd x = prev.state.back();
        x(6) -= burns_data_[k - 1].dropped_kg;
        cg.time_s = {prev.time_s.back(), prev.time_s.back() + std::min(0.25 * b.coast_max_s, 60.0)};
        cg.state = {x, x};
        cg.control = {Eigen::VectorXd(0), Eigen::VectorXd(0)};
      }
      p.set_phase_guess(c, cg);
      link_after_burn(k - 1, c.index);
      coast_total += b.coast_max_s;
    }
    PhaseSpec ps;
    ps.name = "burn " + std::to_string(k + 1);
    ps.segments = b.segments;
    // The time variables of free boundaries (burning seconds of the stage), if any.
    const auto free_boundary = [&](int cut, int event) -> const VarBlock* {
      if (cut >= 0) return &restart_cutoffs_[static_cast<std::size_t>(b.stage - 1)][static_cast<std::size_t>(cut)];
      if (event >= 0) return &event_times_[static_cast<std::size_t>(event)];
      return nullptr;
    };
    const VarBlock* begin_var = free_boundary(b.cutoff_begin, b.event_begin);
    const VarBlock* end_var = free_boundary(b.cutoff_end, b.event_end);
    const double D = b.nominal_duration_s;
    ps.start_time_lower_s = t0 - cutoff_total;
    ps.start_time_upper_s = t0 + coast_total;
    ps.duration_lower_s = ps.duration_upper_s = D;
    if (b.min_duration_s > 0.0) {
      ps.duration_lower_s = b.min_duration_s;
      cutoff_total += D - b.min_duration_s;
    }
    if (b.throttled()) {
      // Its propellant at the full mass flow times τ_max, at τ_min.
      const double full = b.engine.stage_mdot_kgps;
      ps.duration_lower_s = b.propellant_kg / (full * b.throttle_max);
      ps.duration_upper_s = b.propellant_kg / (full * b.throttle_min);
      cutoff_total += std::max(0.0, D - ps.duration_lower_s);
      coast_total += std::max(0.0, ps.duration_upper_s - D);
    } else if (begin_var || end_var) {
      // A boundary at a free cut-off or jettison: D = end − begin within their bounds.
      const auto bound = [&](const VarBlock* v, double fixed, bool upper) {
        if (!v) return fixed;
        return upper ? p.upper()[static_cast<std::size_t>((*v)[0])] : p.lower()[static_cast<std::size_t>((*v)[0])];
      };
      ps.duration_lower_s = std::max(1e-3, bound(end_var, b.end_burn_s, false) - bound(begin_var, b.begin_burn_s, true));
      ps.duration_upper_s = bound(end_var, b.end_burn_s, true) - bound(begin_var, b.begin_burn_s, false);
      cutoff_total += D - ps.duration_lower_s;
      coast_total += ps.duration_upper_s - D;
    }
    ps.time_scale_s = Tu;
    ps.state_lower = xlo;
    ps.state_upper = xhi;
    ps.state_scale = xsc;
    ps.control_lower = {-1.5, -1.5, -1.5};
    ps.control_upper = {1.5, 1.5, 1.5};
    ps.control_scale = {1.0, 1.0, 1.0};
    set_mesh(ps);
    PhaseHandle<7, 3, 0> h;
    if (b.throttled()) {
      ps.control_lower.push_back(b.throttle_min);
      ps.control_upper.push_back(b.throttle_max);
      ps.control_scale.push_back(1.0);
      const auto ht = p.add_phase(ps, ThrottledBurn{earth, atmosphere_, aero, mission_.wind_copy(), b.engine});
      h.index = ht.index;  // the direction's view of the phase (burns())
      // The guess's throttle: the stage's schedule, as the simulated guess flew it.
      PhaseGuess g = guess.phases[k];
      for (std::size_t i = 0; i < g.control.size(); ++i)
        if (g.control[i].size() == 3) {
          Eigen::VectorXd u(4);
          u << g.control[i], std::clamp(b.engine.throttle.at(g.time_s[i] - b.ignition_time_s), b.throttle_min,
                                         b.throttle_max);
          g.control[i] = u;
        }
      p.set_phase_guess(ht, g);
      // The burn ends when its propellant is exhausted.
      const PhaseLayout& L = p.phase(ht);
      p.add_function_constraint<2, 1>(
          "propellant exhausted (" + ps.name + ")",
          gather_inputs<2>({scalar_block(L.initial_state()[6]), scalar_block(L.final_state()[6])}),
          [](const auto* in, auto* g) { g[0] = in[0] - in[1]; }, {b.propellant_kg}, {b.propellant_kg}, {M});
    } else {
      Burn burn{earth, atmosphere_, aero, b.thrust_N, b.mass_flow_kgps, mission_.wind_copy()};
      burn.engine = b.engine;
      burn.ignition_time_s = b.ignition_time_s;
      h = p.add_phase(ps, burn);
      p.set_phase_guess(h, guess.phases[k]);
    }
    burns_.push_back(h);
    if (begin_var || end_var) {
      const int dur = p.phase(h).duration;
      const std::string n = std::string(b.cutoff_begin >= 0 || b.cutoff_end >= 0 ? "burn duration between cut-offs ("
                                                                                 : "burn duration to a free jettison (") +
                            ps.name + ")";
      if (begin_var && end_var) {
        p.add_function_constraint<3, 1>(
            n, gather_inputs<3>({scalar_block(dur), *begin_var, *end_var}),
            [](const auto* in, auto* g) { g[0] = in[0] - (in[2] - in[1]); }, {0.0}, {0.0}, {D});
      } else if (end_var) {
        const double b0 = b.begin_burn_s;
        p.add_function_constraint<2, 1>(
            n, gather_inputs<2>({scalar_block(dur), *end_var}),
            [b0](const auto* in, auto* g) { g[0] = in[0] - (in[1] - b0); }, {0.0}, {0.0}, {D});
      } else {
        const double e0 = b.end_burn_s;
        p.add_function_constraint<2, 1>(
            n, gather_inputs<2>({scalar_block(dur), *begin_var}),
            [e0](const auto* in, auto* g) { g[0] = in[0] - (e0 - in[1]); }, {0.0}, {0.0}, {D});
      }
    }
    p.add_path_constraint<7, 3, 0, 1>(
        h, "unit thrust direction (" + ps.name + ")",
        [](const auto&, const auto*, const auto* u, const auto*, auto* g) {
          g[0] = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] - 1.0;
        },
        {0.0}, {0.0}, {1.0});
    const double az = mission_.azimuth_deg * kRadPerDeg;
    const double sa = std::sin(az), ca = std::cos(az);
    if (!options_.allow_yaw) {
      // u · n = 0, n the unit normal of the plane of r and v_rel (+ v_ref ĥ_A from lift-off).
      const double v_ref = v_ref_;
      p.add_path_constraint<7, 3, 0, 1>(
          h, "no yaw steering (" + ps.name + ")",
          [earth, v_ref, sa, ca](const auto&, const auto* x, const auto* u, const auto*, auto* g) {
            using T = std::decay_t<decltype(x[0])>;
            using std::sqrt;
            const Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
            Vec3<T> w = relative_velocity(earth, r, v);
            if (v_ref != 0.0) {
              Vec3<T> up, east, north;
              local_axes_eci(earth, r, up, east, north);  // geodetic on the ellipsoid, as the steering table's
              w += v_ref * (sa * east + ca * north);
            }
            const Vec3<T> n = r.cross(w);
            g[0] = Vec3<T>(u[0], u[1], u[2]).dot(n) / sqrt(n.squaredNorm());
          },
          {0.0}, {0.0}, {1.0});
    }
    p.add_path_constraint<7, 3, 0, 1>(
        h, "downrange thrust (" + ps.name + ")",
        [sa, ca](const auto&, const auto* x, const auto* u, const auto*, auto* g) {
          using T = std::decay_t<decltype(x[0])>;
          using std::sqrt;
          const Vec3<T> r(x[0], x[1], x[2]);
          const Vec3<T> east(-r(1), r(0), T(0.0));  // ẑ × r
          const Vec3<T> north = r.cross(east);
          const Vec3<T> hA = sa * east / sqrt(east.squaredNorm()) + ca * north / sqrt(north.squaredNorm());
          g[0] = Vec3<T>(u[0], u[1], u[2]).dot(hA);
        },
        {0.0}, {kInf}, {1.0});
    if (k > 0 && coast_before_[k] >= 0) {
      p.link_phases(coasts_[static_cast<std::size_t>(coast_before_[k])], h, std::vector<double>(7, 0.0));
    } else if (k > 0) {
      link_after_burn(k - 1, h.index);
    }
    t0 += D;
  }
  add_event_triggers();
  // Start: position and velocity fixed, mass through the payload.
  const PhaseLayout& first = p.phase(burns_.front());
  p.fix({first.initial_state().offset, 6}, {start_.state(0), start_.state(1), start_.state(2), start_.state(3),
                                            start_.state(4), start_.state(5)});
  const double base = start_.state(6) - payload;
  p.add_function_constraint<2, 1>(
      "initial mass", gather_inputs<2>({scalar_block(first.initial_state()[6]), payload_}),
      [base](const auto* in, auto* g) { g[0] = in[0] - in[1] - base; }, {0.0}, {0.0}, {M});
  p.set_objective_scale(Tu * 1e-3);
}

template <class A, class C>
void AscentProgram<A, C>::add_restart_cutoffs(double margin_s) {
  // Each cut-off lies between the fixed phase boundaries of its stage around it (its
  // ignition or the program's start, timed jettisons, the burnout), `margin_s` (at most
  // a quarter of the gap) inside them.
  const std::vector<Stage>& stages = mission_.vehicle.stages;
  restart_cutoffs_.assign(stages.size(), {});
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const Stage& st = stages[k];
    std::vector<double> fixed;
    for (const ProgramBurn& b : burns_data_) {
      if (b.stage != static_cast<int>(k) + 1) continue;
      if (b.cutoff_begin < 0) fixed.push_back(b.begin_burn_s);
      if (b.cutoff_end < 0) fixed.push_back(b.end_burn_s);
    }
    for (std::size_t r = 0; r < st.restart_cutoff_s.size(); ++r) {
      const double c = st.restart_cutoff_s[r];
      double lo = -kInf, hi = kInf;
      for (double f : fixed) {
        if (f < c) lo = std::max(lo, f);
        if (f > c) hi = std::min(hi, f);
      }
      ASCENDO_CHECK(std::isfinite(lo) && std::isfinite(hi), "a restart cut-off outside its stage's burn");
      const double m = std::min(margin_s, 0.25 * (hi - lo));
      restart_cutoffs_[k].push_back(problem_.add_variables(
          "restart cut-off " + std::to_string(r + 1) + " of stage " + std::to_string(k + 1) + " (s)", {lo + m},
          {hi - m}, {std::max(1.0, c)}, {c}));
    }
  }
}

template <class A, class C>
void AscentProgram<A, C>::add_event_times(double margin_s, const AscentGuess& guess) {
  // Each lies between the fixed phase boundaries of its stage around it, `margin_s` (at
  // most a quarter of the gap) inside them; it starts where the guess's phases put it.
  const std::vector<JettisonTiming>& events = start_.event_jettisons;
  std::vector<double> from_guess(events.size(), 0.0);
  double clock = 0.0;  // burning seconds of the stage at the end of the burn before
  for (std::size_t k = 0; k < burns_data_.size(); ++k) {
    const ProgramBurn& b = burns_data_[k];
    const PhaseGuess& g = guess.phases.at(k);
    const double begin = b.event_begin >= 0 ? clock : b.begin_burn_s;
    clock = g.time_s.size() >= 2 ? begin + (g.time_s.back() - g.time_s.front()) : b.end_burn_s;
    if (b.event_end >= 0) from_guess[static_cast<std::size_t>(b.event_end)] = clock;
  }
  event_times_.clear();
  for (std::size_t i = 0; i < events.size(); ++i) {
    const JettisonTiming& e = events[i];
    double lo = -kInf, hi = kInf;
    for (const ProgramBurn& b : burns_data_) {
      if (b.stage != e.stage) continue;
      if (b.event_begin < 0 && b.begin_burn_s < e.after_ignition_s) lo = std::max(lo, b.begin_burn_s);
      if (b.event_end < 0 && b.end_burn_s > e.after_ignition_s) hi = std::min(hi, b.end_burn_s);
    }
    ASCENDO_CHECK(std::isfinite(lo) && std::isfinite(hi), "an event jettison outside its stage's burn");
    const double m = std::min(margin_s, 0.25 * (hi - lo));
    const std::string& name = mission_.vehicle.jettisons.at(static_cast<std::size_t>(e.jettison)).name;
    event_times_.push_back(problem_.add_variables(
        "jettison " + name + " (s after stage " + std::to_string(e.stage) + " ignition)", {lo + m}, {hi - m},
        {std::max(1.0, e.after_ignition_s)}, {std::clamp(from_guess[i], lo + m, hi - m)}));
  }
}

template <class A, class C>
void AscentProgram<A, C>::add_event_triggers() {
  // At the boundary (the state before the drop) the state meets the trigger as the
  // simulator measures it: the geodetic altitude, or q of the force model (the
  // optimiser's atmosphere, the air-relative velocity in the wind).
  const EarthModel earth = mission_.earth;
  const A atm = atmosphere_;
  const std::optional<WindProfile> wind = mission_.wind_copy();
  for (std::size_t k = 0; k < burns_data_.size(); ++k) {
    if (burns_data_[k].event_end < 0) continue;
    const JettisonTiming& e = start_.event_jettisons[static_cast<std::size_t>(burns_data_[k].event_end)];
    const Jettison& j = mission_.vehicle.jettisons.at(static_cast<std::size_t>(e.jettison));
    const double value = j.value;
    const VarBlock xf = problem_.phase(burns_[k]).final_state();
    // Nothing happens to the steering at a drop: the thrust direction is continuous
    // across the cut, as it is within the simulator's one phase there.
    const PhaseLayout& before = problem_.phase(burns_[k]);
    const VarBlock u_end = before.control(before.points() - 1), u_begin = problem_.phase(burns_.at(k + 1)).control(0);
    problem_.add_function_constraint<6, 3>(
        "thrust direction continuous across the drop of " + j.name,
        gather_inputs<6>({{u_end.offset, 3}, {u_begin.offset, 3}}),
        [](const auto* in, auto* g) {
          for (int i = 0; i < 3; ++i) g[i] = in[i] - in[3 + i];
        },
        {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
    if (j.trigger == Jettison::Trigger::kAltitude) {
      problem_.add_function_constraint<3, 1>(
          "jettison " + j.name + " at its altitude", gather_inputs<3>({{xf.offset, 3}}),
          [earth, value](const auto* in, auto* g) {
            using T = std::decay_t<decltype(in[0])>;
            g[0] = surface_height_m(earth, Vec3<T>(in[0], in[1], in[2])) - value;
          },
          {0.0}, {0.0}, {value});
      continue;
    }
    // q, or the free-molecular heat flux ½ρv³, as the simulator's trigger measures it.
    const bool heat = j.trigger == Jettison::Trigger::kHeatFluxBelow;
    const auto q_of = [earth, atm, wind, heat](const auto* x) {
      using T = std::decay_t<decltype(x[0])>;
      Vec7<T> xx;
      xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
      const AeroState<T> a = aero_state(earth, atm, xx, wind ? &*wind : nullptr);
      return heat ? free_molecular_heat_flux(a) : a.dynamic_pressure_pa;
    };
    const std::string what = heat ? "free-molecular heat flux" : "dynamic pressure";
    problem_.add_function_constraint<7, 1>(
        "jettison " + j.name + " at its " + what, gather_inputs<7>({{xf.offset, 7}}),
        [q_of, value](const auto* in, auto* g) { g[0] = q_of(in) - value; }, {0.0}, {0.0}, {value});
    // The simulator drops it where the value is crossed falling: it stays below over
    // the next burn phase, so the boundary is on the falling side of the peak.
    problem_.add_path_constraint<7, 3, 0, 1>(
        burns_.at(k + 1), what + " below the trigger of jettison " + j.name,
        [q_of](const auto&, const auto* x, const auto*, const auto*, auto* g) { g[0] = q_of(x); }, {-kInf}, {value},
        {value});
  }
}

template <class A, class C>
void AscentProgram<A, C>::link_after_burn(std::size_t k, int next_phase_index) {
  // −dropped(D) = −dropped + ṁ (D − D_nominal) for a burn that may cut off.
  const ProgramBurn& b = burns_data_[k];
  std::vector<double> jump(7, 0.0), per_second(7, 0.0);
  jump[6] = -b.dropped_kg;
  if (b.min_duration_s > 0.0) per_second[6] = b.mass_flow_kgps;
  const PhaseHandle<7, 0, 0> coast_next{next_phase_index};
  const PhaseHandle<7, 3, 0> burn_next{next_phase_index};
  // The next phase is a coast (no control) or a burn: link to the right handle type.
  if (problem_.phases().at(static_cast<std::size_t>(next_phase_index)).nu == 0)
    problem_.link_phases(burns_[k], coast_next, jump, per_second, b.nominal_duration_s);
  else
    problem_.link_phases(burns_[k], burn_next, jump, per_second, b.nominal_duration_s);
}

template <class A, class C>
void AscentProgram<A, C>::add_steering_cost(double weight) {
  if (!(std::isfinite(weight) && weight >= 0.0))
    throw InputError(mission_.source, "steering_cost_weight", "must be finite and not negative");
  if (weight == 0.0) return;
  const EarthModel earth = mission_.earth;
  const double v_ref = v_ref_;
  for (std::size_t k = 0; k < burns_.size(); ++k)
    problem_.add_lagrange_cost(burns_[k], "steering angle squared (burn " + std::to_string(k + 1) + ")",
                               [earth, weight, v_ref](const auto&, const auto* x, const auto* u, const auto*) {
                                 using T = std::decay_t<decltype(x[0])>;
                                 using std::sqrt;
                                 const Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
                                 Vec3<T> w = relative_velocity(earth, r, v);
                                 if (v_ref != 0.0) w += (v_ref / sqrt(r.squaredNorm())) * r;
                                 return weight * angle_squared(Vec3<T>(u[0], u[1], u[2]), w);
                               });
}

template <class A, class C>
void AscentProgram<A, C>::add_injection_target(const InjectionTarget& tg) {
  tg.validate(mission_.earth);
  const PhaseLayout& last = problem_.phase(burns_.back());
  const EarthModel earth = mission_.earth;
  const double gamma = tg.flight_angle_deg * kRadPerDeg;
  const double Lu = earth.radius_m, Vu = std::sqrt(earth.mu_m3ps2 / earth.radius_m);
  problem_.add_function_constraint<6, 3>(
      "injection radius, speed, flight angle", gather_inputs<6>({{last.final_state().offset, 6}}),
      [earth, tg, gamma](const auto* in, auto* g) {
        using T = std::decay_t<decltype(in[0])>;
        const T x[6] = {in[0], in[1], in[2], in[3], in[4], in[5]};
        const auto f = injection_functions<T>(earth, x, tg.frame);
        g[0] = f[0] - tg.radius_m;
        g[1] = f[1] - tg.speed_mps;
        g[2] = f[2] - gamma;
      },
      {0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}, {Lu, Vu, 1.0});
}

template <class A, class C>
void AscentProgram<A, C>::add_orbit_target(const OrbitTarget& target) {
  target.validate(mission_.earth);
  if (!options_.allow_yaw && (target.inclination_deg || target.raan_deg))
    throw InputError("orbit target", target.inclination_deg ? "inclination" : "raan",
                     "without yaw steering the orbit plane follows from the launch azimuth; "
                     "allow yaw to target the plane");
  add_orbit_target_rows(problem_, {problem_.phase(burns_.back()).final_state().offset, 6}, target, mission_.earth);
}

template <class A, class C>
void AscentProgram<A, C>::add_objective(AscentObjective objective) {
  switch (objective) {
    case AscentObjective::kMinimumSteering:
      return;
    case AscentObjective::kMaximumPayload:
      if (!options_.free_payload)
        throw InputError(mission_.source, "free_payload", "maximising the payload needs a free payload");
      problem_.add_function_cost<1>("payload (maximised)", {payload_[0]},
                                    [](const auto* in) { return -detail::kMassCostPerKg * in[0]; });
      return;
    case AscentObjective::kMaximumFinalMass:
      problem_.add_function_cost<1>("final mass (maximised)", {problem_.phase(burns_.back()).final_state()[6]},
                                    [](const auto* in) { return -detail::kMassCostPerKg * in[0]; });
      return;
  }
}

template <class A, class C>
void AscentProgram<A, C>::add_path_limits(const AscentPathLimits& lim) {
  lim.validate();
  const EarthModel earth = mission_.earth;
  const A atm = atmosphere_;
  const double v_ref = v_ref_;
  const std::optional<WindProfile> wind = mission_.wind_copy();
  // The steering reference of steering_reference(), captured by value; in a wind the
  // angle of attack is measured from the velocity relative to the air.
  const auto reference = [earth, atm, v_ref, wind](const auto* x) {
    using T = std::decay_t<decltype(x[0])>;
    using std::sqrt;
    const Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
    Vec3<T> w = relative_velocity(earth, r, v);
    if (wind) {
      Vec7<T> xx;
      xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
      w = aero_state(earth, atm, xx, &*wind).v_rel_eci;
    }
    if (v_ref != 0.0) w += (v_ref / sqrt(r.squaredNorm())) * r;
    return w;
  };
  const auto q_of = [earth, atm, wind](const auto* x) {
    using T = std::decay_t<decltype(x[0])>;
    Vec7<T> xx;
    xx << x[0], x[1], x[2], x[3], x[4], x[5], x[6];
    return aero_state(earth, atm, xx, wind ? &*wind : nullptr).dynamic_pressure_pa;
  };
  // q is a function of the state: bounded in the coasts too.
  for (std::size_t k = 0; k < burns_.size(); ++k)
    if (coast_before_[k] >= 0 && lim.max_dynamic_pressure_pa > 0.0)
      problem_.add_path_constraint<7, 0, 0, 1>(
          coasts_[static_cast<std::size_t>(coast_before_[k])],
          "dynamic pressure limit (coast before burn " + std::to_string(k + 1) + ")",
          [q_of](const auto&, const auto* x, const auto*, const auto*, auto* g) { g[0] = q_of(x); }, {0.0},
          {lim.max_dynamic_pressure_pa}, {lim.max_dynamic_pressure_pa});
  for (std::size_t k = 0; k < burns_.size(); ++k) {
    const auto h = burns_[k];
    const std::string n = " (burn " + std::to_string(k + 1) + ")";
    if (lim.max_dynamic_pressure_pa > 0.0)
      problem_.add_path_constraint<7, 3, 0, 1>(
          h, "dynamic pressure limit" + n,
          [q_of](const auto&, const auto* x, const auto*, const auto*, auto* g) { g[0] = q_of(x); }, {0.0},
          {lim.max_dynamic_pressure_pa}, {lim.max_dynamic_pressure_pa});
    if (lim.max_q_alpha_pa_rad > 0.0) {
      const double L = lim.max_q_alpha_pa_rad;
      problem_.add_path_constraint<7, 3, 0, 1>(
          h, "q-alpha limit" + n,
          [q_of, reference](const auto&, const auto* x, const auto* u, const auto*, auto* g) {
            using T = std::decay_t<decltype(x[0])>;
            const T q = q_of(x);
            g[0] = q * q * angle_squared(Vec3<T>(u[0], u[1], u[2]), reference(x));
          },
          {0.0}, {L * L}, {L * L});
    }
    if (lim.bounds_aoa_of_stage(burns_data_[k].stage)) {
      // cos ε >= w cos α_max − (1 − w), w = 1 − exp(−q/q_fade): the bound where there is
      // air, none in vacuum (AscentPathLimits).
      const double c = std::cos(lim.max_angle_of_attack_deg * kRadPerDeg);
      const double q_fade = lim.aoa_fade_q_pa;
      problem_.add_path_constraint<7, 3, 0, 1>(
          h, "angle-of-attack bound" + n,
          [reference, q_of, c, q_fade](const auto&, const auto* x, const auto* u, const auto*, auto* g) {
            using T = std::decay_t<decltype(x[0])>;
            using std::exp;
            using std::sqrt;
            const Vec3<T> w = reference(x), d(u[0], u[1], u[2]);
            const T cos_e = d.dot(w) / sqrt(d.squaredNorm() * w.squaredNorm());
            g[0] = q_fade > 0.0 ? cos_e + 1.0 - (1.0 + c) * (1.0 - exp(-q_of(x) / q_fade)) : cos_e - c;
          },
          {0.0}, {kInf}, {1.0});
    }
  }
  if (lim.max_pitch_rate_dps > 0.0) add_turn_rate_limit(lim.max_pitch_rate_dps * kRadPerDeg);
}

namespace detail {
/// |u_b − u_a|² − 4 sin²(R D Δτ / 2) over (u_a, u_b, D), the site's weight holding 1/Δτ.
struct TurnChord {
  double R;
  template <class T>
  void operator()(const T* in, const Site<7>& site, T* g) const {
    using std::sin;
    const T dx = in[3] - in[0], dy = in[4] - in[1], dz = in[5] - in[2];
    const T s = sin(0.5 * R * in[6] / site.weight);
    g[0] = dx * dx + dy * dy + dz * dz - 4.0 * s * s;
  }
};
}  // namespace detail

template <class A, class C>
void AscentProgram<A, C>::add_turn_rate_limit(double R) {
  // The chord between unit thrust directions Δt apart, |u_b − u_a|² <= 4 sin²(R Δt/2),
  // Δt = D Δτ of the phase whose spacing it is (Δτ = 1/(2N) on a uniform Hermite–Simpson
  // mesh; the site's weight holds 1/Δτ): inputs (u_a, u_b, D).
  // 1/Δτ between points j and j + 1 of a phase (exactly 2N on a uniform Hermite–Simpson mesh).
  const auto inverse_spacing = [](const PhaseLayout& L, int j) {
    if (L.mesh.empty() && !L.radau) return 2.0 * L.segments;
    return 1.0 / (L.tau(j + 1) - L.tau(j));
  };
  const auto site = [](const VarBlock& ua, const VarBlock& ub, int duration, double inverse) {
    Site<7> s;  // the thrust directions (a throttled burn's throttle follows them)
    s.input = gather_inputs<7>({{ua.offset, 3}, {ub.offset, 3}, scalar_block(duration)});
    s.weight = inverse;
    return s;
  };
  for (std::size_t k = 0; k < burns_.size(); ++k) {
    const PhaseLayout& L = problem_.phase(burns_[k]);
    std::vector<Site<7>> sites;
    for (int j = 0; j + 1 < L.points(); ++j)
      sites.push_back(site(L.control(j), L.control(j + 1), L.duration, inverse_spacing(L, j)));
    if (k > 0 && coast_before_[k] < 0) {
      // The same instant ends burn k − 1 and starts burn k: each side's control is held
      // within one spacing's turn of the other side's neighbour.
      const PhaseLayout& P = problem_.phase(burns_[k - 1]);
      sites.push_back(site(P.control(P.points() - 2), L.control(0), P.duration, inverse_spacing(P, P.points() - 2)));
      sites.push_back(site(P.control(P.points() - 1), L.control(1), L.duration, inverse_spacing(L, 0)));
    }
    const double chord = 2.0 * std::sin(0.5 * R * burns_data_[k].nominal_duration_s / (L.points() - 1));
    problem_.add_constraint(std::make_unique<SiteConstraint<7, 1, detail::TurnChord>>(
        "thrust turn rate limit (burn " + std::to_string(k + 1) + ")", detail::TurnChord{R}, std::move(sites),
        std::array<double, 1>{-kInf}, std::array<double, 1>{0.0}, std::array<double, 1>{chord * chord}));
  }
  // From the attitude the steering takes over at the start: the pitch kick's thrust
  // direction (the vertical after a rise without kick), the vertical on the pad when
  // steering from lift-off; none after a start with an initial speed and no attitude.
  const PitchProgram& pitch = mission_.pitch;
  const bool from_pad = options_.steer_from == SteerFrom::kLiftoff;
  if (!from_pad && pitch.initial_speed_mps > 0.0) return;
  const Vec3<double> r = start_.state.head<3>();
  Vec3<double> up, east, north;
  local_axes_eci(mission_.earth, r, up, east, north);
  Vec3<double> d0 = up;
  if (!from_pad && pitch.kick_duration_s > 0.0) {
    const double kick = pitch.kick_angle_deg * kRadPerDeg, az = mission_.azimuth_deg * kRadPerDeg;
    d0 = std::cos(kick) * up + std::sin(kick) * (std::sin(az) * east + std::cos(az) * north);
  }
  const PhaseLayout& first = problem_.phase(burns_.front());
  const double n2 = inverse_spacing(first, 0);
  const double chord = 2.0 * std::sin(0.5 * R * burns_data_.front().nominal_duration_s / n2);
  problem_.add_function_constraint<4, 1>(
      "thrust turn rate limit (from the attitude at the start)",
      gather_inputs<4>({{first.control(0).offset, 3}, scalar_block(first.duration)}),
      [R, n2, d0](const auto* in, auto* g) {
        using T = std::decay_t<decltype(in[0])>;
        using std::sin;
        const T dx = in[0] - d0(0), dy = in[1] - d0(1), dz = in[2] - d0(2);
        const T s = sin(0.5 * R * in[3] / n2);
        g[0] = dx * dx + dy * dy + dz * dz - 4.0 * s * s;
      },
      {-kInf}, {0.0}, {chord * chord});
}

template <class A, class C>
PathExtremes AscentProgram<A, C>::path_extremes(const SolveResult& result) const {
  PathExtremes e;
  std::size_t burn = 0;
  const WindProfile* wind = mission_.wind_model();
  for (const PhaseTrajectory& ph : result.phases) {
    PhaseExtremes p;
    p.coast = ph.is_coast();
    p.burn = static_cast<int>(burn) + 1;
    if (burn >= burns_data_.size()) break;
    p.stage = burns_data_[burn].stage;
    for (std::size_t j = 0; j < ph.time_s.size(); ++j) {
      const Eigen::VectorXd& x = ph.state[j];
      const Vec7<double> xx = x.head<7>();
      const AeroState<double> s = aero_state(mission_.earth, atmosphere_, xx, wind);
      double a = 0.0;
      if (!p.coast) {
        Vec3<double> w = steering_reference(x.data());
        if (wind) w += s.v_rel_eci - relative_velocity(mission_.earth, Vec3<double>(xx.head<3>()), Vec3<double>(xx.segment<3>(3)));
        a = std::sqrt(angle_squared(Vec3<double>(ph.control[j].head<3>()), w));
      }
      p.add(ph.time_s[j], s.dynamic_pressure_pa, a, UsualPathValues::kLoadedQ_pa);
    }
    e.phases.push_back(p);
    if (!p.coast) ++burn;
  }
  e.finish();
  return e;
}

template <class A, class C>
ProgramSolution AscentProgram<A, C>::read(const SolveResult& result) const {
  ProgramSolution out;
  const std::size_t stages = mission_.vehicle.stages.size();
  out.payload_kg = result.z.empty() ? mission_.vehicle.payload_kg : result.z[static_cast<std::size_t>(payload_[0])];
  out.coast_s.assign(stages, 0.0);
  if (!result.z.empty())
    for (std::size_t k = 0; k < burns_data_.size(); ++k)
      if (coast_before_[k] >= 0 && !burns_data_[k].restart)
        out.coast_s[static_cast<std::size_t>(burns_data_[k].stage - 1)] =
            result.z[static_cast<std::size_t>(problem_.phase(coasts_[static_cast<std::size_t>(coast_before_[k])]).duration)];
  // The restarts: the cut-off variables and the coasts before the restarted burns.
  out.restart_cutoff_s.assign(stages, {});
  out.restart_coast_s.assign(stages, {});
  for (std::size_t k = 0; k < stages; ++k)
    for (const VarBlock& v : restart_cutoffs_[k])
      out.restart_cutoff_s[k].push_back(result.z.empty() ? mission_.vehicle.stages[k].restart_cutoff_s.at(
                                                               out.restart_cutoff_s[k].size())
                                                         : result.z[static_cast<std::size_t>(v[0])]);
  for (std::size_t k = 0; k < burns_data_.size(); ++k) {
    if (!burns_data_[k].restart) continue;
    const std::size_t si = static_cast<std::size_t>(burns_data_[k].stage - 1);
    const int d = problem_.phase(coasts_[static_cast<std::size_t>(coast_before_[k])]).duration;
    out.restart_coast_s[si].push_back(result.z.empty() ? burns_data_[k].coast_max_s
                                                       : result.z[static_cast<std::size_t>(d)]);
  }
  // The free jettison boundaries: their stage's clock from the time variables, the
  // flight's time where the burn before them ends.
  out.event_jettisons = start_.event_jettisons;
  if (!result.z.empty())
    for (std::size_t i = 0; i < event_times_.size(); ++i)
      out.event_jettisons[i].after_ignition_s = result.z[static_cast<std::size_t>(event_times_[i][0])];
  if (result.phases.empty()) return out;
  for (std::size_t i = 0, burn = 0; i < result.phases.size(); ++i) {
    if (result.phases[i].is_coast()) continue;
    const int e = burns_data_.at(burn++).event_end;
    if (e >= 0) out.event_jettisons[static_cast<std::size_t>(e)].t_s = result.phases[i].end_time_s();
  }
  // The burn of each stage: its phases (several with boosters), from its ignition
  // (lift-off for stage 1, whose first phase starts at the program's start).
  out.stage_burn_s.assign(stages, 0.0);
  out.stage_burn_s[0] = start_.time_s;
  std::size_t burn = 0;
  for (const PhaseTrajectory& ph : result.phases) {
    if (ph.is_coast()) continue;
    out.stage_burn_s[static_cast<std::size_t>(burns_data_.at(burn++).stage - 1)] += ph.end_time_s() - ph.start_time_s();
  }
  out.last_burn_s = out.stage_burn_s.back();
  const Eigen::VectorXd& xf = result.phases.back().state.back();
  out.final_mass_kg = xf(6);
  out.orbit = elements_from_state(mission_.earth.mu_m3ps2, Vec3<double>(xf.head<3>()), Vec3<double>(xf.segment<3>(3)));
  out.path = path_extremes(result);
  return out;
}

}  // namespace ascendo::opt
