// CVODE and IDA adapters for the ascent state. All SUNDIALS objects are owned by
// RAII wrappers; every return code is checked and reported as a SolveError.
#include "sim/ode_integrator.hpp"

#include <cvode/cvode.h>
#include <ida/ida.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cfloat>
#include <cmath>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <utility>

#include "ascendo/core/error.hpp"

namespace ascendo::detail {
namespace {

constexpr int kN = 7;

void check(int flag, const char* call) {
  if (flag < 0) {
    throw SolveError(std::string("SUNDIALS call ") + call + " failed with code " +
                     std::to_string(flag));
  }
}

template <class P>
P* check_ptr(P* p, const char* call) {
  if (p == nullptr) throw SolveError(std::string("SUNDIALS call ") + call + " returned null");
  return p;
}

// ---- fixed-size N_Vector -----------------------------------------------------
// A 7-element N_Vector for CVODE. The ascent state is tiny, so the cost of
// SUNDIALS' serial vector is almost all in the generic length handling, the
// special-case dispatch and the call chain of each operation (a CVODE Adams step
// on the paper case makes about 50 vector calls, 30 of them linear sums, most in
// the Nordsieck prediction). These kernels have a compile-time length and reach
// the data through one pointer.
//
// Every operation performs the same floating-point operations, in the same order,
// as the serial vector of SUNDIALS 6.4 (nvector_serial.c), including its special
// cases that change the rounding (a*(x+y) when a == b, a*(x-y) when a == -b, and
// the two-vector linear combination that goes through the linear sum), so the
// integration is identical to the last bit (tests/sim/test_fixed_nvector.cpp
// compares every operation with the serial vector, bit for bit; a build that let
// the compiler contract a*x + b*y into fused multiply-adds would fail it).
//
// It fills SUNDIALS' operation table field by field and copies the kernels of one
// release, so it is compiled only for the releases it was checked against (6.4.x,
// ASCENDO_FIXED_NVECTOR_VERIFIED below) and only when the CMake option
// ASCENDO_FIXED_NVECTOR (ON by default for those releases) passes
// ASCENDO_FIXED_NVECTOR=1. Any other build integrates on SUNDIALS' own serial vector
// with its fused kernels: the same numbers, more slowly (tests/sim/test_serial_fallback.cpp
// flies the paper case on it).
#define ASCENDO_FIXED_NVECTOR_VERIFIED (SUNDIALS_VERSION_MAJOR == 6 && SUNDIALS_VERSION_MINOR == 4)
#if defined(ASCENDO_FIXED_NVECTOR) && ASCENDO_FIXED_NVECTOR && ASCENDO_FIXED_NVECTOR_VERIFIED
#define ASCENDO_USE_FIXED7 1
#else
#define ASCENDO_USE_FIXED7 0
#endif

#if ASCENDO_USE_FIXED7
namespace fixed7 {

// One allocation per vector: the generic header, its operation table, and the data.
struct Block {
  _generic_N_Vector header;
  _generic_N_Vector_Ops ops;
  double* data = nullptr;  // `storage`, or a caller's array (N_VSetArrayPointer)
  double storage[kN];
};

inline double* d(N_Vector v) { return static_cast<Block*>(v->content)->data; }

// sqrt of a non-negative sum, as SUNRsqrt (0 for a non-positive argument).
inline double rsqrt(double x) { return x <= 0.0 ? 0.0 : std::sqrt(x); }

N_Vector_ID get_id(N_Vector) { return SUNDIALS_NVEC_CUSTOM; }

// A block wired to its own header and operation table (table and data unset).
Block* alloc(SUNContext ctx) {
  auto* b = new (std::nothrow) Block{};
  if (b == nullptr) return nullptr;
  b->header.content = b;
  b->header.ops = &b->ops;
  b->header.sunctx = ctx;
  return b;
}

N_Vector clone_empty(N_Vector w) {
  if (w == nullptr) return nullptr;
  Block* b = alloc(w->sunctx);
  if (b == nullptr) return nullptr;
  b->ops = *w->ops;
  return &b->header;
}

N_Vector clone(N_Vector w) {
  N_Vector v = clone_empty(w);
  if (v != nullptr) {
    Block* b = static_cast<Block*>(v->content);
    b->data = b->storage;
  }
  return v;
}

void destroy(N_Vector v) {
  if (v != nullptr) delete static_cast<Block*>(v->content);
}

void space(N_Vector, sunindextype* lrw, sunindextype* liw) {
  *lrw = kN;
  *liw = 1;
}
double* get_array(N_Vector v) { return d(v); }
void set_array(double* p, N_Vector v) { static_cast<Block*>(v->content)->data = p; }
sunindextype length(N_Vector) { return kN; }

// z = a x + b y, with the serial vector's rounding in every case (z may be x or y).
inline void lin_sum(double a, const double* x, double b, const double* y, double* z) {
  if (a == b) {
    for (int i = 0; i < kN; ++i) z[i] = a * (x[i] + y[i]);
  } else if (a == -b) {
    for (int i = 0; i < kN; ++i) z[i] = a * (x[i] - y[i]);
  } else {
    for (int i = 0; i < kN; ++i) z[i] = a * x[i] + b * y[i];
  }
}
void linear_sum(double a, N_Vector x, double b, N_Vector y, N_Vector z) { lin_sum(a, d(x), b, d(y), d(z)); }

void constant(double c, N_Vector z) {
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = c;
}
void prod(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = d(x), *yd = d(y);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = xd[i] * yd[i];
}
void v_div(N_Vector x, N_Vector y, N_Vector z) {
  const double *xd = d(x), *yd = d(y);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = xd[i] / yd[i];
}
void scale(double c, N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = c * xd[i];
}
void v_abs(N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = std::fabs(xd[i]);
}
void inv(N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = 1.0 / xd[i];
}
void add_const(N_Vector x, double b, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = xd[i] + b;
}
inline double dot(const double* x, const double* y) {
  double s = 0.0;
  for (int i = 0; i < kN; ++i) s += x[i] * y[i];
  return s;
}
double dot_prod(N_Vector x, N_Vector y) { return dot(d(x), d(y)); }
double max_norm(N_Vector x) {
  const double* xd = d(x);
  double m = 0.0;
  for (int i = 0; i < kN; ++i)
    if (std::fabs(xd[i]) > m) m = std::fabs(xd[i]);
  return m;
}
inline double wsqr_sum(const double* x, const double* w) {
  double s = 0.0;
  for (int i = 0; i < kN; ++i) {
    const double p = x[i] * w[i];
    s += p * p;
  }
  return s;
}
double wsqr_sum_local(N_Vector x, N_Vector w) { return wsqr_sum(d(x), d(w)); }
double wrms_norm(N_Vector x, N_Vector w) { return rsqrt(wsqr_sum(d(x), d(w)) / kN); }
inline double wsqr_sum_mask(const double* x, const double* w, const double* id) {
  double s = 0.0;
  for (int i = 0; i < kN; ++i) {
    if (id[i] > 0.0) {
      const double p = x[i] * w[i];
      s += p * p;
    }
  }
  return s;
}
double wsqr_sum_mask_local(N_Vector x, N_Vector w, N_Vector id) { return wsqr_sum_mask(d(x), d(w), d(id)); }
double wrms_norm_mask(N_Vector x, N_Vector w, N_Vector id) {
  return rsqrt(wsqr_sum_mask(d(x), d(w), d(id)) / kN);
}
double v_min(N_Vector x) {
  const double* xd = d(x);
  double m = xd[0];
  for (int i = 1; i < kN; ++i)
    if (xd[i] < m) m = xd[i];
  return m;
}
double wl2_norm(N_Vector x, N_Vector w) { return rsqrt(wsqr_sum(d(x), d(w))); }
double l1_norm(N_Vector x) {
  const double* xd = d(x);
  double s = 0.0;
  for (int i = 0; i < kN; ++i) s += std::fabs(xd[i]);
  return s;
}
void compare(double c, N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  for (int i = 0; i < kN; ++i) zd[i] = std::fabs(xd[i]) >= c ? 1.0 : 0.0;
}
sunbooleantype inv_test(N_Vector x, N_Vector z) {
  const double* xd = d(x);
  double* zd = d(z);
  sunbooleantype no_zero = SUNTRUE;
  for (int i = 0; i < kN; ++i) {
    if (xd[i] == 0.0) {
      no_zero = SUNFALSE;
    } else {
      zd[i] = 1.0 / xd[i];
    }
  }
  return no_zero;
}
sunbooleantype constr_mask(N_Vector c, N_Vector x, N_Vector m) {
  const double *cd = d(c), *xd = d(x);
  double* md = d(m);
  bool violated = false;
  for (int i = 0; i < kN; ++i) {
    md[i] = 0.0;
    if (cd[i] == 0.0) continue;
    if ((std::fabs(cd[i]) > 1.5 && xd[i] * cd[i] <= 0.0) || (std::fabs(cd[i]) > 0.5 && xd[i] * cd[i] < 0.0)) {
      md[i] = 1.0;
      violated = true;
    }
  }
  return violated ? SUNFALSE : SUNTRUE;
}
double min_quotient(N_Vector num, N_Vector denom) {
  const double *nd = d(num), *dd = d(denom);
  bool first = true;
  double m = DBL_MAX;
  for (int i = 0; i < kN; ++i) {
    if (dd[i] == 0.0) continue;
    const double q = nd[i] / dd[i];
    if (first) {
      m = q;
      first = false;
    } else {
      m = std::min(m, q);
    }
  }
  return m;
}

// ---- fused and vector-array operations ----
// z = sum c[i] X[i]: one vector is a scaling and two a linear sum, as in the
// serial vector; otherwise c[0] X[0] plus the terms in index order.
inline void lin_comb(int nvec, const double* c, N_Vector* X, N_Vector z) {
  double* zd = d(z);
  if (nvec == 1) {
    const double* xd = d(X[0]);
    for (int j = 0; j < kN; ++j) zd[j] = c[0] * xd[j];
    return;
  }
  if (nvec == 2) {
    lin_sum(c[0], d(X[0]), c[1], d(X[1]), zd);
    return;
  }
  bool aliased = false;  // z among the later terms: keep the serial loop order
  for (int i = 1; i < nvec; ++i) aliased = aliased || X[i] == z;
  if (!aliased) {
    double acc[kN];
    const double* x0 = d(X[0]);
    for (int j = 0; j < kN; ++j) acc[j] = c[0] * x0[j];
    for (int i = 1; i < nvec; ++i) {
      const double* xd = d(X[i]);
      const double ci = c[i];
      for (int j = 0; j < kN; ++j) acc[j] += ci * xd[j];
    }
    for (int j = 0; j < kN; ++j) zd[j] = acc[j];
    return;
  }
  const double* x0 = d(X[0]);
  for (int j = 0; j < kN; ++j) zd[j] = c[0] * x0[j];
  for (int i = 1; i < nvec; ++i) {
    const double* xd = d(X[i]);
    for (int j = 0; j < kN; ++j) zd[j] += c[i] * xd[j];
  }
}
int linear_combination(int nvec, double* c, N_Vector* X, N_Vector z) {
  if (nvec < 1) return -1;
  lin_comb(nvec, c, X, z);
  return 0;
}
int scale_add_multi(int nvec, double* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  const double* xd = d(x);
  for (int i = 0; i < nvec; ++i) {
    const double* yd = d(Y[i]);
    double* zd = d(Z[i]);
    for (int j = 0; j < kN; ++j) zd[j] = a[i] * xd[j] + yd[j];
  }
  return 0;
}
int dot_prod_multi(int nvec, N_Vector x, N_Vector* Y, double* out) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) out[i] = dot(d(x), d(Y[i]));
  return 0;
}
int linear_sum_array(int nvec, double a, N_Vector* X, double b, N_Vector* Y, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) lin_sum(a, d(X[i]), b, d(Y[i]), d(Z[i]));
  return 0;
}
int scale_array(int nvec, double* c, N_Vector* X, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) scale(c[i], X[i], Z[i]);
  return 0;
}
int const_array(int nvec, double c, N_Vector* Z) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) constant(c, Z[i]);
  return 0;
}
int wrms_norm_array(int nvec, N_Vector* X, N_Vector* W, double* nrm) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm(X[i], W[i]);
  return 0;
}
int wrms_norm_mask_array(int nvec, N_Vector* X, N_Vector* W, N_Vector id, double* nrm) {
  if (nvec < 1) return -1;
  for (int i = 0; i < nvec; ++i) nrm[i] = wrms_norm_mask(X[i], W[i], id);
  return 0;
}
int scale_add_multi_array(int nvec, int nsum, double* a, N_Vector* X, N_Vector** Y, N_Vector** Z) {
  if (nvec < 1 || nsum < 1) return -1;
  for (int i = 0; i < nvec; ++i) {
    const double* xd = d(X[i]);
    for (int j = 0; j < nsum; ++j) {
      const double* yd = d(Y[j][i]);
      double* zd = d(Z[j][i]);
      for (int k = 0; k < kN; ++k) zd[k] = a[j] * xd[k] + yd[k];
    }
  }
  return 0;
}
int linear_combination_array(int nvec, int nsum, double* c, N_Vector** X, N_Vector* Z) {
  if (nvec < 1 || nsum < 1) return -1;
  constexpr int kMaxTerms = 16;  // CVODE sums at most q_max + 1 = 13 vectors
  N_Vector local[kMaxTerms];
  std::vector<N_Vector> heap;
  N_Vector* terms = local;
  if (nsum > kMaxTerms) {
    heap.resize(nsum);
    terms = heap.data();
  }
  for (int j = 0; j < nvec; ++j) {
    for (int i = 0; i < nsum; ++i) terms[i] = X[i][j];
    lin_comb(nsum, c, terms, Z[j]);
  }
  return 0;
}

