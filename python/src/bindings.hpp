// The parts of the ascendo extension module (python/src/*.cpp), each adding its
// classes and functions to the module.
#pragma once

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "ascendo/core/orbit.hpp"
#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo::python {

namespace py = pybind11;

/// A simulated flight with the mission it flew (for the Earth radius of the orbit's
/// altitudes, the body names and the JSON document).
struct Flight {
  Mission mission;
  SimulationResult result;
};

/// Osculating elements read against an Earth: altitudes above its radius, degrees.
struct OrbitView {
  OrbitalElements elements;
  EarthModel earth;
};

/// n doubles as the bytes of a native-endian float64 array. Arrays cross to Python as
/// bytes and become NumPy arrays there (numpy.frombuffer), so that the module does not
/// depend on the NumPy C API of the release it was compiled against.
inline py::bytes to_bytes(const double* data, std::size_t n) {
  return py::bytes(reinterpret_cast<const char*>(data), n * sizeof(double));
}

/// n doubles as a Python list.
inline std::vector<double> to_list(const double* data, std::size_t n) { return std::vector<double>(data, data + n); }

void bind_errors(py::module_& m);
void bind_mission(py::module_& m);
void bind_flight(py::module_& m);
void bind_optimize(py::module_& m);
void bind_sizing_and_fits(py::module_& m);
void bind_disperse(py::module_& m);

}  // namespace ascendo::python
