#pragma once
/// \file
/// A UTC instant written as ISO 8601 text, the launch epoch of a case
/// (`flight.launch_epoch_utc`, `simulate --epoch`).
///
/// The one form accepted is `YYYY-MM-DDThh:mm:ss[.f...]Z`: a four-digit year in
/// [kMinYear, kMaxYear], two-digit month, day, hour, minute and second, an optional
/// fraction of one to nine digits, the letters `T` and `Z` in capitals. Nothing
/// else: no offsets other than `Z` (UTC), no week or ordinal dates, no blanks. The
/// day must exist in its month (29 February only in a leap year of the Gregorian
/// calendar). A second of 60 is a leap second and is accepted only at 23:59 on
/// 30 June or 31 December, the ends of the months where the IERS inserts them;
/// whether that day had one is checked where the leap-second table is known
/// (io/oem.hpp).
///
/// The simulator itself needs no epoch: t = 0 is lift-off, and its inertial frame
/// coincides with the Earth-fixed frame then (core/frames.hpp). The epoch only
/// places that frame and those times on the sky and the calendar.

#include <cstdio>
#include <string>

#include "ascendo/core/error.hpp"

namespace ascendo {

/// A UTC calendar instant (Gregorian calendar).
struct UtcEpoch {
  int year = 2000, month = 1, day = 1;
  int hour = 0, minute = 0, second = 0;  ///< second in [0, 60]; 60 is a leap second
  long nanosecond = 0;                   ///< in [0, 1e9)

  static constexpr int kMinYear = 1972;  ///< UTC with whole leap seconds began in 1972
  static constexpr int kMaxYear = 2199;

  /// Seconds of the minute with their fraction.
  double seconds() const { return second + 1e-9 * static_cast<double>(nanosecond); }

  /// The canonical text, `YYYY-MM-DDThh:mm:ss.fffffffffZ` without trailing zeros of
  /// the fraction (and no point when there is none).
  std::string text() const {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%04d-%02d-%02dT%02d:%02d:%02d", year, month, day, hour, minute, second);
    std::string s = buf;
    if (nanosecond > 0) {
      std::snprintf(buf, sizeof buf, ".%09ld", nanosecond);
      std::string f = buf;
      while (f.back() == '0') f.pop_back();
      s += f;
    }
    return s + "Z";
  }
};

/// True for a leap year of the Gregorian calendar.
inline bool is_gregorian_leap_year(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

/// Days in month `m` (1–12) of year `y`.
inline int days_in_month(int y, int m) {
  static constexpr int kDays[12] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && is_gregorian_leap_year(y) ? 29 : kDays[m - 1];
}

/// Reads `text` as a UTC epoch (the form in the file comment). Throws
/// InputError(file, key, problem) saying what is wrong; the problem quotes the text
/// only when it is short and printable.
inline UtcEpoch parse_utc_epoch(const std::string& text, const std::string& file, const std::string& key) {
  const char* kForm = "YYYY-MM-DDThh:mm:ssZ, e.g. 2027-03-21T12:00:00Z";
  bool printable = text.size() <= 40;
  for (char c : text) printable = printable && c >= 0x20 && c < 0x7f;
  const std::string shown = printable ? "'" + text + "'" : "the value";
  const auto fail = [&](const std::string& problem) {
    return InputError(file, key, "not a UTC epoch (" + std::string(kForm) + "): " + shown + " " + problem);
  };
  const auto digits = [&](std::size_t at, std::size_t n, const char* what) {
    int v = 0;
    for (std::size_t i = at; i < at + n; ++i) {
      if (i >= text.size() || text[i] < '0' || text[i] > '9') {
        throw fail(std::string("has no ") + std::to_string(n) + "-digit " + what + " at character " +
                   std::to_string(at + 1));
      }
      v = 10 * v + (text[i] - '0');
    }
    return v;
  };
  const auto sep = [&](std::size_t at, char c, const char* where) {
    if (at >= text.size() || text[at] != c) {
      throw fail(std::string("lacks '") + c + "' " + where + " (character " + std::to_string(at + 1) + ")");
    }
  };
  UtcEpoch e;
  e.year = digits(0, 4, "year");
  sep(4, '-', "after the year");
  e.month = digits(5, 2, "month");
  sep(7, '-', "after the month");
  e.day = digits(8, 2, "day");
  sep(10, 'T', "between the date and the time");
  e.hour = digits(11, 2, "hour");
  sep(13, ':', "after the hour");
  e.minute = digits(14, 2, "minute");
  sep(16, ':', "after the minute");
  e.second = digits(17, 2, "second");
  std::size_t i = 19;
  if (i < text.size() && text[i] == '.') {
    ++i;
    long scale = 100000000;
    std::size_t n = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') {
      if (++n > 9) throw fail("has more than 9 digits of a second's fraction");
      e.nanosecond += scale * (text[i] - '0');
      scale /= 10;
      ++i;
    }
    if (n == 0) throw fail("has no digit after the decimal point");
  }
  if (i >= text.size()) throw fail("lacks the final 'Z' (UTC): no other time zone or local time is accepted");
  if (text[i] != 'Z') {
    throw fail(text[i] == 'z'                      ? std::string("must end in a capital 'Z' (UTC)")
               : text[i] == '+' || text[i] == '-' ? std::string("must end in 'Z' (UTC): offsets are not accepted")
                                                  : "has unexpected text at character " + std::to_string(i + 1) +
                                                        " (expected 'Z')");
  }
  if (i + 1 != text.size()) throw fail("has text after the 'Z'");
  if (e.year < UtcEpoch::kMinYear || e.year > UtcEpoch::kMaxYear) {
    throw fail("has the year " + std::to_string(e.year) + ", outside [" + std::to_string(UtcEpoch::kMinYear) + ", " +
               std::to_string(UtcEpoch::kMaxYear) + "]");
  }
  if (e.month < 1 || e.month > 12) throw fail("has the month " + std::to_string(e.month) + ", not in 1-12");
  if (e.day < 1 || e.day > days_in_month(e.year, e.month)) {
    throw fail("has the day " + std::to_string(e.day) + ", but month " + std::to_string(e.month) + " of " +
               std::to_string(e.year) + " has " + std::to_string(days_in_month(e.year, e.month)) + " days");
  }
  if (e.hour > 23) throw fail("has the hour " + std::to_string(e.hour) + ", not in 0-23");
  if (e.minute > 59) throw fail("has the minute " + std::to_string(e.minute) + ", not in 0-59");
  if (e.second == 60) {
    const bool leap_slot = e.hour == 23 && e.minute == 59 &&
                           ((e.month == 6 && e.day == 30) || (e.month == 12 && e.day == 31));
    if (!leap_slot) throw fail("has the second 60, a leap second, which exists only at 23:59 on 30 June or 31 December");
  } else if (e.second > 60) {
    throw fail("has the second " + std::to_string(e.second) + ", not in 0-59 (60 for a leap second)");
  }
  return e;
}

}  // namespace ascendo
