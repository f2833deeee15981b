// The optimiser fed and checked by the forward simulator (opt/from_simulation.hpp).
#include "ascendo/opt/from_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>
#include <variant>

#include "ascendo/core/angles.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/fit/fit_key.hpp"

namespace ascendo::opt {
namespace {

Eigen::VectorXd relative_direction(const EarthModel& earth, const Vec7<double>& x) {
  const Vec3<double> r = x.head<3>();
  const Vec3<double> v_rel = relative_velocity(earth, r, Vec3<double>(x.segment<3>(3)));
  const double n = v_rel.norm();
  return n > 0.0 ? Eigen::VectorXd(v_rel / n) : Eigen::VectorXd(r.normalized());
}

void check_representable(const Mission& m) {
  if (m.vehicle.aero.cl != 0.0)
    throw InputError(m.source, "vehicle.cl", "the optimiser's vehicle has no lift; CL must be 0");
  if (m.staging.separation_offset_s != 0.0)
    throw InputError(m.source, "staging.separation_offset_s",
                     "the optimiser flies back-to-back burns; the offset must be 0");
}

// Where the simulator hands the thrust direction to a steering law: the end of the
// kick, of the vertical rise if there is no kick, or lift-off (the paper's start
// with a small initial speed and flight angle) if there is neither.
const FlightEvent* handover(const Mission& m, const SimulationResult& r) {
  if (m.pitch.kick_duration_s > 0.0) return r.find(EventKind::kEndOfKick);
  if (m.pitch.rise_duration_s > 0.0) return r.find(EventKind::kEndOfRise);
  return r.find(EventKind::kLiftoff);
}

}  // namespace

AscentSetup ascent_setup_from_simulation(const Mission& mission, const SimOptions& sim,
                                         const AscentTarget& target, int segments_per_burn,
                                         double sample_step_s) {
  check_representable(mission);
  if (segments_per_burn < 1)
    throw InputError(mission.source, "segments", "at least one segment per burn, got " +
                                                     std::to_string(segments_per_burn));
  if (!(sample_step_s > 0.0))
    throw InputError(mission.source, "sample_step_s", "must be positive");
  SimOptions o = sim;
  o.output_step_s = sample_step_s;
  o.propagate_stages = false;
  const SimulationResult gt = simulate(mission, o);

  AscentSetup out;
  AscentSpec& s = out.spec;
  s.earth = mission.earth;
  // One burn per interval of constant thrust (Vehicle::burn_phases), with the mass
  // dropped at its end: burnt-out boosters, and the stage's structure after its last
  // interval (not after the last stage's).
  const Vehicle& veh = mission.vehicle;
  const std::vector<BurnPhase> phases = veh.burn_phases();
  s.stages.clear();
  s.burn_stage.clear();
  for (std::size_t j = 0; j < phases.size(); ++j) {
    const BurnPhase& bp = phases[j];
    double drop = veh.dropped_after_kg(phases, j);
    // The last stage's structure is never dropped, but the spec carries it (as
    // AscentStage::structure_kg of the last burn, like a serial rocket's).
    if (j + 1 == phases.size()) drop += veh.stages.back().structure_kg;
    s.stages.push_back({bp.mdot_kgps * bp.duration_s(), drop, bp.duration_s(), bp.exhaust_velocity_mps()});
    s.burn_stage.push_back(bp.stage);
  }
  s.payload_kg = mission.vehicle.payload_kg;
  s.launch_azimuth_deg = mission.azimuth_deg;
  s.reference_area_m2 = mission.vehicle.aero.reference_area_m2;
  s.target = target;
  s.default_segments = segments_per_burn;

  const std::size_t n = mission.vehicle.stages.size();
  const std::size_t nb = phases.size();
  const FlightEvent* kick = handover(mission, gt);
  if (!kick || !gt.injection || gt.find(EventKind::kBurnout, 0, static_cast<int>(n)) == nullptr ||
      gt.burns.size() != nb)
    throw InputError(mission.source, "vehicle",
                     "the gravity turn does not reach the end of the last burn: " + gt.termination);
  if (!(kick->at.t_s < gt.burns.front().end.t_s))
    throw InputError(mission.source, "pitch_program",
                     "the vertical rise and kick must end within the first burn phase (before " +
                         std::to_string(gt.burns.front().end.t_s) + " s, the first booster event)");
  // The no-yaw constraint needs the vertical plane of the relative velocity.
  if (!(kick->at.speed_mps > 0.0 && kick->at.flight_angle_deg > 1e-6))
    throw InputError(mission.source, "pitch_program",
                     "the vehicle climbs vertically where the optimisation starts (end of the "
                     "pitch kick): the steering plane is undefined; give a kick or an initial "
                     "flight angle");
  out.guess_injection = *gt.injection;
  s.start_time_s = kick->at.t_s;
  s.start_state = kick->at.x_eci;

  const auto& samples = gt.bodies.front().samples;
  for (std::size_t k = 0; k < nb; ++k) {
    const BurnRecord& br = gt.burns[k];
    const FlightPoint& first = k == 0 ? kick->at : br.begin;
    const FlightPoint& last = br.end;
    PhaseGuess pg;
    auto push = [&](const FlightPoint& p) {
      pg.time_s.push_back(p.t_s);
      pg.state.push_back(p.x_eci);
      pg.control.push_back(relative_direction(mission.earth, p.x_eci));
    };
    push(first);
    const double eps = 1e-9 * std::max(1.0, last.t_s);
    for (const FlightPoint& p : samples)
      if (p.t_s > first.t_s + eps && p.t_s < last.t_s - eps) push(p);
    push(last);
    out.guess.phases.push_back(std::move(pg));
    // A coast before this burn (StagingPlan::coast_before_s of its stage): from the
    // previous separation to this ignition, without control.
    const int sn = br.stage;
    if (k > 0 && s.starts_stage(k) && mission.staging.coast_before(static_cast<std::size_t>(sn - 1)) > 0.0) {
      const FlightEvent* sep = gt.find(EventKind::kSeparation, 0, sn - 1);
      ASCENDO_CHECK(sep, "a simulated coast without the separation before it");
      PhaseGuess cg;
      auto push_coast = [&](const FlightPoint& p) {
        cg.time_s.push_back(p.t_s);
        cg.state.push_back(p.x_eci);
        cg.control.push_back(Eigen::VectorXd(0));
      };
      push_coast(sep->at);
      for (const FlightPoint& p : samples)
        if (p.t_s > sep->at.t_s + eps && p.t_s < first.t_s - eps) push_coast(p);
      push_coast(first);
      out.guess.coasts.resize(nb);
      out.guess.coasts[k] = std::move(cg);
    }
  }
  s.validate();
  return out;
}

namespace {

// A constant Cd as the optimiser's smooth model: a clamped cubic spline whose six
// coefficients all equal `cd` is that constant exactly (the B-spline basis sums to
// one), with flat ends.
SmoothCd constant_cd(double cd, const std::string& source) {
  return SmoothCd(CubicBSpline({0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}, std::vector<double>(6, cd), source), source);
}

// The fit in `dir` whose recorded content hash is `hash` and whose kind is `kind`:
// `preferred` (the name `ascendo fit` gives it) first, then every other *.json file
// of the directory in name order. Empty when none matches; `seen` collects what the
// preferred file was fitted to, for the message.
std::string find_fit(const std::filesystem::path& dir, const std::string& preferred, const std::string& kind,
                     const std::string& hash, std::string& seen) {
  namespace fs = std::filesystem;
  std::error_code ec;
  // A preferred file that exists is read whatever it is: the reader refuses a FIFO,
  // a directory or a device by name, without blocking.
  if (fs::exists(preferred, ec)) {
    try {
      const FitSource src = read_fit_source(preferred);
      if (src.kind == kind && src.content_hash == hash) return preferred;
      seen = preferred + " was fitted to " + src.source + " (" +
             (src.content_hash.empty() ? std::string("no content hash recorded") : src.content_hash) + ")";
    } catch (const InputError& e) {
      seen = e.what();  // not a usable fit file: say why, and look at the others
    }
  }
  std::vector<std::string> others;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    std::error_code file_ec;  // a file that cannot be stat'ed is skipped, the scan goes on
    if (it->path().extension() == ".json" && it->path().string() != preferred && it->is_regular_file(file_ec))
      others.push_back(it->path().string());
  }
  std::sort(others.begin(), others.end());
  for (const std::string& f : others) {
    try {
      const FitSource src = read_fit_source(f);
      if (src.kind == kind && src.content_hash == hash) return f;
    } catch (const InputError&) {
      // not a fit file: not a candidate
    }
  }
  return {};
}

}  // namespace

