#pragma once
/// \file
/// Stage sizing of a serial multistage rocket: the paper's Section 4 (Eq. 15-22),
/// for any number of stages, each with its own exhaust velocity and structural ratio.
///
/// Notation (stage 1 burns first; k = 1..N):
///  - ve_k      exhaust velocity (the paper's beta_k = ve_k / ve_1, Eq. 20, is implied
///              by the per-stage ve_k; beta_k = 1 means all ve_k equal);
///  - sigma_k   structural ratio m_struct / (m_struct + m_prop) (Eq. 18);
///  - m0_k      ignition mass of stage k: the stage plus everything above it;
///              m0_{N+1} is the payload;
///  - lambda_k  payload ratio m0_{k+1} / m0_k (Eq. 17);
///  - R_k       mass ratio m0_k / (m0_k - m_prop_k) = 1 / (sigma_k + (1 - sigma_k) lambda_k).
///
/// Ideal Delta-V (Tsiolkovsky, stage by stage, Eq. 15-16):  dV = sum_k ve_k ln R_k.
///
/// Optimal staging minimises the lift-off mass m0_1 = m_pay / prod_k lambda_k subject
/// to the Delta-V. With x_k = ln R_k the objective ln(m0_1 / m_pay) =
/// sum_k [x_k + ln(1 - sigma_k) - ln(1 - sigma_k e^{x_k})] is strictly convex and the
/// constraint sum_k ve_k x_k = dV is linear, so the stationary point of the Lagrangian
/// is the unique minimum. Stationarity gives 1 / (1 - sigma_k R_k) = mu ve_k, i.e. with
/// s = 1/mu (a velocity):
///     R_k = (ve_k - s) / (sigma_k ve_k),
///     lambda_k = sigma_k s / ((1 - sigma_k)(ve_k - s)),
///     m_stage_k = m0_{k+1} ((1 - sigma_k) ve_k - s) / (sigma_k s),
/// and s is the root of g(s) = sum_k ve_k [ln(1 - s/ve_k) - ln sigma_k] - dV on
/// (0, min_k (1 - sigma_k) ve_k). g is strictly decreasing and concave there, so a
/// Newton iteration started at the right end of the bracket converges monotonically;
/// it is nevertheless safeguarded by bisection. mu = 1/s equals d ln(m0_1)/d(dV) at the
/// optimum (envelope theorem): the relative growth of lift-off mass per m/s.
///
/// Feasibility: dV must lie below sum_k ve_k ln(1/sigma_k) (where the lift-off mass
/// becomes infinite) and, when the stages differ, above the Delta-V at which the
/// optimum would leave the weakest stage (largest 1/((1 - sigma_k) ve_k)) empty; in
/// that case fewer stages do the job better and the request is rejected.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "ascendo/core/constants.hpp"
#include "ascendo/core/error.hpp"
#include "ascendo/core/numbers.hpp"
#include "ascendo/vehicle/vehicle.hpp"

namespace ascendo {

namespace staging_detail {

// Significant digits of the numbers in sizing messages: enough to show where a
// Delta-V "within rounding" of its limit differs from it.
constexpr int kMessageDigits = 10;

/// Key of a per-stage field, stages counted from 1 (the first to burn).
inline std::string stage_key(std::size_t index0, const char* field) {
  return "stage " + std::to_string(index0 + 1) + " " + field;
}

inline bool positive_finite(double x) { return std::isfinite(x) && x > 0.0; }

inline void require_positive(const char* where, const std::string& key, double x,
                             const char* unit) {
  if (!positive_finite(x)) {
    throw InputError(where, key,
                     "must be a positive finite number (" + std::string(unit) +
                         "), got " + number_text(x, kMessageDigits));
  }
}

}  // namespace staging_detail

/// What a stage to be sized is made of: its exhaust velocity and structural ratio.
struct StageSpec {
  double exhaust_velocity_mps = 0.0;  ///< ve_k = Isp_k g0, m/s
  double structural_ratio = 0.0;      ///< sigma_k = m_struct / (m_struct + m_prop)
};

/// What to size: the ideal Delta-V, the payload and, per stage, ve_k and sigma_k.
struct StagingRequest {
  double delta_v_mps = 0.0;  ///< ideal (Tsiolkovsky) Delta-V of the whole stack, m/s
  double payload_kg = 0.0;   ///< mass carried by the last stage, kg
  std::vector<StageSpec> stages; ///< stage 1 (first to burn) first

