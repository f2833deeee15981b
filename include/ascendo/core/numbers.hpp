#pragma once
/// \file
/// Strict reading of numbers typed by a user (command-line values, CSV fields).
///
/// A decimal number is: an optional sign, digits with at most one decimal point
/// (at least one digit), and an optional exponent `e`/`E` with an optional sign
/// and at least one digit. Nothing else: no blanks, no hexadecimal (`0x12c`, which
/// strtod would read as 300), no `inf` or `nan`, no trailing text, not the empty
/// string, and no value that overflows a double (`1e999`). An integer is an
/// optional sign and digits only, within the range asked for.

#include <cerrno>
#include <cmath>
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

}  // namespace ascendo
