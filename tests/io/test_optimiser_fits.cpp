// The optimiser's models for any mission in one call (io/optimiser_fits.hpp) and the
// data search path (io/data_path.hpp): the built-in fits equal the shipped files, a
// Cd table built in code is fitted once and then read from the cache, a corrupt or
// wrong cache entry is made again, and nothing is fitted when that is turned off.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <variant>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/cd_fit.hpp"
#include "ascendo/fit/fit_key.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/io/data_path.hpp"
#include "ascendo/io/optimiser_fits.hpp"

namespace {

using namespace ascendo;
namespace fs = std::filesystem;

const std::string kSource = ASCENDO_SOURCE_DIR;

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(ASCENDO_BINARY_DIR) / "test-optimiser-fits" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A search of the cache `dir` only (no directories, no built-in fits), notes collected.
FitSearch cache_only(const fs::path& dir, std::vector<std::string>& notes) {
  FitSearch s;
  s.data_path = false;
  s.built_in = false;
  s.cache_dir = dir.string();
  s.note = [&notes](const std::string& line) { notes.push_back(line); };
  return s;
}

// The paper's case with a Cd table of its own, built in code: a drag rise to 0.6 at
// Mach 1.2, and no file behind it.
Mission mission_with_code_table() {
  Mission m = load_default_case().mission;
  m.atmosphere = ExponentialAtmosphere(1.225, 7200.0);  // exact: only the Cd needs a fit
  m.vehicle.aero.cd_model = CdTable({0.0, 0.8, 1.0, 1.2, 2.0, 4.0, 10.0}, {0.25, 0.27, 0.45, 0.60, 0.42, 0.30, 0.28},
                                    "table built in code");
  return m;
}

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OptimiserFits, BuiltInFitsAreTheShippedFiles) {
  std::vector<std::string> notes;
  FitSearch s = cache_only(scratch("built-in"), notes);
  s.built_in = true;
  s.make_missing = false;
  const opt::OptimiserModels m = optimiser_models(load_default_case().mission, s);
  EXPECT_TRUE(notes.empty());
  EXPECT_EQ(m.atmosphere_file, "<embedded>/data/fits/atmosphere_ardc1959.json");
  EXPECT_EQ(m.cd_file, "<embedded>/data/fits/cd_paper.json");
  // Read independently from the source tree's files: the same splines, bit for bit.
  const SmoothCd cd = SmoothCd::from_json(kSource + "/data/fits/cd_paper.json");
  EXPECT_EQ(m.cd.spline().coefficients(), cd.spline().coefficients());
  const SmoothAtmosphere air = SmoothAtmosphere::from_json(kSource + "/data/fits/atmosphere_ardc1959.json");
  const auto& flown = std::get<SmoothAtmosphere>(m.atmosphere);
  for (const double h : {0.0, 11e3, 47e3, 86e3, 150e3, 500e3})
    EXPECT_EQ(flown.at(h).density_kgpm3, air.at(h).density_kgpm3) << h;
  // Nothing was written.
  EXPECT_TRUE(fs::is_empty(s.cache_dir));
}

// A dispersed sample's density or Cd scale has no smooth fit: the optimiser refuses it
// by name rather than fly the unscaled models.
TEST(OptimiserFits, ScaledModelsAreRefused) {
  std::vector<std::string> notes;
  FitSearch s = cache_only(scratch("scaled"), notes);
  s.built_in = true;
  s.make_missing = false;
  Mission m = load_default_case().mission;
  m.density_scale = 1.02;
  try {
    optimiser_models(m, s);
    ADD_FAILURE() << "a density scale of 1.02 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "density_scale");
  }
  m.density_scale = 1.0;
  m.vehicle.aero.cd_scale = 0.95;
  try {
    optimiser_models(m, s);
    ADD_FAILURE() << "a Cd scale of 0.95 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.cd_scale");
  }
}