  /// sum_k ve_k ln(1/sigma_k): the Delta-V at which the lift-off mass becomes infinite.
  /// Meaningful only for stages that pass validation.
  double delta_v_limit_mps() const {
    double sum = 0.0;
    for (const StageSpec& st : stages) sum -= st.exhaust_velocity_mps * std::log(st.structural_ratio);
    return sum;
  }

  /// The Delta-V at or below which the N-stage optimum would give the weakest stage
  /// no propellant (0 when all (1 - sigma_k) ve_k are equal). Meaningful only for
  /// stages that pass validation.
  double delta_v_floor_mps() const {
    const double s0 = weakest_stage_speed_mps();
    double sum = 0.0;
    for (const StageSpec& st : stages) {
      const double ve = st.exhaust_velocity_mps;
      sum += ve * (std::log1p(-s0 / ve) - std::log(st.structural_ratio));
    }
    return std::max(sum, 0.0);
  }

  /// min_k (1 - sigma_k) ve_k: the right end of the bracket of s = 1/mu.
  double weakest_stage_speed_mps() const {
    double s0 = std::numeric_limits<double>::infinity();
    for (const StageSpec& st : stages)
      s0 = std::min(s0, (1.0 - st.structural_ratio) * st.exhaust_velocity_mps);
    return s0;
  }

  /// Throws ascendo::InputError (file "StagingRequest") naming the first bad field.
  void validate() const {
    using staging_detail::kMessageDigits;
    using staging_detail::stage_key;
    const char* where = "StagingRequest";
    if (stages.empty())
      throw InputError(where, "stages", "at least one stage is needed, got 0");
    for (std::size_t k = 0; k < stages.size(); ++k) {
      staging_detail::require_positive(where, stage_key(k, "exhaust_velocity_mps"),
                                       stages[k].exhaust_velocity_mps, "m/s");
      const double sigma = stages[k].structural_ratio;
      if (!(std::isfinite(sigma) && sigma > 0.0 && sigma < 1.0)) {
        throw InputError(where, stage_key(k, "structural_ratio"),
                         "must lie strictly between 0 and 1, got " + number_text(sigma, kMessageDigits));
      }
    }
    staging_detail::require_positive(where, "payload_kg", payload_kg, "kg");
    staging_detail::require_positive(where, "delta_v_mps", delta_v_mps, "m/s");
    const double limit = delta_v_limit_mps();
    if (!(delta_v_mps < limit)) {
      throw InputError(where, "delta_v_mps",
                       number_text(delta_v_mps, kMessageDigits) + " m/s is not below " +
                           number_text(limit, kMessageDigits) + " m/s = sum_k ve_k ln(1/sigma_k), the most these stages can "
                           "give with any lift-off mass");
    }
    const double floor = delta_v_floor_mps();
    if (!(delta_v_mps > floor)) {
      const double s0 = weakest_stage_speed_mps();
      std::size_t weak = 0;
      for (std::size_t k = 0; k < stages.size(); ++k)
        if ((1.0 - stages[k].structural_ratio) * stages[k].exhaust_velocity_mps == s0) weak = k;
      throw InputError(where, "delta_v_mps",
                       number_text(delta_v_mps, kMessageDigits) + " m/s is not above " +
                           number_text(floor, kMessageDigits) + " m/s, below which the optimum leaves stage " +
                           std::to_string(weak + 1) +
                           " without propellant: size the vehicle with fewer stages");
    }
  }
};

/// A stage given by what sizing reads (see StagedVehicle), the other fields at their
/// defaults.
inline Stage sized_stage(std::string name, double propellant_kg, double structure_kg, double exhaust_velocity_mps) {
  Stage s;
  s.name = std::move(name);
  s.propellant_kg = propellant_kg;
  s.structure_kg = structure_kg;
  s.exhaust_velocity_mps = exhaust_velocity_mps;
  return s;
}

/// A vehicle given by its masses: stage 1 (first to burn) first. Sizing reads each
/// stage's propellant, structure (everything of the stage that is not propellant)
/// and exhaust velocity; its burn time is what size_propulsion derives, not an input.
struct StagedVehicle {
  double payload_kg = 0.0;
  std::vector<Stage> stages;