OptimiserModels load_optimiser_models(const Mission& mission, const std::string& fits_dir) {
  namespace fs = std::filesystem;

  OptimiserModels m;
  const fs::path dir(fits_dir);
  const auto refit = [&](const std::string& key, const std::string& what, const std::string& hash,
                         const std::string& seen, const std::string& command) {
    throw InputError(mission.source, key,
                     "no fit in " + fits_dir + " was made from " + what + " (content hash " + hash + ")" +
                         (seen.empty() ? "" : "; " + seen) + ": the optimiser uses a fit only of the model it "
                         "replaces; run `" + command + " --out " + fits_dir + "` (or pass --fits DIR)");
  };

  if (const auto* smooth = std::get_if<SmoothAtmosphere>(&mission.atmosphere)) {
    // models.atmosphere_fit: already C2, the optimiser flies the case's own fit.
    m.atmosphere = *smooth;
    m.atmosphere_file = smooth->source();
  } else {
    const std::string name = atmosphere_name(mission.atmosphere);
    const std::string hash = atmosphere_content_hash(mission.atmosphere);
    std::string seen;
    m.atmosphere_file = find_fit(dir, (dir / ("atmosphere_" + name + ".json")).string(), "atmosphere", hash, seen);
    if (m.atmosphere_file.empty())
      refit("models.atmosphere", "the case's atmosphere '" + name + "'", hash, seen, "ascendo fit --density " + name);
    m.atmosphere = SmoothAtmosphere::from_json(m.atmosphere_file);
  }

  const AeroModel& aero = mission.vehicle.aero;
  if (const auto* smooth = std::get_if<SmoothCd>(&aero.cd_model)) {
    // vehicle.cd_fit: already a C2 model, the optimiser flies the mission's own Cd.
    m.cd = *smooth;
    m.cd_file = smooth->source();
    return m;
  }
  const auto* table = std::get_if<CdTable>(&aero.cd_model);
  if (!table)
    throw InputError(mission.source, "vehicle.cd_table",
                     "the optimiser needs a Cd table with a smooth fit, or a smooth Cd");
  const std::vector<double>& cd = table->cd();
  if (std::all_of(cd.begin(), cd.end(), [&](double c) { return c == cd.front(); })) {
    // A constant Cd (vehicle.cd_constant, or a table of one value) needs no fit.
    m.cd_file = "constant Cd " + std::to_string(cd.front()) + " (" + table->source() + ")";
    m.cd = constant_cd(cd.front(), m.cd_file);
    return m;
  }
  // `ascendo fit` names the fit of TABLE.csv TABLE.json; any fit of the same nodes will do.
  const std::string hash = cd_table_content_hash(*table);
  std::string seen;
  m.cd_file = find_fit(dir, (dir / (fs::path(table->source()).stem().string() + ".json")).string(), "cd_mach",
                       hash, seen);
  if (m.cd_file.empty())
    refit("vehicle.cd_table", "the Cd table " + table->source(), hash, seen, "ascendo fit --cd " + table->source());
  m.cd = SmoothCd::from_json(m.cd_file);
  return m;
}

