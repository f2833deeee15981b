// The paper's optimal ascent as an AscentProgram built from the embedded case:
// solves from the gravity-turn guess, meets the Table 3 injection state, and an
// independent RK4 re-integration of the optimal control (tests/opt/rk4_reference.hpp)
// lands on the same state; the program accepts user path constraints.
#include <gtest/gtest.h>

#include <algorithm>
#include <bitset>
#include <cmath>
#include <cstdio>
#include <type_traits>
#include <vector>

#include "ascendo/opt/nlp.hpp"
#include "ascent_fixture.hpp"
#include "rk4_reference.hpp"

namespace {

using namespace ascendo::opt;
using ascendo::ExponentialAtmosphere;
using ascent_fixture::BumpCd;
using ascent_fixture::PaperSetup;
using ascent_fixture::Program;

void print_injection(const char* what, const InjectionState& s) {
  std::printf("%-22s r = %.4f km, V = %.4f m/s, flight angle = %.5f deg\n", what,
              s.radius_m / 1e3, s.speed_mps, s.flight_angle_deg);
}

TEST(OptAscent, GuessIsAGravityTurnNearTheTarget) {
  const PaperSetup c = ascent_fixture::paper_setup(20);
  ASSERT_EQ(c.guess.phases.size(), 3u);
  const auto& last = c.guess.phases.back();
  const InjectionState s =
      injection_state(c.mission.earth, last.state.back(), VelocityFrameKind::kInertial);
  print_injection("gravity-turn guess:", s);
  EXPECT_GT(s.radius_m, c.mission.earth.radius_m + 100e3);
  // A gravity turn: the thrust follows the Earth-relative velocity at every sample.
  for (const auto& ph : c.guess.phases)
    for (std::size_t k = 0; k < ph.time_s.size(); ++k) {
      const ascendo::Vec3<double> r = ph.state[k].head<3>(), v = ph.state[k].segment<3>(3);
      const ascendo::Vec3<double> u = ph.control[k];
      EXPECT_LT(angle_squared(u, ascendo::relative_velocity(c.mission.earth, r, v)), 1e-20);
    }
  // The mass at injection is the payload plus the third-stage structure.
  EXPECT_NEAR(last.state.back()(6), 200.0 + 117.85, 1e-6);
}

/// The paper problem on the fixture's models and the guess perturbed by up to 0.1 %
/// per variable (canonical units), so that no derivative sits at a special point.
struct PerturbedProblem {
  Program ap;
  explicit PerturbedProblem(int segments) : ap(ascent_fixture::paper_program(ascent_fixture::paper_setup(segments))) {}
  std::vector<double> point(const Nlp& nlp) const {
    std::vector<double> z(nlp.num_variables());
    nlp.starting_point(z.data());
    for (std::size_t k = 0; k < z.size(); ++k) z[k] *= 1.0 + 1e-3 * std::sin(1.0 + k);
    return z;
  }
};

// The Jacobian of the whole paper problem (defects through the full ascent
// dynamics, path and terminal constraints) against central differences of the
// constraints at a perturbed guess.
TEST(OptAscent, JacobianMatchesCentralDifferences) {
  const PerturbedProblem pp(20);
  Nlp nlp(pp.ap.problem(), true);  // the structural pattern (the dense one: below)
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> z = pp.point(nlp);
  std::vector<double> jv(nlp.jacobian_rows().size());
  ASSERT_TRUE(nlp.jacobian(z.data(), jv.data()));
  std::vector<double> dense(static_cast<std::size_t>(n) * m, 0.0);
  for (std::size_t k = 0; k < jv.size(); ++k)
    dense[static_cast<std::size_t>(nlp.jacobian_rows()[k]) * n + nlp.jacobian_cols()[k]] += jv[k];
  std::vector<double> gp(m), gm(m);
  double worst = 0.0;
  for (int col = 0; col < n; ++col) {
    const double e = 1e-7 * std::max(1.0, std::fabs(z[col]));
    std::vector<double> zp = z, zm = z;
    zp[col] += e;
    zm[col] -= e;
    ASSERT_TRUE(nlp.constraints(zp.data(), gp.data()));
    ASSERT_TRUE(nlp.constraints(zm.data(), gm.data()));
    for (int r = 0; r < m; ++r) {
      const std::size_t at = static_cast<std::size_t>(r) * n + col;
      const double fd = (gp[r] - gm[r]) / (zp[col] - zm[col]);
      worst = std::max(worst, std::fabs(dense[at] - fd) / (1.0 + std::fabs(fd)));
    }
  }
  std::printf("ascent Jacobian vs central differences: worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

// The exact Hessian of the Lagrangian of the whole paper problem (forward-over-
// reverse through the ascent dynamics, the path constraints, the steering cost and
// the terminal constraints) against central differences of its gradient
// σ∇f + Jᵀλ, at a perturbed guess with multipliers of both signs.
TEST(OptAscent, LagrangianHessianMatchesCentralDifferences) {
  const PerturbedProblem pp(6);
  Nlp nlp(pp.ap.problem(), true);  // the structural pattern (the dense one: below)
  const int n = nlp.num_variables(), m = nlp.num_constraints();
  std::vector<double> z = pp.point(nlp), lambda(m);
  for (int r = 0; r < m; ++r) lambda[r] = std::cos(0.7 * r + 0.2);
  const double sigma = 0.9;
  const std::size_t nnz_j = nlp.jacobian_rows().size();
  const auto lagrangian_gradient = [&](const std::vector<double>& zz) {
    std::vector<double> g(n), jj(nnz_j);
    EXPECT_TRUE(nlp.gradient(zz.data(), g.data()));
    EXPECT_TRUE(nlp.jacobian(zz.data(), jj.data()));
    for (double& v : g) v *= sigma;
    for (std::size_t k = 0; k < nnz_j; ++k) g[nlp.jacobian_cols()[k]] += lambda[nlp.jacobian_rows()[k]] * jj[k];
    return g;
  };
  std::vector<double> hv(nlp.hessian_rows().size());
  ASSERT_TRUE(nlp.hessian(z.data(), sigma, lambda.data(), hv.data()));
  std::vector<double> H(static_cast<std::size_t>(n) * n, 0.0);
  for (std::size_t k = 0; k < hv.size(); ++k) {
    const int r = nlp.hessian_rows()[k], col = nlp.hessian_cols()[k];
    ASSERT_GE(r, col);
    H[static_cast<std::size_t>(r) * n + col] += hv[k];
    if (r != col) H[static_cast<std::size_t>(col) * n + r] += hv[k];
  }
  double worst = 0.0, largest = 0.0;
  for (int col = 0; col < n; ++col) {
    // Central differences lose O(e²) (measured: 1.5e-2, 1.5e-4, 1.5e-6 at
    // e = 1e-5, 1e-6, 1e-7, the exact Hessian fixed), so e = 1e-7.
    const double e = 1e-7 * std::max(1.0, std::fabs(z[col]));
    std::vector<double> zp = z, zm = z;
    zp[col] += e;
    zm[col] -= e;
    const auto a = lagrangian_gradient(zp), b = lagrangian_gradient(zm);
    for (int r = 0; r < n; ++r) {
      const double fd = (a[r] - b[r]) / (zp[col] - zm[col]);
      const double h = H[static_cast<std::size_t>(r) * n + col];
      worst = std::max(worst, std::fabs(h - fd) / (1.0 + std::fabs(fd)));
      largest = std::max(largest, std::fabs(h));
    }
  }
  std::printf("ascent Lagrangian Hessian vs central differences: worst relative error %.2e "
              "(largest entry %.2e)\n", worst, largest);
  EXPECT_GT(largest, 1.0);
  EXPECT_LT(worst, 1e-5);
}

// The structural sparsity of the burn dynamics (Structural scalars) against the
// physics: position rates read only the velocity, the mass rate nothing (a constant
// flow), the acceleration every state and control but not the time (still air, no
// throttle schedule); and it covers every derivative that Dual and Hyper find
// non-zero at a state in flight.
TEST(OptAscent, BurnDynamicsSparsityIsThePhysicalOne) {
  const PaperSetup c = ascent_fixture::paper_setup(6);
  using Burn = BurnDynamics<ExponentialAtmosphere, BumpCd>;
  Burn burn;
  burn.earth = c.mission.earth;
  burn.atmosphere = c.atmosphere;
  burn.aero.reference_area_m2 = 1.2;
  burn.thrust_N = 1.9e5;
  burn.mass_flow_kgps = 70.0;
  constexpr int NA = 1 + 7 + 3;  // (t, r, v, m, u)
  const auto& x = c.guess.phases.front().state.at(3);
  const auto& u = c.guess.phases.front().control.at(3);
  double y[NA] = {c.start.time_s + 3.0};
  for (int i = 0; i < 7; ++i) y[1 + i] = x(i);
  for (int i = 0; i < 3; ++i) y[8 + i] = u(i);
  LocalSparsity<NA, 7> s;
  add_structural_sparsity<NA, 7>(
      y, [&](const Structural<NA>* in, Structural<NA>* out) { burn(in[0], in + 1, in + 8, in, out); }, s);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.jacobian[i], std::bitset<NA>().set(4 + i)) << "position rate " << i;
    EXPECT_FALSE(s.jacobian[i].test(7)) << "d(position rate)/d(mass) must be a structural zero";
    EXPECT_TRUE(s.jacobian[3 + i].test(7) && s.jacobian[3 + i].test(8 + i) && s.jacobian[3 + i].test(1 + i));
    EXPECT_FALSE(s.jacobian[3 + i].test(0)) << "acceleration " << i << " reads no time";
  }
  EXPECT_TRUE(s.jacobian[6].none()) << "constant mass flow";
  EXPECT_TRUE(s.hessian[0].none()) << "no second derivative involves the time";
  // Dual and Hyper at the same point: every non-zero lies inside the pattern.
  Dual<NA> yd[NA], fd[7];
  Hyper<NA> yh[NA], fh[7];
  for (int a = 0; a < NA; ++a) {
    yd[a] = Dual<NA>::variable(y[a], a);
    yh[a] = Hyper<NA>::variable(y[a], a);
  }
  burn(yd[0], yd + 1, yd + 8, yd, fd);
  burn(yh[0], yh + 1, yh + 8, yh, fh);
  int jac_nonzeros = 0, hess_nonzeros = 0;
  for (int i = 0; i < 7; ++i)
    for (int a = 0; a < NA; ++a) {
      if (fd[i].v(a) != 0.0) {
        ++jac_nonzeros;
        EXPECT_TRUE(s.jacobian[i].test(a)) << "row " << i << " input " << a;
      }
      for (int b = 0; b <= a; ++b)
        if (fh[i].hessian(a, b) != 0.0) {
          ++hess_nonzeros;
          EXPECT_TRUE(s.hessian[a].test(b) && s.hessian[b].test(a)) << "row " << i << " (" << a << ", " << b << ")";
        }
    }
  int listed = 0;
  for (int i = 0; i < 7; ++i) listed += static_cast<int>(s.jacobian[i].count());
  std::printf("burn dynamics: %d structural Jacobian entries of %d (Dual non-zeros %d), %d Hyper "
              "second-derivative non-zeros\n", listed, 7 * NA, jac_nonzeros, hess_nonzeros);
  EXPECT_EQ(listed, jac_nonzeros);  // smooth dynamics: no structural entry is zero by chance
}

// The structural sparsity of the whole paper problem against its dense blocks: the
// Nlp lists fewer entries, every one inside the dense pattern, and the Jacobian and
// the Hessian of the Lagrangian scattered into full matrices are the same numbers
// at a perturbed guess (a dense entry left out is exactly zero).
TEST(OptAscent, StructuralSparsityEqualsTheDenseBlocks) {
  const PerturbedProblem pp(6);
  const auto scatter = [](const Nlp& nlp, const std::vector<int>& rows, const std::vector<int>& cols,
                          const std::vector<double>& v, int nrows, bool symmetric) {
    const int n = nlp.num_variables();
    std::vector<double> full(static_cast<std::size_t>(nrows) * n, 0.0);
    for (std::size_t k = 0; k < v.size(); ++k) {
      full[static_cast<std::size_t>(rows[k]) * n + cols[k]] += v[k];
      if (symmetric && rows[k] != cols[k]) full[static_cast<std::size_t>(cols[k]) * n + rows[k]] += v[k];
    }
    return full;
  };
  struct Eval {
    std::size_t jac_nnz, hess_nnz;
    std::vector<double> J, H;
  };
  // One Nlp at a time: building one derives the pieces' structure anew.
  const auto evaluate = [&](bool structural) {
    Nlp nlp(pp.ap.problem(), structural);
    const int n = nlp.num_variables(), m = nlp.num_constraints();
    std::vector<double> z = pp.point(nlp), lambda(m);
    for (int r = 0; r < m; ++r) lambda[r] = std::cos(0.7 * r + 0.2);
    std::vector<double> jv(nlp.jacobian_rows().size()), hv(nlp.hessian_rows().size());
    EXPECT_TRUE(nlp.jacobian(z.data(), jv.data()));
    EXPECT_TRUE(nlp.hessian(z.data(), 0.9, lambda.data(), hv.data()));
    return Eval{jv.size(), hv.size(), scatter(nlp, nlp.jacobian_rows(), nlp.jacobian_cols(), jv, m, false),
                scatter(nlp, nlp.hessian_rows(), nlp.hessian_cols(), hv, n, true)};
  };
  const Eval dense = evaluate(false), sparse = evaluate(true);
  std::printf("paper problem, 6 segments: Jacobian %zu -> %zu entries, Hessian %zu -> %zu\n",
              dense.jac_nnz, sparse.jac_nnz, dense.hess_nnz, sparse.hess_nnz);
  EXPECT_LT(sparse.jac_nnz, dense.jac_nnz * 3 / 4);
  // The Hessian shrinks less: a burn point's acceleration couples r, v, m and u.
  EXPECT_LT(sparse.hess_nnz, dense.hess_nnz * 9 / 10);
  const auto worst = [](const std::vector<double>& a, const std::vector<double>& b) {
    double w = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) w = std::max(w, std::fabs(a[k] - b[k]) / (1.0 + std::fabs(a[k])));
    return w;
  };
  ASSERT_EQ(dense.J.size(), sparse.J.size());
  ASSERT_EQ(dense.H.size(), sparse.H.size());
  EXPECT_LT(worst(dense.J, sparse.J), 1e-14);
  EXPECT_LT(worst(dense.H, sparse.H), 1e-14);
}

