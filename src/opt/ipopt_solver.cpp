// Ipopt adapter: a TNLP that forwards to ascendo::opt::Nlp. Callbacks never throw;
// a failed evaluation returns false, which Ipopt handles by backtracking or
// stopping with an error status.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

// The include directory is Ipopt's own (pkg-config's -I.../coin, or ASCENDO_IPOPT_DIR).
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpUtils.hpp>
#include <IpTNLP.hpp>
#include <IpoptConfig.h>

#include "ascendo/opt/condensed.hpp"
#include "ascendo/opt/nlp.hpp"
#include "ascendo/opt/solver.hpp"

namespace ascendo::opt {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// A starting primal-dual point in the solver's scaled values of the program it solves.
struct ScaledStart {
  std::vector<double> x, z_lower, z_upper, lambda;
};

// Bound to one program per solve (bind); a SolverSession keeps the object, because Ipopt
// re-optimises only the TNLP it solved last.
class AscendoTnlp final : public Ipopt::TNLP {
 public:
  void bind(ScaledProgram& nlp, bool exact_hessian, const SolverOptions& options, double objective_scale,
            const ScaledStart* warm) {
    nlp_ = &nlp;
    exact_ = exact_hessian;
    progress_ = &options.progress;
    objective_scale_ = objective_scale;
    finalized_ = false;
    solver_return_ = Ipopt::UNASSIGNED;
    iterations_ = 0;
    objective_scaled_ = 0.0;
    const int n = nlp.num_variables(), m = nlp.num_constraints();
    last_zbar_.resize(n);
    nlp.starting_point(last_zbar_.data());
    last_g_.assign(m, 0.0);
    last_lambda_.assign(m, 0.0);
    warm_ = warm != nullptr;
    warm_zl_.clear();
    warm_zu_.clear();
    if (warm != nullptr) {
      last_zbar_ = warm->x;
      warm_zl_ = warm->z_lower;
      warm_zu_ = warm->z_upper;
      last_lambda_ = warm->lambda;
    }
    last_zl_.assign(n, 0.0);
    last_zu_.assign(n, 0.0);
  }
  // The Nlp dies with its solve: a kept TNLP holds none between solves.
  void unbind() {
    nlp_ = nullptr;
    progress_ = nullptr;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_->num_variables();
    m = nlp_->num_constraints();
    nnz_jac = static_cast<Index>(nlp_->jacobian_rows().size());
    nnz_h = exact_ ? static_cast<Index>(nlp_->hessian_rows().size()) : 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* xl, Number* xu, Index, Number* gl, Number* gu) override {
    nlp_->variable_bounds(xl, xu);
    nlp_->constraint_bounds(gl, gu);
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_L, Number* z_U, Index m,
                          bool init_lambda, Number* lambda) override {
    if (warm_) {
      if (init_x) std::copy(last_zbar_.begin(), last_zbar_.begin() + n, x);
      if (init_z) {
        std::copy(warm_zl_.begin(), warm_zl_.begin() + n, z_L);
        std::copy(warm_zu_.begin(), warm_zu_.begin() + n, z_U);
      }
      if (init_lambda) std::copy(last_lambda_.begin(), last_lambda_.begin() + m, lambda);
      return true;
    }
    if (init_z || init_lambda) return false;
    if (init_x) nlp_->starting_point(x);
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& f) override {
    return guard([&] { return nlp_->objective(x, f); });
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    return guard([&] { return nlp_->gradient(x, g); });
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    return guard([&] { return nlp_->constraints(x, g); });
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index nele, Index* rows, Index* cols,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < nele; ++k) {
        rows[k] = nlp_->jacobian_rows()[k];
        cols[k] = nlp_->jacobian_cols()[k];
      }
      return true;
    }
    return guard([&] { return nlp_->jacobian(x, values); });
  }
  bool eval_h(Index, const Number* x, bool, Number sigma, Index, const Number* lambda, bool,
              Index nele, Index* rows, Index* cols, Number* values) override {
    if (!exact_) return false;
    if (values == nullptr) {
      for (Index k = 0; k < nele; ++k) {
        rows[k] = nlp_->hessian_rows()[k];
        cols[k] = nlp_->hessian_cols()[k];
      }
      return true;
    }
    return guard([&] { return nlp_->hessian(x, sigma, lambda, values); });
  }
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Index iter, Number obj_value, Number inf_pr,
                             Number inf_du, Number, Number, Number, Number, Number, Index,
                             const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (progress_ != nullptr && *progress_) {
      IterationProgress p;
      p.iteration = iter;
      p.objective = obj_value * objective_scale_;
      p.constraint_violation = inf_pr;
      p.dual_infeasibility = inf_du;
      p.restoration = mode == Ipopt::RestorationPhaseMode;
      guard([&] {
        (*progress_)(p);
        return true;
      });
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number* z_L,
                         const Number* z_U, Index m, const Number* g, const Number* lambda,
                         Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    finalized_ = true;
    solver_return_ = status;
    if (x != nullptr) last_zbar_.assign(x, x + n);
    if (g != nullptr) last_g_.assign(g, g + m);
    if (lambda != nullptr) last_lambda_.assign(lambda, lambda + m);
    if (z_L != nullptr) last_zl_.assign(z_L, z_L + n);
    if (z_U != nullptr) last_zu_.assign(z_U, z_U + n);
    objective_scaled_ = obj;
  }

  bool finalized_ = false;
  Ipopt::SolverReturn solver_return_ = Ipopt::UNASSIGNED;
  int iterations_ = 0;
  double objective_scaled_ = 0.0;
  std::vector<double> last_zbar_, last_g_, last_lambda_, last_zl_, last_zu_;
  bool warm_ = false;

 private:
  template <class F>
  static bool guard(F&& f) {
    try {
      return f();
    } catch (...) {
      return false;
    }
  }
  ScaledProgram* nlp_ = nullptr;
  bool exact_ = true;
  const std::function<void(const IterationProgress&)>* progress_ = nullptr;
  double objective_scale_ = 1.0;
  std::vector<double> warm_zl_, warm_zu_;
};