AscentSolution solve_ascent_smooth(const AscentSpec& spec, const OptimiserModels& models,
                                   const AscentGuess& guess, const SolverOptions& options) {
  return solve_ascent(spec, models.atmosphere, models.cd, guess, options);
}

Vec7<double> resimulate_rk4_smooth(const AscentSpec& spec, const OptimiserModels& models,
                                   const SolveResult& result, double dt) {
  return resimulate_rk4(spec, models.atmosphere, models.cd, result, dt);
}

CollocationSteering::CollocationSteering(std::vector<PhaseTrajectory> phases)
    : phases_(std::move(phases)) {
  for (const PhaseTrajectory& p : phases_)
    ASCENDO_CHECK(!p.time_s.empty() && p.control.size() == p.time_s.size(),
                  "CollocationSteering: a phase without controls");
}

Vec3<double> CollocationSteering::direction(double t_s, const Vec7<double>&, int phase) const {
  ASCENDO_CHECK(phase >= 1 && phase <= static_cast<int>(phases_.size()),
                "CollocationSteering: no collocation phase for this burn phase");
  const Eigen::VectorXd u = phases_[static_cast<std::size_t>(phase - 1)].control_at(t_s);
  const Vec3<double> d = u.head<3>();
  const double n = d.norm();
  ASCENDO_CHECK(n > 0.0, "CollocationSteering: zero control");
  return d / n;
}