TEST(OptimiserFits, ACodeTableIsFittedOnceThenCached) {
  const fs::path cache = scratch("code-table");
  std::vector<std::string> notes;
  const Mission m = mission_with_code_table();
  const auto& table = std::get<CdTable>(m.vehicle.aero.cd_model);
  const std::string entry = fit_cache_file(cache.string(), "cd_mach", cd_table_content_hash(table));

  const opt::OptimiserModels first = optimiser_models(m, cache_only(cache, notes));
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("fitted the Cd table table built in code (" + cd_table_content_hash(table) +
                          ", vehicle.cd_table)"),
            std::string::npos)
      << notes[0];
  EXPECT_NE(notes[0].find("; cached in " + entry), std::string::npos) << notes[0];
  EXPECT_EQ(first.cd_file, entry);
  EXPECT_TRUE(fs::is_regular_file(entry));
  // The fit follows the table: within 0.02 of every node (the fitter's own report
  // bounds it tighter; this is the table's own numbers, not the fit's).
  for (std::size_t k = 0; k < table.mach().size(); ++k)
    EXPECT_NEAR(first.cd(table.mach()[k]), table.cd()[k], 0.02) << table.mach()[k];
  // The file records the table's hash, as any fit file does.
  const FitSource src = read_fit_source(entry);
  EXPECT_EQ(src.kind, "cd_mach");
  EXPECT_EQ(src.content_hash, cd_table_content_hash(table));

  // The second call reads the cache and fits nothing: the same spline.
  const opt::OptimiserModels second = optimiser_models(m, cache_only(cache, notes));
  EXPECT_EQ(notes.size(), 1u);
  EXPECT_EQ(second.cd.spline().coefficients(), first.cd.spline().coefficients());
  // And it equals what fit_cd makes of the table directly.
  EXPECT_EQ(fit_cd(table).model.spline().coefficients(), first.cd.spline().coefficients());
}

TEST(OptimiserFits, ACorruptOrForeignCacheEntryIsMadeAgain) {
  const fs::path cache = scratch("corrupt");
  const Mission m = mission_with_code_table();
  const auto& table = std::get<CdTable>(m.vehicle.aero.cd_model);
  const std::string entry = fit_cache_file(cache.string(), "cd_mach", cd_table_content_hash(table));
  std::vector<std::string> notes;
  const std::vector<double> good = optimiser_models(m, cache_only(cache, notes)).cd.spline().coefficients();
  const std::string good_text = text_of(entry);

  // Half a file (a crash of another writer would never leave one, but a full disk might).
  std::ofstream(entry) << good_text.substr(0, good_text.size() / 2);
  notes.clear();
  EXPECT_EQ(optimiser_models(m, cache_only(cache, notes)).cd.spline().coefficients(), good);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("replacing the unusable cache entry"), std::string::npos) << notes[0];
  EXPECT_EQ(text_of(entry), good_text);

  // The paper's fit under this table's name: a valid file, but not this table's fit.
  fs::copy_file(kSource + "/data/fits/cd_paper.json", entry, fs::copy_options::overwrite_existing);
  notes.clear();
  EXPECT_EQ(optimiser_models(m, cache_only(cache, notes)).cd.spline().coefficients(), good);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("it is the fit of data/aero/cd_paper.csv"), std::string::npos) << notes[0];
  EXPECT_EQ(text_of(entry), good_text);
}

TEST(OptimiserFits, NoFittingWhenTurnedOff) {
  std::vector<std::string> notes;
  FitSearch s = cache_only(scratch("off"), notes);
  s.make_missing = false;
  try {
    optimiser_models(mission_with_code_table(), s);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "vehicle.cd_table");
    EXPECT_NE(e.problem().find("run `ascendo fit --cd table built in code`"), std::string::npos) << e.problem();
  }
  EXPECT_TRUE(notes.empty());
  EXPECT_TRUE(fs::is_empty(s.cache_dir));
}