// A new vector with the operation table filled in.
N_Vector make(SUNContext ctx) {
  Block* b = alloc(ctx);
  if (b == nullptr) return nullptr;
  b->data = b->storage;
  _generic_N_Vector_Ops& o = b->ops;
  o.nvgetvectorid = get_id;
  o.nvclone = clone;
  o.nvcloneempty = clone_empty;
  o.nvdestroy = destroy;
  o.nvspace = space;
  o.nvgetarraypointer = get_array;
  o.nvsetarraypointer = set_array;
  o.nvgetlength = length;
  o.nvgetlocallength = length;
  o.nvlinearsum = linear_sum;
  o.nvconst = constant;
  o.nvprod = prod;
  o.nvdiv = v_div;
  o.nvscale = scale;
  o.nvabs = v_abs;
  o.nvinv = inv;
  o.nvaddconst = add_const;
  o.nvdotprod = dot_prod;
  o.nvmaxnorm = max_norm;
  o.nvwrmsnorm = wrms_norm;
  o.nvwrmsnormmask = wrms_norm_mask;
  o.nvmin = v_min;
  o.nvwl2norm = wl2_norm;
  o.nvl1norm = l1_norm;
  o.nvcompare = compare;
  o.nvinvtest = inv_test;
  o.nvconstrmask = constr_mask;
  o.nvminquotient = min_quotient;
  o.nvlinearcombination = linear_combination;
  o.nvscaleaddmulti = scale_add_multi;
  o.nvdotprodmulti = dot_prod_multi;
  o.nvlinearsumvectorarray = linear_sum_array;
  o.nvscalevectorarray = scale_array;
  o.nvconstvectorarray = const_array;
  o.nvwrmsnormvectorarray = wrms_norm_array;
  o.nvwrmsnormmaskvectorarray = wrms_norm_mask_array;
  o.nvscaleaddmultivectorarray = scale_add_multi_array;
  o.nvlinearcombinationvectorarray = linear_combination_array;
  o.nvdotprodlocal = dot_prod;
  o.nvmaxnormlocal = max_norm;
  o.nvminlocal = v_min;
  o.nvl1normlocal = l1_norm;
  o.nvinvtestlocal = inv_test;
  o.nvconstrmasklocal = constr_mask;
  o.nvminquotientlocal = min_quotient;
  o.nvwsqrsumlocal = wsqr_sum_local;
  o.nvwsqrsummasklocal = wsqr_sum_mask_local;
  o.nvdotprodmultilocal = dot_prod_multi;
  return &b->header;
}

}  // namespace fixed7
#endif  // ASCENDO_USE_FIXED7

