// Segment errors and mesh refinement of a collocation solution (opt/mesh.hpp).
#include "ascendo/opt/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "ascendo/core/error.hpp"

namespace ascendo::opt {

namespace {
// Point fraction j of the mesh `nodes` (node, midpoint, node, ...).
double point_fraction(const std::vector<double>& nodes, std::size_t j) {
  const std::size_t k = j / 2;
  return j % 2 == 0 ? nodes[k] : 0.5 * (nodes[k] + nodes[k + 1]);
}

// The Simpson weight of point j on the mesh `nodes`: 4h/6 at a midpoint, h/6 per
// segment that meets at a node (the weights of Problem::add_lagrange_cost).
double simpson_weight(const std::vector<double>& nodes, std::size_t j) {
  const std::size_t k = j / 2, segments = nodes.size() - 1;
  if (j % 2 == 1) return 4.0 * (nodes[k + 1] - nodes[k]) / 6.0;
  return (k > 0 ? (nodes[k] - nodes[k - 1]) / 6.0 : 0.0) + (k < segments ? (nodes[k + 1] - nodes[k]) / 6.0 : 0.0);
}

// The points of a phase placed on a mesh (Hermite–Simpson or Radau), their fractions
// and their quadrature weights (of Problem::add_lagrange_cost: 0 at a Radau phase's
// last point, which no quadrature reads).
std::size_t point_count(const MeshPlacement::Phase& P) {
  const std::size_t n = P.nodes.size() - 1;
  return P.radau ? n * static_cast<std::size_t>(P.radau->points) + 1 : 2 * n + 1;
}
double fraction(const MeshPlacement::Phase& P, std::size_t j) {
  if (!P.radau) return point_fraction(P.nodes, j);
  const std::size_t K = static_cast<std::size_t>(P.radau->points), k = j / K;
  if (j + 1 == point_count(P)) return 1.0;
  return P.nodes[k] + 0.5 * (1.0 + P.radau->root[j % K]) * (P.nodes[k + 1] - P.nodes[k]);
}
double weight(const MeshPlacement::Phase& P, std::size_t j) {
  if (!P.radau) return simpson_weight(P.nodes, j);
  const std::size_t K = static_cast<std::size_t>(P.radau->points), k = j / K;
  if (j + 1 == point_count(P)) return 0.0;
  return 0.5 * P.radau->weight[j % K] * (P.nodes[k + 1] - P.nodes[k]);
}
int radau_points(const MeshPlacement::Phase& P) { return P.radau ? P.radau->points : 0; }

// y(at) linear between the samples (x increasing), the end values outside them.
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  if (at <= x.front()) return y.front();
  if (at >= x.back()) return y.back();
  const std::size_t b = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double f = (at - x[b - 1]) / (x[b] - x[b - 1]);
  return y[b - 1] + f * (y[b] - y[b - 1]);
}

// How the defect rows of segment k scale with its length h: the Hermite rows' multipliers
// like h, the Simpson rows' not at all (docs/optimizer.md, "Mesh refinement").
constexpr double kHermiteLengthPower = 1.0;

// The point sites of a constraint set (MeshPlacement::Kind::kPointSites), when each of its
// rows reads the variables of exactly one point (phase_of/point_of per variable, -1 for
// the others), K rows per point, the points increasing along one phase.
bool place_point_sites(const ConstraintSet& c, const std::vector<int>& phase_of, const std::vector<int>& point_of,
                       const std::vector<PhaseLayout>& layouts, MeshPlacement::Rows& r) {
  if (r.size == 0) return false;
  std::vector<Entry> entries;
  c.jacobian_structure(entries);
  constexpr int kNone = -1, kMany = -2;
  std::vector<std::pair<int, int>> at(static_cast<std::size_t>(r.size), {kNone, kNone});
  for (const auto& [row, var] : entries) {
    if (row < 0 || row >= r.size || var < 0 || var >= static_cast<int>(phase_of.size())) return false;
    const std::pair<int, int> p{phase_of[static_cast<std::size_t>(var)], point_of[static_cast<std::size_t>(var)]};
    if (p.first < 0) continue;
    auto& a = at[static_cast<std::size_t>(row)];
    if (a.first == kNone) a = p;
    else if (a != p) a.first = kMany;
  }
  if (at.front().first < 0) return false;
  const int phase = at.front().first;
  std::vector<int> points;
  int per_site = 0, run = 0;
  for (std::size_t row = 0; row < at.size(); ++row) {
    if (at[row].first != phase) return false;
    if (row > 0 && at[row] == at[row - 1]) {
      ++run;
    } else {
      if (!points.empty() && (at[row].second <= points.back() || (per_site > 0 && run != per_site))) return false;
      if (!points.empty()) per_site = run;
      points.push_back(at[row].second);
      run = 1;
    }
  }
  if (per_site > 0 && run != per_site) return false;
  per_site = run;
  const PhaseLayout& L = layouts[static_cast<std::size_t>(phase)];
  MeshPlacement::Phase P;
  P.nodes = L.mesh.empty() ? uniform_mesh(L.segments) : L.mesh;
  P.radau = L.radau;
  r.kind = MeshPlacement::Kind::kPointSites;
  r.phase = phase;
  r.per_site = per_site;
  const int collocated = L.points() - (L.radau ? 1 : 0);  // a Radau phase's last point is not
  const bool every_point = static_cast<int>(points.size()) == collocated;
  for (int j : points) r.site_tau.push_back(L.tau(j));
  for (std::size_t s = 0; s < points.size(); ++s) {
    if (every_point) {
      r.site_weight.push_back(weight(P, static_cast<std::size_t>(points[s])));
    } else if (points.size() == 1) {
      r.site_weight.push_back(1.0);
    } else {  // trapezoid weights of the sites' fractions
      const double a = r.site_tau[s > 0 ? s - 1 : s], b = r.site_tau[s + 1 < points.size() ? s + 1 : s];
      r.site_weight.push_back(0.5 * (b - a));
    }
  }
  return true;
}
}  // namespace

