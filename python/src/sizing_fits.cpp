// Stage sizing (vehicle/staging.hpp, the `ascendo size` computation) and the Ceres
// fits of Cd(Mach) and of the atmospheres (fit/*.hpp, the `ascendo fit` computation).
#include <sstream>
#include <utility>

#include <pybind11/stl.h>

#include "ascendo/fit/atmosphere_fit.hpp"
#include "ascendo/fit/cd_fit.hpp"
#include "ascendo/fit/fit_json.hpp"
#include "ascendo/io/data_path.hpp"
#include "ascendo/io/sizing_json.hpp"
#include "ascendo/io/vehicle_toml.hpp"
#include "ascendo/vehicle/staging.hpp"
#include "bindings.hpp"

namespace ascendo::python {

namespace {

struct Sizing {
  StagingResult staging;
  PropulsionSizing motors;

  // The sized stages as a vehicle flies them: masses, exhaust velocity and the burn
  // time of the motor sized from T/W.
  std::vector<Stage> stages() const {
    std::vector<Stage> out = staging.vehicle().stages;
    for (std::size_t k = 0; k < out.size(); ++k) out[k].burn_time_s = motors.stages.at(k).burn_time_s;
    return out;
  }
};

std::shared_ptr<Sizing> run_size(double delta_v_mps, double payload_kg, const std::vector<double>& ve_mps,
                                 const std::vector<double>& sigma, const std::vector<double>& thrust_to_weight,
                                 double g0_mps2) {
  if (ve_mps.size() != sigma.size())
    throw InputError("size()", "sigma", "has " + std::to_string(sigma.size()) + " values for " +
                                            std::to_string(ve_mps.size()) + " exhaust velocities");
  StagingRequest rq;
  rq.delta_v_mps = delta_v_mps;
  rq.payload_kg = payload_kg;
  for (std::size_t k = 0; k < ve_mps.size(); ++k) rq.stages.push_back({ve_mps[k], sigma[k]});
  auto s = std::make_shared<Sizing>();
  s->staging = size_stages(rq);
  s->motors = size_propulsion(s->staging.vehicle(), thrust_to_weight, g0_mps2);
  return s;
}

CdTable cd_table_for(const std::optional<std::string>& path) {
  if (path) return CdTable::from_csv(*path);
  const DataText paper = read_data_file("aero/cd_paper.csv");
  std::istringstream in(paper.text);
  return CdTable::from_csv_stream(in, paper.name);
}

}  // namespace

void bind_sizing_and_fits(py::module_& m) {
  py::class_<StageSizing>(m, "StageSizing", "A sized stage; total_kg is its ignition mass with everything above it")
      .def_readonly("exhaust_velocity_mps", &StageSizing::exhaust_velocity_mps)
      .def_readonly("structural_ratio", &StageSizing::structural_ratio)
      .def_readonly("propellant_kg", &StageSizing::propellant_kg)
      .def_readonly("structure_kg", &StageSizing::structure_kg)
      .def_readonly("total_kg", &StageSizing::total_kg)
      .def_readonly("payload_ratio", &StageSizing::payload_ratio)
      .def_readonly("mass_ratio", &StageSizing::mass_ratio)
      .def_readonly("delta_v_mps", &StageSizing::delta_v_mps);

  py::class_<StagePropulsion>(m, "StagePropulsion", "A stage's motor sized from its T/W at ignition")
      .def_readonly("thrust_to_weight", &StagePropulsion::thrust_to_weight)
      .def_readonly("ignition_mass_kg", &StagePropulsion::ignition_mass_kg)
      .def_readonly("thrust_N", &StagePropulsion::thrust_N)
      .def_readonly("mdot_kgps", &StagePropulsion::mdot_kgps)
      .def_readonly("burn_time_s", &StagePropulsion::burn_time_s);

  py::class_<Sizing, std::shared_ptr<Sizing>>(m, "Sizing", "Optimal staging (Lagrange multiplier) and motors from T/W")
      .def_property_readonly("stages", [](const Sizing& s) { return s.staging.stages; })
      .def_property_readonly("motors", [](const Sizing& s) { return s.motors.stages; })
      .def_property_readonly("payload_kg", [](const Sizing& s) { return s.staging.payload_kg; })
      .def_property_readonly("liftoff_mass_kg", [](const Sizing& s) { return s.staging.liftoff_mass_kg; })
      .def_property_readonly("requested_delta_v_mps", [](const Sizing& s) { return s.staging.requested_delta_v_mps; })
      .def_property_readonly("delta_v_mps", [](const Sizing& s) { return s.staging.delta_v_mps; })
      .def_property_readonly("lagrange_multiplier_spm", [](const Sizing& s) { return s.staging.lagrange_multiplier_spm; })
      .def("vehicle_stages", &Sizing::stages, "The sized stages as Stage objects for Mission.vehicle.stages")
      .def("json_text", [](const Sizing& s, double diameter_m) {
        return sizing_json(s.staging, s.motors, diameter_m).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
      }, py::arg("diameter_m"), "The `ascendo size --json` document, with the vehicle's diameter")
      .def("toml", [](const Sizing& s, double diameter_m) { return vehicle_toml(s.staging, s.motors, diameter_m); },
           py::arg("diameter_m"), "The [vehicle] table of a case file (`ascendo size --toml`)");

  m.def("size", &run_size, py::arg("delta_v_mps"), py::arg("payload_kg"), py::arg("exhaust_velocity_mps"),
        py::arg("structural_ratio"), py::arg("thrust_to_weight"), py::arg("g0_mps2"));

  py::class_<CdFitResult>(m, "CdFit", "A smooth C2 fit of a Cd(Mach) table (Ceres)")
      .def_readonly("source", &CdFitResult::source)
      .def_readonly("content_hash", &CdFitResult::content_hash)
      .def_property_readonly("converged", [](const CdFitResult& f) { return f.summary.converged; })
      .def("cd", [](const CdFitResult& f, double mach) { return f.model(mach); }, py::arg("mach"))
      .def("statistics_text", [](const CdFitResult& f) { return cd_fit_statistics_json(f); })
      .def("file_text", [](const CdFitResult& f, const std::string& command) { return cd_fit_json(f, command); },
           py::arg("command") = "ascendo.fit()");

  py::class_<AtmosphereFitResult>(m, "AtmosphereFit", "Smooth C2 fits of an atmosphere's profiles (Ceres)")
      .def_readonly("source", &AtmosphereFitResult::source)
      .def_readonly("content_hash", &AtmosphereFitResult::content_hash)
      .def_property_readonly("converged", &AtmosphereFitResult::converged)
      .def("at", [](const AtmosphereFitResult& f, double altitude_m) {
        const AtmosphereState<double> s = f.model.at(altitude_m);
        return py::dict(py::arg("temperature_K") = s.temperature_K, py::arg("pressure_Pa") = s.pressure_Pa,
                        py::arg("density_kgpm3") = s.density_kgpm3, py::arg("speed_of_sound_mps") = s.speed_of_sound_mps);
      }, py::arg("altitude_m"))
      .def("statistics_text", [](const AtmosphereFitResult& f) { return atmosphere_fit_statistics_json(f); })
      .def("file_text", [](const AtmosphereFitResult& f, const std::string& command) {
        return atmosphere_fit_json(f, command);
      }, py::arg("command") = "ascendo.fit()");

  m.def("fit_cd", [](const std::optional<std::string>& path) { return fit_cd(cd_table_for(path)); },
        py::arg("path") = py::none(), py::call_guard<py::gil_scoped_release>(),
        "Fits the Cd table of a CSV file (None: the paper's data/aero/cd_paper.csv)");
  m.def("fit_cd_nodes", [](std::vector<double> mach, std::vector<double> cd, const std::string& source) {
    return fit_cd(CdTable(std::move(mach), std::move(cd), source));
  }, py::arg("mach"), py::arg("cd"), py::arg("source") = "Python", py::call_guard<py::gil_scoped_release>());
  m.def("fit_atmosphere", [](const std::string& model) { return fit_atmosphere(model); }, py::arg("model"),
        py::call_guard<py::gil_scoped_release>());
  m.def("fit_cache_dir", &fits_cache_dir);
}

}  // namespace ascendo::python