// ---- move-only owners ------------------------------------------------------
class Context {
 public:
  Context() { check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create"); }
  ~Context() {
    if (ctx_) SUNContext_Free(&ctx_);
  }
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;
  SUNContext get() const { return ctx_; }

 private:
  SUNContext ctx_ = nullptr;
};

// Which N_Vector implementation backs an integrator's vectors. CVODE's Adams
// method with fixed-point iteration needs only vector operations and uses the
// fixed-size vector where it is compiled in; the dense linear solvers (BDF, IDA)
// accept only SUNDIALS' serial vector.
enum class VectorKind { kSerial, kFixed7 };

class Vector {
 public:
  Vector(SUNContext ctx, VectorKind kind) : v_(check_ptr(create(ctx, kind), "N_VNew")) {}
  ~Vector() {
    if (v_) N_VDestroy(v_);
  }
  Vector(const Vector&) = delete;
  Vector& operator=(const Vector&) = delete;
  N_Vector get() const { return v_; }
  double* data() const { return N_VGetArrayPointer(v_); }
  void set(const Vec7<double>& x) { std::memcpy(data(), x.data(), sizeof(double) * kN); }
  Vec7<double> value() const { return Eigen::Map<const Vec7<double>>(data()); }

 private:
  static N_Vector create(SUNContext ctx, VectorKind kind) {
#if ASCENDO_USE_FIXED7
    if (kind == VectorKind::kFixed7) return fixed7::make(ctx);
#else
    (void)kind;  // the serial vector for every integrator
#endif
    N_Vector v = check_ptr(N_VNew_Serial(kN, ctx), "N_VNew_Serial");
    // Fused kernels: one call per linear combination in the Nordsieck updates
    // instead of one per term; for 7 states the per-call overhead dominates.
    check(N_VEnableFusedOps_Serial(v, SUNTRUE), "N_VEnableFusedOps_Serial");
    return v;
  }
  N_Vector v_;
};

class Matrix {
 public:
  Matrix(SUNContext ctx) : m_(check_ptr(SUNDenseMatrix(kN, kN, ctx), "SUNDenseMatrix")) {}
  ~Matrix() {
    if (m_) SUNMatDestroy(m_);
  }
  Matrix(const Matrix&) = delete;
  Matrix& operator=(const Matrix&) = delete;
  SUNMatrix get() const { return m_; }

