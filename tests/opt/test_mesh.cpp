// Non-uniform Hermite–Simpson meshes, the segment error estimate and refinement
// (opt/mesh.hpp, PhaseSpec::mesh), and the pipeline's --mesh-tol and --guess.
//  - Transcription: on a segment of length h (in time) the Hermite row of an exact
//    trajectory is x(m) − H(m) = h⁴ x''''/384 and the Simpson row vanishes for a
//    cubic rate, so on a non-uniform mesh each segment's defect follows its own h;
//    the Jacobian and the Hessian of the defects agree with finite differences of
//    the values; the Simpson cost of a cubic integrand is exact segment by segment.
//  - Error estimate: for x' = λx the local error of the collocation's step from node
//    k is |e^{λh} x_k − x_k+1| (closed form), which segment_errors must reproduce.
//  - Pipeline: on the paper's problem, refinement to 1e-7 brings every segment below
//    the tolerance and the CVODE re-flight closer to the collocation than the uniform
//    20 segments do (both measured here); a guess read back from the --csv files
//    converges to the same objective, also on another mesh.
//  - Warm passes (refined_warm_start): multipliers carried from 20 to 40 and from 40 to
//    80 segments agree with the finer solve's own, closer on the finer mesh; carried
//    bound multipliers match a closed form; warm refinement reaches the cold answer in
//    fewer iterations; a failed warm pass is retried cold.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ascendo/io/case_file.hpp"
#include "ascendo/io/optimize_report.hpp"
#include "ascendo/opt/mesh.hpp"
#include "ascendo/opt/optimize.hpp"
#include "drift_problem.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;

constexpr double kT0 = 2.0, kD = 3.0;
const std::vector<double> kMesh = {0.0, 0.1, 0.35, 0.7, 1.0};

/// x0 cubic in t, x1 = ∫ x0 (quartic), x2' = u.
struct PolynomialDynamics {
  static constexpr int kStates = 3, kControls = 1, kParams = 0;
  static constexpr double c3 = 0.7, c1 = -1.3, c0 = 0.4;
  template <class T>
  void operator()(const T& t, const T* x, const T* u, const T*, T* dx) const {
    dx[0] = 3.0 * c3 * t * t + c1 + 0.0 * x[0];
    dx[1] = x[0];
    dx[2] = u[0] * u[0] + t * x[1];
  }
  static double x0(double t) { return c3 * t * t * t + c1 * t + c0; }
  static double x1(double t) { return c3 * t * t * t * t / 4.0 + c1 * t * t / 2.0 + c0 * t; }
};

/// x' = λ x (+ 0·u, so that the phase has a control to interpolate).
struct ExponentialDynamics {
  static constexpr int kStates = 1, kControls = 1, kParams = 0;
  static constexpr double lambda = 1.5;
  template <class T>
  void operator()(const T&, const T* x, const T* u, const T*, T* dx) const {
    dx[0] = lambda * x[0] + 0.0 * u[0];
  }
};

PhaseSpec spec(int nx, int segments, double duration, std::vector<double> mesh = {}) {
  PhaseSpec s;
  s.segments = segments;
  s.mesh = std::move(mesh);
  s.start_time_lower_s = s.start_time_upper_s = kT0;
  s.duration_lower_s = s.duration_upper_s = duration;
  s.state_lower.assign(nx, -1e3);
  s.state_upper.assign(nx, 1e3);
  s.state_scale.assign(nx, 1.0);
  s.control_lower = {-10.0};
  s.control_upper = {10.0};
  s.control_scale = {1.0};
  return s;
}

std::vector<double> values(const ConstraintSet& c, const std::vector<double>& z) {
  std::vector<double> g(c.size());
  EXPECT_TRUE(c.evaluate(z.data(), g.data()));
  return g;
}