std::vector<double> uniform_mesh(int segments) {
  ASCENDO_CHECK(segments >= 1, "uniform_mesh: at least one segment");
  std::vector<double> s(static_cast<std::size_t>(segments) + 1);
  for (int k = 0; k <= segments; ++k) s[static_cast<std::size_t>(k)] = static_cast<double>(k) / segments;
  s.back() = 1.0;
  return s;
}

std::vector<std::vector<double>> segment_errors(const Problem& problem, const SolveResult& result,
                                                const MeshErrorOptions& o) {
  const std::vector<PhaseLayout>& layouts = problem.phases();
  ASCENDO_CHECK(result.phases.size() == layouts.size(), "segment_errors: the result is not of this problem");
  ASCENDO_CHECK(o.max_step_s > 0.0 && o.min_steps >= 1, "segment_errors: bad options");
  std::vector<std::vector<double>> out;
  for (std::size_t p = 0; p < layouts.size(); ++p) {
    const PhaseLayout& L = layouts[p];
    const PhaseTrajectory& ph = result.phases[p];
    const int triples = L.radau ? L.radau->points : 1;  // node-midpoint-node triples per segment
    ASCENDO_CHECK(ph.triples_per_segment == triples &&
                      static_cast<int>(ph.time_s.size()) == 2 * triples * L.segments + 1,
                  "segment_errors: point count");
    const int nx = L.nx;
    Eigen::VectorXd w(nx);
    for (int i = 0; i < nx; ++i) {
      w(i) = problem.scale()[static_cast<std::size_t>(L.state(0)[i])];
      for (const Eigen::VectorXd& x : ph.state) w(i) = std::max(w(i), std::fabs(x(i)));
    }
    const auto rate = [&](double t, const Eigen::VectorXd& x) {
      const Eigen::VectorXd u = L.nu > 0 ? ph.control_at(t) : Eigen::VectorXd(0);
      Eigen::VectorXd f(nx);
      L.dynamics->rate(t, x.data(), u.data(), ph.params.data(), f.data());
      return f;
    };
    // Classical Runge–Kutta from (ta, x) to tb in `steps` equal steps. The control is
    // continuous at the nodes (their point is shared), so a step ending on tb may
    // read the next segment's quadratic there.
    const auto integrate = [&](double ta, double tb, Eigen::VectorXd x, int steps) {
      const double h = (tb - ta) / steps;
      for (int s = 0; s < steps; ++s) {
        const double t = ta + s * h, t1 = s + 1 == steps ? tb : ta + (s + 1) * h;
        const double tm = 0.5 * (t + t1), dt = t1 - t;
        const Eigen::VectorXd k1 = rate(t, x);
        const Eigen::VectorXd k2 = rate(tm, x + 0.5 * dt * k1);
        const Eigen::VectorXd k3 = rate(tm, x + 0.5 * dt * k2);
        const Eigen::VectorXd k4 = rate(t1, x + dt * k3);
        x += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      }
      return x;
    };
    std::vector<double> e(static_cast<std::size_t>(L.segments), 0.0);
    for (int k = 0; k < L.segments; ++k) {
      const std::size_t j0 = static_cast<std::size_t>(2 * triples * k), j1 = j0 + static_cast<std::size_t>(2 * triples);
      const double ta = ph.time_s[j0], tb = ph.time_s[j1];
      const int steps = std::max(o.min_steps, static_cast<int>(std::ceil((tb - ta) / o.max_step_s)));
      // n and 2n steps, extrapolated (x_2n + (x_2n − x_n)/15): the integration error
      // is then far below the collocation's.
      const Eigen::VectorXd coarse = integrate(ta, tb, ph.state[j0], steps);
      Eigen::VectorXd x = integrate(ta, tb, ph.state[j0], 2 * steps);
      x += (x - coarse) / 15.0;
      const double m = (x - ph.state[j1]).cwiseAbs().cwiseQuotient(w).maxCoeff();
      e[static_cast<std::size_t>(k)] = std::isfinite(m) ? m : HUGE_VAL;
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::vector<double> refine_mesh(const std::vector<double>& nodes_in, const std::vector<double>& errors,
                                double tolerance, int max_split) {
  ASCENDO_CHECK(!errors.empty() && tolerance > 0.0 && max_split >= 2, "refine_mesh: bad arguments");
  const std::vector<double> nodes = nodes_in.empty() ? uniform_mesh(static_cast<int>(errors.size())) : nodes_in;
  ASCENDO_CHECK(nodes.size() == errors.size() + 1, "refine_mesh: one error per segment");
  std::vector<double> out{0.0};
  for (std::size_t k = 0; k < errors.size(); ++k) {
    int parts = 1;
    if (errors[k] > tolerance) {
      const double r = std::isfinite(errors[k]) ? std::pow(errors[k] / tolerance, 0.25) : max_split;
      parts = std::clamp(static_cast<int>(std::ceil(r)), 2, max_split);
    }
    const double a = nodes[k], b = nodes[k + 1];
    for (int q = 1; q <= parts; ++q) out.push_back(q == parts ? b : a + (b - a) * q / parts);
  }
  out.back() = 1.0;
  return out;
}

PhaseGuess resample(const PhaseTrajectory& ph, const std::vector<double>& nodes, bool unit_control, int radau_points) {
  ASCENDO_CHECK(ph.time_s.size() >= 3 && nodes.size() >= 2, "resample: empty phase or mesh");
  ASCENDO_CHECK(radau_points >= 0 && radau_points <= kMaxRadauPoints, "resample: Radau points");
  const double t0 = ph.start_time_s(), D = ph.end_time_s() - t0;
  PhaseGuess g;
  MeshPlacement::Phase P;
  P.nodes = nodes;
  if (radau_points > 0) P.radau = radau_rule(radau_points);
  const std::size_t points = point_count(P);
  for (std::size_t j = 0; j < points; ++j) {
    const double t = j + 1 == points ? ph.end_time_s() : t0 + fraction(P, j) * D;
    g.time_s.push_back(t);
    g.state.push_back(ph.state_at(t));
    Eigen::VectorXd u = ph.is_coast() ? Eigen::VectorXd(0) : ph.control_at(t);
    if (unit_control && u.size() > 0 && u.norm() > 0.0) u /= u.norm();
    g.control.push_back(u);
  }
  return g;
}

MeshPlacement place_on_mesh(const Problem& problem) {
  MeshPlacement out;
  out.num_variables = problem.num_variables();
  const std::size_t n = static_cast<std::size_t>(problem.num_variables());
  std::vector<int> phase_of(n, -1), point_of(n, -1);
  const std::vector<PhaseLayout>& layouts = problem.phases();
  for (std::size_t p = 0; p < layouts.size(); ++p) {
    const PhaseLayout& L = layouts[p];
    out.phases.push_back({L.name, L.nx, L.nu, L.first_point, L.mesh.empty() ? uniform_mesh(L.segments) : L.mesh,
                          L.radau});
    for (int j = 0; j < L.points(); ++j)
      for (int a = 0; a < L.stride(); ++a) {
        const std::size_t v = static_cast<std::size_t>(L.state(j).offset + a);
        phase_of[v] = static_cast<int>(p);
        point_of[v] = j;
      }
  }
  for (std::size_t v = 0; v < n; ++v)
    if (phase_of[v] < 0) {
      out.other_variables.push_back(static_cast<int>(v));
      out.other_names.push_back(problem.block_names()[v]);
    }
  for (const std::unique_ptr<ConstraintSet>& c : problem.constraints()) {
    MeshPlacement::Rows r;
    r.name = c->name();
    r.size = c->size();
    for (std::size_t p = 0; p < layouts.size() && r.kind == MeshPlacement::Kind::kOther; ++p)
      if (r.name == "collocation defects (" + layouts[p].name + ")" &&
          r.size == (layouts[p].radau ? layouts[p].nx * (layouts[p].points() - 1)
                                      : 2 * layouts[p].nx * layouts[p].segments)) {
        r.kind = MeshPlacement::Kind::kDefects;
        r.phase = static_cast<int>(p);
      }
    if (r.kind == MeshPlacement::Kind::kOther && !place_point_sites(*c, phase_of, point_of, layouts, r)) {
      r.site_tau.clear();
      r.site_weight.clear();
    }
    out.sets.push_back(std::move(r));
  }
  return out;
}

std::optional<MeshWarmStart> refined_warm_start(const MeshPlacement& from, const SolveResult& sol, const Problem& next) {
  const MeshPlacement to = place_on_mesh(next);
  const std::size_t n_old = static_cast<std::size_t>(from.num_variables);
  std::size_t m_old = 0;
  for (const MeshPlacement::Rows& r : from.sets) m_old += static_cast<std::size_t>(r.size);
  if (sol.z.size() != n_old || sol.bound_multipliers_lower.size() != n_old ||
      sol.bound_multipliers_upper.size() != n_old || sol.constraint_multipliers.size() != m_old)
    return std::nullopt;
  if (from.phases.size() != to.phases.size() || from.sets.size() != to.sets.size() ||
      from.other_names != to.other_names)
    return std::nullopt;
  for (std::size_t p = 0; p < from.phases.size(); ++p)
    if (from.phases[p].name != to.phases[p].name || from.phases[p].nx != to.phases[p].nx ||
        from.phases[p].nu != to.phases[p].nu || radau_points(from.phases[p]) != radau_points(to.phases[p]))
      return std::nullopt;
  for (std::size_t c = 0; c < from.sets.size(); ++c)
    if (from.sets[c].name != to.sets[c].name) return std::nullopt;

  MeshWarmStart out;
  WarmStart& w = out.start;
  const std::size_t n_new = static_cast<std::size_t>(to.num_variables);
  w.z = next.guess();
  w.bound_multipliers_lower.assign(n_new, 0.0);
  w.bound_multipliers_upper.assign(n_new, 0.0);
  const std::vector<double>* old_bounds[] = {&sol.bound_multipliers_lower, &sol.bound_multipliers_upper};
  std::vector<double>* new_bounds[] = {&w.bound_multipliers_lower, &w.bound_multipliers_upper};
  for (std::size_t m = 0; m < from.other_variables.size(); ++m) {
    const std::size_t a = static_cast<std::size_t>(from.other_variables[m]);
    const std::size_t b = static_cast<std::size_t>(to.other_variables[m]);
    w.z[b] = sol.z[a];
    for (int s = 0; s < 2; ++s) (*new_bounds[s])[b] = (*old_bounds[s])[a];
  }
  // Bound multipliers of the point variables: densities, over every point for a control,
  // over the interior points for a state (whose end values are copied); a Radau phase's
  // last control, which no quadrature weighs, is copied as well.
  for (std::size_t p = 0; p < from.phases.size(); ++p) {
    const MeshPlacement::Phase& A = from.phases[p];
    const MeshPlacement::Phase& B = to.phases[p];
    const std::size_t nx = static_cast<std::size_t>(A.nx), stride = nx + static_cast<std::size_t>(A.nu);
    const std::size_t pa = point_count(A), pb = point_count(B);
    const auto var = [stride](const MeshPlacement::Phase& P, std::size_t j, std::size_t c) {
      return static_cast<std::size_t>(P.first_point) + j * stride + c;
    };
    for (int s = 0; s < 2; ++s)
      for (std::size_t c = 0; c < stride; ++c) {
        const std::vector<double>& old = *old_bounds[s];
        std::vector<double>& now = *new_bounds[s];
        // End points left out of the densities (and copied).
        const std::size_t first = c < nx ? 1 : 0, last = c < nx || A.radau ? 1 : 0;
        std::vector<double> tau, density;
        for (std::size_t j = first; j + last < pa; ++j) {
          tau.push_back(fraction(A, j));
          density.push_back(old[var(A, j, c)] / weight(A, j));
        }
        for (std::size_t j = first; j + last < pb; ++j)
          now[var(B, j, c)] = weight(B, j) * interpolate(tau, density, fraction(B, j));
        if (first > 0) now[var(B, 0, c)] = old[var(A, 0, c)];
        if (last > 0) now[var(B, pb - 1, c)] = old[var(A, pa - 1, c)];
      }
  }
  // Constraint multipliers, set by set.
  std::size_t row_old = 0;
  for (std::size_t c = 0; c < from.sets.size(); ++c) {
    const MeshPlacement::Rows& A = from.sets[c];
    const MeshPlacement::Rows& B = to.sets[c];
    const double* old = sol.constraint_multipliers.data() + row_old;
    row_old += static_cast<std::size_t>(A.size);
    const std::size_t row_new = w.constraint_multipliers.size();
    w.constraint_multipliers.resize(row_new + static_cast<std::size_t>(B.size), 0.0);
    double* now = w.constraint_multipliers.data() + row_new;
    if (A.size == B.size) {
      std::copy(old, old + A.size, now);
      out.copied_rows += B.size;
    } else if (A.kind == MeshPlacement::Kind::kDefects && B.kind == MeshPlacement::Kind::kDefects &&
               A.phase == B.phase && from.phases[static_cast<std::size_t>(A.phase)].radau) {
      // Radau rows, one per collocation point and state: Λ_j / w_i estimates the costate,
      // w_i the rule's weight of the point (the rows and the quadrature share h_k / 2).
      const MeshPlacement::Phase& PA = from.phases[static_cast<std::size_t>(A.phase)];
      const MeshPlacement::Phase& PB = to.phases[static_cast<std::size_t>(B.phase)];
      const std::size_t nx = static_cast<std::size_t>(PA.nx), na = point_count(PA) - 1, nb = point_count(PB) - 1;
      const RadauRule& q = *PA.radau;
      const std::size_t K = static_cast<std::size_t>(q.points);
      std::vector<double> tau(na), y(na);
      for (std::size_t i = 0; i < nx; ++i) {
        for (std::size_t j = 0; j < na; ++j) {
          tau[j] = fraction(PA, j);
          y[j] = old[nx * j + i] / q.weight[j % K];
        }
        for (std::size_t j = 0; j < nb; ++j) now[nx * j + i] = q.weight[j % K] * interpolate(tau, y, fraction(PB, j));
      }
      out.interpolated_rows += B.size;
    } else if (A.kind == MeshPlacement::Kind::kDefects && B.kind == MeshPlacement::Kind::kDefects &&
               A.phase == B.phase) {
      const std::vector<double>& sa = from.phases[static_cast<std::size_t>(A.phase)].nodes;
      const std::vector<double>& sb = to.phases[static_cast<std::size_t>(B.phase)].nodes;
      const std::size_t rows = 2 * static_cast<std::size_t>(from.phases[static_cast<std::size_t>(A.phase)].nx);
      const std::size_t ka = sa.size() - 1, kb = sb.size() - 1;
      std::vector<double> centre(ka), y(ka);
      for (std::size_t k = 0; k < ka; ++k) centre[k] = 0.5 * (sa[k] + sa[k + 1]);
      for (std::size_t i = 0; i < rows; ++i) {
        const double power = i < rows / 2 ? kHermiteLengthPower : 0.0;
        for (std::size_t k = 0; k < ka; ++k) y[k] = old[rows * k + i] / std::pow(sa[k + 1] - sa[k], power);
        for (std::size_t k = 0; k < kb; ++k)
          now[rows * k + i] = std::pow(sb[k + 1] - sb[k], power) * interpolate(centre, y, 0.5 * (sb[k] + sb[k + 1]));
      }
      out.interpolated_rows += B.size;
    } else if (A.kind == MeshPlacement::Kind::kPointSites && B.kind == MeshPlacement::Kind::kPointSites &&
               A.phase == B.phase && A.per_site == B.per_site &&
               !from.phases[static_cast<std::size_t>(A.phase)].radau) {
      const std::size_t K = static_cast<std::size_t>(A.per_site);
      std::vector<double> y(A.site_tau.size());
      for (std::size_t o = 0; o < K; ++o) {
        for (std::size_t s = 0; s < y.size(); ++s) y[s] = old[K * s + o] / A.site_weight[s];
        for (std::size_t s = 0; s < B.site_tau.size(); ++s)
          now[K * s + o] = B.site_weight[s] * interpolate(A.site_tau, y, B.site_tau[s]);
      }
      out.interpolated_rows += B.size;
    } else {
      out.zero_rows += B.size;
    }
  }
  return out;
}

}  // namespace ascendo::opt
