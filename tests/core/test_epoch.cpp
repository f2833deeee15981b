// The UTC epoch parser (include/ascendo/core/epoch.hpp): the one ISO 8601 form,
// the Gregorian calendar's month lengths and leap years, leap-second slots, and
// messages that name the file, the key and what is wrong.
#include "ascendo/core/epoch.hpp"

#include <gtest/gtest.h>

#include <string>

#include "core/input_error_of.hpp"

namespace {

using ascendo::parse_utc_epoch;
using ascendo::UtcEpoch;
using ascendo_test::input_error_of;

UtcEpoch parse(const std::string& s) { return parse_utc_epoch(s, "case.toml", "flight.launch_epoch_utc"); }
std::string error_of(const std::string& s) { return input_error_of([&] { parse(s); }); }

TEST(UtcEpoch, ReadsEveryField) {
  const UtcEpoch e = parse("2027-03-21T12:34:56Z");
  EXPECT_EQ(e.year, 2027);
  EXPECT_EQ(e.month, 3);
  EXPECT_EQ(e.day, 21);
  EXPECT_EQ(e.hour, 12);
  EXPECT_EQ(e.minute, 34);
  EXPECT_EQ(e.second, 56);
  EXPECT_EQ(e.nanosecond, 0);
  EXPECT_EQ(e.text(), "2027-03-21T12:34:56Z");
}

TEST(UtcEpoch, FractionOfASecondToTheNanosecond) {
  const UtcEpoch e = parse("2027-03-21T09:41:27.25Z");
  EXPECT_EQ(e.nanosecond, 250000000);
  EXPECT_DOUBLE_EQ(e.seconds(), 27.25);
  EXPECT_EQ(e.text(), "2027-03-21T09:41:27.25Z");
  EXPECT_EQ(parse("2000-01-01T00:00:00.000000001Z").nanosecond, 1);
  EXPECT_EQ(parse("2000-01-01T00:00:59.999999999Z").nanosecond, 999999999);
  EXPECT_NE(error_of("2000-01-01T00:00:00.0000000001Z").find("more than 9 digits"), std::string::npos);
  EXPECT_NE(error_of("2000-01-01T00:00:00.Z").find("no digit after the decimal point"), std::string::npos);
}

TEST(UtcEpoch, GregorianLeapYears) {
  EXPECT_EQ(parse("2028-02-29T00:00:00Z").day, 29);  // divisible by 4
  EXPECT_EQ(parse("2000-02-29T00:00:00Z").day, 29);  // divisible by 400
  const std::string e2027 = error_of("2027-02-29T00:00:00Z");
  EXPECT_NE(e2027.find("has the day 29, but month 2 of 2027 has 28 days"), std::string::npos) << e2027;
  const std::string e2100 = error_of("2100-02-29T00:00:00Z");  // divisible by 100, not by 400
  EXPECT_NE(e2100.find("month 2 of 2100 has 28 days"), std::string::npos) << e2100;
  EXPECT_NE(error_of("2027-04-31T00:00:00Z").find("month 4 of 2027 has 30 days"), std::string::npos);
  EXPECT_EQ(parse("2027-12-31T23:59:59Z").day, 31);
}

TEST(UtcEpoch, MessageNamesFileKeyAndProblem) {
  const std::string e = error_of("2027-13-01T00:00:00Z");
  EXPECT_EQ(e.rfind("case.toml: flight.launch_epoch_utc: not a UTC epoch", 0), 0u) << e;
  EXPECT_NE(e.find("'2027-13-01T00:00:00Z' has the month 13, not in 1-12"), std::string::npos) << e;
  EXPECT_NE(error_of("2027-00-01T00:00:00Z").find("month 0"), std::string::npos);
  EXPECT_NE(error_of("2027-01-00T00:00:00Z").find("day 0"), std::string::npos);
  EXPECT_NE(error_of("2027-01-01T24:00:00Z").find("hour 24"), std::string::npos);
  EXPECT_NE(error_of("2027-01-01T23:60:00Z").find("minute 60"), std::string::npos);
  EXPECT_NE(error_of("2027-01-01T23:00:61Z").find("second 61"), std::string::npos);
}

TEST(UtcEpoch, TheZoneMustBeZ) {
  EXPECT_NE(error_of("2027-03-21T12:00:00").find("lacks the final 'Z'"), std::string::npos);
  EXPECT_NE(error_of("2027-03-21T12:00:00+00:00").find("offsets are not accepted"), std::string::npos);
  EXPECT_NE(error_of("2027-03-21T12:00:00-05:00").find("offsets are not accepted"), std::string::npos);
  EXPECT_NE(error_of("2027-03-21T12:00:00z").find("capital"), std::string::npos);
  EXPECT_NE(error_of("2027-03-21T12:00:00Z ").find("text after the 'Z'"), std::string::npos);
  EXPECT_NE(error_of("2027-03-21T12:00:00ZZ").find("text after the 'Z'"), std::string::npos);
}

TEST(UtcEpoch, OnlyTheOneForm) {
  for (const char* bad : {"", "2027", "2027-03-21", "2027-03-21 12:00:00Z", "2027-3-21T12:00:00Z",
                          "27-03-21T12:00:00Z", "2027/03/21T12:00:00Z", "2027-03-21t12:00:00Z",
                          "2027-03-21T12:00Z", "2027-03-21T12h00:00Z", " 2027-03-21T12:00:00Z",
                          "2027-080T12:00:00Z", "+2027-03-21T12:00:00Z"}) {
    const std::string e = error_of(bad);
    EXPECT_NE(e.find("case.toml: flight.launch_epoch_utc: not a UTC epoch (YYYY-MM-DDThh:mm:ssZ"), std::string::npos)
        << "'" << bad << "': " << e;
  }
  EXPECT_NE(error_of("2027-03-21 12:00:00Z").find("lacks 'T' between the date and the time"), std::string::npos);
}

TEST(UtcEpoch, YearsOfWholeLeapSecondUtc) {
  EXPECT_EQ(parse("1972-01-01T00:00:00Z").year, 1972);
  EXPECT_EQ(parse("2199-12-31T23:59:59Z").year, 2199);
  EXPECT_NE(error_of("1971-12-31T23:59:59Z").find("year 1971, outside [1972, 2199]"), std::string::npos);
  EXPECT_NE(error_of("2200-01-01T00:00:00Z").find("year 2200"), std::string::npos);
}

TEST(UtcEpoch, LeapSecondOnlyWhereOneCanBe) {
  const UtcEpoch e = parse("2016-12-31T23:59:60.5Z");
  EXPECT_EQ(e.second, 60);
  EXPECT_DOUBLE_EQ(e.seconds(), 60.5);
  EXPECT_EQ(parse("2015-06-30T23:59:60Z").second, 60);
  EXPECT_NE(error_of("2016-12-31T23:58:60Z").find("second 60, a leap second"), std::string::npos);
  EXPECT_NE(error_of("2016-11-30T23:59:60Z").find("second 60, a leap second"), std::string::npos);
}

TEST(UtcEpoch, UnprintableTextIsNotQuoted) {
  const std::string e = error_of(std::string("2027-03-21T12:00:00\x01Z"));
  EXPECT_EQ(e.find('\x01'), std::string::npos);
  EXPECT_NE(e.find("the value has unexpected text at character 20"), std::string::npos) << e;
  const std::string longer = error_of(std::string(200, '9'));
  EXPECT_LT(longer.size(), 200u);
}

}  // namespace