// Ipopt's own default of `mu_init`, restored on a kept application for a cold start.
constexpr double kIpoptDefaultMuInit = 0.1;

SolveStatus map_status(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return SolveStatus::kSolved;
    case Ipopt::Solved_To_Acceptable_Level: return SolveStatus::kSolvedToAcceptableLevel;
    case Ipopt::Infeasible_Problem_Detected: return SolveStatus::kInfeasible;
    case Ipopt::Search_Direction_Becomes_Too_Small: return SolveStatus::kSearchDirectionTooSmall;
    case Ipopt::Maximum_Iterations_Exceeded: return SolveStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded: return SolveStatus::kMaxTime;
#if IPOPT_VERSION_MAJOR * 100 + IPOPT_VERSION_MINOR >= 314
    case Ipopt::Maximum_WallTime_Exceeded: return SolveStatus::kMaxTime;
#endif
    case Ipopt::Restoration_Failed: return SolveStatus::kRestorationFailed;
    case Ipopt::Invalid_Number_Detected: return SolveStatus::kEvaluationError;
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
    case Ipopt::Invalid_Problem_Definition:
    case Ipopt::Invalid_Option: return SolveStatus::kInvalidProblem;
    default: return SolveStatus::kOtherFailure;
  }
}

const char* ipopt_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
#if IPOPT_VERSION_MAJOR * 100 + IPOPT_VERSION_MINOR >= 314
    case Ipopt::Maximum_WallTime_Exceeded: return "Maximum_WallTime_Exceeded";
#endif
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "Unknown";
}

}  // namespace

void SolverOptions::validate() const {
  const char* f = "solver options";
  if (!(tolerance > 0.0)) throw InputError(f, "tolerance", "must be positive");
  if (!(constraint_tolerance > 0.0)) throw InputError(f, "constraint_tolerance", "must be positive");
  if (max_iterations < 0) throw InputError(f, "max_iterations", "must not be negative");
  if (!(max_cpu_time_s > 0.0)) throw InputError(f, "max_cpu_time_s", "must be positive");
  if (print_level < 0 || print_level > 12) throw InputError(f, "print_level", "must be 0..12");
  if (lbfgs_memory < 1) throw InputError(f, "lbfgs_memory", "must be positive");
  if (linear_solver.empty()) throw InputError(f, "linear_solver", "must not be empty");
  if (!(warm_start_bound_push > 0.0)) throw InputError(f, "warm_start_bound_push", "must be positive");
  if (!(warm_start_mult_bound_push > 0.0)) throw InputError(f, "warm_start_mult_bound_push", "must be positive");
  if (!(warm_start_mu_init > 0.0)) throw InputError(f, "warm_start_mu_init", "must be positive");
}

