// Stage sizing (include/ascendo/vehicle/staging.hpp) against the closed-form optimum
// for equal stages, a brute-force minimisation for unequal stages, Tsiolkovsky on
// the sized masses, the envelope theorem for the multiplier, and the paper's tables.
#include "ascendo/vehicle/staging.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace {

using ascendo::InputError;
using ascendo::sized_stage;
using ascendo::StagedVehicle;
using ascendo::StageSpec;
using ascendo::StagingRequest;
using ascendo::StagingResult;

StagingRequest paper_request() {
  return StagingRequest{9700.0, 200.0, {{2160.0, 0.1}, {2160.0, 0.1}, {2160.0, 0.1}}};
}

// ln(m0_k / m0_{k+1}) of a stage that delivers dv: -ln lambda with
// lambda = (exp(-dv/ve) - sigma) / (1 - sigma); +inf where no finite mass does it.
double stage_log_growth(const StageSpec& st, double dv) {
  const double x = std::exp(-dv / st.exhaust_velocity_mps) - st.structural_ratio;
  if (!(x > 0.0)) return std::numeric_limits<double>::infinity();
  return -std::log(x / (1.0 - st.structural_ratio));
}

// Golden-section minimisation of a convex f on [a, b].
double golden_min(const std::function<double(double)>& f, double a, double b,
                  double* argmin) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = f(c), fd = f(d);
  while (b - a > 1e-9 * (1.0 + std::abs(a) + std::abs(b))) {
    if (fc < fd) {
      b = d; d = c; fd = fc; c = b - r * (b - a); fc = f(c);
    } else {
      a = c; c = d; fc = fd; d = a + r * (b - a); fd = f(d);
    }
  }
  *argmin = 0.5 * (a + b);
  return f(*argmin);
}

// Brute force: the minimum over Delta-V splits of ln(m0 / m_pay), by nested golden
// sections over dv_1 .. dv_{N-1} (dv_N takes the rest). The objective is a sum of
// convex functions of the dv_k on a simplex, so every nested minimum is convex too.
double brute_force_log_growth(const StagingRequest& req, std::size_t k, double remaining,
                              std::vector<double>* split) {
  const auto& st = req.stages;
  const std::size_t n = st.size();
  if (k + 1 == n) {
    (*split)[k] = remaining;
    return stage_log_growth(st[k], remaining);
  }
  double above_limit = 0.0;
  for (std::size_t j = k + 1; j < n; ++j)
    above_limit -= st[j].exhaust_velocity_mps * std::log(st[j].structural_ratio);
  const double own_limit = -st[k].exhaust_velocity_mps * std::log(st[k].structural_ratio);
  const double lo = std::max(0.0, remaining - above_limit);
  const double hi = std::min(own_limit, remaining);
  auto f = [&](double dv) {
    return stage_log_growth(st[k], dv) + brute_force_log_growth(req, k + 1, remaining - dv, split);
  };
  double best_dv = 0.0;
  golden_min(f, lo, hi, &best_dv);
  (*split)[k] = best_dv;
  return stage_log_growth(st[k], best_dv) +
         brute_force_log_growth(req, k + 1, remaining - best_dv, split);
}

// ---- equal stages: closed form ------------------------------------------------

TEST(Staging, EqualStagesMatchClosedForm) {
  struct Case { double dv, pay, ve, sigma; int n; };
  for (const Case c : {Case{9700.0, 200.0, 2160.0, 0.1, 3}, Case{3000.0, 1000.0, 3100.0, 0.07, 1},
                       Case{9300.0, 5000.0, 3300.0, 0.12, 2}, Case{11000.0, 50.0, 2900.0, 0.09, 5}}) {
    StagingRequest req{c.dv, c.pay, std::vector<StageSpec>(c.n, {c.ve, c.sigma})};
    const StagingResult r = ascendo::size_stages(req);
    const double lambda = (std::exp(-c.dv / (c.n * c.ve)) - c.sigma) / (1.0 - c.sigma);
    EXPECT_NEAR(r.liftoff_mass_kg / (c.pay / std::pow(lambda, c.n)), 1.0, 1e-12);
    double above = c.pay;
    for (int k = c.n - 1; k >= 0; --k) {
      const auto& s = r.stages[k];
      EXPECT_NEAR(s.payload_ratio / lambda, 1.0, 1e-12);
      EXPECT_NEAR(s.delta_v_mps / (c.dv / c.n), 1.0, 1e-12);
      EXPECT_NEAR(s.structure_kg / (s.structure_kg + s.propellant_kg), c.sigma, 1e-14);
      EXPECT_NEAR(s.total_kg, above / lambda, 1e-12 * s.total_kg);
      above = s.total_kg;
    }
  }
}

