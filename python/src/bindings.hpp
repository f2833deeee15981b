// The parts of the ascendo extension module (python/src/*.cpp), each adding its
// classes and functions to the module.
#pragma once

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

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

void bind_errors(py::module_& m);
void bind_mission(py::module_& m);
void bind_flight(py::module_& m);
void bind_optimize(py::module_& m);
void bind_sizing_and_fits(py::module_& m);

}  // namespace ascendo::python
