// The optimisation pipeline (opt/optimize.hpp): the request, opt::optimize with the
// GIL released and the smooth models found or made as `ascendo optimize` finds them
// (io/optimiser_fits.hpp), and the report with its re-flight.
#include <utility>

#include <pybind11/stl.h>

#include "ascendo/io/optimiser_fits.hpp"
#include "ascendo/io/optimize_report.hpp"
#include "ascendo/opt/optimize.hpp"
#include "bindings.hpp"

namespace ascendo::python {

namespace {

// A report with the request that produced it and the case's name, for its JSON.
struct Optimization {
  std::string case_name;
  opt::OptimizeRequest request;
  opt::OptimizeReport report;
};

std::shared_ptr<Optimization> run_optimize(const Mission& mission, const opt::OptimizeRequest& request,
                                           const std::string& fits_dir) {
  auto o = std::make_shared<Optimization>();
  o->case_name = mission.name;
  o->request = request;
  FitSearch search;
  search.fits_dir = fits_dir;
  o->request.models = optimiser_models(mission, search);
  o->report = opt::optimize(mission, o->request);
  return o;
}

}  // namespace

void bind_optimize(py::module_& m) {
  py::class_<opt::InjectionTarget>(m, "InjectionTarget", "Radius, inertial speed and flight angle at the last burnout")
      .def(py::init([](double radius_m, double speed_mps, double flight_angle_deg) {
             return opt::InjectionTarget{radius_m, speed_mps, flight_angle_deg, opt::VelocityFrameKind::kInertial};
           }),
           py::arg("radius_m"), py::arg("speed_mps"), py::arg("flight_angle_deg"))
      .def_readwrite("radius_m", &opt::InjectionTarget::radius_m)
      .def_readwrite("speed_mps", &opt::InjectionTarget::speed_mps)
      .def_readwrite("flight_angle_deg", &opt::InjectionTarget::flight_angle_deg);

  py::class_<opt::OptimizeRequest>(m, "OptimizeRequest", "What to optimise and how (opt::OptimizeRequest)")
      .def(py::init<>())
      .def_readwrite("injection", &opt::OptimizeRequest::injection)
      .def("set_orbit_element", [](opt::OptimizeRequest& rq, const std::string& key, double value) {
        opt::set_orbit_element(rq.orbit, key, value);
      }, py::arg("key"), py::arg("value"), "An orbit element of the target by its `--target` key")
      .def_property_readonly("has_orbit_target", [](const opt::OptimizeRequest& rq) { return !rq.orbit.empty(); })
      .def_property(
          "objective", [](const opt::OptimizeRequest& rq) { return std::string(opt::to_string(rq.objective)); },
          [](opt::OptimizeRequest& rq, const std::string& s) {
            if (s == "payload") rq.objective = opt::AscentObjective::kMaximumPayload;
            else if (s == "final-mass") rq.objective = opt::AscentObjective::kMaximumFinalMass;
            else if (s == "steering") rq.objective = opt::AscentObjective::kMinimumSteering;
            else throw InputError("optimize()", "maximize", "expected payload, final-mass or steering, got '" + s + "'");
          })
      .def_property(
          "steer_from", [](const opt::OptimizeRequest& rq) { return std::string(opt::to_string(rq.program.steer_from)); },
          [](opt::OptimizeRequest& rq, const std::string& s) {
            rq.program.steer_from = opt::steer_from_string(s, "optimize()", "steer_from");
          })
      .def_property(
          "segments_per_burn", [](const opt::OptimizeRequest& rq) { return rq.program.segments_per_burn; },
          [](opt::OptimizeRequest& rq, int n) { rq.program.segments_per_burn = n; })
      .def_property(
          "collocation", [](const opt::OptimizeRequest& rq) { return std::string(opt::to_string(rq.program.collocation)); },
          [](opt::OptimizeRequest& rq, const std::string& s) {
            if (s == "radau") rq.program.collocation = opt::Collocation::kRadau;
            else if (s == "hermite-simpson") rq.program.collocation = opt::Collocation::kHermiteSimpson;
            else throw InputError("optimize()", "collocation", "expected hermite-simpson or radau, got '" + s + "'");
          },
          "hermite-simpson (default) or radau (Legendre–Gauss–Radau, radau_points per segment)")
      .def_property(
          "radau_points", [](const opt::OptimizeRequest& rq) { return rq.program.radau_points; },
          [](opt::OptimizeRequest& rq, int n) { rq.program.radau_points = n; },
          "Collocation points per Radau segment (1 to 12)")
      .def_property(
          "allow_yaw", [](const opt::OptimizeRequest& rq) { return rq.program.allow_yaw; },
          [](opt::OptimizeRequest& rq, bool y) { rq.program.allow_yaw = y; })
      .def_property(
          "coast_max_s", [](const opt::OptimizeRequest& rq) { return rq.program.coast_max_s; },
          [](opt::OptimizeRequest& rq, std::vector<double> v) { rq.program.coast_max_s = std::move(v); },
          "Per stage: the longest free coast before its ignition (0: none)")
      .def_property(
          "cutoff_min_s", [](const opt::OptimizeRequest& rq) { return rq.program.cutoff_min_s; },
          [](opt::OptimizeRequest& rq, std::vector<double> v) { rq.program.cutoff_min_s = std::move(v); },
          "Per stage: > 0 lets it cut off early after this many seconds of burn")
      .def_property(
          "hessian",
          [](const opt::OptimizeRequest& rq) {
            return std::string(rq.solver.hessian == opt::HessianMode::kExact ? "exact" : "lbfgs");
          },
          [](opt::OptimizeRequest& rq, const std::string& s) {
            if (s == "exact") rq.solver.hessian = opt::HessianMode::kExact;
            else if (s == "lbfgs") rq.solver.hessian = opt::HessianMode::kLimitedMemory;
            else throw InputError("optimize()", "hessian", "expected exact or lbfgs, got '" + s + "'");
          })
      .def_property(
          "max_iterations", [](const opt::OptimizeRequest& rq) { return rq.solver.max_iterations; },
          [](opt::OptimizeRequest& rq, int n) { rq.solver.max_iterations = n; })
      .def_property(
          "max_dynamic_pressure_pa", [](const opt::OptimizeRequest& rq) { return rq.limits.max_dynamic_pressure_pa; },
          [](opt::OptimizeRequest& rq, double v) { rq.limits.max_dynamic_pressure_pa = v; })
      .def_property(
          "max_q_alpha_pa_rad", [](const opt::OptimizeRequest& rq) { return rq.limits.max_q_alpha_pa_rad; },
          [](opt::OptimizeRequest& rq, double v) { rq.limits.max_q_alpha_pa_rad = v; })
      .def_property(
          "max_angle_of_attack_deg", [](const opt::OptimizeRequest& rq) { return rq.limits.max_angle_of_attack_deg; },
          [](opt::OptimizeRequest& rq, double v) { rq.limits.max_angle_of_attack_deg = v; })
      .def_property(
          "aoa_stages", [](const opt::OptimizeRequest& rq) { return rq.limits.aoa_stages; },
          [](opt::OptimizeRequest& rq, int n) { rq.limits.aoa_stages = n; },
          "0: the angle-of-attack bound in every burn; N > 0: in the burns of stages 1..N only")
      .def_property(
          "max_pitch_rate_dps", [](const opt::OptimizeRequest& rq) { return rq.limits.max_pitch_rate_dps; },
          [](opt::OptimizeRequest& rq, double v) { rq.limits.max_pitch_rate_dps = v; },
          "Turn-rate limit of the thrust direction [deg/s] (0: none)")
      .def_readwrite("max_backoff_solves", &opt::OptimizeRequest::max_backoff_solves,
                     "Re-solves at most with a tightened bound when the re-flight exceeds a path limit")
      .def("set_reflight_tolerance", [](opt::OptimizeRequest& rq, const std::string& key, double value) {
        rq.tolerances.set(key, value);
      }, py::arg("key"), py::arg("value"), "A re-flight tolerance by its `--reflight-tol` key")
      .def_readwrite("sim", &opt::OptimizeRequest::sim)
      .def("validate", &opt::OptimizeRequest::validate, py::arg("mission"));

  py::class_<opt::ReflightCheckItem>(m, "ReflightCheck", "One check of the re-flight against the target")
      .def_readonly("name", &opt::ReflightCheckItem::name)
      .def_readonly("target", &opt::ReflightCheckItem::target)
      .def_readonly("reflown", &opt::ReflightCheckItem::reflown)
      .def_readonly("difference", &opt::ReflightCheckItem::difference)
      .def_readonly("tolerance", &opt::ReflightCheckItem::tolerance)
      .def_readonly("passed", &opt::ReflightCheckItem::passed)
      .def("__repr__", [](const opt::ReflightCheckItem& c) {
        return "ReflightCheck(" + c.name + (c.passed ? ", passed)" : ", FAILED)");
      });

  py::class_<Optimization, std::shared_ptr<Optimization>>(m, "Optimization", "The report of opt::optimize")
      .def_property_readonly("status", [](const Optimization& o) { return o.report.status; })
      .def_property_readonly("converged", [](const Optimization& o) { return o.report.converged(); })
      .def_property_readonly("verified", [](const Optimization& o) { return o.report.verified(); })
      .def_property_readonly("ipopt_status", [](const Optimization& o) { return o.report.result.ipopt_status; })
      .def_property_readonly("solver", [](const Optimization& o) { return o.report.result.solver; })
      .def_property_readonly("iterations", [](const Optimization& o) { return o.report.result.iterations; })
      .def_property_readonly("objective", [](const Optimization& o) { return o.report.result.objective; })
      .def_property_readonly("max_constraint_violation",
                             [](const Optimization& o) { return o.report.result.max_constraint_violation; })
      .def_property_readonly("payload_kg", [](const Optimization& o) { return o.report.solution.payload_kg; })
      .def_property_readonly("final_mass_kg", [](const Optimization& o) { return o.report.solution.final_mass_kg; })
      .def_property_readonly("stage_burn_s", [](const Optimization& o) { return o.report.solution.stage_burn_s; })
      .def_property_readonly("coast_before_stage_s", [](const Optimization& o) { return o.report.solution.coast_s; })
      .def_property_readonly("last_burn_s", [](const Optimization& o) { return o.report.solution.last_burn_s; })
      .def_property_readonly("start_time_s", [](const Optimization& o) { return o.report.start.time_s; })
      .def_property_readonly("solves", [](const Optimization& o) { return o.report.solves; })
      .def_property_readonly("total_wall_s", [](const Optimization& o) { return o.report.total_wall_s; })
      .def_property_readonly("orbit", [](const Optimization& o) {
        return OrbitView{o.report.solution.orbit, o.report.mission.earth};
      })
      .def_property_readonly("injection", [](const Optimization& o) { return o.report.collocation_injection; })
      .def_property_readonly("guess_injection", [](const Optimization& o) { return o.report.guess_injection; })
      .def_property_readonly("mission", [](const Optimization& o) { return o.report.mission; },
                             "The mission as re-flown (solved payload, coasts and cut-offs)")
      .def_property_readonly("resimulated", [](const Optimization& o) -> std::shared_ptr<Flight> {
        if (!o.report.resimulated) return nullptr;
        return std::make_shared<Flight>(Flight{o.report.mission, o.report.resimulated->simulation});
      }, "The CVODE re-flight of the solution (a Flight), or None")
      .def_property_readonly("verification", [](const Optimization& o) {
        return o.report.verification ? o.report.verification->checks : std::vector<opt::ReflightCheckItem>{};
      })
      .def_property_readonly("failures", [](const Optimization& o) {
        return o.report.verification ? o.report.verification->failures() : o.report.reflight_error;
      })
      .def_property_readonly("path_limits_passed",
                             [](const Optimization& o) { return !o.report.path_check || o.report.path_check->passed(); })
      .def_property_readonly("path_limit_failures", [](const Optimization& o) {
        return o.report.path_check ? o.report.path_check->failures() : std::string();
      })
      .def_property_readonly("backoff_solves", [](const Optimization& o) { return o.report.backoff.solves; })
      .def_property_readonly("reflight_error", [](const Optimization& o) { return o.report.reflight_error; })
      .def("steering", [](const Optimization& o) {
        // The collocation points of every phase: times (n), states (n x 7: r, v [SI],
        // mass) and thrust directions (n x 3, ECI; none on a coast), as float64 bytes.
        py::list phases;
        for (const auto& ph : o.report.result.phases) {
          const std::size_t n = ph.time_s.size();
          const std::size_t nu = ph.is_coast() ? 0 : static_cast<std::size_t>(ph.control.front().size());
          std::vector<double> x, u;
          for (std::size_t k = 0; k < n; ++k) {
            for (Eigen::Index j = 0; j < 7; ++j) x.push_back(ph.state[k](j));
            for (std::size_t j = 0; j < nu; ++j) u.push_back(ph.control[k](static_cast<Eigen::Index>(j)));
          }
          phases.append(py::dict(py::arg("name") = ph.name, py::arg("t_s") = to_bytes(ph.time_s.data(), n),
                                 py::arg("state") = to_bytes(x.data(), x.size()),
                                 py::arg("thrust_direction_eci") = to_bytes(u.data(), u.size()),
                                 py::arg("points") = n, py::arg("controls") = nu));
        }
        return phases;
      })
      .def("summary", [](const Optimization& o) { return optimize_summary(o.case_name, o.request, o.report); })
      .def("json_text", [](const Optimization& o) {
        return optimize_json(o.case_name, o.request, o.report)
            .dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
      }, "The `ascendo optimize --json` document of this report");

  m.def("optimize", &run_optimize, py::arg("mission"), py::arg("request"), py::arg("fits_dir") = "",
        py::call_guard<py::gil_scoped_release>(),
        "The smooth models (found or made), then opt::optimize (GIL released)");
}

}  // namespace ascendo::python