TEST(OptAscent, SolvesAndResimulationMatches) {
  const InjectionTarget target = ascent_fixture::paper_target();
  double prev_dr = 0.0;
  for (int segments : {10, 20}) {
    const PaperSetup c = ascent_fixture::paper_setup(segments);
    Program ap = ascent_fixture::paper_program(c, target);
    const SolveResult r = solve(ap.problem());
    std::printf("segments %d: %s\n", segments, r.brief_report().c_str());
    ASSERT_EQ(r.status, SolveStatus::kSolved) << r.brief_report() << " " << r.worst_constraint;
    const InjectionState col = injection_state(c.mission.earth, r.phases.back().state.back(), target.frame);
    EXPECT_NEAR(col.radius_m, target.radius_m, 1e-3);
    EXPECT_NEAR(col.speed_mps, target.speed_mps, 1e-5);
    EXPECT_NEAR(col.flight_angle_deg, target.flight_angle_deg, 1e-6);
    const Eigen::VectorXd xs = rk4_reference::resimulate_rk4(c.mission, c.atmosphere, BumpCd{}, ap.burn_data(), r, 0.05);
    const InjectionState sim = injection_state(c.mission.earth, xs, target.frame);
    print_injection("collocation:", col);
    print_injection("RK4 re-simulation:", sim);
    const double dr = std::fabs(sim.radius_m - col.radius_m);
    const double dv = std::fabs(sim.speed_mps - col.speed_mps);
    const double dg = std::fabs(sim.flight_angle_deg - col.flight_angle_deg);
    std::printf("  |dr| = %.4f m, |dV| = %.5f m/s, |dgamma| = %.6f deg, cost %.6e\n", dr, dv, dg,
                r.objective);
    EXPECT_LT(dr, 500.0);
    EXPECT_LT(dv, 0.5);
    EXPECT_LT(dg, 0.02);
    if (prev_dr > 0.0) {
      // Hermite–Simpson states converge as h^4: halving h divides the gap by ~16.
      EXPECT_LT(dr, prev_dr / 8.0) << "re-simulation does not converge with the mesh";
    }
    prev_dr = dr;
  }
}

