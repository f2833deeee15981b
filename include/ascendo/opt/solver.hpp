#pragma once
/// \file
/// Solving a Problem with Ipopt (the backend stays in src/opt), and the result:
/// how the solve ended and the solution as interpolants.
///
/// The solution of a phase is sampled as the transcription defines it: on each
/// segment the state is the cubic Hermite polynomial through (x, f) at the two
/// nodes (it also passes through the midpoint state, by the Hermite defect), and
/// the control is the quadratic through the node, midpoint and node controls.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ascendo/opt/problem.hpp"

namespace ascendo::opt {

enum class HessianMode {
  kExact,          ///< exact Hessian of the Lagrangian by forward-over-reverse AD (Taped)
  kLimitedMemory,  ///< Ipopt's L-BFGS approximation
};

/// The state of the solve after one Ipopt iteration (what Ipopt's iteration log prints).
struct IterationProgress {
  int iteration = 0;                ///< 0 for the starting point, then 1, 2, ...
  double objective = 0.0;           ///< Σ costs at the iterate, SI (as SolveResult::objective)
  double constraint_violation = 0.0;  ///< Ipopt's inf_pr: max. primal infeasibility, scaled problem
  double dual_infeasibility = 0.0;  ///< Ipopt's inf_du
  bool restoration = false;         ///< the iterate belongs to Ipopt's feasibility restoration
};

class SolverSession;

/// Makes glibc's allocator serve blocks up to 256 MiB from the heap and keep up to
/// 512 MiB of freed memory there (mallopt M_MMAP_THRESHOLD, M_TRIM_THRESHOLD), so that
/// the workspace MUMPS allocates and frees at every factorisation reuses pages already
/// mapped instead of faulting in new ones. The freed memory stays resident: the
/// process keeps its peak heap. Process-wide and done once; nothing when the process
/// was started with ASCENDO_RETAIN_FREED_MEMORY=0, with MALLOC_MMAP_THRESHOLD_,
/// MALLOC_TRIM_THRESHOLD_ or MALLOC_TOP_PAD_, or with glibc.malloc tunables in
/// GLIBC_TUNABLES (the user's own settings stay), nor on another C library or one
/// that refuses the threshold (a sanitizer's allocator). Returns true when the
/// threshold was set.
bool retain_freed_memory();

/// The program Ipopt is given for a collocated problem (docs/optimizer.md, "Compressed
/// Hermite–Simpson").
enum class Transcription {
  kSeparated,   ///< every point's state a variable, the Hermite rows constraints
  /// Midpoint states eliminated by their Hermite rows (CondensedNlp): fewer variables
  /// and rows, denser blocks. Their bounds are checked after the solve.
  kCompressed,
};

struct SolverOptions {
  HessianMode hessian = HessianMode::kExact;  ///< the faster one (docs/performance.md)
  double tolerance = 1e-8;           ///< Ipopt `tol` (scaled problem)
  double constraint_tolerance = 1e-8;  ///< Ipopt `constr_viol_tol` (canonical units)
  int max_iterations = 500;
  double max_cpu_time_s = 60.0;
  int print_level = 0;               ///< Ipopt print level 0..12
  int lbfgs_memory = 12;             ///< history of the L-BFGS approximation
  std::string linear_solver = "mumps";
  bool adaptive_barrier = true;      ///< mu_strategy adaptive (else monotone)
  /// List only the structural non-zeros of the Jacobian and Hessian (Nlp); false:
  /// the pieces' dense blocks, the same values in a larger KKT matrix that Debian's
  /// MUMPS 5.5.1 factors faster (docs/performance.md, "Structural sparsity").
  bool structural_sparsity = false;
  Transcription transcription = Transcription::kSeparated;
  /// Keep the memory that the linear solver frees between factorisations in the
  /// process's heap (retain_freed_memory()) instead of returning it to the kernel and
  /// faulting it in again at the next factorisation: 18-20 % of the boosters' solve
  /// time with Debian's MUMPS 5.5.1 (docs/performance.md, "The boosters against
  /// compiled CasADi, and the allocator under MUMPS").
  /// Process-wide, set at the first solve that asks for it; false leaves the allocator
  /// as it is.
  bool retain_freed_memory = true;
  /// Called after every iteration when set (a progress display); it must not throw
  /// (an exception is caught and ignored) and cannot stop the solve.
  std::function<void(const IterationProgress&)> progress;
  /// A solve given a WarmStart with multipliers starts from that primal-dual point
  /// (Ipopt `warm_start_init_point`): the primal is pushed at least this far inside its
  /// bounds (`warm_start_bound_push`, `warm_start_slack_bound_push`), the bound
  /// multipliers at least this far from zero (`warm_start_mult_bound_push`), and the
  /// barrier starts at `warm_start_mu_init` (`mu_init`) instead of Ipopt's 0.1, which would
  /// throw the start away (docs/optimizer.md, "Warm starts").
  double warm_start_bound_push = 1e-6;
  double warm_start_mult_bound_push = 1e-6;
  double warm_start_mu_init = 1e-4;
  /// When set, the solves given these options share one Ipopt application
  /// (SolverSession): a solve of the same layout as the session's last one re-optimises
  /// in place instead of setting Ipopt up again. Copies of the options share the session.
  std::shared_ptr<SolverSession> session;

