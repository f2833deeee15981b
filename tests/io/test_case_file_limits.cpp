// Case files under hostile input: the pre-scan that runs before toml++ (nesting
// and length limits), user files that are not regular files, error messages that
// never quote a file in the wrong format, and the physical range of every key.
#include "ascendo/io/case_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "core/input_error_of.hpp"

namespace {

namespace fs = std::filesystem;
using ascendo::InputError;

const std::string kCases = std::string(ASCENDO_SOURCE_DIR) + "/data/cases";

std::string paper_text() {
  std::ifstream in(kCases + "/paper_guajira.toml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// `t` with its line starting with `prefix` replaced by `line`.
std::string with_line(const std::string& t, const std::string& prefix, const std::string& line) {
  const std::size_t at = t.find("\n" + prefix);
  EXPECT_NE(at, std::string::npos) << prefix;
  const std::size_t end = t.find('\n', at + 1);
  return t.substr(0, at + 1) + line + t.substr(end);
}

// The paper's case with the line starting with `prefix` replaced by `line`.
std::string paper_with(const std::string& prefix, const std::string& line) {
  return with_line(paper_text(), prefix, line);
}

using ascendo_test::input_error_of;

std::string parse_error(const std::string& text) {
  return input_error_of([&] { ascendo::parse_case_text(text, "hostile.toml", kCases); });
}

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("ascendo_test_case_limits_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(TomlLimits, FiftyThousandDottedComponentsAreRefusedNotACrash) {
  // 100 kB on one line: toml++ alone overflows the stack on it.
  const std::string key = "a" + repeat(".a", 49999);
  const std::string msg = parse_error("[case]\nname = \"x\"\n" + key + " = 1\n");
  EXPECT_NE(msg.find("hostile.toml: line 3: nested deeper than 32 levels"), std::string::npos) << msg.substr(0, 200);
}

TEST(TomlLimits, EveryKindOfNestingCountsTowardsOneLimit) {
  const char* kNested = "nested deeper than 32 levels";
  // 33 levels each way: header components, inline tables, arrays, and a mix
  // (a 20-component header with a 13-component key).
  EXPECT_NE(parse_error("[" + std::string("t") + repeat(".t", 32) + "]\n").find(kNested), std::string::npos);
  EXPECT_NE(parse_error("[[" + std::string("t") + repeat(".t", 32) + "]]\n").find(kNested), std::string::npos);
  EXPECT_NE(parse_error("x = " + repeat("{a = ", 33) + "1" + repeat("}", 33) + "\n").find(kNested),
            std::string::npos);
  EXPECT_NE(parse_error("x = " + repeat("[", 33) + repeat("]", 33) + "\n").find(kNested), std::string::npos);
  EXPECT_NE(parse_error("x = [\n" + repeat("[\n", 32) + repeat("]\n", 33)).find("line 32: " + std::string(kNested)),
            std::string::npos);
  EXPECT_NE(parse_error("[t" + repeat(".t", 19) + "]\nk" + repeat(".k", 12) + " = 1\n").find("line 2: " + std::string(kNested)),
            std::string::npos);
  // 32 levels pass the pre-scan and reach the case reader (which knows no `x`).
  const std::string at_limit = parse_error("x = " + repeat("[", 31) + repeat("]", 31) + "\n");
  EXPECT_EQ(at_limit.find(kNested), std::string::npos) << at_limit;
  EXPECT_NE(at_limit.find("x: unknown key"), std::string::npos) << at_limit;
}

TEST(TomlLimits, LongKeysAndLinesAreRefusedWithTheirLine) {
  EXPECT_NE(parse_error("[case]\n" + repeat("k", 300) + " = 1\n").find("line 2: has a key longer than 256 bytes"),
            std::string::npos);
  EXPECT_NE(parse_error("[case]\nname = \"" + repeat("n", 20000) + "\"\n").find("line 2: longer than 16384 bytes"),
            std::string::npos);
}

TEST(TomlLimits, BracketsDotsAndQuotesInsideStringsAndCommentsDoNotCount) {
  const std::string deep = repeat("[{.", 40);
  // A basic string with an escaped quote, a comment, a multi-line literal string
  // holding quotes, and a quoted key with dots.
  std::string text = paper_with("name = ", "name = \"a\\\"" + deep + "\" # " + deep);
  text = with_line(text, "description = ", "description = '''\n" + deep + "\n\"\"\" ''' ");
  text = with_line(text, "payload_kg = ", "\"payload_kg\" = 200.0");
  const ascendo::CaseFile c = ascendo::parse_case_text(text, "strings.toml", kCases);
  EXPECT_EQ(c.mission.name, "a\"" + deep);
  EXPECT_EQ(c.mission.vehicle.payload_kg, 200.0);
  const std::string dotted = parse_error(with_line(paper_text(), "payload_kg = ", "\"" + repeat("a.", 40) + "\" = 1"));
  EXPECT_EQ(dotted.find("nested"), std::string::npos) << dotted;
  EXPECT_NE(dotted.find("unknown key"), std::string::npos) << dotted;
}

TEST(CaseFile, RefusesADirectoryAFifoAndADeviceAsCaseOrCdTable) {
  const fs::path d = scratch("kinds");
  EXPECT_NE(input_error_of([&] { ascendo::load_case_file(d.string()); }).find("the case file is a directory"),
            std::string::npos);
  EXPECT_NE(input_error_of([&] { ascendo::load_case_file("/dev/zero"); }).find("the case file is a character device"),
            std::string::npos);
  const fs::path fifo = d / "cd.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string msg = input_error_of([&] {
    ascendo::parse_case_text(paper_with("cd_table = ", "cd_table = \"" + fifo.string() + "\""), "fifo.toml", kCases);
  });
  EXPECT_NE(msg.find("fifo.toml: vehicle.cd_table: " + fifo.string() + ": the Cd table is a FIFO"), std::string::npos)
      << msg;
}

TEST(CaseFile, MessagesNeverQuoteAFileInTheWrongFormat) {
  const fs::path d = scratch("leak");
  const fs::path secret = d / "secret";
  { std::ofstream(secret) << "root:S3CRET-HASH:19000:0:99999:7:::\nmach,cd\n0,S3CRET2\n"; }
  for (const char* key : {"cd_table", "cd_fit"}) {
    const std::string text = paper_with("cd_table = ", std::string(key) + " = \"" + secret.string() + "\"");
    const std::string msg = input_error_of([&] { ascendo::parse_case_text(text, "leak.toml", kCases); });
    EXPECT_NE(msg.find(secret.string() + ": line 1"), std::string::npos) << key << ": " << msg;
    EXPECT_EQ(msg.find("S3CRET"), std::string::npos) << key << ": " << msg;
    EXPECT_EQ(msg.find("root"), std::string::npos) << key << ": " << msg;
  }
  // As a case file and as a vehicle file (TOML syntax errors).
  for (const auto& f : {std::function<void()>([&] { ascendo::load_case_file(secret.string()); }),
                        std::function<void()>([&] { ascendo::load_case_with_vehicle("", secret.string()); })}) {
    const std::string msg = input_error_of(f);
    EXPECT_NE(msg.find("line 1, column"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("S3CRET"), std::string::npos) << msg;
    EXPECT_EQ(msg.find("saw"), std::string::npos) << msg;
  }
  // A Cd table whose header is right but whose row is not: still not quoted.
  { std::ofstream(secret) << "mach,cd\n0,S3CRET\n"; }
  const std::string row = input_error_of([&] {
    ascendo::parse_case_text(paper_with("cd_table = ", "cd_table = \"" + secret.string() + "\""), "leak.toml", kCases);
  });
  EXPECT_NE(row.find("line 2: cannot read Cd"), std::string::npos) << row;
  EXPECT_EQ(row.find("S3CRET"), std::string::npos) << row;
}

// Values that overflow what is derived from them (thrust = ve mdot, areas, T/W),
// or that are outside any launcher, name the file and the key.
TEST(CaseFile, OverflowingAndUnphysicalValuesNameFileAndKey) {
  struct Case {
    const char* prefix;
    const char* line;
    const char* key;
  };
  for (const Case& c : {
           Case{"exhaust_velocity_mps = 2160.0\nburn_time_s = 130", "exhaust_velocity_mps = 1e308", "vehicle.stages[0].exhaust_velocity_mps"},
           Case{"exhaust_velocity_mps = 2160.0\nburn_time_s = 130", "isp_s = 1e306", "vehicle.stages[0].isp_s"},
           Case{"burn_time_s = 130.455708", "burn_time_s = 1e308", "vehicle.stages[0].burn_time_s"},
           Case{"burn_time_s = 130.455708", "burn_time_s = 5e-324", "vehicle.stages[0].burn_time_s"},
           Case{"diameter_m = ", "diameter_m = 9.2e18", "vehicle.diameter_m"},
           Case{"radius_m = ", "radius_m = 5e-324", "earth.radius_m"},
           Case{"mu_m3ps2 = ", "mu_m3ps2 = 1e300", "earth.mu_m3ps2"},
           Case{"step_s = ", "step_s = 1e-7", "output.step_s"},
           Case{"step_s = ", "step_s = 1e-300", "output.step_s"},
           Case{"azimuth_deg = ", "azimuth_deg = 400", "flight.azimuth_deg"},
           Case{"longitude_deg = ", "longitude_deg = 1e300", "site.longitude_deg"},
           Case{"propellant_kg = 50416.36", "propellant_kg = 1e300", "vehicle.stages[0].propellant_kg"},
           Case{"structure_kg = 5601.81", "structure_kg = 5e-324", "vehicle.stages[0].structure_kg"},
           Case{"payload_kg = ", "payload_kg = 1e300", "vehicle.payload_kg"},
           Case{"rise_duration_s = ", "rise_duration_s = 5e-324", "pitch_program.rise_duration_s"},
           Case{"max_coast_s = ", "max_coast_s = 1e300", "simulation.max_coast_s"},
           Case{"atol_velocity_mps = ", "atol_velocity_mps = 5e-324", "tolerances.atol_velocity_mps"},
       }) {
    std::string text = paper_text();
    const std::string p = std::string("\n") + c.prefix;
    const std::size_t at = text.find(p);
    ASSERT_NE(at, std::string::npos) << c.prefix;
    const std::size_t end = text.find('\n', at + 1);
    text = text.substr(0, at + 1) + c.line + text.substr(end);
    const std::string msg = input_error_of([&] { ascendo::parse_case_text(text, "range.toml", kCases); });
    EXPECT_NE(msg.find(std::string("range.toml: ") + c.key + ": "), std::string::npos) << c.line << " -> " << msg;
  }
}

TEST(CaseFile, ThrustDerivedFromInRangeKeysIsCheckedWhereItIsDerived) {
  // Each key within its range, their product (1e5 m/s x 1e9 kg / 1e-3 s) is not.
  std::string text = paper_with("propellant_kg = 50416.36", "propellant_kg = 1e9");
  text = text.replace(text.find("exhaust_velocity_mps = 2160.0"), 29, "exhaust_velocity_mps = 1e5");
  text = text.replace(text.find("burn_time_s = 130.455708"), 24, "burn_time_s = 1e-3");
  const std::string msg = input_error_of([&] { ascendo::parse_case_text(text, "thrust.toml", kCases); });
  EXPECT_NE(msg.find("thrust.toml: vehicle.stages[0].burn_time_s: gives a thrust"), std::string::npos) << msg;
  EXPECT_NE(msg.find("1e+17 N"), std::string::npos) << msg;
}

}  // namespace
