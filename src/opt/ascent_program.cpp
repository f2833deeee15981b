// The ascent program's non-template parts and its instantiations for the optimiser's
// smooth models (opt/ascent_program.hpp).
#include "ascendo/opt/ascent_program.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "ascendo/environment/exponential_atmosphere.hpp"
#include "ascendo/environment/smooth_atmosphere.hpp"
#include "ascendo/vehicle/smooth_cd.hpp"

namespace ascendo::opt {

const char* to_string(SteerFrom s) {
  switch (s) {
    case SteerFrom::kKick: return "kick";
    case SteerFrom::kLiftoff: return "liftoff";
  }
  return "unknown";
}

SteerFrom steer_from_string(const std::string& s, const std::string& file, const std::string& key) {
  if (s == "kick") return SteerFrom::kKick;
  if (s == "liftoff") return SteerFrom::kLiftoff;
  throw InputError(file, key, "expected kick or liftoff, got '" + s + "'");
}

void InjectionTarget::validate(const EarthModel& earth) const {
  const char* f = "injection target";
  if (!(std::isfinite(radius_m) && radius_m > earth.radius_m))
    throw InputError(f, "radius_m", "must lie above the surface (" + std::to_string(earth.radius_m) + " m)");
  if (!(std::isfinite(speed_mps) && speed_mps > 0.0)) throw InputError(f, "speed_mps", "must be positive");
  if (!(flight_angle_deg > 0.0 && flight_angle_deg < 180.0))
    throw InputError(f, "flight_angle_deg", "must lie in (0, 180) deg from the local vertical");
}

void ProgramOptions::validate(const Mission& mission) const {
  const char* f = "program options";
  const Vehicle& veh = mission.vehicle;
  const std::size_t n = veh.stages.size();
  if (segments_per_burn < kMinSegmentsPerBurn)
    throw InputError(f, "segments_per_burn", "must be at least " + std::to_string(kMinSegmentsPerBurn) + ", got " +
                                                 std::to_string(segments_per_burn));
  if (segments_per_burn > kMaxSegmentsPerBurn)
    throw InputError(f, "segments_per_burn", "must be at most " + std::to_string(kMaxSegmentsPerBurn) +
                                                 " (the NLP grows with the segments; 20 reproduce the paper), got " +
                                                 std::to_string(segments_per_burn));
  if (coast_segments < 1) throw InputError(f, "coast_segments", "at least one segment per coast");
  if (collocation == Collocation::kRadau && (radau_points < 1 || radau_points > kMaxRadauPoints))
    throw InputError(f, "radau_points", "must be 1 to " + std::to_string(kMaxRadauPoints) + ", got " +
                                            std::to_string(radau_points));
  if (collocation == Collocation::kRadau && segments_per_burn * radau_points > 2 * kMaxSegmentsPerBurn)
    throw InputError(f, "segments_per_burn",
                     "at most " + std::to_string(2 * kMaxSegmentsPerBurn) + " Radau points per burn (segments x "
                     "radau_points, as many as " + std::to_string(kMaxSegmentsPerBurn) +
                     " Hermite–Simpson segments hold), got " + std::to_string(segments_per_burn * radau_points));
  if (!(std::isfinite(payload_lower_kg) && std::isfinite(payload_upper_kg) && payload_lower_kg >= 0.0 &&
        payload_upper_kg >= payload_lower_kg))
    throw InputError(f, "payload_lower_kg", "payload bounds must be finite with 0 <= lower <= upper");
  if (!(std::isfinite(liftoff_reference_speed_mps) && liftoff_reference_speed_mps > 0.0))
    throw InputError(f, "liftoff_reference_speed_mps", "must be positive and finite");
  if (!coast_max_s.empty() && coast_max_s.size() != n)
    throw InputError(f, "coast_max_s", "one value per stage (" + std::to_string(n) + ")");
  for (std::size_t k = 0; k < coast_max_s.size(); ++k)
    if (!(std::isfinite(coast_max_s[k]) && coast_max_s[k] >= 0.0 && (k > 0 || coast_max_s[k] == 0.0)))
      throw InputError(f, "coast_max_s[" + std::to_string(k) + "]",
                       k == 0 ? "must be 0 (no coast before stage 1)" : "must be finite and not negative");
  if (!(std::isfinite(restart_coast_max_s) && restart_coast_max_s >= 0.0 && restart_coast_max_s <= 1e6))
    throw InputError(f, "restart_coast_max_s", "must lie in [0, 1e6] s (0: twice each restart's coast)");
  if (!cutoff_min_s.empty() && cutoff_min_s.size() != n)
    throw InputError(f, "cutoff_min_s", "one value per stage (" + std::to_string(n) + ")");
  for (std::size_t k = 0; k < cutoff_min_s.size(); ++k) {
    const double b = cutoff_min_s[k];
    const std::string key = "cutoff_min_s[" + std::to_string(k) + "]";
    if (!(std::isfinite(b) && b >= 0.0)) throw InputError(f, key, "must be finite and not negative");
    if (b == 0.0) continue;
    if (!veh.stages[k].restart_cutoff_s.empty())
      throw InputError(mission.source, "vehicle.stages[" + std::to_string(k) + "].restart_cutoff_s",
                       "an early cut-off needs a stage without restarts (its burns share the propellant to burnout)");
    for (const BoosterGroup& g : veh.boosters)
      if (g.stage == static_cast<int>(k) + 1)
        throw InputError(mission.source, "vehicle.boosters",
                         "an early cut-off needs a stage without boosters (stage " + std::to_string(k + 1) + ")");
    if (!(b < veh.stages[k].burn_time_s))
      throw InputError(f, key, "must lie in (0, " + std::to_string(veh.stages[k].burn_time_s) +
                                   " s), the stage's burn time");
  }
}

Vehicle with_timed_jettisons(const Vehicle& vehicle, const std::vector<JettisonTiming>& event_jettisons) {
  Vehicle v = vehicle;
  for (const JettisonTiming& e : event_jettisons) {
    Jettison& j = v.jettisons.at(static_cast<std::size_t>(e.jettison));
    j.trigger = Jettison::Trigger::kTime;
    j.stage = e.stage;
    j.value = e.after_ignition_s;
  }
  return v;
}

namespace {

std::string trigger_key(const Vehicle& veh, std::size_t e) {
  return "vehicle.jettison[" + std::to_string(e) + "]." + Jettison::key_of(veh.jettisons[e].trigger);
}

// Refuses an altitude- or pressure-triggered jettison the program cannot drop at a
// boundary of free time: none placed, before the start, or in a stage whose burn the
// program shapes otherwise (restarts, an early cut-off, a throttle it chooses).
void check_event_jettisons(const Mission& mission, const ProgramOptions& options, double start_time_s,
                           const std::vector<JettisonTiming>& event_jettisons) {
  const Vehicle& veh = mission.vehicle;
  for (std::size_t e = 0; e < veh.jettisons.size(); ++e) {
    if (veh.jettisons[e].trigger == Jettison::Trigger::kTime) continue;
    const std::string key = trigger_key(veh, e);
    const auto it = std::find_if(event_jettisons.begin(), event_jettisons.end(),
                                 [e](const JettisonTiming& t) { return t.jettison == static_cast<int>(e); });
    if (it == event_jettisons.end())
      throw InputError(mission.source, key,
                       "the optimiser drops this jettison where a guess flight met its trigger, and none was given "
                       "(ProgramStart::event_jettisons; start_with_guess finds it)");
    if (it->stage < 1 || it->stage > static_cast<int>(veh.stages.size()))
      throw InputError(mission.source, key, "placed in stage " + std::to_string(it->stage) + ", which the vehicle has not");
    const std::size_t si = static_cast<std::size_t>(it->stage - 1);
    const Stage& st = veh.stages[si];
    const std::string in_stage = "its trigger is met in the burn of stage " + std::to_string(it->stage) + ", ";
    const char* why = nullptr;
    if (!st.restart_cutoff_s.empty()) why = "which restarts (restart_cutoff_s)";
    if (st.throttleable()) why = "whose throttle the optimiser chooses (throttle_min, throttle_max)";
    if (options.cutoff_min_of(si) > 0.0) why = "which may cut off early (cutoff_min_s)";
    if (why)
      throw InputError(mission.source, key,
                       "the optimiser drops an altitude- or pressure-triggered jettison only within a burn of fixed "
                       "length and full or scheduled throttle: " + in_stage + why);
    if (!(it->after_ignition_s > (si == 0 ? start_time_s : 0.0) + Vehicle::kMinGapS &&
          it->after_ignition_s < st.burn_time_s - Vehicle::kMinGapS))
      throw InputError(mission.source, key,
                       in_stage + std::to_string(it->after_ignition_s) + " s after its ignition: the optimiser drops it "
                       "only within a burn it steers (after the start, " + std::to_string(start_time_s) +
                       " s, before the stage's burnout)");
  }
}

}  // namespace

std::vector<ProgramBurn> program_burns(const Mission& mission, const ProgramOptions& options, double start_time_s,
                                       const std::vector<JettisonTiming>& event_jettisons) {
  check_event_jettisons(mission, options, start_time_s, event_jettisons);
  // An altitude- or pressure-triggered jettison cuts the burn where the guess met it.
  const Vehicle timed = with_timed_jettisons(mission.vehicle, event_jettisons);
  const Vehicle& veh = timed;
  const std::vector<BurnPhase> phases = veh.burn_phases();
  // A throttle schedule runs on the clock of its stage's ignition, which must then be
  // a fixed time of the program: no free coast or early cut-off up to that stage.
  bool ignition_free = false;
  std::vector<double> ignition_s(veh.stages.size(), 0.0);
  for (std::size_t k = 0; k < veh.stages.size(); ++k) {
    if (k > 0) ignition_s[k] = ignition_s[k - 1] + veh.stages[k - 1].burn_time_s;
    ignition_free = ignition_free || options.coast_max_of(k) > 0.0;
    if (!veh.stages[k].throttle.empty() && (ignition_free || options.cutoff_min_of(k) > 0.0))
      throw InputError(mission.source, "vehicle.stages[" + std::to_string(k) + "].throttle",
                       "the optimiser flies a throttle schedule only on a stage whose ignition and burn time it does not "
                       "choose: no free coast before it or an earlier stage, no early cut-off of it or an earlier stage");
    ignition_free = ignition_free || options.cutoff_min_of(k) > 0.0 || !veh.stages[k].restart_cutoff_s.empty();
    if (veh.stages[k].throttleable()) {
      // A throttle the optimiser chooses: one phase of free duration (nothing else may
      // cut the stage's burn), and every later ignition is free.
      const std::string key = "vehicle.stages[" + std::to_string(k) + "].throttle_min";
      const char* why = nullptr;
      for (const BoosterGroup& g : veh.boosters)
        if (g.stage == static_cast<int>(k) + 1) why = "strap-on boosters burn beside it";
      for (const Jettison& e : veh.jettisons)
        if (e.trigger == Jettison::Trigger::kTime && e.stage == static_cast<int>(k) + 1)
          why = "a timed jettison falls within its burn";
      if (!veh.stages[k].restart_cutoff_s.empty()) why = "it restarts (restart_cutoff_s)";
      if (options.cutoff_min_of(k) > 0.0) why = "it may also cut off early (its burn already ends when the propellant is exhausted)";
      if (why)
        throw InputError(mission.source, key, std::string("the optimiser chooses the throttle of a stage burning in one phase: ") + why);
      ignition_free = true;
    }
  }
  std::vector<ProgramBurn> out;
  for (std::size_t j = 0; j < phases.size(); ++j) {
    const BurnPhase& bp = phases[j];
    ProgramBurn b;
    b.stage = bp.stage;
    b.thrust_N = bp.thrust_N;
    b.mass_flow_kgps = bp.mdot_kgps;
    b.engine = bp;
    b.ignition_time_s = ignition_s[static_cast<std::size_t>(bp.stage - 1)];
    b.nominal_duration_s = bp.duration_s() - (j == 0 ? start_time_s : 0.0);
    b.dropped_kg = j + 1 < phases.size() ? veh.dropped_after_kg(phases, j) : 0.0;
    b.starts_stage = j == 0 || phases[j - 1].stage != bp.stage;
    b.ends_stage = j + 1 == phases.size() || phases[j + 1].stage != bp.stage;
    const std::size_t si = static_cast<std::size_t>(bp.stage - 1);
    if (b.starts_stage && j > 0) b.coast_max_s = options.coast_max_of(si);
    const double cut = options.cutoff_min_of(si);
    if (cut > 0.0 && b.ends_stage) {
      // validate() refused stages with boosters: this burn is the whole stage.
      b.min_duration_s = cut - (j == 0 ? start_time_s : 0.0);
      if (!(b.min_duration_s > 0.0))
        throw InputError("program options", "cutoff_min_s[" + std::to_string(si) + "]",
                         "the shortest burn must end after the optimisation starts (t = " +
                             std::to_string(start_time_s) + " s)");
    }
    // A restart: a free coast before it; its boundaries at the stage's cut-offs are free.
    const Stage& st = veh.stages[si];
    b.begin_burn_s = j == 0 ? start_time_s : bp.begin_s;
    b.end_burn_s = bp.end_s;
    for (std::size_t r = 0; r < st.restart_cutoff_s.size(); ++r) {
      if (std::fabs(st.restart_cutoff_s[r] - bp.begin_s) <= Vehicle::kMergeS) b.cutoff_begin = static_cast<int>(r);
      if (std::fabs(st.restart_cutoff_s[r] - bp.end_s) <= Vehicle::kMergeS) b.cutoff_end = static_cast<int>(r);
    }
    // A boundary at an event jettison: its time is free (the trigger decides it).
    for (std::size_t i = 0; i < event_jettisons.size(); ++i) {
      const int e = event_jettisons[i].jettison;
      const auto drops = [e](const BurnPhase& p) { return std::count(p.jettisons.begin(), p.jettisons.end(), e) > 0; };
      if (drops(bp)) {
        if (b.ends_stage || bp.jettisons.size() > 1 || !bp.burns_out.empty())
          throw InputError(mission.source, trigger_key(mission.vehicle, static_cast<std::size_t>(e)),
                           "its trigger is met at another event of stage " + std::to_string(bp.stage) + " (" +
                               std::to_string(bp.end_s) + " s after ignition): the optimiser cannot place it there");
        b.event_end = static_cast<int>(i);
      }
      if (j > 0 && !b.starts_stage && drops(phases[j - 1])) b.event_begin = static_cast<int>(i);
    }
    if (bp.coast_before_s > 0.0) {
      b.restart = true;
      b.coast_max_s = options.restart_coast_max_s > 0.0 ? options.restart_coast_max_s : 2.0 * bp.coast_before_s;
    }
    if (!(b.nominal_duration_s > 0.0))
      throw InputError(mission.source, "start", "the optimisation must start within the first burn phase (before " +
                                                    std::to_string(bp.duration_s()) + " s)");
    if (st.throttleable()) {
      b.throttle_min = st.throttle_min;
      b.throttle_max = st.throttle_max;
      // What the schedule burnt before the start (stage 1 from the kick) is spent.
      b.propellant_kg = st.propellant_kg - (j == 0 ? st.propellant_burnt_kg(start_time_s) : 0.0);
    }
    out.push_back(b);
  }
  // Phases of a stage separated only by a throttle corner (nothing ignites, burns out
  // or is dropped there) share the segments of one burn, in proportion to duration.
  for (std::size_t first = 0; first < out.size();) {
    std::size_t last = first;
    while (last + 1 < out.size() && phases[last + 1].stage == phases[last].stage && phases[last].burns_out.empty() &&
           phases[last].jettisons.empty() && phases[last + 1].ignites.empty() &&
           phases[last + 1].coast_before_s == 0.0)
      ++last;
    double total = 0.0;
    for (std::size_t j = first; j <= last; ++j) total += out[j].nominal_duration_s;
    for (std::size_t j = first; j <= last; ++j) {
      const double share = options.segments_per_burn * out[j].nominal_duration_s / total;
      out[j].segments = std::max(ProgramOptions::kMinSegmentsPerBurn, static_cast<int>(std::lround(share)));
    }
    first = last + 1;
  }
  return out;
}

template class AscentProgram<SmoothAtmosphere, SmoothCd>;
template class AscentProgram<ExponentialAtmosphere, SmoothCd>;

}  // namespace ascendo::opt
