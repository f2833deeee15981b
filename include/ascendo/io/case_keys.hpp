#pragma once
/// \file
/// The keys of the case format, one row per key: where it lives, its type, unit,
/// default, whether it is required, its range and what it means. The case reader
/// (case_file.hpp) refuses every key that has no row here and takes its defaults
/// and most of its ranges from the rows; `ascendo schema` (case_schema_json) and
/// the key tables of docs/case-file.md are made from the same rows, and a test
/// (tests/io/check_case_doc.py) fails when the document and the rows differ.
/// Adding a key to the format is adding one row to case_keys() (src/io/case_keys.cpp)
/// and reading it in src/io/case_file.cpp.

#include <optional>
#include <string>
#include <vector>

namespace ascendo {

/// The version a case may state with `format = "ascendo-case/1"`.
inline constexpr const char* kCaseFormat = "ascendo-case/1";

enum class CaseKeyType {
  kTable,          ///< a [section]
  kArrayOfTables,  ///< a [[section]] repeated
  kNumber,         ///< an integer or a floating-point number
  kInteger,
  kBoolean,
  kString,
  kNumberArray,    ///< an array of numbers
};

/// "table", "array of tables", "number", "integer", "boolean", "string", "array of numbers".
const char* to_string(CaseKeyType type);

struct CaseKey {
  std::string section;  ///< dotted table name: "" for the top level, "vehicle.stages", ...
  std::string name;
  CaseKeyType type = CaseKeyType::kNumber;
  bool required = false;
  std::string unit;                      ///< SI unit (degrees where the name ends in _deg); "" if none
  std::optional<double> default_number;  ///< the value used when the key is absent (numbers, integers)
  std::string default_text;              ///< that default as TOML text; "" when there is none
  std::optional<double> minimum, maximum;
  bool minimum_exclusive = false, maximum_exclusive = false;
  std::vector<std::string> choices;  ///< the values a string key accepts, when it is a fixed set
  std::string range_note;            ///< a condition the bounds do not express ("0, or at least 0.001 s")
  std::string description;
  std::string example;  ///< a valid value as TOML text ("1.2", "\"us1976\"", "[0.0, 30.0]"); "" for tables

  /// "section.name", or "name" at the top level.
  std::string dotted() const { return section.empty() ? name : section + "." + name; }
  /// The range as text: "[0, 1e4]", "(0, 1000]", ">= 1", "one of adams, bdf, ida"; "" if none.
  std::string range_text() const;
  /// Whether `v` lies within minimum/maximum.
  bool in_range(double v) const;
};

/// Keys of one section of which exactly one (or at most one) may be given.
struct CaseKeyGroup {
  std::string section;
  std::vector<std::string> keys;
  bool exactly_one = true;  ///< false: at most one
};

/// Every key of the format, grouped by section in the order of docs/case-file.md.
const std::vector<CaseKey>& case_keys();
/// The exclusive choices between keys (diameter_m or reference_area_m2, ...).
const std::vector<CaseKeyGroup>& case_key_groups();
/// The row of `name` in `section`, or nullptr.
const CaseKey* find_case_key(const std::string& section, const std::string& name);
/// The sections in the order of first appearance ("" first).
std::vector<std::string> case_sections();

/// A JSON Schema (draft 2020-12) of the case format built from case_keys(): types,
/// units in the descriptions, bounds, defaults, required keys, exclusive groups and
/// additionalProperties false everywhere. Pretty-printed with `indent` spaces.
std::string case_schema_json(int indent = 2);

/// The rows of case_keys() as a JSON array (section, key, type, required, unit,
/// default, range, example, description): the source of the key tables of docs/case-file.md.
std::string case_keys_json(int indent = 2);

}  // namespace ascendo