double max_dynamic_pressure(const SolveResult& r, const ExponentialAtmosphere& atm,
                            const ascendo::EarthModel& earth) {
  double q = 0.0;
  for (const auto& ph : r.phases)
    for (const auto& x : ph.state) {
      const ascendo::Vec3<double> rr = x.head<3>(), v = x.segment<3>(3);
      const double vr = ascendo::relative_velocity(earth, rr, v).norm();
      q = std::max(q, 0.5 * atm.at(rr.norm() - earth.radius_m).density_kgpm3 * vr * vr);
    }
  return q;
}

// The user's extension, added to the program's problem through its burn handles:
// q = ½ ρ |v_rel|² <= q_limit on the first burn.
void add_user_q_limit(Program& program, double q_limit) {
  const ascendo::EarthModel earth = program.earth();
  const ExponentialAtmosphere atm = program.atmosphere();
  program.problem().add_path_constraint<7, 3, 0, 1>(
      program.burns().front(), "dynamic pressure limit",
      [atm, earth](const auto&, const auto* x, const auto*, const auto*, auto* g) {
        using T = std::decay_t<decltype(x[0])>;
        using std::sqrt;
        const ascendo::Vec3<T> r(x[0], x[1], x[2]), v(x[3], x[4], x[5]);
        const T h = sqrt(r.squaredNorm()) - earth.radius_m;
        g[0] = 0.5 * atm.at(h).density_kgpm3 * ascendo::relative_velocity(earth, r, v).squaredNorm();
      },
      {-kInf}, {q_limit}, {1e4});
}