  bool is_valid() const {
    return tolerance > 0.0 && constraint_tolerance > 0.0 && max_iterations >= 0 &&
           max_cpu_time_s > 0.0 && print_level >= 0 && print_level <= 12 &&
           lbfgs_memory > 0 && !linear_solver.empty() && warm_start_bound_push > 0.0 &&
           warm_start_mult_bound_push > 0.0 && warm_start_mu_init > 0.0;
  }
  /// Throws InputError naming the first invalid field.
  void validate() const;
};

enum class SolveStatus {
  kSolved,
  kSolvedToAcceptableLevel,
  kInfeasible,
  kMaxIterations,
  kMaxTime,
  kSearchDirectionTooSmall,
  kRestorationFailed,
  kEvaluationError,   ///< a model returned non-finite values Ipopt could not avoid
  kInvalidProblem,    ///< Ipopt rejected the problem or options
  kOtherFailure,
};
const char* to_string(SolveStatus s);

/// One phase of the solution with its interpolants.
struct PhaseTrajectory {
  std::string name;
  std::vector<double> time_s;               ///< the 2N+1 points (node, midpoint, node, ...)
  std::vector<Eigen::VectorXd> state;       ///< x at each point
  std::vector<Eigen::VectorXd> state_rate;  ///< f at each point
  std::vector<Eigen::VectorXd> control;     ///< u at each point
  Eigen::VectorXd params;                   ///< static parameters of the dynamics
  std::vector<double> mesh;                 ///< node fractions of the phase (empty: uniform)
  /// Node-midpoint-node triples per collocation segment: 1 for Hermite–Simpson; K for a
  /// Radau phase, whose K + 1 points per segment are given with the midpoints between
  /// them (its state and control polynomials there), `mesh` then the points' fractions.
  int triples_per_segment = 1;

  /// A phase without controls: an unpowered coast (burns have a thrust direction).
  bool is_coast() const { return control.empty() || control.front().size() == 0; }

  double start_time_s() const { return time_s.front(); }
  double end_time_s() const { return time_s.back(); }
  /// Cubic Hermite state at t (clamped to the phase).
  Eigen::VectorXd state_at(double t) const;
  /// Quadratic control at t (clamped to the phase).
  Eigen::VectorXd control_at(double t) const;
};

struct SolveResult {
  SolveStatus status = SolveStatus::kOtherFailure;
  std::string ipopt_status;        ///< Ipopt's own name of the return status
  std::string solver;              ///< the Ipopt build ascendo was compiled against ("Ipopt 3.11.9")
  int iterations = 0;
  double objective = 0.0;          ///< Σ costs, SI
  double max_constraint_violation = 0.0;  ///< canonical units (what Ipopt sees)
  std::string worst_constraint;    ///< the piece of the largest violation
  double wall_time_s = 0.0;
  std::vector<double> z;           ///< last iterate, SI (the guess if Ipopt never ran)
  std::vector<double> constraint_multipliers;  ///< SI
  /// Multipliers of the variable bounds z >= lower and z <= upper (both >= 0), per
  /// variable in the units of constraint_multipliers (Ipopt's z_L, z_U over the variable
  /// scale); empty when Ipopt never reached finalize_solution.
  std::vector<double> bound_multipliers_lower, bound_multipliers_upper;
  bool warm_started = false;       ///< the solve started from a WarmStart's primal-dual point
  bool reused_session = false;     ///< it re-optimised a SolverSession's kept application
  /// "separated" or "compressed" (the program Ipopt solved); "compressed, then separated"
  /// when a compressed answer put a midpoint state outside its bounds and the separated
  /// form was solved from it (`iterations` counts both, the status is the second
  /// solve's); "compressed, then out of time for the separated form" (kMaxTime).
  std::string transcription = "separated";
  std::vector<PhaseTrajectory> phases;