TEST(NonUniformMesh, HermiteDefectFollowsEachSegmentLength) {
  Problem p;
  const auto h = p.add_phase(spec(3, 4, kD, kMesh), PolynomialDynamics{});
  const PhaseLayout& L = p.phase(h);
  std::vector<double> z = p.guess();
  z[L.start_time] = kT0;
  z[L.duration] = kD;
  for (int j = 0; j < L.points(); ++j) {
    const double t = kT0 + L.tau(j) * kD;
    z[L.state(j)[0]] = PolynomialDynamics::x0(t);
    z[L.state(j)[1]] = PolynomialDynamics::x1(t);
    z[L.state(j)[2]] = 0.3;
    z[L.control(j)[0]] = 0.2;
  }
  EXPECT_DOUBLE_EQ(L.tau(3), 0.5 * (0.1 + 0.35));
  const std::vector<double> g = values(*p.constraints().front(), z);
  for (int k = 0; k < 4; ++k) {
    const double hk = (kMesh[k + 1] - kMesh[k]) * kD;
    const double hermite_x1 = std::pow(hk, 4) * 6.0 * PolynomialDynamics::c3 / 384.0;
    EXPECT_NEAR(g[6 * k + 0], 0.0, 1e-13) << "segment " << k;              // Hermite, cubic x0
    EXPECT_NEAR(g[6 * k + 1], hermite_x1, 1e-13) << "segment " << k;       // Hermite, quartic x1
    EXPECT_NEAR(g[6 * k + 3], 0.0, 1e-13) << "segment " << k;              // Simpson, x0' quadratic
    EXPECT_NEAR(g[6 * k + 4], 0.0, 1e-13) << "segment " << k;              // Simpson, x1' = x0 cubic
  }
}

TEST(NonUniformMesh, JacobianAndHessianAgreeWithFiniteDifferences) {
  Problem p;
  p.add_phase(spec(3, 4, kD, kMesh), PolynomialDynamics{});
  const ConstraintSet& c = *p.constraints().front();
  const int n = p.num_variables(), m = c.size();
  std::vector<double> z(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) z[i] = 0.3 + 0.1 * std::sin(1.7 * i);
  std::vector<Entry> js;
  c.jacobian_structure(js);
  std::vector<double> jv(js.size());
  ASSERT_TRUE(c.jacobian(z.data(), jv.data()));
  std::map<Entry, double> J;
  for (std::size_t e = 0; e < js.size(); ++e) J[js[e]] += jv[e];
  const double eps = 1e-6;
  std::vector<double> lambda(static_cast<std::size_t>(m));
  for (int r = 0; r < m; ++r) lambda[r] = std::cos(0.9 * r);
  const auto lagrangian_gradient = [&](const std::vector<double>& zz) {
    std::vector<double> v(js.size());
    EXPECT_TRUE(c.jacobian(zz.data(), v.data()));
    std::vector<double> grad(static_cast<std::size_t>(n), 0.0);
    for (std::size_t e = 0; e < js.size(); ++e) grad[js[e].second] += lambda[js[e].first] * v[e];
    return grad;
  };
  std::vector<Entry> hs;
  c.hessian_structure(hs);
  std::vector<double> hv(hs.size());
  ASSERT_TRUE(c.hessian(z.data(), lambda.data(), hv.data()));
  std::map<Entry, double> H;
  for (std::size_t e = 0; e < hs.size(); ++e) {
    const Entry lower{std::max(hs[e].first, hs[e].second), std::min(hs[e].first, hs[e].second)};
    H[lower] += hv[e];
  }
  for (int col = 0; col < n; ++col) {
    std::vector<double> zp = z, zm = z;
    zp[col] += eps;
    zm[col] -= eps;
    const std::vector<double> gp = values(c, zp), gm = values(c, zm);
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * eps);
      const auto it = J.find({r, col});
      EXPECT_NEAR(it == J.end() ? 0.0 : it->second, fd, 1e-7) << "d g" << r << " / d z" << col;
    }
    const std::vector<double> hp = lagrangian_gradient(zp), hm = lagrangian_gradient(zm);
    for (int row = col; row < n; ++row) {
      const double fd = (hp[row] - hm[row]) / (2 * eps);
      const auto it = H.find({row, col});
      EXPECT_NEAR(it == H.end() ? 0.0 : it->second, fd, 1e-6) << "H(" << row << ", " << col << ")";
    }
  }
}