 private:
  SUNMatrix m_;
};

class LinearSolver {
 public:
  LinearSolver(N_Vector y, SUNMatrix A, SUNContext ctx)
      : ls_(check_ptr(SUNLinSol_Dense(y, A, ctx), "SUNLinSol_Dense")) {}
  ~LinearSolver() {
    if (ls_) SUNLinSolFree(ls_);
  }
  LinearSolver(const LinearSolver&) = delete;
  LinearSolver& operator=(const LinearSolver&) = delete;
  SUNLinearSolver get() const { return ls_; }

 private:
  SUNLinearSolver ls_;
};

class FixedPointSolver {
 public:
  FixedPointSolver(N_Vector y, SUNContext ctx)
      : nls_(check_ptr(SUNNonlinSol_FixedPoint(y, 0, ctx), "SUNNonlinSol_FixedPoint")) {}
  ~FixedPointSolver() {
    if (nls_) SUNNonlinSolFree(nls_);
  }
  FixedPointSolver(const FixedPointSolver&) = delete;
  FixedPointSolver& operator=(const FixedPointSolver&) = delete;
  SUNNonlinearSolver get() const { return nls_; }

 private:
  SUNNonlinearSolver nls_;
};

// Absolute tolerances per component: position, velocity, mass.
void fill_atol(const SimOptions& o, Vector& v) {
  double* a = v.data();
  for (int k = 0; k < 3; ++k) a[k] = o.atol_position_m;
  for (int k = 3; k < 6; ++k) a[k] = o.atol_velocity_mps;
  a[6] = o.atol_mass_kg;
}

// Exceptions raised inside callbacks are parked here and rethrown once the
// SUNDIALS call has returned.
class CallbackGuard {
 protected:
  void rethrow_callback_error() {
    if (error_) {
      std::exception_ptr e = error_;
      error_ = nullptr;
      std::rethrow_exception(e);
    }
  }
  // The system's f and g, with any exception parked instead of unwinding through
  // SUNDIALS. Returns 0 on success, 1 for a recoverable failure (the integrator
  // retries with a smaller step), -1 after an exception.
  int eval_rhs(const OdeSystem& sys, double t, N_Vector y, Vec7<double>& dx) {
    try {
      const Eigen::Map<const Vec7<double>> x(N_VGetArrayPointer(y));
      return sys.rhs(t, x, dx) && dx.allFinite() ? 0 : 1;
    } catch (...) {
      error_ = std::current_exception();
      return -1;
    }
  }
  int eval_roots(const OdeSystem& sys, double t, N_Vector y, double* g) {
    try {
      const Eigen::Map<const Vec7<double>> x(N_VGetArrayPointer(y));
      sys.roots(t, x, g);
      return 0;
    } catch (...) {
      error_ = std::current_exception();
      return -1;
    }
  }
  std::exception_ptr error_;
};

// Running totals over segments: the backends' counters restart with every ReInit.
IntegratorStats plus(IntegratorStats a, const IntegratorStats& b) {
  a.steps += b.steps;
  a.rhs_evaluations += b.rhs_evaluations;
  a.root_evaluations += b.root_evaluations;
  return a;
}

// ---- CVODE -------------------------------------------------------------------
class CvodeIntegrator final : public OdeIntegrator, private CallbackGuard {
 public:
  CvodeIntegrator(const SimOptions& o, bool bdf)
      : opt_(o), bdf_(bdf), y_(ctx_.get(), kind(bdf)), atol_(ctx_.get(), kind(bdf)),
        work_(ctx_.get(), kind(bdf)) {
    fill_atol(o, atol_);
  }
  ~CvodeIntegrator() override { free_mem(); }