WarmStart WarmStart::from(const SolveResult& r) {
  return {r.z, r.bound_multipliers_lower, r.bound_multipliers_upper, r.constraint_multipliers};
}

WarmStart WarmStart::extrapolated(const WarmStart& a, double sa, const WarmStart& b, double sb, double s) {
  if (!(sa != sb) || !std::isfinite(s) || a.z.size() != b.z.size() ||
      a.constraint_multipliers.size() != b.constraint_multipliers.size() ||
      a.bound_multipliers_lower.size() != b.bound_multipliers_lower.size() ||
      a.bound_multipliers_upper.size() != b.bound_multipliers_upper.size())
    return b;
  const double f = (s - sb) / (sb - sa);
  const auto line = [f](const std::vector<double>& va, const std::vector<double>& vb, bool non_negative) {
    std::vector<double> v(vb.size());
    for (std::size_t i = 0; i < v.size(); ++i) {
      v[i] = vb[i] + f * (vb[i] - va[i]);
      if (non_negative) v[i] = std::max(v[i], 0.0);
    }
    return v;
  };
  return {line(a.z, b.z, false), line(a.bound_multipliers_lower, b.bound_multipliers_lower, true),
          line(a.bound_multipliers_upper, b.bound_multipliers_upper, true),
          line(a.constraint_multipliers, b.constraint_multipliers, false)};
}

bool WarmStart::fits(const Problem& problem) const {
  const std::size_t n = static_cast<std::size_t>(problem.num_variables());
  std::size_t m = 0;
  for (const auto& c : problem.constraints()) m += static_cast<std::size_t>(c->size());
  return z.size() == n && bound_multipliers_lower.size() == n && bound_multipliers_upper.size() == n &&
         constraint_multipliers.size() == m;
}

const char* to_string(SolveStatus s) {
  switch (s) {
    case SolveStatus::kSolved: return "solved";
    case SolveStatus::kSolvedToAcceptableLevel: return "solved to acceptable level";
    case SolveStatus::kInfeasible: return "infeasible";
    case SolveStatus::kMaxIterations: return "maximum iterations";
    case SolveStatus::kMaxTime: return "maximum time";
    case SolveStatus::kSearchDirectionTooSmall: return "search direction too small";
    case SolveStatus::kRestorationFailed: return "restoration failed";
    case SolveStatus::kEvaluationError: return "evaluation error";
    case SolveStatus::kInvalidProblem: return "invalid problem";
    case SolveStatus::kOtherFailure: return "failure";
  }
  return "failure";
}

std::string ipopt_version() { return IPOPT_VERSION; }

std::string SolveResult::brief_report() const {
  std::ostringstream os;
  os << to_string(status) << " (" << ipopt_status << "), " << iterations << " iterations, objective "
     << objective << ", max violation " << max_constraint_violation << ", " << wall_time_s * 1e3
     << " ms";
  return os.str();
}

SolveResult solve(const Problem& problem, const SolverOptions& options) { return solve(problem, options, WarmStart{}); }

