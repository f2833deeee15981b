// A program's derivatives against central differences of its own functions: the
// Jacobian of the constraints, the gradient of the objective and the Hessian of the
// Lagrangian σ f + λᵀ g (from differences of its gradient), at the point y.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "ascendo/opt/nlp.hpp"

namespace derivative_check {

inline void expect_matches_differences(ascendo::opt::ScaledProgram& p, const std::vector<double>& y,
                                       const std::vector<double>& lambda, double sigma, const std::string& what) {
  const int n = p.num_variables(), m = p.num_constraints();
  const double e = 1e-6;
  std::vector<double> jv(p.jacobian_rows().size());
  ASSERT_TRUE(p.jacobian(y.data(), jv.data())) << what;
  std::vector<double> J(static_cast<std::size_t>(n) * m, 0.0);
  for (std::size_t k = 0; k < jv.size(); ++k) J[p.jacobian_rows()[k] * n + p.jacobian_cols()[k]] += jv[k];
  std::vector<double> grad(n), gp(m), gm(m);
  ASSERT_TRUE(p.gradient(y.data(), grad.data())) << what;
  for (int c = 0; c < n; ++c) {
    std::vector<double> yp = y, ym = y;
    yp[c] += e;
    ym[c] -= e;
    ASSERT_TRUE(p.constraints(yp.data(), gp.data())) << what;
    ASSERT_TRUE(p.constraints(ym.data(), gm.data())) << what;
    for (int r = 0; r < m; ++r) {
      const double fd = (gp[r] - gm[r]) / (2 * e);
      ASSERT_NEAR(J[r * n + c], fd, 1e-6 * (1.0 + std::fabs(fd))) << what << ": Jacobian row " << r << " var " << c;
    }
    double fp = 0.0, fm = 0.0;
    ASSERT_TRUE(p.objective(yp.data(), fp)) << what;
    ASSERT_TRUE(p.objective(ym.data(), fm)) << what;
    const double fd = (fp - fm) / (2 * e);
    ASSERT_NEAR(grad[c], fd, 1e-6 * (1.0 + std::fabs(fd))) << what << ": gradient " << c;
  }
  const auto lagrangian_gradient = [&](const std::vector<double>& yy) {
    std::vector<double> gr(n), jj(jv.size());
    EXPECT_TRUE(p.gradient(yy.data(), gr.data()));
    EXPECT_TRUE(p.jacobian(yy.data(), jj.data()));
    for (double& v : gr) v *= sigma;
    for (std::size_t k = 0; k < jj.size(); ++k) gr[p.jacobian_cols()[k]] += lambda[p.jacobian_rows()[k]] * jj[k];
    return gr;
  };
  std::vector<double> hv(p.hessian_rows().size());
  ASSERT_TRUE(p.hessian(y.data(), sigma, lambda.data(), hv.data())) << what;
  std::vector<double> H(static_cast<std::size_t>(n) * n, 0.0);
  for (std::size_t k = 0; k < hv.size(); ++k) {
    const int r = p.hessian_rows()[k], c = p.hessian_cols()[k];
    ASSERT_GE(r, c) << what << ": the Hessian lists its lower triangle";
    H[r * n + c] += hv[k];
    if (r != c) H[c * n + r] += hv[k];
  }
  for (int c = 0; c < n; ++c) {
    std::vector<double> yp = y, ym = y;
    yp[c] += e;
    ym[c] -= e;
    const auto a = lagrangian_gradient(yp), b = lagrangian_gradient(ym);
    for (int r = 0; r < n; ++r) {
      const double fd = (a[r] - b[r]) / (2 * e);
      ASSERT_NEAR(H[r * n + c], fd, 1e-5 * (1.0 + std::fabs(fd))) << what << ": Hessian " << r << "," << c;
    }
  }
}

/// The same at the program's starting point moved by up to ±0.2 in every canonical
/// variable, with multipliers up to ±1 (both drawn from `seed`).
inline void expect_matches_differences_near_start(ascendo::opt::ScaledProgram& p, unsigned seed, double sigma,
                                                  const std::string& what) {
  std::vector<double> y(p.num_variables());
  p.starting_point(y.data());
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.2, 0.2);
  for (double& v : y) v += U(rng);
  std::vector<double> lambda(p.num_constraints());
  for (double& v : lambda) v = 5.0 * U(rng);
  expect_matches_differences(p, y, lambda, sigma, what);
}

}  // namespace derivative_check