  /// Throws ascendo::InputError (file "StagedVehicle") naming the first bad field.
  void validate() const {
    const char* where = "StagedVehicle";
    if (stages.empty())
      throw InputError(where, "stages", "at least one stage is needed, got 0");
    staging_detail::require_positive(where, "payload_kg", payload_kg, "kg");
    for (std::size_t k = 0; k < stages.size(); ++k) {
      using staging_detail::stage_key;
      staging_detail::require_positive(where, stage_key(k, "propellant_kg"),
                                       stages[k].propellant_kg, "kg");
      staging_detail::require_positive(where, stage_key(k, "structure_kg"),
                                       stages[k].structure_kg, "kg");
      staging_detail::require_positive(where, stage_key(k, "exhaust_velocity_mps"),
                                       stages[k].exhaust_velocity_mps, "m/s");
    }
  }

  /// Ignition mass of stage `index0` (0-based): that stage plus everything above it.
  double ignition_mass_kg(std::size_t index0) const {
    double m = payload_kg;
    for (std::size_t k = stages.size(); k-- > index0;)
      m += stages[k].propellant_kg + stages[k].structure_kg;
    return m;
  }
  double liftoff_mass_kg() const { return ignition_mass_kg(0); }
};

/// Ideal Delta-V of one stage of a stack.
struct StageDeltaV {
  double ignition_mass_kg = 0.0;  ///< m0_k
  double burnout_mass_kg = 0.0;   ///< m0_k - m_prop_k
  double delta_v_mps = 0.0;       ///< ve_k ln(m0_k / burnout)
};

/// Ideal Delta-V of a vehicle, stage by stage.
struct StackDeltaV {
  std::vector<StageDeltaV> stages;
  double liftoff_mass_kg = 0.0;
  double delta_v_mps = 0.0;  ///< sum over stages
};

/// Tsiolkovsky stage by stage (paper Eq. 15). Validates the vehicle first.
inline StackDeltaV delta_v_of(const StagedVehicle& vehicle) {
  vehicle.validate();
  StackDeltaV out;
  out.stages.resize(vehicle.stages.size());
  double above = vehicle.payload_kg;
  for (std::size_t k = vehicle.stages.size(); k-- > 0;) {
    const Stage& st = vehicle.stages[k];
    StageDeltaV& o = out.stages[k];
    o.burnout_mass_kg = above + st.structure_kg;
    o.ignition_mass_kg = o.burnout_mass_kg + st.propellant_kg;
    o.delta_v_mps = st.exhaust_velocity_mps * std::log1p(st.propellant_kg / o.burnout_mass_kg);
    above = o.ignition_mass_kg;
  }
  out.liftoff_mass_kg = above;
  for (const StageDeltaV& o : out.stages) out.delta_v_mps += o.delta_v_mps;
  return out;
}

/// One stage of an optimal staging: its given ve_k and sigma_k and the sized masses.
struct StageSizing {
  double exhaust_velocity_mps = 0.0;
  double structural_ratio = 0.0;
  double propellant_kg = 0.0;
  double structure_kg = 0.0;
  double total_kg = 0.0;       ///< ignition mass: the stage plus everything above it
  double payload_ratio = 0.0;  ///< lambda_k = (mass above) / total_kg (paper Eq. 17)
  double mass_ratio = 0.0;     ///< R_k = total_kg / (total_kg - propellant_kg)
  double delta_v_mps = 0.0;    ///< ve_k ln R_k, from the masses
};

/// The optimum and how it was found.
struct StagingResult {
  std::vector<StageSizing> stages;
  double payload_kg = 0.0;
  double liftoff_mass_kg = 0.0;
  double requested_delta_v_mps = 0.0;
  double delta_v_mps = 0.0;  ///< Tsiolkovsky on the sized masses (equals the request)
  /// mu = 1/s, s/m: d ln(liftoff_mass) / d(delta_v) at the optimum.
  double lagrange_multiplier_spm = 0.0;
  int iterations = 0;        ///< root-finder iterations (Newton steps and bisections)
  double residual_mps = 0.0; ///< g(s) at the returned root