TEST(OptAscent, UserDynamicPressureLimitIsHonoured) {
  const PaperSetup c = ascent_fixture::paper_setup(12);
  const ExponentialAtmosphere atm = c.atmosphere;
  Program free_ap = ascent_fixture::paper_program(c);
  const SolveResult free_r = solve(free_ap.problem());
  ASSERT_TRUE(free_r.solved()) << free_r.brief_report();
  const double q_free = max_dynamic_pressure(free_r, atm, c.mission.earth);

  // The user's limit: 95 % of the free ascent's maximum.
  const double q_limit = 0.95 * q_free;
  Program ap = ascent_fixture::paper_program(c);
  add_user_q_limit(ap, q_limit);
  const SolveResult r = solve(ap.problem());
  std::printf("q_max free %.0f Pa, limited to %.0f Pa: %s\n", q_free, q_limit,
              r.brief_report().c_str());
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.brief_report();
  EXPECT_LT(max_dynamic_pressure(r, atm, c.mission.earth), q_limit * (1.0 + 1e-6));
  EXPECT_GT(r.objective, free_r.objective);  // the limit costs steering
}

// The program's own q limit (add_path_limits, on every burn) is the user's
// constraint above: the same optimum, and path_extremes() reports the maximum q of
// the collocation points as computed here from the states.
TEST(OptAscent, ProgramDynamicPressureLimitMatchesTheUsersConstraint) {
  const PaperSetup c = ascent_fixture::paper_setup(12);
  Program free_ap = ascent_fixture::paper_program(c);
  const SolveResult free_r = solve(free_ap.problem());
  ASSERT_TRUE(free_r.solved()) << free_r.brief_report();
  const double q_free = max_dynamic_pressure(free_r, c.atmosphere, c.mission.earth);
  EXPECT_NEAR(free_ap.path_extremes(free_r).max_dynamic_pressure_pa, q_free, 1e-9 * q_free);
  const double q_limit = 0.95 * q_free;

  Program user = ascent_fixture::paper_program(c);
  add_user_q_limit(user, q_limit);
  const SolveResult ru = solve(user.problem());
  ASSERT_EQ(ru.status, SolveStatus::kSolved) << ru.brief_report();

  Program own = ascent_fixture::paper_program(c);
  AscentPathLimits limits;
  limits.max_dynamic_pressure_pa = q_limit;
  own.add_path_limits(limits);
  const SolveResult ro = solve(own.problem());
  ASSERT_EQ(ro.status, SolveStatus::kSolved) << ro.brief_report();
  std::printf("q limit %.0f Pa: user constraint cost %.9f, add_path_limits cost %.9f\n", q_limit, ru.objective,
              ro.objective);
  EXPECT_NEAR(ro.objective, ru.objective, 1e-6 * ru.objective);
  const double q_own = max_dynamic_pressure(ro, c.atmosphere, c.mission.earth);
  EXPECT_LT(q_own, q_limit * (1.0 + 1e-6));
  EXPECT_NEAR(own.path_extremes(ro).max_dynamic_pressure_pa, q_own, 1e-9 * q_own);
}

