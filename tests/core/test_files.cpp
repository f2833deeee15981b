// User files (include/ascendo/core/files.hpp) and strict numbers
// (include/ascendo/core/numbers.hpp).
#include "ascendo/core/files.hpp"
#include "ascendo/core/numbers.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "core/input_error_of.hpp"

namespace {

namespace fs = std::filesystem;
using ascendo::InputError;

// A fresh directory under the test temporary directory.
fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("ascendo_test_files_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

using ascendo_test::input_error_of;

TEST(ReadUserFile, ReturnsTheBytesOfARegularFile) {
  const fs::path d = scratch("regular");
  std::string bytes = "line 1\nline 2\r\n";
  bytes.push_back('\0');
  bytes += "after a NUL byte";
  { std::ofstream(d / "f.txt", std::ios::binary) << bytes; }
  EXPECT_EQ(ascendo::read_user_file((d / "f.txt").string(), "test file"), bytes);
  { std::ofstream(d / "empty.txt", std::ios::binary); }
  EXPECT_EQ(ascendo::read_user_file((d / "empty.txt").string(), "test file"), "");
}

TEST(ReadUserFile, RefusesWhatIsNotARegularFileNamingPathAndKind) {
  const fs::path d = scratch("kinds");
  const std::string dir_msg = input_error_of([&] { ascendo::read_user_file(d.string(), "case file"); });
  EXPECT_NE(dir_msg.find(d.string() + ": the case file is a directory, not a regular file"), std::string::npos)
      << dir_msg;
  // A FIFO with no writer: opening it must not block, and it is refused.
  const fs::path fifo = d / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string fifo_msg = input_error_of([&] { ascendo::read_user_file(fifo.string(), "Cd table"); });
  EXPECT_NE(fifo_msg.find("the Cd table is a FIFO"), std::string::npos) << fifo_msg;
  // An endless device is refused before a byte is read.
  const std::string zero_msg = input_error_of([&] { ascendo::read_user_file("/dev/zero", "fit file"); });
  EXPECT_NE(zero_msg.find("/dev/zero: the fit file is a character device"), std::string::npos) << zero_msg;
  const std::string missing = input_error_of([&] { ascendo::read_user_file((d / "absent").string(), "case file"); });
  EXPECT_NE(missing.find("cannot open the case file: No such file or directory"), std::string::npos) << missing;
  EXPECT_NE(input_error_of([] { ascendo::read_user_file("", "case file"); }).find("path is empty"), std::string::npos);
}

TEST(ReadUserFile, RefusesAFileOverTheSizeLimitAndReadsOneAtIt) {
  const fs::path d = scratch("size");
  const fs::path at = d / "at_limit", over = d / "over_limit";
  { std::ofstream(at, std::ios::binary); }
  { std::ofstream(over, std::ios::binary); }
  // Sparse files: no disk space used.
  ASSERT_EQ(::truncate(at.c_str(), static_cast<off_t>(ascendo::kMaxUserFileBytes)), 0);
  ASSERT_EQ(::truncate(over.c_str(), static_cast<off_t>(ascendo::kMaxUserFileBytes + 1)), 0);
  EXPECT_EQ(ascendo::read_user_file(at.string(), "case file").size(), ascendo::kMaxUserFileBytes);
  const std::string msg = input_error_of([&] { ascendo::read_user_file(over.string(), "case file"); });
  EXPECT_NE(msg.find("16777217 bytes, more than the limit of 16777216"), std::string::npos) << msg;
}

TEST(WriteUserFile, ReplacesAFileWholeAndLeavesNoTemporary) {
  const fs::path d = scratch("write");
  const fs::path f = d / "out.json";
  ascendo::write_user_file(f.string(), "first\n", "output");
  ascendo::write_user_file(f.string(), "second, longer\n", "output");
  EXPECT_EQ(ascendo::read_user_file(f.string(), "output"), "second, longer\n");
  int entries = 0;
  for (const auto& e : fs::directory_iterator(d)) entries += e.path() == f ? 0 : 1;
  EXPECT_EQ(entries, 0) << "a temporary file was left beside the output";
}

TEST(WriteUserFile, RefusesDevicesAndDirectoriesAndCleansUpAfterFailure) {
  const std::string full = input_error_of([] { ascendo::write_user_file("/dev/full", "x", "problem file"); });
  EXPECT_NE(full.find("/dev/full: cannot write the problem file here: the path is a character device"),
            std::string::npos) << full;
  const fs::path d = scratch("write_fail");
  const std::string dir = input_error_of([&] { ascendo::write_user_file(d.string(), "x", "output"); });
  EXPECT_NE(dir.find("is a directory"), std::string::npos) << dir;
  const fs::path nowhere = d / "no_such_dir" / "out.csv";
  EXPECT_NE(input_error_of([&] { ascendo::write_user_file(nowhere.string(), "x", "output"); }).find("cannot create the output"),
            std::string::npos);
  EXPECT_TRUE(fs::is_empty(d));
}

TEST(ParseDecimal, AcceptsDecimalSyntaxWithTheValueStrtodGives) {
  for (const char* s : {"0", "-0", "+1", "300", "2.5", ".5", "5.", "-2.5e3", "1E-7", "6378140.0", "1e308",
                        "5e-324"}) {
    double v = -1.0;
    ASSERT_TRUE(ascendo::parse_decimal(s, v)) << s;
    EXPECT_EQ(v, std::strtod(s, nullptr)) << s;
  }
}

TEST(ParseDecimal, RefusesHexInfNanBlanksEmptyTrailingTextAndOverflow) {
  for (const char* s : {"", " ", " 1", "1 ", "0x12c", "0X1p3", "inf", "-inf", "nan", "NaN", "infinity", "1e999",
                        "-1e400", "1e", "1e+", ".", "+", "-", "1.2.3", "1,5", "15abc", "e5", "--1", "1_000"}) {
    double v = 42.0;
    EXPECT_FALSE(ascendo::parse_decimal(s, v)) << "'" << s << "'";
    EXPECT_EQ(v, 42.0) << s;
  }
}

TEST(ParseInteger, ReadsDigitsWithinTheRangeOnly) {
  long long v = 0;
  EXPECT_TRUE(ascendo::parse_integer("20", 1, 20, v));
  EXPECT_EQ(v, 20);
  EXPECT_TRUE(ascendo::parse_integer("-3", -5, 5, v));
  EXPECT_EQ(v, -3);
  for (const char* s : {"21", "0", "-1", "", "0x5", "5.0", "1e1", " 5", "18446744073709551615", "99999999999999999999"})
    EXPECT_FALSE(ascendo::parse_integer(s, 1, 20, v)) << s;
}

}  // namespace