TEST(NonUniformMesh, SimpsonCostIsExactForACubicIntegrand) {
  Problem p;
  const auto h = p.add_phase(spec(3, 4, kD, kMesh), PolynomialDynamics{});
  p.add_lagrange_cost(h, "cubic", [](const auto& t, const auto*, const auto*, const auto*) { return t * t * t - 2.0 * t; });
  double J = 0.0;
  ASSERT_TRUE(p.costs().front()->evaluate(p.guess().data(), J));
  const double a = kT0, b = kT0 + kD;
  const double exact = (std::pow(b, 4) - std::pow(a, 4)) / 4.0 - (b * b - a * a);
  EXPECT_NEAR(J, exact, 1e-12 * std::fabs(exact));
}

TEST(NonUniformMesh, RefusesABadMesh) {
  Problem p;
  EXPECT_THROW(p.add_phase(spec(1, 3, kD, {0.0, 0.5, 1.0}), ExponentialDynamics{}), InputError);        // size
  EXPECT_THROW(p.add_phase(spec(1, 2, kD, {0.0, 0.6, 0.9}), ExponentialDynamics{}), InputError);        // end
  EXPECT_THROW(p.add_phase(spec(1, 3, kD, {0.0, 0.6, 0.5, 1.0}), ExponentialDynamics{}), InputError);   // order
}

TEST(MeshRefinement, SplitsInProportionToTheFourthRootOfTheError) {
  const std::vector<double> r = refine_mesh({}, {0.5e-7, 16e-7, 81e-7, 1e-3}, 1e-7);
  // 1, 2 (16^(1/4) = 2), 3 (81^(1/4) = 3), 8 (the cap) parts of the quarters.
  ASSERT_EQ(r.size(), 1u + 1 + 2 + 3 + 8);
  EXPECT_EQ(r.front(), 0.0);
  EXPECT_EQ(r.back(), 1.0);
  EXPECT_DOUBLE_EQ(r[1], 0.25);
  EXPECT_DOUBLE_EQ(r[2], 0.375);
  EXPECT_DOUBLE_EQ(r[3], 0.5);
  EXPECT_DOUBLE_EQ(r[4], 0.5 + 0.25 / 3);
  for (std::size_t k = 1; k < r.size(); ++k) EXPECT_GT(r[k], r[k - 1]);
}

// The collocation solution of x' = λx, x(t0) = 1, on `mesh`; its segment errors
// against the closed-form step e^{λh} x_k.
void check_exponential_errors(const std::vector<double>& mesh, std::vector<double>& errors) {
  Problem p;
  const int N = static_cast<int>(mesh.size()) - 1;
  const auto h = p.add_phase(spec(1, N, kD, mesh), ExponentialDynamics{});
  p.fix(p.phase(h).initial_state(), {1.0});
  p.add_lagrange_cost(h, "u^2", [](const auto&, const auto*, const auto* u, const auto*) { return u[0] * u[0]; });
  const SolveResult r = solve(p);
  ASSERT_TRUE(r.solved()) << r.brief_report();
  errors = segment_errors(p, r).front();
  ASSERT_EQ(static_cast<int>(errors.size()), N);
  const PhaseTrajectory& ph = r.phases.front();
  double w = 1.0;
  for (const auto& x : ph.state) w = std::max(w, std::fabs(x(0)));
  for (int k = 0; k < N; ++k) {
    const double hk = ph.time_s[2 * k + 2] - ph.time_s[2 * k];
    const double exact = std::fabs(std::exp(ExponentialDynamics::lambda * hk) * ph.state[2 * k](0) - ph.state[2 * k + 2](0)) / w;
    EXPECT_NEAR(errors[k], exact, 1e-3 * exact + 1e-13) << "segment " << k;
  }
}

TEST(MeshRefinement, SegmentErrorIsTheLocalErrorOfTheStep) {
  std::vector<double> coarse, fine;
  check_exponential_errors(uniform_mesh(6), coarse);
  check_exponential_errors(refine_mesh({}, coarse, 1e-300, 2), fine);  // every segment halved
  // The Hermite–Simpson step's local error is O(h⁵): halving h divides it by ≈ 32.
  const double ratio = coarse.front() / std::max(fine[0], fine[1]);
  EXPECT_GT(ratio, 20.0);
  EXPECT_LT(ratio, 40.0);
}