  void start(const OdeSystem& sys, double t0, const Vec7<double>& x0, double t_stop) override {
    sys_ = &sys;
    y_.set(x0);
    if (mem_ == nullptr) {
      mem_ = check_ptr(CVodeCreate(bdf_ ? CV_BDF : CV_ADAMS, ctx_.get()), "CVodeCreate");
      check(CVodeInit(mem_, &CvodeIntegrator::f, t0, y_.get()), "CVodeInit");
      check(CVodeSVtolerances(mem_, opt_.rtol, atol_.get()), "CVodeSVtolerances");
      check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
      check(CVodeSetMaxNumSteps(mem_, opt_.max_steps), "CVodeSetMaxNumSteps");
      // Root functions that start at zero (r-dot and dq/dt on the pad) are expected.
      check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
      if (bdf_) {
        A_ = std::make_unique<Matrix>(ctx_.get());
        ls_ = std::make_unique<LinearSolver>(y_.get(), A_->get(), ctx_.get());
        check(CVodeSetLinearSolver(mem_, ls_->get(), A_->get()), "CVodeSetLinearSolver");
      } else {
        nls_ = std::make_unique<FixedPointSolver>(y_.get(), ctx_.get());
        check(CVodeSetNonlinearSolver(mem_, nls_->get()), "CVodeSetNonlinearSolver");
      }
    } else {
      accumulate();
      check(CVodeReInit(mem_, t0, y_.get()), "CVodeReInit");
    }
    nroots_ = sys.num_roots();
    check(CVodeRootInit(mem_, nroots_, nroots_ > 0 ? &CvodeIntegrator::g : nullptr), "CVodeRootInit");
    if (nroots_ > 0) {
      dirs_.assign(nroots_, 0);
      sys.root_directions(dirs_.data());
      check(CVodeSetRootDirection(mem_, dirs_.data()), "CVodeSetRootDirection");
    }
    check(CVodeSetStopTime(mem_, t_stop), "CVodeSetStopTime");
    t_stop_ = t_stop;
    ++segments_;
  }