  bool solved() const {
    return status == SolveStatus::kSolved || status == SolveStatus::kSolvedToAcceptableLevel;
  }
  /// One line: status, iterations, objective, violation, time.
  std::string brief_report() const;
};

/// The primal and dual point of an earlier solve of a problem with the same layout
/// (the same variables and constraint rows, in the same order; bounds, targets and fixed
/// values may differ): the start of a related solve (the next payload iteration, the
/// next target of a sweep).
struct WarmStart {
  std::vector<double> z;                       ///< SI, the problem's variables
  std::vector<double> bound_multipliers_lower;  ///< as SolveResult's
  std::vector<double> bound_multipliers_upper;
  std::vector<double> constraint_multipliers;   ///< as SolveResult's

  /// The last iterate and multipliers of `r`.
  static WarmStart from(const SolveResult& r);
  /// The secant predictor of a continuation in a parameter s: the solutions `a` at s = sa
  /// and `b` at s = sb (sa != sb, one layout) extrapolated linearly to s, primal and
  /// multipliers, the bound multipliers kept non-negative. Returns `b` when the two are
  /// not of one layout or sa == sb.
  static WarmStart extrapolated(const WarmStart& a, double sa, const WarmStart& b, double sb, double s);
  /// Primal and multipliers sized for `problem` (else the solve starts cold).
  bool fits(const Problem& problem) const;
};

/// Ipopt's application, kept between the solves of a sequence of related problems (the
/// points of a payload map, the payload iterations of one point). A solve whose problem
/// has the layout of the session's last solve (the same variables and constraint rows,
/// the same Jacobian and Hessian sparsity, the same fixed variables, equality rows and
/// finite bounds) and the same options re-optimises in place (Ipopt's ReOptimizeTNLP with
/// `warm_start_same_structure`): the application, its options and the internal spaces
/// are not built again and MUMPS keeps its symbolic analysis (the ordering of the KKT
/// matrix); bounds, fixed values, the starting point and the functions are the new
/// problem's. Any other solve builds a new application, which the session then keeps.
/// The answers are those of a new application up to the rounding of the factorisation.
/// Not for concurrent solves: one session serves one thread at a time.
class SolverSession {
 public:
  SolverSession();
  ~SolverSession();
  SolverSession(const SolverSession&) = delete;
  SolverSession& operator=(const SolverSession&) = delete;

  int solves() const;         ///< solves run in this session
  int reused_solves() const;  ///< of them, those that re-optimised the kept application
  /// Forgets the kept application (the next solve builds a new one).
  void reset();

  struct Impl;  ///< the Ipopt objects (src/opt/ipopt_solver.cpp)

 private:
  std::unique_ptr<Impl> impl_;
  friend SolveResult solve(const Problem&, const SolverOptions&, const WarmStart&);
};

/// Solves the problem with Ipopt. Never throws for a failed solve: the status says
/// how it ended and `z`/`phases` hold the last iterate. Throws InputError only
/// for invalid options.
SolveResult solve(const Problem& problem, const SolverOptions& options = {});
/// As above, from `warm` when it fits the problem (WarmStart::fits; the result's
/// `warm_started` says so), else from the problem's guess.
SolveResult solve(const Problem& problem, const SolverOptions& options, const WarmStart& warm);

/// The Ipopt release this library was compiled against, e.g. "3.11.9" (IpoptConfig.h).
std::string ipopt_version();

/// Builds the trajectories of every phase from a decision vector (SI).
std::vector<PhaseTrajectory> phase_trajectories(const Problem& problem,
                                                const std::vector<double>& z);

}  // namespace ascendo::opt
