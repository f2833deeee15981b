#pragma once
/// \file
/// How accurate a collocation solution is between its points, and a finer mesh
/// where it is not accurate enough.
///
/// The error of segment k of a phase: the phase's own dynamics integrated across the
/// segment from the collocation state at its left node, with the solution's control
/// (the quadratic through node, midpoint and node, PhaseTrajectory::control_at), by
/// classical Runge–Kutta with n steps of at most `max_step_s` (n at least
/// `min_steps`) and with 2n, Richardson-extrapolated, compared with the collocation
/// state at the right node (of a Radau phase: across each segment's K points, with the
/// control polynomial, to the segment's end point):
///
///     e_k = max_i |x_i(RK) − x_i(2k+2)| / w_i,   w_i = max(scale_i, max_j |x_i(j)|)
///
/// scale_i the variable scale of state i (the canonical units of the ascent program:
/// Earth radius, circular speed, start mass), so 1e-7 is 0.64 m and 0.79 mm/s. It is
/// the local error of the Hermite–Simpson step (O(h⁵)), which the re-flight
/// accumulates.
///
/// refine_mesh splits each segment whose error exceeds the tolerance into
/// ceil((e_k / tol)^(1/4)) equal parts (at least 2, at most `max_split`).

#include <optional>
#include <string>
#include <vector>

#include "ascendo/opt/problem.hpp"
#include "ascendo/opt/solver.hpp"

namespace ascendo::opt {

struct MeshErrorOptions {
  double max_step_s = 0.25;  ///< longest Runge–Kutta step
  int min_steps = 8;         ///< Runge–Kutta steps per segment at least (and twice as many)
};

/// The error e_k of every segment of every phase of `result` (one vector per phase,
/// in the problem's order). Requires result.phases from `problem` (same layout).
std::vector<std::vector<double>> segment_errors(const Problem& problem, const SolveResult& result,
                                                const MeshErrorOptions& options = {});

/// The node fractions of a phase's mesh (`nodes` empty: the uniform mesh of
/// errors.size() segments), each segment with e_k > tolerance split into
/// ceil((e_k / tol)^(1/4)) equal parts, clamped to [2, max_split]; the result ends
/// exactly at 1.
std::vector<double> refine_mesh(const std::vector<double>& nodes, const std::vector<double>& errors,
                                double tolerance, int max_split = 8);

/// The node fractions of the uniform mesh of `segments` segments.
std::vector<double> uniform_mesh(int segments);

/// A phase's solution sampled at the 2N+1 points of another mesh of the same span
/// (node fractions `nodes`; with radau_points = K > 0, at the N K + 1 points of a Radau
/// phase on it): the Hermite state and the quadratic control, the control normalised
/// to unit length when `unit_control` (a thrust direction).
PhaseGuess resample(const PhaseTrajectory& phase, const std::vector<double>& nodes, bool unit_control,
                    int radau_points = 0);

/// Where the variables and constraint rows of a problem sit on its phases' meshes: what
/// carries a solution's multipliers onto another mesh of the same program
/// (refined_warm_start). It depends on the problem's layout only (not on a solution).
///
/// A constraint set is one of
///  - the collocation defects of a phase (named as Problem::add_phase names them,
///    2 nx rows per Hermite–Simpson segment, nx per Radau collocation point);
///  - point sites: each row reads the variables of one point of one phase, K rows per
///    point, the points in increasing order (Problem::add_path_constraint);
///  - anything else (boundary conditions, linkage, events, rows over several points),
///    carried only to a problem where its size is the same.
struct MeshPlacement {
  enum class Kind { kDefects, kPointSites, kOther };
  struct Rows {
    std::string name;
    int size = 0;
    Kind kind = Kind::kOther;
    int phase = -1;                  ///< kDefects, kPointSites
    int per_site = 0;                ///< kPointSites: rows per point (K)
    std::vector<double> site_tau;    ///< kPointSites: the phase fraction of each site
    std::vector<double> site_weight; ///< kPointSites: its quadrature weight
  };
  struct Phase {
    std::string name;
    int nx = 0, nu = 0;
    int first_point = -1;
    std::vector<double> nodes;  ///< node fractions (uniform when the layout has none)
    std::shared_ptr<const RadauRule> radau;  ///< the rule of a Radau phase; null: Hermite–Simpson
  };
  std::vector<Phase> phases;
  std::vector<Rows> sets;  ///< one per constraint set, in the problem's order
  /// The variables that are not point variables of a phase (t0, D, parameters,
  /// payload, event times), in index order, and their names (Problem::block_names).
  std::vector<int> other_variables;
  std::vector<std::string> other_names;
  int num_variables = 0;
};

MeshPlacement place_on_mesh(const Problem& problem);

/// A primal-dual start carried from one mesh to another, and how its rows were made.
struct MeshWarmStart {
  WarmStart start;
  int interpolated_rows = 0;  ///< defect and point-site rows interpolated onto the new mesh
  int copied_rows = 0;        ///< rows of a set of unchanged size
  int zero_rows = 0;          ///< rows that could not be carried (multiplier 0)
};

/// The start of `next` (the same program on other meshes, e.g. refine_mesh's) from
/// `solution`, a solve of the problem placed as `from`:
///  - primal: next.guess() at the points (the solution resampled onto the new mesh,
///    which the caller built `next` from), the solution's own values elsewhere;
///  - bound multipliers of a point variable: z_j = w_j ρ(τ_j), the density ρ = z / w
///    of the solution's points interpolated linearly in τ, w_j the Simpson weight of
///    point j (h/6 at a node per adjacent segment, 4h/6 at a midpoint); a state's at the
///    two end points, where a bound acts as a boundary condition, the value itself (and
///    its density from the interior points only);
///  - defect multipliers, per segment at its centre: the Simpson rows' interpolated as
///    they are (they approximate the costate), the Hermite rows' as ν/h (they scale
///    with the segment length h), see docs/optimizer.md ("Mesh refinement");
///  - point-site multipliers: per output, w ρ(τ) as for the bounds, w the Simpson
///    weight of the point when the sites are every point of the phase, else the
///    trapezoid weight of the sites' fractions;
///  - a set of the same size in both problems: copied; any other: 0.
/// On a Radau phase the weight of a point is its quadrature weight h_k w_i / 2 (w_i the
/// rule's), and the defect rows, one per collocation point, carry Λ_j = w_i λ(τ_j) (the
/// rows and the quadrature share h_k / 2, so Λ_j / w_i estimates the costate); its last
/// control, which no quadrature weighs, keeps its bound multipliers as they are; its
/// point-site rows start at 0 (carried as the other rows, they made the passes of the
/// paper's and the boosters' refinements slower: docs/optimizer.md, "Radau collocation").
/// Returns nothing when the problems do not correspond (other phases, another
/// collocation, other constraint sets or other non-point variables) or `solution` has
/// no multipliers.
std::optional<MeshWarmStart> refined_warm_start(const MeshPlacement& from, const SolveResult& solution,
                                                const Problem& next);

}  // namespace ascendo::opt
