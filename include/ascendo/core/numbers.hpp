#pragma once
/// \file
/// Strict reading of numbers typed by a user (command-line values, CSV fields), and
/// the two ways ascendo writes a number as text: briefly in a message
/// (number_text) and exactly in a file that is read back (round_trip_text).
///
/// A decimal number is: an optional sign, digits with at most one decimal point
/// (at least one digit), and an optional exponent `e`/`E` with an optional sign
/// and at least one digit. Nothing else: no blanks, no hexadecimal (`0x12c`, which
/// strtod would read as 300), no `inf` or `nan`, no trailing text, not the empty
/// string, and no value that overflows a double (`1e999`). An integer is an
/// optional sign and digits only, within the range asked for.

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace ascendo {

/// True when `text` has the decimal-number syntax above (the value is not checked).
inline bool is_decimal_syntax(const std::string& text) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < n && text[i] >= '0' && text[i] <= '9') ++i, ++digits;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exp_digits = 0;
    while (i < n && text[i] >= '0' && text[i] <= '9') ++i, ++exp_digits;
    if (exp_digits == 0) return false;
  }
  return i == n;
}

/// Reads a decimal number (see the file comment) into `out`; false when `text` is
/// not one or its value is not a finite double. Underflow to zero or a subnormal
/// is accepted (the value is then checked against the key's range).
inline bool parse_decimal(const std::string& text, double& out) {
  if (!is_decimal_syntax(text)) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(v)) return false;
  if (errno == ERANGE && std::fabs(v) > 1.0) return false;  // overflow
  out = v;
  return true;
}

/// Reads an integer of optional sign and digits in [lo, hi] into `out`.
inline bool parse_integer(const std::string& text, long long lo, long long hi, long long& out) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  if (i == text.size() || text.size() - i > 18) return false;  // 18 digits fit in long long
  for (std::size_t k = i; k < text.size(); ++k)
    if (text[k] < '0' || text[k] > '9') return false;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (v < lo || v > hi) return false;
  out = v;
  return true;
}

/// `v` for a message: printf's `%g` with `significant_digits` significant digits
/// (6 by default), so 400 is "400", 1e300 is "1e+300", 0.1 + 0.2 is "0.3".
inline std::string number_text(double v, int significant_digits = 6) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", significant_digits, v);
  return buf;
}

/// The shortest decimal that reads back as exactly `v` (std::to_chars), with ".0"
/// appended when it would otherwise look like an integer, so that TOML reads a
/// float: 2 is "2.0", 0.1 is "0.1", 1e22 is "1e+22"; inf and nan stay "inf", "nan".
inline std::string round_trip_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  std::string s(buf, r.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

}  // namespace ascendo