Resimulation resimulate(const Mission& mission, const SimOptions& sim, const SolveResult& result) {
  check_representable(mission);  // the burn phases below assume the optimiser's staging
  // The burns steer; coast phases (no control) are flown by the mission's
  // StagingPlan::coast_before_s.
  std::vector<PhaseTrajectory> burns;
  for (const PhaseTrajectory& ph : result.phases)
    if (!ph.is_coast()) burns.push_back(ph);
  const std::size_t nb = mission.vehicle.burn_phases().size();
  if (burns.size() != nb)
    throw InputError(mission.source, "vehicle.stages",
                     "the solution has " + std::to_string(burns.size()) +
                         " burns, the mission " + std::to_string(nb) + " burn phases");
  const CollocationSteering law(std::move(burns));
  Resimulation out;
  out.simulation = simulate(mission, sim, law);
  if (!out.simulation.injection || !out.simulation.orbit)
    throw VerificationError("the CVODE re-flight of the solution has no injection (status reflight_mismatch): " +
                            out.simulation.termination);
  out.injection = *out.simulation.injection;
  out.orbit = *out.simulation.orbit;
  return out;
}

FlightPoint collocation_injection(const Mission& mission, const SolveResult& result) {
  ASCENDO_CHECK(!result.phases.empty(), "collocation_injection: a result without phases");
  const PhaseTrajectory& last = result.phases.back();
  return describe_state(mission, last.end_time_s(), Vec7<double>(last.state.back().head<7>()));
}

SteeringAngles steering_angles(const EarthModel& earth, const Vec7<double>& x_eci,
                               const Vec3<double>& u) {
  const Vec3<double> r = x_eci.head<3>();
  const Vec3<double> up = r.normalized();
  const Vec3<double> east = Vec3<double>(0.0, 0.0, 1.0).cross(up).normalized();
  const Vec3<double> north = up.cross(east);
  const Vec3<double> d = u.normalized();
  SteeringAngles a;
  a.pitch_deg = rad_to_deg(std::atan2(d.cross(up).norm(), d.dot(up)));
  a.yaw_deg = rad_to_deg(wrap_two_pi(std::atan2(d.dot(east), d.dot(north))));
  const Vec3<double> v_rel = relative_velocity(earth, r, Vec3<double>(x_eci.segment<3>(3)));
  a.angle_of_attack_deg = rad_to_deg(std::atan2(d.cross(v_rel).norm(), d.dot(v_rel)));
  return a;
}

}  // namespace ascendo::opt