// ---- the pipeline on the paper's problem --------------------------------------

std::string source(const std::string& rel) { return std::string(ASCENDO_SOURCE_DIR) + "/" + rel; }

OptimizeRequest paper_request(const CaseFile& c) {
  OptimizeRequest rq;
  rq.injection = InjectionTarget{c.target->radius_m, c.target->inertial_speed_mps, c.target->inertial_flight_angle_deg,
                                 VelocityFrameKind::kInertial};
  rq.sim = c.sim;
  rq.fits_dir = source("data/fits");
  return rq;
}

OptimizeRequest paper_request(const CaseFile& c, double mesh_tolerance) {
  OptimizeRequest rq = paper_request(c);
  rq.mesh.tolerance = mesh_tolerance;
  return rq;
}

// ECI position [m] and velocity [m/s] between the re-flown and the collocation injection.
std::pair<double, double> gap(const OptimizeReport& r) {
  const Vec7<double>& a = r.collocation_injection->x_eci;
  const Vec7<double>& b = r.resimulated->injection.x_eci;
  return {(b.head<3>() - a.head<3>()).norm(), (b.segment<3>(3) - a.segment<3>(3)).norm()};
}

TEST(MeshRefinement, PaperCaseRefinedBelowToleranceAndCloserToTheReflight) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  OptimizeRequest uniform = paper_request(c);
  uniform.mesh.tolerance = 1.0;  // estimate only: the uniform 20 segments already meet 1
  const OptimizeReport u = optimize(c.mission, uniform);
  ASSERT_EQ(u.status, "solved");
  ASSERT_TRUE(u.mesh && u.mesh->tolerance_met);
  EXPECT_EQ(u.mesh->passes, 0);
  const double tol = 1e-7;
  ASSERT_GT(u.mesh->max_error, tol) << "20 uniform segments already meet the tolerance: the test shows nothing";

  OptimizeRequest refined = paper_request(c);
  refined.mesh.tolerance = tol;
  const OptimizeReport r = optimize(c.mission, refined);
  ASSERT_EQ(r.status, "solved") << (r.mesh ? r.mesh->stopped_by : "");
  ASSERT_TRUE(r.mesh);
  EXPECT_TRUE(r.mesh->tolerance_met);
  EXPECT_LT(r.mesh->max_error, tol);
  EXPECT_GE(r.mesh->passes, 1);
  const auto [du_r, du_v] = gap(u);
  const auto [dr_r, dr_v] = gap(r);
  std::printf("uniform 20: max error %.3g, re-flight gap %.4f m, %.4f mm/s, %d iterations, %.3f s Ipopt\n",
              u.mesh->max_error, du_r, 1e3 * du_v, u.result.iterations, u.solve_wall_s);
  std::printf("refined:   max error %.3g, re-flight gap %.4f m, %.4f mm/s, %d passes, segments", r.mesh->max_error, dr_r,
              1e3 * dr_v, r.mesh->passes);
  for (int s : r.mesh->segments) std::printf(" %d", s);
  std::printf(", iterations per solve");
  for (int i : r.mesh->pass_iterations) std::printf(" %d", i);
  std::printf(", %.3f s Ipopt in all\n", r.solve_wall_s);
  EXPECT_LT(dr_r, du_r);
  EXPECT_LT(dr_v, du_v);
  // The same optimum to well within the uniform mesh's discretisation.
  EXPECT_NEAR(r.result.objective, u.result.objective, 1e-3 * u.result.objective);
}

TEST(MeshRefinement, PassLimitIsReportedNotSolved) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  OptimizeRequest rq = paper_request(c, 1e-9);
  rq.mesh.max_passes = 0;
  const OptimizeReport r = optimize(c.mission, rq);
  ASSERT_TRUE(r.mesh);
  EXPECT_FALSE(r.mesh->tolerance_met);
  EXPECT_EQ(r.status, "mesh_tolerance_unmet");
  EXPECT_NE(r.mesh->stopped_by.find("pass limit"), std::string::npos) << r.mesh->stopped_by;
}