  AdvanceStatus step(double& t, Vec7<double>& x, std::vector<int>& roots_found) override {
    const int flag = CVode(mem_, t_stop_, y_.get(), &t, CV_ONE_STEP);
    rethrow_callback_error();
    check(flag, "CVode");
    x = y_.value();
    if (flag == CV_ROOT_RETURN) {
      roots_found.assign(nroots_, 0);
      check(CVodeGetRootInfo(mem_, roots_found.data()), "CVodeGetRootInfo");
      return AdvanceStatus::kRoot;
    }
    return flag == CV_TSTOP_RETURN ? AdvanceStatus::kReachedStop : AdvanceStatus::kStep;
  }

  void interpolate(double t, Vec7<double>& x) override {
    check(CVodeGetDky(mem_, t, 0, work_.get()), "CVodeGetDky");
    x = work_.value();
  }

  IntegratorStats stats() const override {
    IntegratorStats s = mem_ ? plus(acc_, counters()) : acc_;
    s.segments = segments_;
    return s;
  }

 private:
  static VectorKind kind(bool bdf) { return bdf ? VectorKind::kSerial : VectorKind::kFixed7; }
  static int f(double t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<CvodeIntegrator*>(user);
    Vec7<double> dx;
    const int flag = self->eval_rhs(*self->sys_, t, y, dx);
    if (flag == 0) std::memcpy(N_VGetArrayPointer(ydot), dx.data(), sizeof(double) * kN);
    return flag;
  }
  static int g(double t, N_Vector y, double* gout, void* user) {
    auto* self = static_cast<CvodeIntegrator*>(user);
    return self->eval_roots(*self->sys_, t, y, gout);
  }
  // CVODE's counters of the current segment.
  IntegratorStats counters() const {
    IntegratorStats c;
    CVodeGetNumSteps(mem_, &c.steps);
    CVodeGetNumRhsEvals(mem_, &c.rhs_evaluations);
    CVodeGetNumGEvals(mem_, &c.root_evaluations);
    return c;
  }
  void accumulate() { acc_ = plus(acc_, counters()); }
  void free_mem() {
    if (mem_) CVodeFree(&mem_);
  }