  /// The sized masses as a StagedVehicle (for delta_v_of, size_propulsion).
  StagedVehicle vehicle() const {
    StagedVehicle v;
    v.payload_kg = payload_kg;
    for (std::size_t k = 0; k < stages.size(); ++k) {
      const StageSizing& st = stages[k];
      v.stages.push_back(sized_stage(std::to_string(k + 1), st.propellant_kg, st.structure_kg, st.exhaust_velocity_mps));
    }
    return v;
  }
};

/// Stage masses that minimise the lift-off mass for the requested ideal Delta-V.
/// Throws ascendo::InputError for an invalid or infeasible request.
inline StagingResult size_stages(const StagingRequest& request) {
  request.validate();
  const std::vector<StageSpec>& st = request.stages;
  const double dv = request.delta_v_mps;

  // g(s) and g'(s); g(0) = limit - dv > 0, g(s0) = floor - dv < 0 (validated).
  auto g = [&](double s) {
    double sum = 0.0;
    for (const auto& x : st)
      sum += x.exhaust_velocity_mps * (std::log1p(-s / x.exhaust_velocity_mps) -
                                       std::log(x.structural_ratio));
    return sum - dv;
  };
  auto dg = [&](double s) {
    double sum = 0.0;
    for (const auto& x : st) sum -= 1.0 / (1.0 - s / x.exhaust_velocity_mps);
    return sum;
  };

  double lo = 0.0;                                  // g > 0
  double hi = request.weakest_stage_speed_mps();    // g < 0
  double s = hi;
  double gs = g(s);
  int iterations = 0;
  constexpr int kMaxIterations = 200;
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  // g is a sum of terms of size ve_k |ln sigma_k| and dv: below a few ulps of that
  // sum its value is rounding noise.
  const double g_noise = 16.0 * kEps * (dv + request.delta_v_limit_mps());
  for (; iterations < kMaxIterations; ++iterations) {
    if (std::abs(gs) <= g_noise) break;
    if (gs > 0.0) lo = s; else hi = s;
    double next = s - gs / dg(s);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // safeguard: bisect
    const bool tiny_step = std::abs(next - s) <= 4.0 * kEps * s;
    s = next;
    gs = g(s);
    if (tiny_step || hi - lo <= 4.0 * kEps * hi) {
      ++iterations;
      break;
    }
  }
  ASCENDO_CHECK(iterations < kMaxIterations && s > 0.0,
                "size_stages: Lagrange-multiplier root find did not converge");

  StagingResult out;
  out.payload_kg = request.payload_kg;
  out.requested_delta_v_mps = dv;
  out.lagrange_multiplier_spm = 1.0 / s;
  out.iterations = iterations;
  out.residual_mps = gs;
  out.stages.resize(st.size());
  double above = request.payload_kg;
  for (std::size_t k = st.size(); k-- > 0;) {
    const double ve = st[k].exhaust_velocity_mps;
    const double sigma = st[k].structural_ratio;
    const double stage_kg = above * ((1.0 - sigma) * ve - s) / (sigma * s);
    if (!(stage_kg > 0.0)) {  // only within rounding of the floor
      throw InputError("StagingRequest", "delta_v_mps",
                       number_text(dv, staging_detail::kMessageDigits) + " m/s is within rounding of " +
                           number_text(request.delta_v_floor_mps(), staging_detail::kMessageDigits) +
                           " m/s, below which the optimum leaves stage " +
                           std::to_string(k + 1) +
                           " without propellant: size the vehicle with fewer stages");
    }
    StageSizing& o = out.stages[k];
    o.exhaust_velocity_mps = ve;
    o.structural_ratio = sigma;
    o.propellant_kg = (1.0 - sigma) * stage_kg;
    o.structure_kg = sigma * stage_kg;
    o.total_kg = above + stage_kg;
    o.payload_ratio = above / o.total_kg;
    above = o.total_kg;
  }
  out.liftoff_mass_kg = above;
  if (!std::isfinite(out.liftoff_mass_kg)) {
    throw InputError("StagingRequest", "delta_v_mps",
                     number_text(dv, staging_detail::kMessageDigits) + " m/s is so close to the limit " +
                         number_text(request.delta_v_limit_mps(), staging_detail::kMessageDigits) +
                         " m/s that the lift-off mass overflows");
  }
  const StackDeltaV check = delta_v_of(out.vehicle());
  for (std::size_t k = 0; k < st.size(); ++k) {
    const StageDeltaV& c = check.stages[k];
    out.stages[k].mass_ratio = c.ignition_mass_kg / c.burnout_mass_kg;
    out.stages[k].delta_v_mps = c.delta_v_mps;
  }
  out.delta_v_mps = check.delta_v_mps;
  return out;
}

/// Thrust, mass flow and burn time of a stage from its thrust-to-weight ratio at
/// ignition (weight of the stage plus everything above it, at g0).
struct StagePropulsion {
  double thrust_to_weight = 0.0;
  double ignition_mass_kg = 0.0;
  double thrust_N = 0.0;     ///< T = (T/W) g0 m0_k
  double mdot_kgps = 0.0;    ///< T / ve_k (constant mass flow, no pressure thrust)
  double burn_time_s = 0.0;  ///< m_prop_k / mdot
};

/// The motors of a whole vehicle, stage by stage.
struct PropulsionSizing {
  std::vector<StagePropulsion> stages;
  double g0_mps2 = kG0_mps2;
};

/// Sizes the motors of `vehicle` for the given T/W per stage (one value per stage).
/// Throws ascendo::InputError (file "size_propulsion") for bad input: a T/W that is
/// not positive and finite, a first-stage (lift-off) T/W not above 1, or derived
/// thrust, mass flow or burn time that is not positive and finite.
inline PropulsionSizing size_propulsion(const StagedVehicle& vehicle,
                                        const std::vector<double>& thrust_to_weight,
                                        double g0_mps2 = kG0_mps2) {
  vehicle.validate();
  const char* where = "size_propulsion";
  staging_detail::require_positive(where, "g0_mps2", g0_mps2, "m/s^2");
  if (thrust_to_weight.size() != vehicle.stages.size()) {
    throw InputError(where, "thrust_to_weight",
                     "needs one value per stage (" + std::to_string(vehicle.stages.size()) +
                         "), got " + std::to_string(thrust_to_weight.size()));
  }
  PropulsionSizing out;
  out.g0_mps2 = g0_mps2;
  out.stages.resize(vehicle.stages.size());
  for (std::size_t k = 0; k < vehicle.stages.size(); ++k) {
    const std::string key = staging_detail::stage_key(k, "thrust_to_weight");
    staging_detail::require_positive(where, key, thrust_to_weight[k], "dimensionless");
    // The first stage lifts the whole vehicle off the pad: its thrust must exceed
    // the lift-off weight (upper stages ignite in flight and may have T/W < 1).
    if (k == 0 && !(thrust_to_weight[0] > 1.0))
      throw InputError(where, key,
                       "the lift-off thrust-to-weight ratio must exceed 1, got " +
                           number_text(thrust_to_weight[0], staging_detail::kMessageDigits) + ": the vehicle would not leave the pad");
    StagePropulsion& o = out.stages[k];
    o.thrust_to_weight = thrust_to_weight[k];
    o.ignition_mass_kg = vehicle.ignition_mass_kg(k);
    o.thrust_N = o.thrust_to_weight * g0_mps2 * o.ignition_mass_kg;
    o.mdot_kgps = o.thrust_N / vehicle.stages[k].exhaust_velocity_mps;
    o.burn_time_s = vehicle.stages[k].propellant_kg / o.mdot_kgps;
    if (!(staging_detail::positive_finite(o.thrust_N) && staging_detail::positive_finite(o.mdot_kgps) &&
          staging_detail::positive_finite(o.burn_time_s)))
      throw InputError(where, key,
                       "gives a thrust of " + number_text(o.thrust_N, staging_detail::kMessageDigits) + " N, a mass flow of " +
                           number_text(o.mdot_kgps, staging_detail::kMessageDigits) + " kg/s and a burn of " +
                           number_text(o.burn_time_s, staging_detail::kMessageDigits) + " s: not all positive and finite");
  }
  return out;
}

}  // namespace ascendo