// ---- guesses read back from the --csv files ---------------------------------------

struct TempDir {
  std::filesystem::path path;
  TempDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "ascendo_guess_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path / name) << text; }
};

TEST(GuessFromCsv, ConvergesToTheSameObjectiveOnAnyMesh) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  const OptimizeRequest rq = paper_request(c);
  const OptimizeReport first = optimize(c.mission, rq);
  ASSERT_EQ(first.status, "solved");
  TempDir dir;
  for (const CsvFile& f : optimize_csv_files(first)) dir.write(f.name, f.text);
  const std::size_t burns = c.mission.vehicle.burn_phases().size();
  OptimizeRequest again = rq;
  again.guess = read_optimize_guess(dir.path.string(), c.mission.earth, burns);
  ASSERT_EQ(again.guess->phases.size(), burns);
  const OptimizeReport second = optimize(c.mission, again);
  ASSERT_EQ(second.status, "solved");
  std::printf("from the simulated guess: %d iterations; from the --csv guess: %d iterations, objective %.12g vs %.12g\n",
              first.result.iterations, second.result.iterations, second.result.objective, first.result.objective);
  // Ipopt starts from the primal point alone (no multipliers) and first pushes it
  // into the interior of its bounds and inequality slacks: from the answer itself it
  // takes as many iterations as from the simulated gravity turn (docs/optimizer.md).
  EXPECT_LE(second.result.iterations, first.result.iterations);
  EXPECT_NEAR(second.result.objective, first.result.objective, 1e-8 * std::fabs(first.result.objective));

  // Another mesh: the samples are interpolated onto 33 segments per burn.
  again.program.segments_per_burn = 33;
  const OptimizeReport other = optimize(c.mission, again);
  EXPECT_EQ(other.status, "solved");
  std::printf("33 segments from the --csv guess of 20: %d iterations\n", other.result.iterations);
}

TEST(GuessFromCsv, BadFilesNameTheFileAndColumn) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  const EarthModel& e = c.mission.earth;
  const std::size_t burns = c.mission.vehicle.burn_phases().size();
  TempDir dir;
  const auto message = [&](auto&& f) {
    try {
      f();
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string("no error");
  };
  // Missing files.
  EXPECT_NE(message([&] { read_optimize_guess(dir.path.string(), e, burns); }).find("states.csv"), std::string::npos);
  // A missing column.
  dir.write("states.csv", "t_s,burn,mass_kg,x_m,y_m,z_m,vx_mps,vy_mps\n1,1,1000,6378137,0,0,0,0\n");
  dir.write("pitch_program.csv", "t_s,burn,pitch_deg,yaw_deg\n1,1,0,90\n");
  std::string m = message([&] { read_optimize_guess(dir.path.string(), e, burns); });
  EXPECT_NE(m.find("states.csv"), std::string::npos) << m;
  EXPECT_NE(m.find("vz_mps"), std::string::npos) << m;
  // A value that is not a number.
  dir.write("states.csv", "t_s,burn,mass_kg,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n1,1,abc,6378137,0,0,0,0,0\n");
  m = message([&] { read_optimize_guess(dir.path.string(), e, burns); });
  EXPECT_NE(m.find("mass_kg"), std::string::npos) << m;
  // A burn the vehicle does not have.
  dir.write("states.csv", "t_s,burn,mass_kg,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n1,9,1000,6378137,0,0,0,0,0\n");
  dir.write("pitch_program.csv", "t_s,burn,pitch_deg,yaw_deg\n1,9,0,90\n");
  m = message([&] { read_optimize_guess(dir.path.string(), e, burns); });
  EXPECT_NE(m.find("column burn"), std::string::npos) << m;
  // Rows of the two files that do not match.
  dir.write("states.csv", "t_s,burn,mass_kg,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps\n1,1,1000,6378137,0,0,0,0,0\n");
  dir.write("pitch_program.csv", "t_s,burn,pitch_deg,yaw_deg\n2,1,0,90\n");
  m = message([&] { read_optimize_guess(dir.path.string(), e, burns); });
  EXPECT_NE(m.find("pitch_program.csv"), std::string::npos) << m;
}

