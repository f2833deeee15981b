// Monte Carlo dispersions (sim/dispersion_run.hpp, the `ascendo disperse` computation):
// the statistics document and every sample's record.
#include <optional>
#include <string>
#include <vector>

#include "ascendo/io/case_file.hpp"
#include "ascendo/io/data_path.hpp"
#include "ascendo/io/dispersion_json.hpp"
#include "ascendo/io/territories.hpp"
#include "ascendo/sim/dispersion_run.hpp"
#include "bindings.hpp"

namespace ascendo::python {

namespace {

struct DisperseOutput {
  std::string statistics_json;  ///< as `ascendo disperse --json` prints it
  std::string columns;          ///< the samples.csv header
  std::vector<double> records;  ///< samples x record_length, in sample order
  std::size_t record_length = 0;
  std::vector<std::string> outcomes;  ///< outcome name of each sample
};

DisperseOutput run(const CaseFile& c, const std::optional<std::string>& dispersions_path, std::size_t samples,
                   std::uint64_t seed, unsigned threads, double min_perigee_km,
                   const std::optional<std::string>& territories) {
  DispersionSetup s;
  s.case_name = c.mission.name;
  s.nominal = c.mission;
  s.sim = c.sim;
  s.parameters = dispersions_path ? load_dispersions_file(*dispersions_path, c.mission) : c.dispersions;
  if (s.parameters.empty())
    throw InputError(c.mission.source, "dispersions.parameters", "the case has no dispersed parameters");
  if (samples == 0) throw InputError("disperse()", "samples", "must be at least 1");
  s.seed = seed;
  s.samples = samples;
  s.min_perigee_km = min_perigee_km;
  const std::string path = territories ? *territories : find_data_file("geo/territories_caribbean.txt");
  TerritoryMap map;
  if (!path.empty() && path != "none") {
    map = TerritoryMap::from_file(path);
    s.territory_names = map.names();
    s.territory_of = [&map](double lat, double lon) { return map.territory_at(lat, lon); };
  }
  const SampleFlight flight(s);
  DisperseOutput out;
  out.record_length = flight.record_length();
  out.columns = samples_csv_header(flight.bodies());
  out.records.reserve(samples * out.record_length);
  out.outcomes.reserve(samples);
  const DispersionSummary summary = run_dispersions(s, flight, threads, [&out](std::size_t, const double* rec) {
    out.records.insert(out.records.end(), rec, rec + out.record_length);
    out.outcomes.emplace_back(outcome_name(rec[record::kOutcome]));
  });
  out.statistics_json = dispersion_json(summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
  return out;
}

}  // namespace

void bind_disperse(py::module_& m) {
  py::class_<DisperseOutput>(m, "DisperseOutput", "Statistics and per-sample records of a dispersion run")
      .def_readonly("statistics_json", &DisperseOutput::statistics_json)
      .def_readonly("columns", &DisperseOutput::columns)
      .def_readonly("record_length", &DisperseOutput::record_length)
      .def_readonly("outcomes", &DisperseOutput::outcomes)
      .def_property_readonly("records", [](const DisperseOutput& o) { return to_bytes(o.records.data(), o.records.size()); });
  m.def("disperse", &run, py::arg("case"), py::arg("dispersions_path"), py::arg("samples"), py::arg("seed"),
        py::arg("threads"), py::arg("min_perigee_km"), py::arg("territories"),
        py::call_guard<py::gil_scoped_release>(), "The `ascendo disperse` run of a case");
  m.def("find_data_file", &find_data_file, py::arg("relative"),
        "The path of a data file (e.g. dispersions/paper_guajira.toml) on the data search path, or ''");
}

}  // namespace ascendo::python
