// ascendo._ascendo: the C++ library as a Python extension module. The Python
// package (python/ascendo/__init__.py) builds the public functions on it.
#include "bindings.hpp"

#include "ascendo/core/error.hpp"

namespace ascendo::python {

namespace {

// The value a problem text states ("..., got 12.5" -> "12.5"), or None.
py::object stated_value(const std::string& problem) {
  const std::size_t at = problem.rfind("got ");
  if (at == std::string::npos) return py::none();
  std::string v = problem.substr(at + 4);
  while (!v.empty() && (v.back() == ')' || v.back() == '.' || v.back() == ' ')) v.pop_back();
  return py::str(v);
}

}  // namespace

void bind_errors(py::module_& m) {
  // InputError is a ValueError (bad input), SolveError and VerificationError are
  // RuntimeErrors (the work failed); each carries the C++ exception's fields.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<SolveError> solve_error(m, "SolveError", PyExc_RuntimeError);
  static py::exception<VerificationError> verification_error(m, "VerificationError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object err = py::reinterpret_borrow<py::object>(input_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("key") = e.key();
      err.attr("problem") = e.problem();
      err.attr("value") = stated_value(e.problem());
      PyErr_SetObject(input_error.ptr(), err.ptr());
    } catch (const VerificationError& e) {
      PyErr_SetString(verification_error.ptr(), e.what());
    } catch (const SolveError& e) {
      PyErr_SetString(solve_error.ptr(), e.what());
    }
  });
}

}  // namespace ascendo::python

PYBIND11_MODULE(_ascendo, m) {
  m.doc() = "ascendo's C++ library: missions, simulation, optimisation, sizing and fits";
  namespace ap = ascendo::python;
  m.attr("library_type") = ASCENDO_LIBRARY_TYPE_NAME;
  ap::bind_errors(m);
  ap::bind_mission(m);
  ap::bind_flight(m);
  ap::bind_optimize(m);
  ap::bind_sizing_and_fits(m);
  ap::bind_disperse(m);
}