  SimOptions opt_;
  bool bdf_;
  Context ctx_;
  Vector y_, atol_, work_;
  double t_stop_ = 0.0;
  std::unique_ptr<Matrix> A_;
  std::unique_ptr<LinearSolver> ls_;
  std::unique_ptr<FixedPointSolver> nls_;
  void* mem_ = nullptr;
  const OdeSystem* sys_ = nullptr;
  int nroots_ = 0;
  std::vector<int> dirs_;
  IntegratorStats acc_;
  int segments_ = 0;
};

// ---- IDA ---------------------------------------------------------------------
class IdaIntegrator final : public OdeIntegrator, private CallbackGuard {
 public:
  explicit IdaIntegrator(const SimOptions& o)
      : opt_(o), yy_(ctx_.get(), VectorKind::kSerial), yp_(ctx_.get(), VectorKind::kSerial),
        atol_(ctx_.get(), VectorKind::kSerial), work_(ctx_.get(), VectorKind::kSerial) {
    fill_atol(o, atol_);
  }
  ~IdaIntegrator() override {
    if (mem_) IDAFree(&mem_);
  }

  void start(const OdeSystem& sys, double t0, const Vec7<double>& x0, double t_stop) override {
    sys_ = &sys;
    yy_.set(x0);
    Vec7<double> dx;
    if (!sys.rhs(t0, x0, dx)) throw SolveError("IDA: right-hand side fails at the initial state");
    yp_.set(dx);  // consistent initial derivative of the explicit ODE
    if (mem_ == nullptr) {
      mem_ = check_ptr(IDACreate(ctx_.get()), "IDACreate");
      check(IDAInit(mem_, &IdaIntegrator::res, t0, yy_.get(), yp_.get()), "IDAInit");
      check(IDASVtolerances(mem_, opt_.rtol, atol_.get()), "IDASVtolerances");
      check(IDASetUserData(mem_, this), "IDASetUserData");
      check(IDASetMaxNumSteps(mem_, opt_.max_steps), "IDASetMaxNumSteps");
      check(IDASetNoInactiveRootWarn(mem_), "IDASetNoInactiveRootWarn");
      A_ = std::make_unique<Matrix>(ctx_.get());
      ls_ = std::make_unique<LinearSolver>(yy_.get(), A_->get(), ctx_.get());
      check(IDASetLinearSolver(mem_, ls_->get(), A_->get()), "IDASetLinearSolver");
    } else {
      accumulate();
      check(IDAReInit(mem_, t0, yy_.get(), yp_.get()), "IDAReInit");
    }
    nroots_ = sys.num_roots();
    check(IDARootInit(mem_, nroots_, nroots_ > 0 ? &IdaIntegrator::g : nullptr), "IDARootInit");
    if (nroots_ > 0) {
      dirs_.assign(nroots_, 0);
      sys.root_directions(dirs_.data());
      check(IDASetRootDirection(mem_, dirs_.data()), "IDASetRootDirection");
    }
    check(IDASetStopTime(mem_, t_stop), "IDASetStopTime");
    t_stop_ = t_stop;
    ++segments_;
  }