// read() states the solution in the mission's terms: the fixed payload, the final
// mass of a full burn (payload + third-stage structure), each stage's burn from its
// ignition (stage 1 from lift-off, although the program starts at 15 s), no coasts,
// and the osculating orbit of the final state.
TEST(OptAscent, ReadStatesTheSolutionInTheMissionsTerms) {
  const PaperSetup c = ascent_fixture::paper_setup(10);
  Program ap = ascent_fixture::paper_program(c);
  const SolveResult r = solve(ap.problem());
  ASSERT_TRUE(r.solved()) << r.brief_report();
  const ProgramSolution s = ap.read(r);
  EXPECT_DOUBLE_EQ(s.payload_kg, 200.0);
  EXPECT_NEAR(s.final_mass_kg, 200.0 + 117.85, 1e-6);
  ASSERT_EQ(s.stage_burn_s.size(), 3u);
  EXPECT_NEAR(s.stage_burn_s[0], 130.4, 1e-9);
  EXPECT_NEAR(s.stage_burn_s[1], 188.4, 1e-9);
  EXPECT_NEAR(s.stage_burn_s[2], 150.0, 1e-9);
  EXPECT_EQ(s.last_burn_s, s.stage_burn_s[2]);
  for (double coast : s.coast_s) EXPECT_EQ(coast, 0.0);
  // Vis-viva at the injection radius and speed fixes the semi-major axis, the
  // angular momentum r V sin(gamma) the semi-latus rectum a (1 - e^2).
  const InjectionTarget t = ascent_fixture::paper_target();
  const double mu = c.mission.earth.mu_m3ps2;
  const double a = 1.0 / (2.0 / t.radius_m - t.speed_mps * t.speed_mps / mu);
  const double h = t.radius_m * t.speed_mps * std::sin(t.flight_angle_deg * ascendo::kRadPerDeg);
  const double e = std::sqrt(1.0 - h * h / (mu * a));
  std::printf("orbit: a = %.3f km (vis-viva %.3f km), e = %.7f (%.7f)\n", s.orbit.a_m / 1e3, a / 1e3, s.orbit.e, e);
  EXPECT_NEAR(s.orbit.a_m, a, 1e-6 * a);
  EXPECT_NEAR(s.orbit.e, e, 1e-6);
}