// ---- unequal stages: brute force ----------------------------------------------

TEST(Staging, UnequalStagesMatchBruteForceMinimisation) {
  const std::vector<StagingRequest> cases = {
      {7000.0, 500.0, {{2500.0, 0.08}, {3400.0, 0.12}}},
      {9700.0, 200.0, {{2160.0, 0.10}, {2400.0, 0.14}, {2900.0, 0.20}}},
      {9000.0, 1500.0, {{2650.0, 0.06}, {3050.0, 0.10}, {4400.0, 0.16}}},
      {10500.0, 100.0, {{2400.0, 0.07}, {2800.0, 0.09}, {3100.0, 0.12}, {3300.0, 0.18}}}};
  for (const StagingRequest& req : cases) {
    const StagingResult r = ascendo::size_stages(req);
    std::vector<double> split(req.stages.size());
    const double brute = req.payload_kg *
                         std::exp(brute_force_log_growth(req, 0, req.delta_v_mps, &split));
    // Same minimum, and the brute force cannot beat the Lagrange solution.
    EXPECT_NEAR(r.liftoff_mass_kg / brute, 1.0, 1e-8) << req.stages.size() << " stages";
    EXPECT_LE(r.liftoff_mass_kg, brute * (1.0 + 1e-13));
    // The Delta-V split: a minimum is flat, so golden sections locate its argument
    // only to ~sqrt(machine epsilon) = 1.5e-8 relative (observed: up to 1.2e-8).
    for (std::size_t k = 0; k < split.size(); ++k)
      EXPECT_NEAR(r.stages[k].delta_v_mps, split[k], 1e-7 * req.delta_v_mps) << "stage " << k + 1;
    // Unequal stages do get unequal splits (the test would pass vacuously otherwise).
    EXPECT_GT(std::abs(r.stages.front().delta_v_mps - r.stages.back().delta_v_mps), 10.0);
  }
}

// ---- Delta-V of the sized vehicle ---------------------------------------------

TEST(Staging, SizedVehicleDeliversTheRequestedDeltaV) {
  std::vector<StagingRequest> cases = {
      paper_request(),
      {9700.0, 200.0, {{2160.0, 0.10}, {2400.0, 0.14}, {2900.0, 0.20}}},
      {450.0, 10.0, {{3000.0, 0.05}}},
      {16000.0, 7.5, {{2500.0, 0.05}, {2700.0, 0.06}, {3000.0, 0.08}, {3400.0, 0.1},
                       {4400.0, 0.2}}}};
  // Near both ends of the feasible range: almost the limit (enormous masses) and
  // just above the floor where the weakest stage is almost empty.
  StagingRequest near_limit{0.0, 100.0, {{2500.0, 0.1}, {3300.0, 0.15}}};
  near_limit.delta_v_mps = near_limit.delta_v_limit_mps() * (1.0 - 1e-6);
  cases.push_back(near_limit);
  StagingRequest near_floor{0.0, 100.0, {{3000.0, 0.1}, {1000.0, 0.3}}};
  near_floor.delta_v_mps = near_floor.delta_v_floor_mps() * (1.0 + 1e-6);
  cases.push_back(near_floor);
  for (const StagingRequest& req : cases) {
    const StagingResult r = ascendo::size_stages(req);
    const ascendo::StackDeltaV dv = ascendo::delta_v_of(r.vehicle());
    EXPECT_NEAR(dv.delta_v_mps, req.delta_v_mps, 1e-9 * req.delta_v_mps);
    EXPECT_NEAR(r.delta_v_mps, req.delta_v_mps, 1e-9 * req.delta_v_mps);
    EXPECT_NEAR(dv.liftoff_mass_kg, r.liftoff_mass_kg, 1e-12 * r.liftoff_mass_kg);
    EXPECT_LT(r.iterations, 12);  // Newton from the right end converges fast
    for (const auto& s : r.stages) {
      EXPECT_GT(s.propellant_kg, 0.0);
      EXPECT_TRUE(std::isfinite(s.total_kg));
    }
  }
  // The almost-empty stage really is almost empty.
  const StagingResult r = ascendo::size_stages(near_floor);
  EXPECT_LT(r.stages[1].propellant_kg, 1e-3 * r.stages[0].propellant_kg);
}

