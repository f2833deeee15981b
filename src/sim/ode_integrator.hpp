#pragma once
// Private integrator adapters over SUNDIALS CVODE and IDA for the 7-state ascent
// problem, behind an interface that knows nothing of SUNDIALS. Every SUNDIALS
// handle is owned by a move-only RAII wrapper in the .cpp file. With SUNDIALS 6.4
// and ASCENDO_FIXED_NVECTOR on, CVODE's Adams method runs on a fixed-size 7-element
// N_Vector whose kernels round exactly as SUNDIALS' serial vector does
// (tests/sim/test_fixed_nvector.cpp compares them); otherwise on the serial vector.

#include <memory>
#include <string>
#include <vector>

#include "ascendo/core/types.hpp"
#include "ascendo/sim/simulator.hpp"

// SUNDIALS' handle types, declared so that this header does not include SUNDIALS.
struct _generic_N_Vector;
struct _SUNContext;

namespace ascendo::detail {

/// Whether CVODE Adams integrates on the fixed-size vector in this build (SUNDIALS
/// 6.4 and ASCENDO_FIXED_NVECTOR on) rather than on SUNDIALS' serial vector.
bool fixed_vector7_compiled();

/// A new fixed-size 7-element N_Vector, the one CVODE Adams integrates on; the
/// caller releases it with N_VDestroy. Exposed for its test against the serial
/// vector; defined only where fixed_vector7_compiled().
_generic_N_Vector* new_fixed_vector7(_SUNContext* ctx);

/// The system being integrated: x' = f(t, x) with root functions g(t, x).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// Returns false if f cannot be evaluated at (t, x) (the integrator retries).
  virtual bool rhs(double t, const Vec7<double>& x, Vec7<double>& dx) const = 0;
  virtual int num_roots() const = 0;
  virtual void roots(double t, const Vec7<double>& x, double* g) const = 0;
  /// -1: report only falling crossings, +1 rising, 0 both; one per root.
  virtual void root_directions(int* dirs) const = 0;
};

enum class AdvanceStatus { kStep, kReachedStop, kRoot };

class OdeIntegrator {
 public:
  virtual ~OdeIntegrator() = default;
  /// (Re)starts integration of `sys` at (t0, x0); integration stops exactly at t_stop.
  virtual void start(const OdeSystem& sys, double t0, const Vec7<double>& x0, double t_stop) = 0;
  /// Takes one internal step towards t_stop. On return t and x hold the state reached
  /// (the end of the step, t_stop, or a root inside the step). For kRoot,
  /// `roots_found` flags the roots that fired.
  virtual AdvanceStatus step(double& t, Vec7<double>& x, std::vector<int>& roots_found) = 0;
  /// The dense-output state at t, valid within the last step taken.
  virtual void interpolate(double t, Vec7<double>& x) = 0;
  virtual IntegratorStats stats() const = 0;
};

std::unique_ptr<OdeIntegrator> make_integrator(const SimOptions& options);

}  // namespace ascendo::detail