TEST(OptAscent, EarthRelativeTargetFrameIsSupported) {
  const PaperSetup c = ascent_fixture::paper_setup(12);
  InjectionTarget target = ascent_fixture::paper_target();
  target.frame = VelocityFrameKind::kEarthRelative;
  target.speed_mps = 7700.0;  // relative speed is ~340 m/s lower at this azimuth
  Program ap = ascent_fixture::paper_program(c, target);
  const SolveResult r = solve(ap.problem());
  ASSERT_EQ(r.status, SolveStatus::kSolved) << r.brief_report();
  const ascendo::EarthModel& earth = c.mission.earth;
  const Eigen::VectorXd xf = r.phases.back().state.back();
  const InjectionState rel = injection_state(earth, xf, VelocityFrameKind::kEarthRelative);
  const InjectionState ine = injection_state(earth, xf, VelocityFrameKind::kInertial);
  EXPECT_NEAR(rel.speed_mps, 7700.0, 1e-5);
  EXPECT_NEAR(rel.flight_angle_deg, target.flight_angle_deg, 1e-6);
  // Independent check of the frame: |v_i|² = |v_rel|² + 2 v_rel·(ω×r) + |ω×r|².
  const ascendo::Vec3<double> rr = xf.head<3>();
  const ascendo::Vec3<double> wxr(-earth.omega_radps * rr(1), earth.omega_radps * rr(0), 0.0);
  const ascendo::Vec3<double> vrel = ascendo::relative_velocity(earth, rr, ascendo::Vec3<double>(xf.segment<3>(3)));
  EXPECT_NEAR(ine.speed_mps, (vrel + wxr).norm(), 1e-9);
  EXPECT_GT(ine.speed_mps, rel.speed_mps + 200.0);
}