TEST(Staging, LagrangeMultiplierIsTheLiftoffMassSensitivity) {
  // Envelope theorem: d ln(m0) / d(dV) = mu at the optimum.
  StagingRequest req{9000.0, 1500.0, {{2650.0, 0.06}, {3050.0, 0.10}, {4400.0, 0.16}}};
  const StagingResult r = ascendo::size_stages(req);
  const double h = 1.0;
  StagingRequest up = req, down = req;
  up.delta_v_mps += h;
  down.delta_v_mps -= h;
  const double fd = (std::log(ascendo::size_stages(up).liftoff_mass_kg) -
                     std::log(ascendo::size_stages(down).liftoff_mass_kg)) / (2.0 * h);
  EXPECT_NEAR(fd / r.lagrange_multiplier_spm, 1.0, 1e-6);
}

// ---- Tsiolkovsky and motor sizing on given masses ------------------------------

TEST(Staging, DeltaVOfGivenMasses) {
  // Two stages by hand: stage 2 burns 800 of 1100 kg, stage 1 burns 8000 of 11000 kg.
  const StagedVehicle v{100.0, {sized_stage("1", 8000.0, 1900.0, 2500.0), sized_stage("2", 800.0, 200.0, 3000.0)}};
  const ascendo::StackDeltaV dv = ascendo::delta_v_of(v);
  EXPECT_DOUBLE_EQ(dv.liftoff_mass_kg, 11000.0);
  EXPECT_DOUBLE_EQ(dv.stages[1].ignition_mass_kg, 1100.0);
  EXPECT_DOUBLE_EQ(dv.stages[1].burnout_mass_kg, 300.0);
  EXPECT_NEAR(dv.stages[0].delta_v_mps, 2500.0 * std::log(11000.0 / 3000.0), 1e-10);
  EXPECT_NEAR(dv.stages[1].delta_v_mps, 3000.0 * std::log(1100.0 / 300.0), 1e-10);
  EXPECT_NEAR(dv.delta_v_mps, dv.stages[0].delta_v_mps + dv.stages[1].delta_v_mps, 1e-10);
}

TEST(Staging, MotorSizingFromThrustToWeight) {
  const StagedVehicle v{100.0, {sized_stage("1", 8000.0, 1900.0, 2500.0), sized_stage("2", 800.0, 200.0, 3000.0)}};
  const ascendo::PropulsionSizing p = ascendo::size_propulsion(v, {1.4, 0.8}, 9.81);
  EXPECT_NEAR(p.stages[0].thrust_N, 1.4 * 9.81 * 11000.0, 1e-8);
  EXPECT_NEAR(p.stages[1].thrust_N, 0.8 * 9.81 * 1100.0, 1e-9);
  EXPECT_NEAR(p.stages[0].mdot_kgps, 1.4 * 9.81 * 11000.0 / 2500.0, 1e-11);
  EXPECT_NEAR(p.stages[1].burn_time_s, 800.0 / (0.8 * 9.81 * 1100.0 / 3000.0), 1e-10);
  // Total impulse of a constant-flow motor: T t_b = ve m_prop.
  EXPECT_NEAR(p.stages[0].thrust_N * p.stages[0].burn_time_s, 2500.0 * 8000.0, 1e-6);
  // The default g0 is standard gravity.
  const ascendo::PropulsionSizing q = ascendo::size_propulsion(v, {1.4, 0.8});
  EXPECT_NEAR(q.stages[0].thrust_N, 1.4 * 9.80665 * 11000.0, 1e-8);
}