  AdvanceStatus step(double& t, Vec7<double>& x, std::vector<int>& roots_found) override {
    const int flag = IDASolve(mem_, t_stop_, &t, yy_.get(), yp_.get(), IDA_ONE_STEP);
    rethrow_callback_error();
    check(flag, "IDASolve");
    x = yy_.value();
    if (flag == IDA_ROOT_RETURN) {
      roots_found.assign(nroots_, 0);
      check(IDAGetRootInfo(mem_, roots_found.data()), "IDAGetRootInfo");
      return AdvanceStatus::kRoot;
    }
    return flag == IDA_TSTOP_RETURN ? AdvanceStatus::kReachedStop : AdvanceStatus::kStep;
  }

  void interpolate(double t, Vec7<double>& x) override {
    check(IDAGetDky(mem_, t, 0, work_.get()), "IDAGetDky");
    x = work_.value();
  }

  IntegratorStats stats() const override {
    IntegratorStats s = mem_ ? plus(acc_, counters()) : acc_;
    s.segments = segments_;
    return s;
  }

 private:
  static int res(double t, N_Vector y, N_Vector yp, N_Vector r, void* user) {
    auto* self = static_cast<IdaIntegrator*>(user);
    Vec7<double> dx;
    const int flag = self->eval_rhs(*self->sys_, t, y, dx);
    if (flag == 0) {
      Eigen::Map<Vec7<double>>(N_VGetArrayPointer(r)) =
          Eigen::Map<const Vec7<double>>(N_VGetArrayPointer(yp)) - dx;
    }
    return flag;
  }
  static int g(double t, N_Vector y, N_Vector, double* gout, void* user) {
    auto* self = static_cast<IdaIntegrator*>(user);
    return self->eval_roots(*self->sys_, t, y, gout);
  }
  // IDA's counters of the current segment.
  IntegratorStats counters() const {
    IntegratorStats c;
    IDAGetNumSteps(mem_, &c.steps);
    IDAGetNumResEvals(mem_, &c.rhs_evaluations);
    IDAGetNumGEvals(mem_, &c.root_evaluations);
    return c;
  }
  void accumulate() { acc_ = plus(acc_, counters()); }

  SimOptions opt_;
  Context ctx_;
  Vector yy_, yp_, atol_, work_;
  double t_stop_ = 0.0;
  std::unique_ptr<Matrix> A_;
  std::unique_ptr<LinearSolver> ls_;
  void* mem_ = nullptr;
  const OdeSystem* sys_ = nullptr;
  int nroots_ = 0;
  std::vector<int> dirs_;
  IntegratorStats acc_;
  int segments_ = 0;
};

}  // namespace

bool fixed_vector7_compiled() { return ASCENDO_USE_FIXED7 != 0; }

#if ASCENDO_USE_FIXED7
N_Vector new_fixed_vector7(SUNContext ctx) { return fixed7::make(ctx); }
#endif

std::unique_ptr<OdeIntegrator> make_integrator(const SimOptions& options) {
  switch (options.integrator) {
    case IntegratorKind::kCvodeAdams: return std::make_unique<CvodeIntegrator>(options, false);
    case IntegratorKind::kCvodeBdf: return std::make_unique<CvodeIntegrator>(options, true);
    case IntegratorKind::kIda: return std::make_unique<IdaIntegrator>(options);
  }
  ASCENDO_CHECK(false, "unknown integrator kind");
  return nullptr;
}

}  // namespace ascendo::detail

std::string ascendo::sundials_version() { return SUNDIALS_VERSION; }