// A vehicle the mission cannot fly is refused when the program is built, naming the
// case file and the key.
TEST(OptAscent, InvalidMissionThrowsInputError) {
  PaperSetup c = ascent_fixture::paper_setup(4);
  c.mission.vehicle.stages[1].burn_time_s = -1.0;
  try {
    ascent_fixture::bare_program(c);
    ADD_FAILURE() << "a negative burn time was accepted";
  } catch (const ascendo::InputError& e) {
    EXPECT_EQ(e.file(), c.mission.source) << e.what();
    EXPECT_EQ(e.key(), "vehicle.stages[1].burn_time_s") << e.what();
  }
}

// The mission's Earth, site and azimuth have no defaults: one left unset is refused
// by name when the program is built, not flown as the paper's.
TEST(OptAscent, UnsetMissionFieldIsNamed) {
  const PaperSetup base = ascent_fixture::paper_setup(4);
  const char* keys[] = {"earth.radius_m", "site.longitude_deg", "flight.azimuth_deg"};
  for (int i = 0; i < 3; ++i) {
    PaperSetup c = base;
    if (i == 0) c.mission.earth = ascendo::EarthModel{};
    if (i == 1) c.mission.site.longitude_deg = ascendo::EarthModel::kUnset;
    if (i == 2) c.mission.azimuth_deg = ascendo::EarthModel::kUnset;
    try {
      ascent_fixture::bare_program(c);
      ADD_FAILURE() << keys[i] << " unset was accepted";
    } catch (const ascendo::InputError& e) {
      EXPECT_EQ(e.key(), keys[i]) << e.what();
      EXPECT_NE(e.problem().find("is not set"), std::string::npos) << e.what();
    }
  }
}

// A target is always stated and checked: an injection below the surface or with a
// flight angle outside (0°, 180°) is refused before anything is added.
TEST(OptAscent, InvalidInjectionTargetThrowsInputError) {
  const PaperSetup c = ascent_fixture::paper_setup(4);
  for (const auto& bad : {InjectionTarget{}, InjectionTarget{6000e3, 8000.0, 90.0},
                          InjectionTarget{6649.7e3, 8000.0, 180.0}}) {
    Program p = ascent_fixture::bare_program(c);
    EXPECT_THROW(p.add_injection_target(bad), ascendo::InputError);
  }
}

}  // namespace