// ---- multipliers carried from one mesh to another (refined_warm_start) ------------

// The rows of a problem's sets of one kind (defects: the Hermite or the Simpson rows).
enum class RowGroup { kHermite, kSimpson, kPointSites };
std::vector<std::size_t> rows_of(const MeshPlacement& P, RowGroup g) {
  std::vector<std::size_t> rows;
  std::size_t offset = 0;
  for (const MeshPlacement::Rows& r : P.sets) {
    if (r.kind == MeshPlacement::Kind::kDefects && g != RowGroup::kPointSites) {
      const int nx = P.phases[static_cast<std::size_t>(r.phase)].nx;
      for (int row = 0; row < r.size; ++row)
        if ((row % (2 * nx) < nx) == (g == RowGroup::kHermite)) rows.push_back(offset + static_cast<std::size_t>(row));
    } else if (r.kind == MeshPlacement::Kind::kPointSites && g == RowGroup::kPointSites) {
      for (int row = 0; row < r.size; ++row) rows.push_back(offset + static_cast<std::size_t>(row));
    }
    offset += static_cast<std::size_t>(r.size);
  }
  return rows;
}

// The median over the rows of |a − b| / |b|, the rows with |b| above 1e-8 of the
// largest |b| among them: smaller multipliers are at the level of Ipopt's barrier term
// (an inactive inequality, the unit-thrust rows at 1e-12) and carry no information. The
// median, not a norm: the first segment of the first burn (right after the pitch kick)
// holds a multiplier peak that 20 segments do not resolve (0.56 on its Hermite row of
// the horizontal speed against −0.001 and 0.34 on the two halves of 40 segments), and
// it would dominate any norm.
double median_relative_difference(const std::vector<double>& a, const std::vector<double>& b,
                                  const std::vector<std::size_t>& rows) {
  double largest = 0.0;
  for (std::size_t r : rows) largest = std::max(largest, std::fabs(b[r]));
  std::vector<double> d;
  for (std::size_t r : rows)
    if (std::fabs(b[r]) > 1e-8 * largest) d.push_back(std::fabs(a[r] - b[r]) / std::fabs(b[r]));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

// The paper's problem solved on `segments` per burn, where its rows sit, and the
// solution of `coarser` carried onto it.
struct PlacedSolve {
  OptimizeReport report;
  MeshPlacement placement;
  std::optional<MeshWarmStart> carried;
};
PlacedSolve placed_solve(const CaseFile& c, int segments, const PlacedSolve* coarser = nullptr) {
  OptimizeRequest rq = paper_request(c);
  rq.program.segments_per_burn = segments;
  PlacedSolve out;
  rq.extend = [&out, coarser](ProgramPieces& pieces) {
    out.placement = place_on_mesh(pieces.problem);
    if (coarser) out.carried = refined_warm_start(coarser->placement, coarser->report.result, pieces.problem);
  };
  out.report = optimize(c.mission, rq);
  return out;
}

// The KKT conditions of the transcription make the Simpson rows' multipliers approximate
// the costate and the Hermite rows' scale with the segment length: carried from 20 to 40
// uniform segments per burn they must agree with the 40-segment solve's own multipliers
// to the discretisation error, and closer from 40 to 80. Carrying the Hermite rows
// unscaled is a factor 2 off, which this notices.
TEST(MeshWarmStart, CarriedMultipliersAgreeWithTheFinerSolve) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  std::vector<PlacedSolve> solves;
  solves.reserve(3);
  for (int segments : {20, 40, 80}) {
    solves.push_back(placed_solve(c, segments, solves.empty() ? nullptr : &solves.back()));
    ASSERT_EQ(solves.back().report.status, "solved") << segments;
  }
  std::array<std::array<double, 3>, 2> diff{};
  for (std::size_t k = 0; k < 2; ++k) {
    const PlacedSolve& fine = solves[k + 1];
    ASSERT_TRUE(fine.carried);
    EXPECT_EQ(fine.carried->zero_rows, 0);
    EXPECT_GT(fine.carried->interpolated_rows, 0);
    const std::vector<double>& lam = fine.report.result.constraint_multipliers;
    ASSERT_EQ(fine.carried->start.constraint_multipliers.size(), lam.size());
    for (RowGroup g : {RowGroup::kHermite, RowGroup::kSimpson, RowGroup::kPointSites}) {
      const std::vector<std::size_t> rows = rows_of(fine.placement, g);
      ASSERT_FALSE(rows.empty());
      diff[k][static_cast<std::size_t>(g)] = median_relative_difference(fine.carried->start.constraint_multipliers, lam, rows);
    }
    std::printf("%d -> %d segments per burn: multipliers carried against solved, median relative difference: Hermite %.3g, "
                "Simpson %.3g, point-site rows %.3g\n",
                20 << k, 20 << (k + 1), diff[k][0], diff[k][1], diff[k][2]);
  }
  for (std::size_t g = 0; g < 3; ++g) {
    EXPECT_LT(diff[0][g], 0.1) << "row group " << g;
    EXPECT_LT(diff[1][g], 0.5 * diff[0][g]) << "row group " << g << ": not converging with h";
  }
}