namespace {

// What Ipopt's spaces and MUMPS's symbolic analysis depend on: the sizes, the sparsity,
// and which variables are fixed and which bounds exist (Ipopt splits the variables and
// rows by their bounds once, when it builds its spaces).
struct Layout {
  std::vector<int> jac_row, jac_col, hes_row, hes_col;
  std::vector<unsigned char> variable_kind, row_kind;  // bit 0: lower finite, 1: upper finite, 2: fixed/equality
  bool operator==(const Layout& o) const {
    return jac_row == o.jac_row && jac_col == o.jac_col && hes_row == o.hes_row && hes_col == o.hes_col &&
           variable_kind == o.variable_kind && row_kind == o.row_kind;
  }
};

std::vector<unsigned char> bound_kinds(const std::vector<double>& lo, const std::vector<double>& hi) {
  // Ipopt's default nlp_lower_bound_inf / nlp_upper_bound_inf; Nlp sends ±2e19 for none.
  constexpr double kInf = 1e19;
  std::vector<unsigned char> k(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i)
    k[i] = static_cast<unsigned char>((lo[i] > -kInf ? 1 : 0) | (hi[i] < kInf ? 2 : 0) | (lo[i] == hi[i] ? 4 : 0));
  return k;
}

Layout layout_of(const ScaledProgram& nlp, bool exact_hessian) {
  Layout L;
  L.jac_row = nlp.jacobian_rows();
  L.jac_col = nlp.jacobian_cols();
  if (exact_hessian) {
    L.hes_row = nlp.hessian_rows();
    L.hes_col = nlp.hessian_cols();
  }
  const std::size_t n = static_cast<std::size_t>(nlp.num_variables()), m = static_cast<std::size_t>(nlp.num_constraints());
  std::vector<double> lo(n), hi(n), glo(m), ghi(m);
  nlp.variable_bounds(lo.data(), hi.data());
  nlp.constraint_bounds(glo.data(), ghi.data());
  L.variable_kind = bound_kinds(lo, hi);
  L.row_kind = bound_kinds(glo, ghi);
  return L;
}

// The options an application is set up with (all but the progress callback and the session).
bool same_setup(const SolverOptions& a, const SolverOptions& b) {
  return a.hessian == b.hessian && a.tolerance == b.tolerance && a.constraint_tolerance == b.constraint_tolerance &&
         a.max_iterations == b.max_iterations && a.max_cpu_time_s == b.max_cpu_time_s &&
         a.print_level == b.print_level && a.lbfgs_memory == b.lbfgs_memory && a.linear_solver == b.linear_solver &&
         a.adaptive_barrier == b.adaptive_barrier && a.structural_sparsity == b.structural_sparsity &&
         a.transcription == b.transcription &&
         a.warm_start_bound_push == b.warm_start_bound_push &&
         a.warm_start_mult_bound_push == b.warm_start_mult_bound_push && a.warm_start_mu_init == b.warm_start_mu_init;
}

// Statuses after which a kept application is not trusted again.
bool broken(Ipopt::ApplicationReturnStatus st) {
  return st == Ipopt::Internal_Error || st == Ipopt::Unrecoverable_Exception || st == Ipopt::NonIpopt_Exception_Thrown ||
         st == Ipopt::Invalid_Problem_Definition || st == Ipopt::Invalid_Option || st == Ipopt::Insufficient_Memory;
}

}  // namespace

struct SolverSession::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;  // null: none kept
  Ipopt::SmartPtr<AscendoTnlp> tnlp;              // the TNLP `app` solved last
  Layout layout;
  SolverOptions options;                           // without progress and session
  int solves = 0, reused = 0;
  // Ipopt's CPU clock (Ipopt::CpuTime) when `app` first solved: Ipopt 3.11 starts its
  // max_cpu_time clock once per application, so a re-optimisation is allowed the limit
  // plus what the process spent since.
  double cpu_at_build = 0.0;
};

SolverSession::SolverSession() : impl_(std::make_unique<Impl>()) {}
SolverSession::~SolverSession() = default;
int SolverSession::solves() const { return impl_->solves; }
int SolverSession::reused_solves() const { return impl_->reused; }
void SolverSession::reset() {
  impl_->app = nullptr;
  impl_->tnlp = nullptr;
  impl_->layout = Layout{};
}

bool retain_freed_memory() {
  static bool changed = false;
  static std::once_flag once;
  std::call_once(once, [] {
#if defined(__GLIBC__)
    const char* off = std::getenv("ASCENDO_RETAIN_FREED_MEMORY");
    if (off != nullptr && std::string(off) == "0") return;
    for (const char* v : {"MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_"})
      if (std::getenv(v) != nullptr) return;
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (tunables != nullptr && std::string(tunables).find("glibc.malloc.") != std::string::npos) return;
    // MUMPS allocates its workspace anew at every factorisation (Ipopt's mumps_mem_percent
    // 1000 reserves ten times its estimate: 34 MB for the boosters case at 40 segments per
    // phase), by default each block mmapped and faulted in page by page. With the threshold
    // at 256 MiB such blocks come from the heap, and freed memory stays there up to 512 MiB
    // (the trim threshold, best effort). A glibc that refuses the threshold is left as it is.
    changed = mallopt(M_MMAP_THRESHOLD, 256 << 20) == 1;
    if (changed) mallopt(M_TRIM_THRESHOLD, 512 << 20);
#endif
  });
  return changed;
}