TEST(OptimiserFits, ExplicitDirectoryComesFirst) {
  // A fit of the paper's table under another name in --fits DIR is the one flown.
  const fs::path d = scratch("explicit");
  fs::copy_file(kSource + "/data/fits/cd_paper.json", d / "drag.json");
  std::vector<std::string> notes;
  FitSearch s = cache_only(scratch("explicit-cache"), notes);
  s.fits_dir = d.string();
  s.built_in = true;
  const opt::OptimiserModels m = optimiser_models(load_default_case().mission, s);
  EXPECT_EQ(m.cd_file, (d / "drag.json").string());
  EXPECT_EQ(m.atmosphere_file, "<embedded>/data/fits/atmosphere_ardc1959.json");
}

// Sets an environment variable for one scope.
class Env {
 public:
  Env(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old, had_ = true;
    if (value) ::setenv(name, value, 1);
    else ::unsetenv(name);
  }
  ~Env() {
    if (had_) ::setenv(name_.c_str(), old_.c_str(), 1);
    else ::unsetenv(name_.c_str());
  }

 private:
  std::string name_, old_;
  bool had_ = false;
};

TEST(DataPath, OrderAndOrigins) {
  const fs::path a = scratch("data-a"), b = scratch("data-b");
  {
    const Env env("ASCENDO_DATA", (a.string() + "::" + b.string()).c_str());
    const std::vector<DataDir> dirs = data_search_path();
    ASSERT_GE(dirs.size(), 3u);
    EXPECT_EQ(dirs[0].path, fs::canonical(a).string());
    EXPECT_EQ(dirs[0].origin, "ASCENDO_DATA");
    EXPECT_EQ(dirs[1].path, fs::canonical(b).string());
    // This test runs against the build tree's library: the source data comes last.
    EXPECT_EQ(dirs.back().origin, "source tree");
    EXPECT_EQ(dirs.back().path, fs::canonical(kSource + "/data").string());
    // A file in the second directory shadows the source tree's.
    fs::create_directories(b / "aero");
    std::ofstream(b / "aero" / "cd_paper.csv") << "mach,cd\n0,0.5\n1,0.5\n";
    EXPECT_EQ(find_data_file("aero/cd_paper.csv"), (fs::canonical(b) / "aero" / "cd_paper.csv").string());
    EXPECT_EQ(read_data_file("aero/cd_paper.csv").text, "mach,cd\n0,0.5\n1,0.5\n");
  }
  {
    const Env env("ASCENDO_DATA", (a.string() + "/no-such-dir").c_str());
    try {
      data_search_path();
      ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), "ASCENDO_DATA");
      EXPECT_NE(e.problem().find("not a directory"), std::string::npos);
    }
  }
  const Env env("ASCENDO_DATA", nullptr);
  EXPECT_EQ(read_data_file("aero/cd_paper.csv").name, fs::canonical(kSource + "/data").string() + "/aero/cd_paper.csv");
  EXPECT_THROW(read_data_file("aero/no_such_table.csv"), InputError);
}

TEST(DataPath, UserCacheDirectory) {
  {
    const Env xdg("XDG_CACHE_HOME", "/somewhere/cache"), home("HOME", "/home/someone");
    EXPECT_EQ(user_cache_dir(), "/somewhere/cache/ascendo");
    EXPECT_EQ(fits_cache_dir(), "/somewhere/cache/ascendo/fits");
  }
  {
    // A relative XDG_CACHE_HOME is ignored, as the XDG base-directory rules say.
    const Env xdg("XDG_CACHE_HOME", "relative/cache"), home("HOME", "/home/someone");
    EXPECT_EQ(user_cache_dir(), "/home/someone/.cache/ascendo");
  }
  const Env xdg("XDG_CACHE_HOME", nullptr), home("HOME", nullptr);
  EXPECT_EQ(user_cache_dir(), "");
  EXPECT_EQ(fits_cache_dir(), "");
}

}  // namespace