// min ∫ (u0 − 1)² + (u1 − 2)² dt over D = 1 s, x(0) = 0, x(D) <= 0.5, u1 <= 1: u0 = 0.5,
// u1 = 1; the bound of x(D) holds multiplier 1 on any mesh (d cost / d x(D) = 2(1 − u0) D),
// the bound of u1 at point j the quadrature weight × the density 2 (u1 − 2) = 2 w_j D.
std::pair<Problem, SolveResult> drift_solve(const std::vector<double>& mesh) {
  Problem p;
  drift::add(p, drift::spec(mesh));
  SolveResult r = solve(p);
  return {std::move(p), std::move(r)};
}

// Bound and defect multipliers carried from 4 uniform segments onto a non-uniform mesh of
// 7 agree with that mesh's own solve and with the closed form above.
TEST(MeshWarmStart, CarriedBoundMultipliersAreWeightTimesDensity) {
  const auto [coarse, rc] = drift_solve(uniform_mesh(4));
  const auto [fine, rf] = drift_solve({0.0, 0.1, 0.25, 0.5, 0.6, 0.75, 0.875, 1.0});
  ASSERT_TRUE(rc.solved() && rf.solved());
  const std::optional<MeshWarmStart> w = refined_warm_start(place_on_mesh(coarse), rc, fine);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->zero_rows, 0);
  const PhaseLayout& L = fine.phases().front();
  const std::vector<double>& nodes = L.mesh;
  for (int j = 0; j < L.points(); ++j) {
    const std::size_t k = static_cast<std::size_t>(j / 2);
    const double weight = j % 2 == 1 ? 4.0 * (nodes[k + 1] - nodes[k]) / 6.0
                                     : (k > 0 ? (nodes[k] - nodes[k - 1]) / 6.0 : 0.0) +
                                           (k + 1 < nodes.size() ? (nodes[k + 1] - nodes[k]) / 6.0 : 0.0);
    const std::size_t u1 = static_cast<std::size_t>(L.control(j)[1]);
    EXPECT_NEAR(rf.bound_multipliers_upper[u1], 2.0 * weight, 1e-6) << "solved, point " << j;
    EXPECT_NEAR(w->start.bound_multipliers_upper[u1], 2.0 * weight, 1e-6) << "carried, point " << j;
  }
  const std::size_t xf = static_cast<std::size_t>(L.final_state()[0]);
  EXPECT_NEAR(rf.bound_multipliers_upper[xf], 1.0, 1e-6);
  EXPECT_NEAR(w->start.bound_multipliers_upper[xf], 1.0, 1e-6);
  ASSERT_EQ(w->start.constraint_multipliers.size(), rf.constraint_multipliers.size());
  for (std::size_t r = 0; r < rf.constraint_multipliers.size(); ++r)
    EXPECT_NEAR(w->start.constraint_multipliers[r], rf.constraint_multipliers[r], 1e-6) << "row " << r;
  EXPECT_EQ(w->start.z.size(), rf.z.size());
}