SolveResult solve(const Problem& problem, const SolverOptions& options, const WarmStart& warm_start) {
  options.validate();
  if (options.retain_freed_memory) retain_freed_memory();
  const auto start = std::chrono::steady_clock::now();
  SolveResult res;
  Nlp nlp(problem, options.structural_sparsity);
  std::unique_ptr<CondensedNlp> condensed;
  if (options.transcription == Transcription::kCompressed) {
    condensed = std::make_unique<CondensedNlp>(nlp, options.hessian == HessianMode::kExact);
    if (!condensed->eliminates_any()) condensed.reset();
  }
  ScaledProgram& program = condensed ? static_cast<ScaledProgram&>(*condensed) : nlp;
  res.transcription = condensed ? "compressed" : "separated";
  const int n_full = nlp.num_variables(), m_full = nlp.num_constraints();
  const bool warm = warm_start.fits(problem);
  ScaledStart start_point;
  if (warm) {
    // The solver's scaled values: z̄ = z / s, λ̄ = λ s_g, z̄_L = z_L s (the inverse of the reading below).
    const std::vector<double>& s = problem.scale();
    ScaledStart full{std::vector<double>(n_full), std::vector<double>(n_full), std::vector<double>(n_full),
                     std::vector<double>(m_full)};
    nlp.to_scaled(warm_start.z.data(), full.x.data());
    for (int i = 0; i < n_full; ++i) {
      full.z_lower[i] = warm_start.bound_multipliers_lower[i] * s[i];
      full.z_upper[i] = warm_start.bound_multipliers_upper[i] * s[i];
    }
    for (int r = 0; r < m_full; ++r) full.lambda[r] = warm_start.constraint_multipliers[r] * nlp.constraint_scale()[r];
    if (condensed) {
      const int n = condensed->num_variables(), m = condensed->num_constraints();
      start_point = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(m)};
      condensed->restrict_variables(full.x.data(), start_point.x.data());
      condensed->restrict_variables(full.z_lower.data(), start_point.z_lower.data());
      condensed->restrict_variables(full.z_upper.data(), start_point.z_upper.data());
      condensed->restrict_rows(full.lambda.data(), start_point.lambda.data());
    } else {
      start_point = std::move(full);
    }
  }
  const bool exact = options.hessian == HessianMode::kExact;
  SolverSession::Impl* session = options.session ? options.session->impl_.get() : nullptr;
  Layout layout;
  if (session != nullptr) layout = layout_of(program, exact);
  const bool reuse = session != nullptr && IsValid(session->app) && same_setup(session->options, options) &&
                     session->layout == layout;
  Ipopt::SmartPtr<AscendoTnlp> tnlp = reuse ? session->tnlp : Ipopt::SmartPtr<AscendoTnlp>(new AscendoTnlp);
  tnlp->bind(program, exact, options, problem.objective_scale(), warm ? &start_point : nullptr);
  res.warm_started = warm;
  res.reused_session = reuse;
  Ipopt::ApplicationReturnStatus st = Ipopt::Internal_Error;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  const double cpu_at_start = Ipopt::CpuTime();
  try {
    app = reuse ? session->app : Ipopt::SmartPtr<Ipopt::IpoptApplication>(IpoptApplicationFactory());
    auto o = app->Options();
    if (!reuse) {
      app->RethrowNonIpoptException(false);
      o->SetIntegerValue("print_level", options.print_level);
      o->SetStringValue("sb", "yes");
      o->SetNumericValue("tol", options.tolerance);
      o->SetNumericValue("constr_viol_tol", options.constraint_tolerance);
      o->SetIntegerValue("max_iter", options.max_iterations);
      o->SetNumericValue("max_cpu_time", options.max_cpu_time_s);
      o->SetStringValue("linear_solver", options.linear_solver);
      o->SetStringValue("mu_strategy", options.adaptive_barrier ? "adaptive" : "monotone");
      if (options.hessian == HessianMode::kLimitedMemory) {
        o->SetStringValue("hessian_approximation", "limited-memory");
        o->SetIntegerValue("limited_memory_max_history", options.lbfgs_memory);
      }
      o->SetNumericValue("warm_start_bound_push", options.warm_start_bound_push);
      o->SetNumericValue("warm_start_bound_frac", options.warm_start_bound_push);
      o->SetNumericValue("warm_start_slack_bound_push", options.warm_start_bound_push);
      o->SetNumericValue("warm_start_slack_bound_frac", options.warm_start_bound_push);
      o->SetNumericValue("warm_start_mult_bound_push", options.warm_start_mult_bound_push);
      st = app->Initialize();
    } else {
      // The kept spaces and symbolic analysis; the starting point and barrier are this solve's.
      o->SetStringValue("warm_start_same_structure", "yes");
      o->SetNumericValue("max_cpu_time", options.max_cpu_time_s + (cpu_at_start - session->cpu_at_build));
      st = Ipopt::Solve_Succeeded;
    }
    o->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    o->SetNumericValue("mu_init", warm ? options.warm_start_mu_init : kIpoptDefaultMuInit);
    if (st == Ipopt::Solve_Succeeded) {
      st = reuse ? app->ReOptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)))
                 : app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(tnlp)));
      Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
      if (IsValid(stats)) res.iterations = stats->IterationCount();
      else res.iterations = tnlp->iterations_;
    }
  } catch (const std::exception&) {
    st = Ipopt::NonIpopt_Exception_Thrown;
  } catch (...) {
    st = Ipopt::Unrecoverable_Exception;
  }
  tnlp->unbind();
  if (session != nullptr) {
    ++session->solves;
    if (reuse) ++session->reused;
    if (reuse && (broken(st) || st == Ipopt::Maximum_CpuTime_Exceeded)) {
      // The kept application failed where a new one may not: forget it and solve anew.
      options.session->reset();
      --session->solves;
      --session->reused;
      return solve(problem, options, warm_start);
    }
    // Kept only after an iteration: the symbolic analysis exists from the first one on.
    if (!reuse && !broken(st) && tnlp->finalized_ && res.iterations > 0) {
      session->app = app;
      session->tnlp = tnlp;
      session->cpu_at_build = cpu_at_start;
      session->layout = std::move(layout);
      session->options = options;
      session->options.progress = nullptr;
      session->options.session.reset();
    }
  }
  res.status = map_status(st);
  res.ipopt_status = ipopt_name(st);
  res.solver = "Ipopt " + ipopt_version();
  if (!tnlp->finalized_) res.iterations = std::max(res.iterations, tnlp->iterations_);

  // Last iterate (or the guess when Ipopt stopped before iterating) and its multipliers,
  // in the full program: a condensed solve's defined variables from their rows, their
  // rows' multipliers from stationarity, their bound multipliers zero (no bound was
  // imposed on them).
  std::vector<double> zbar(static_cast<std::size_t>(n_full)), lambda(static_cast<std::size_t>(m_full), 0.0),
      zl(static_cast<std::size_t>(n_full), 0.0), zu(static_cast<std::size_t>(n_full), 0.0);
  if (condensed) {
    std::vector<char> defined(static_cast<std::size_t>(n_full), 0);
    for (int v : condensed->eliminated_variables()) defined[v] = 1;
    // The models may throw on a non-finite input (Ipopt's callbacks catch it; here it is
    // caught too and counts as an evaluation that failed).
    const auto evaluates = [](auto&& f) {
      try {
        return f();
      } catch (...) {
        return false;
      }
    };
    if (!evaluates([&] { return condensed->expand(tnlp->last_zbar_.data(), zbar.data()); })) {
      // The defining rows cannot be evaluated there: the defined variables stay at the guess.
      nlp.starting_point(zbar.data());
      for (int i = 0, k = 0; i < n_full; ++i)
        if (!defined[i]) zbar[i] = tnlp->last_zbar_[k++];
    }
    if (!evaluates([&] {
          return condensed->full_multipliers(tnlp->last_zbar_.data(), 1.0, tnlp->last_lambda_.data(), lambda.data());
        })) {
      // The kept rows' multipliers are Ipopt's; the defining rows' stay unknown (zero).
      std::fill(lambda.begin(), lambda.end(), 0.0);
      const std::vector<int>& kept = condensed->kept_rows();
      for (std::size_t k = 0; k < kept.size(); ++k) lambda[kept[k]] = tnlp->last_lambda_[k];
    }
    if (tnlp->finalized_)
      for (int i = 0, k = 0; i < n_full; ++i)
        if (!defined[i]) {
          zl[i] = tnlp->last_zl_[k];
          zu[i] = tnlp->last_zu_[k++];
        }
  } else {
    zbar = tnlp->last_zbar_;
    lambda = tnlp->last_lambda_;
    zl = tnlp->last_zl_;
    zu = tnlp->last_zu_;
  }
  res.z.resize(nlp.num_variables());
  nlp.to_si(zbar.data(), res.z.data());
  std::vector<double> g(nlp.num_constraints(), 0.0);
  if (nlp.constraints(zbar.data(), g.data())) {
    res.max_constraint_violation = 0.0;
    int worst = -1;
    std::vector<double> lo(nlp.num_constraints()), hi(nlp.num_constraints());
    nlp.constraint_bounds(lo.data(), hi.data());
    for (int r = 0; r < nlp.num_constraints(); ++r) {
      const double v = std::max(lo[r] - g[r], g[r] - hi[r]);
      if (v > res.max_constraint_violation) {
        res.max_constraint_violation = v;
        worst = r;
      }
    }
    if (worst >= 0) res.worst_constraint = nlp.constraint_name(worst);
  } else {
    res.max_constraint_violation = std::numeric_limits<double>::infinity();
    res.worst_constraint = "constraints could not be evaluated at the last iterate";
  }
  double f = 0.0;
  if (nlp.objective(zbar.data(), f)) res.objective = f * problem.objective_scale();
  else res.objective = std::numeric_limits<double>::infinity();
  res.constraint_multipliers.resize(nlp.num_constraints());
  for (int r = 0; r < nlp.num_constraints(); ++r)
    res.constraint_multipliers[r] = lambda[r] / nlp.constraint_scale()[r];
  if (tnlp->finalized_) {
    const std::vector<double>& s = problem.scale();
    res.bound_multipliers_lower.resize(nlp.num_variables());
    res.bound_multipliers_upper.resize(nlp.num_variables());
    for (int i = 0; i < nlp.num_variables(); ++i) {
      res.bound_multipliers_lower[i] = zl[i] / s[i];
      res.bound_multipliers_upper[i] = zu[i] / s[i];
    }
  }
  res.phases = phase_trajectories(problem, res.z);
  res.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (condensed && res.solved()) {
    // The compressed program bounds no midpoint state: an answer that leaves a bound is
    // solved again in the separated form, from it.
    bool outside = false;
    for (int v : condensed->eliminated_variables()) {
      const double lo = problem.lower()[v], hi = problem.upper()[v];
      const double tol = options.constraint_tolerance * problem.scale()[v];
      outside = outside || res.z[v] < lo - tol || res.z[v] > hi + tol;
    }
    if (outside) {
      // Its own application (the session keeps the compressed one for the next solves of
      // a sequence) and what is left of the time limit. Its status is the answer's: a
      // compressed answer outside a bound is no answer.
      SolverOptions separated = options;
      separated.transcription = Transcription::kSeparated;
      separated.session.reset();
      separated.max_cpu_time_s = options.max_cpu_time_s - (Ipopt::CpuTime() - cpu_at_start);
      if (!(separated.max_cpu_time_s > 0.0)) {
        res.status = SolveStatus::kMaxTime;
        res.ipopt_status = "Maximum_CpuTime_Exceeded";
        res.transcription = "compressed, then out of time for the separated form";
        return res;
      }
      SolveResult again = solve(problem, separated, WarmStart::from(res));
      again.iterations += res.iterations;
      again.wall_time_s += res.wall_time_s;
      again.warm_started = res.warm_started;
      again.reused_session = res.reused_session;
      again.transcription = "compressed, then separated";
      return again;
    }
  }
  return res;
}

}  // namespace ascendo::opt