// ---- the paper's Tables 1 and 2 -----------------------------------------------

// Table 1 as printed: propellant and structure of stages I-III (kg), payload 200 kg.
const StagedVehicle kTable1{200.0, {sized_stage("1", 50416.36, 5601.81, 2160.0),
                                    sized_stage("2", 7313.36, 812.60, 2160.0),
                                    sized_stage("3", 1060.87, 117.85, 2160.0)}};

TEST(StagingPaper, Table1MassesGive9508MpsNot9700) {
  const ascendo::StackDeltaV dv = ascendo::delta_v_of(kTable1);
  EXPECT_NEAR(dv.delta_v_mps, 9508.1, 0.05);
  // The printed "total" column transposes digits: the sums are 9504.68 and 65522.85.
  EXPECT_NEAR(dv.stages[2].ignition_mass_kg, 1378.72, 0.005);
  EXPECT_NEAR(dv.stages[1].ignition_mass_kg, 9504.68, 0.005);
  EXPECT_NEAR(dv.stages[0].ignition_mass_kg, 65522.85, 0.005);
  // At the stated 9.7 km/s and 2160 m/s the optimum is 17 % heavier.
  EXPECT_NEAR(ascendo::size_stages(paper_request()).liftoff_mass_kg, 76804.42, 0.01);
}

TEST(StagingPaper, Table1IsTheOptimumFor9500MpsWithIsp220sTimes981) {
  const double ve = 220.0 * 9.81;  // 2158.2 m/s, rounded to 2160 in the text
  const StagingResult r = ascendo::size_stages(
      StagingRequest{9500.0, 200.0, {{ve, 0.1}, {ve, 0.1}, {ve, 0.1}}});
  // The "total" column as printed, with the transposed digits of stages I and II
  // put back (65552.89 -> 65522.89, 9054.70 -> 9504.70). The table disagrees with
  // itself at 2e-5 (stage III: 1060.87 + 117.85 + 200 = 1378.72, printed 1378.75),
  // which bounds how closely any reproduction can match it.
  const double totals[3] = {65522.89, 9504.70, 1378.75};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(r.stages[k].propellant_kg / kTable1.stages[k].propellant_kg, 1.0, 1e-5);
    EXPECT_NEAR(r.stages[k].total_kg / totals[k], 1.0, 1e-5);
  }
}

TEST(StagingPaper, Table2ThrustsOfStagesOneAndTwoUseG0Of9p8) {
  const ascendo::PropulsionSizing p = ascendo::size_propulsion(kTable1, {1.3, 0.9, 1.1}, 9.8);
  EXPECT_NEAR(p.stages[0].thrust_N, 834761.0, 1.0);
  EXPECT_NEAR(p.stages[1].thrust_N, 83831.0, 1.0);
  EXPECT_NEAR(p.stages[0].mdot_kgps, 386.46, 0.01);  // printed 386.4 (truncated)
  EXPECT_NEAR(p.stages[1].mdot_kgps, 38.81, 0.01);   // printed 38.8
  EXPECT_NEAR(p.stages[0].burn_time_s, 130.46, 0.01);  // printed 130.4 (truncated)
  EXPECT_NEAR(p.stages[1].burn_time_s, 188.44, 0.01);  // printed 188.4
  // With standard gravity the stage-1 thrust would be 566 N higher.
  const ascendo::PropulsionSizing q = ascendo::size_propulsion(kTable1, {1.3, 0.9, 1.1});
  EXPECT_GT(q.stages[0].thrust_N - 834761.0, 500.0);
  // Stage 3 at T/W 1.1 gets 14863 N, not the printed 15271 N: that thrust is
  // 2160 m/s x 7.07 kg/s, the flow that burns 1060.87 kg in 150 s (T/W 1.13).
  EXPECT_NEAR(p.stages[2].thrust_N, 14862.6, 0.1);
  EXPECT_NEAR(2160.0 * kTable1.stages[2].propellant_kg / 150.0, 15271.0, 6.0);
}

