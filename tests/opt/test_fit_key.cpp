// The optimiser's smooth models are found by the content of the case's own table or
// model (fit/fit_key.hpp), never by a file name alone: a table of four times the
// paper's drag in a file called cd_paper.csv is refused, a fit of the same nodes
// under another name is found, a constant Cd needs no fit, and the case's own
// smooth atmosphere is flown.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include "ascendo/fit/fit_key.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/opt/optimiser_models.hpp"

namespace {

using namespace ascendo;
using namespace ascendo::opt;
namespace fs = std::filesystem;

const std::string kSource = ASCENDO_SOURCE_DIR;
const std::string kFits = kSource + "/data/fits";

// A fresh directory under the build tree.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(ASCENDO_BINARY_DIR) / "test-fit-key" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The paper's table with every Cd multiplied by `factor`, in a file of the same name.
CdTable scaled_paper_table(double factor) {
  const CdTable paper = CdTable::from_csv(kSource + "/data/aero/cd_paper.csv");
  std::vector<double> cd = paper.cd();
  for (double& c : cd) c *= factor;
  return CdTable(paper.mach(), cd, "elsewhere/cd_paper.csv");
}

std::string refusal(const Mission& m, const std::string& dir) {
  try {
    load_optimiser_models(m, dir);
  } catch (const InputError& e) {
    return e.file() + " | " + e.key() + " | " + e.problem();
  }
  return "";
}

TEST(FitKey, CdHashIsOfTheNumbersOnly) {
  std::istringstream a("# a comment\nmach,cd\n0.0,0.3\n1.0,0.5\n2.0,0.4\n");
  std::istringstream b("mach,cd\n\n0,0.30\n1,0.5\n# between\n2.0,4e-1\n");
  const CdTable ta = CdTable::from_csv_stream(a, "a.csv"), tb = CdTable::from_csv_stream(b, "b.csv");
  EXPECT_EQ(cd_table_content_hash(ta), cd_table_content_hash(tb));
  // One ulp in one Cd changes it.
  CdTable tc({0.0, 1.0, 2.0}, {0.3, std::nextafter(0.5, 1.0), 0.4}, "a.csv");
  EXPECT_NE(cd_table_content_hash(ta), cd_table_content_hash(tc));
}

TEST(FitKey, ShippedFitsRecordTheHashOfWhatTheyFit) {
  const FitSource cd = read_fit_source(kFits + "/cd_paper.json");
  EXPECT_EQ(cd.kind, "cd_mach");
  EXPECT_EQ(cd.source, "data/aero/cd_paper.csv");
  EXPECT_EQ(cd.content_hash, cd_table_content_hash(CdTable::from_csv(kSource + "/data/aero/cd_paper.csv")));
  for (const char* name : {"ardc1959", "us1976"}) {
    const FitSource a = read_fit_source(kFits + "/atmosphere_" + name + ".json");
    EXPECT_EQ(a.kind, "atmosphere");
    EXPECT_EQ(a.source, name);
    EXPECT_EQ(a.content_hash, atmosphere_content_hash(atmosphere_from_name(name)));
  }
  EXPECT_NE(atmosphere_content_hash(atmosphere_from_name("ardc1959")),
            atmosphere_content_hash(atmosphere_from_name("us1976")));
}

TEST(FitKey, FourTimesThePaperDragUnderThePaperNameIsRefused) {
  CaseFile c = load_default_case();
  c.mission.vehicle.aero.cd_model = scaled_paper_table(4.0);
  const std::string p = refusal(c.mission, kFits);
  EXPECT_NE(p.find("| vehicle.cd_table |"), std::string::npos) << p;
  EXPECT_EQ(p.rfind(c.mission.source, 0), 0u) << p;  // the case file
  EXPECT_NE(p.find("cd_paper.json was fitted to data/aero/cd_paper.csv"), std::string::npos) << p;
  EXPECT_NE(p.find("ascendo fit --cd elsewhere/cd_paper.csv"), std::string::npos) << p;
  // The paper's own nodes pass.
  c.mission.vehicle.aero.cd_model = scaled_paper_table(1.0);
  EXPECT_EQ(refusal(c.mission, kFits), "");
}

TEST(FitKey, AFitIsFoundByContentUnderAnyName) {
  const fs::path d = scratch("renamed");
  fs::copy_file(kFits + "/cd_paper.json", d / "my_drag.json");
  fs::copy_file(kFits + "/atmosphere_ardc1959.json", d / "air.json");
  const CaseFile c = load_default_case();
  const OptimiserModels m = load_optimiser_models(c.mission, d.string());
  EXPECT_EQ(m.cd_file, (d / "my_drag.json").string());
  EXPECT_EQ(m.atmosphere_file, (d / "air.json").string());
  // The other atmosphere under this one's name is not used.
  CaseFile u = c;
  u.mission.atmosphere = UsStandard1976{};
  fs::copy_file(kFits + "/atmosphere_ardc1959.json", d / "atmosphere_us1976.json");
  const std::string p = refusal(u.mission, d.string());
  EXPECT_NE(p.find("| models.atmosphere |"), std::string::npos) << p;
  EXPECT_NE(p.find("atmosphere_us1976.json was fitted to ardc1959"), std::string::npos) << p;
}

TEST(FitKey, AFitWithoutAHashIsNotTrusted) {
  const fs::path d = scratch("old");
  std::ifstream in(kFits + "/cd_paper.json");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string hash_line = ",\n    \"content_hash\": \"" + read_fit_source(kFits + "/cd_paper.json").content_hash + "\"";
  const auto at = s.find(hash_line);
  ASSERT_NE(at, std::string::npos);
  s.erase(at, hash_line.size());
  std::ofstream(d / "cd_paper.json") << s;
  fs::copy_file(kFits + "/atmosphere_ardc1959.json", d / "atmosphere_ardc1959.json");
  EXPECT_EQ(read_fit_source((d / "cd_paper.json").string()).content_hash, "");
  const std::string p = refusal(load_default_case().mission, d.string());
  EXPECT_NE(p.find("no content hash recorded"), std::string::npos) << p;
}

TEST(FitKey, ConstantCdNeedsNoFit) {
  {
    // A zero-Cd table called cd_paper.csv flies without drag, not with the paper's fit.
    CaseFile c = load_default_case();
    c.mission.vehicle.aero.cd_model = scaled_paper_table(0.0);
    const OptimiserModels m = load_optimiser_models(c.mission, kFits);
    for (const double mach : {0.0, 0.5, 0.97, 3.0, 25.0}) EXPECT_EQ(m.cd(mach), 0.0);
    EXPECT_NE(m.cd_file.find("constant Cd"), std::string::npos);
  }
  // vehicle.cd_constant: the constant, exactly (the B-spline basis sums to one).
  CaseFile c = load_default_case();
  c.mission.vehicle.aero.cd_model = CdTable({0.0, 1.0}, {0.3, 0.3}, "case.toml: vehicle.cd_constant");
  const OptimiserModels m = load_optimiser_models(c.mission, kFits);
  for (const double mach : {0.0, 0.5, 0.97, 3.0, 25.0}) EXPECT_NEAR(m.cd(mach), 0.3, 1e-15);
  EXPECT_EQ(m.cd_file, "constant Cd 0.300000 (case.toml: vehicle.cd_constant)");
}

TEST(FitKey, TheCasesOwnSmoothModelsAreFlown) {
  const CaseFile c = load_case_file(kSource + "/tests/data/cases/good_paper_smooth.toml");
  // An empty fits directory: nothing is looked up.
  const fs::path d = scratch("empty");
  const OptimiserModels m = load_optimiser_models(c.mission, d.string());
  EXPECT_NE(m.atmosphere_file.find("atmosphere_ardc1959.json"), std::string::npos);
  EXPECT_NE(m.cd_file.find("cd_paper.json"), std::string::npos);
  const auto& own = std::get<SmoothAtmosphere>(c.mission.atmosphere_model());
  ASSERT_TRUE(std::holds_alternative<SmoothAtmosphere>(m.atmosphere));
  const auto& flown = std::get<SmoothAtmosphere>(m.atmosphere);
  for (const double h : {0.0, 11e3, 50e3, 90e3})
    EXPECT_EQ(flown.at(h).density_kgpm3, own.at(h).density_kgpm3);
}

TEST(FitKey, NegativeConstantCdNamesFileAndKeyOnce) {
  const std::string text =
      "[site]\nlatitude_deg = 10\nlongitude_deg = 0\n[flight]\nazimuth_deg = 90\n"
      "[vehicle]\npayload_kg = 1\ndiameter_m = 1\ncd_constant = -0.5\n"
      "[[vehicle.stages]]\npropellant_kg = 10\nstructure_kg = 1\nexhaust_velocity_mps = 2000\nburn_time_s = 10\n";
  try {
    parse_case_text(text, "mine.toml", "");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "mine.toml: vehicle.cd_constant: must lie in [0, 100], got -0.5");
  }
}

}  // namespace