// A refined solve whose passes start warm reaches the answer of the cold passes (the
// same meshes, objective and segment errors: both converge to Ipopt's tolerance 1e-8 on
// the same program) in fewer iterations.
TEST(MeshWarmStart, WarmPassesReachTheColdAnswerInFewerIterations) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  OptimizeRequest rq = paper_request(c, 1e-8);
  rq.mesh.warm_passes = false;
  const OptimizeReport cold = optimize(c.mission, rq);
  rq.mesh.warm_passes = true;
  const OptimizeReport warm = optimize(c.mission, rq);
  ASSERT_EQ(cold.status, "solved");
  ASSERT_EQ(warm.status, "solved");
  ASSERT_TRUE(cold.mesh && warm.mesh);
  ASSERT_GE(warm.mesh->passes, 2);
  EXPECT_EQ(warm.mesh->passes, cold.mesh->passes);
  EXPECT_EQ(warm.mesh->cold_retries, 0);
  ASSERT_EQ(warm.mesh->pass_warm.size(), warm.mesh->pass_iterations.size());
  EXPECT_FALSE(warm.mesh->pass_warm.front());
  for (std::size_t k = 0; k < cold.mesh->pass_warm.size(); ++k) EXPECT_FALSE(cold.mesh->pass_warm[k]);
  int warm_passes = 0, cold_passes = 0;
  for (std::size_t k = 1; k < warm.mesh->pass_iterations.size(); ++k) {
    EXPECT_TRUE(warm.mesh->pass_warm[k]) << "pass " << k;
    warm_passes += warm.mesh->pass_iterations[k];
    cold_passes += cold.mesh->pass_iterations.at(k);
  }
  std::printf("iterations per solve, cold:");
  for (int i : cold.mesh->pass_iterations) std::printf(" %d", i);
  std::printf("; warm:");
  for (int i : warm.mesh->pass_iterations) std::printf(" %d", i);
  std::printf("; objective %.12g vs %.12g\n", warm.result.objective, cold.result.objective);
  EXPECT_LT(warm_passes, cold_passes);
  EXPECT_EQ(warm.mesh->segments, cold.mesh->segments);
  EXPECT_NEAR(warm.result.objective, cold.result.objective, 1e-8 * std::fabs(cold.result.objective));
  ASSERT_EQ(warm.mesh->errors.size(), cold.mesh->errors.size());
  for (std::size_t p = 0; p < cold.mesh->errors.size(); ++p)
    for (std::size_t k = 0; k < cold.mesh->errors[p].size(); ++k)
      EXPECT_NEAR(warm.mesh->errors[p][k], cold.mesh->errors[p][k], 0.01 * rq.mesh.tolerance) << p << " " << k;
  EXPECT_TRUE(warm.verified());
}

// A warm pass that does not converge is solved again cold; when that fails too the
// previous answer stays, and the report counts both solves. With 20 iterations at most
// the first solve converges (15) and the first pass of 1e-8 does not, warm (35) or
// cold (32).
TEST(MeshWarmStart, FailedWarmPassIsRetriedColdAndCounted) {
  const CaseFile c = load_case_file(source("data/cases/paper_guajira.toml"));
  OptimizeRequest rq = paper_request(c, 1e-8);
  rq.solver.max_iterations = 20;
  const OptimizeReport r = optimize(c.mission, rq);
  ASSERT_TRUE(r.mesh);
  EXPECT_EQ(r.status, "mesh_tolerance_unmet");
  EXPECT_EQ(r.mesh->passes, 1);
  EXPECT_EQ(r.mesh->cold_retries, 1);
  ASSERT_EQ(r.mesh->pass_iterations.size(), 2u);
  EXPECT_EQ(r.mesh->pass_iterations[1], 2 * rq.solver.max_iterations);
  EXPECT_FALSE(r.mesh->pass_warm[1]);
  EXPECT_NE(r.mesh->stopped_by.find("pass 1"), std::string::npos) << r.mesh->stopped_by;
  EXPECT_EQ(r.mesh->segments, (std::vector<int>{20, 20, 20}));  // the first solve's answer kept
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(r.solves, 3);
}

}  // namespace