// ---- rejections ----------------------------------------------------------------

// Runs f, expects an InputError whose key contains `key` and whose message contains
// every string in `contains`.
template <class F>
void expect_input_error(F f, const std::string& key, std::vector<std::string> contains) {
  try {
    f();
    ADD_FAILURE() << "no InputError for " << key;
  } catch (const InputError& e) {
    EXPECT_NE(e.key().find(key), std::string::npos) << e.what();
    contains.push_back(key);
    for (const std::string& s : contains)
      EXPECT_NE(std::string(e.what()).find(s), std::string::npos) << e.what() << " lacks " << s;
  }
}

TEST(StagingRejects, EveryInvalidRequest) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  auto size_with = [](StagingRequest req) { return [req] { ascendo::size_stages(req); }; };
  StagingRequest r = paper_request();

  r.stages.clear();
  expect_input_error(size_with(r), "stages", {"0"});

  for (double sigma : {0.0, 1.0, -0.2, 1.5, nan}) {
    r = paper_request();
    r.stages[1].structural_ratio = sigma;
    expect_input_error(size_with(r), "structural_ratio", {"stage 2"});
  }
  r = paper_request();
  r.stages[2].structural_ratio = 1.5;
  expect_input_error(size_with(r), "structural_ratio", {"stage 3", "1.5"});

  for (double ve : {0.0, -2160.0, nan, inf}) {
    r = paper_request();
    r.stages[0].exhaust_velocity_mps = ve;
    expect_input_error(size_with(r), "exhaust_velocity_mps", {"stage 1"});
  }
  for (double pay : {0.0, -1.0, nan, inf}) {
    r = paper_request();
    r.payload_kg = pay;
    expect_input_error(size_with(r), "payload_kg", {});
  }
  for (double dv : {0.0, -100.0, nan, inf}) {
    r = paper_request();
    r.delta_v_mps = dv;
    expect_input_error(size_with(r), "delta_v_mps", {});
  }
  // At and beyond the limit sum ve ln(1/sigma) = 3 x 2160 x ln 10 = 14920.75 m/s.
  for (double dv : {3.0 * 2160.0 * std::log(10.0), 15000.0}) {
    r = paper_request();
    r.delta_v_mps = dv;
    expect_input_error(size_with(r), "delta_v_mps", {"14920.75"});
  }
  // Below the floor of unequal stages the optimum would empty stage 2.
  r = StagingRequest{100.0, 100.0, {{3000.0, 0.1}, {1000.0, 0.3}}};
  expect_input_error(size_with(r), "delta_v_mps", {"100 m/s", "stage 2", "fewer stages"});
}

TEST(StagingRejects, InvalidMassesAndMotors) {
  auto dv_of = [](StagedVehicle v) { return [v] { ascendo::delta_v_of(v); }; };
  StagedVehicle v = kTable1;
  v.stages.clear();
  expect_input_error(dv_of(v), "stages", {"0"});
  v = kTable1;
  v.payload_kg = 0.0;
  expect_input_error(dv_of(v), "payload_kg", {});
  v = kTable1;
  v.stages[1].propellant_kg = -5.0;
  expect_input_error(dv_of(v), "propellant_kg", {"stage 2", "-5"});
  v = kTable1;
  v.stages[2].structure_kg = 0.0;
  expect_input_error(dv_of(v), "structure_kg", {"stage 3"});
  v = kTable1;
  v.stages[0].exhaust_velocity_mps = 0.0;
  expect_input_error(dv_of(v), "exhaust_velocity_mps", {"stage 1"});

  expect_input_error([] { ascendo::size_propulsion(kTable1, {1.3, 0.9}); },
                     "thrust_to_weight", {"3", "2"});
  expect_input_error([] { ascendo::size_propulsion(kTable1, {1.3, -0.9, 1.1}); },
                     "thrust_to_weight", {"stage 2", "-0.9"});
  expect_input_error([] { ascendo::size_propulsion(kTable1, {1.3, 0.9, 1.1}, 0.0); },
                     "g0_mps2", {"0"});
}

}  // namespace
