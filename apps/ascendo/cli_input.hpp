#pragma once
// Strict reading of command-line values, shared by every subcommand: numbers in
// the decimal syntax of ascendo/core/numbers.hpp (no hexadecimal, inf, nan, empty
// string or trailing text), lists without empty items, KEY=VALUE values with the
// same rules, and no empty string for any option or positional argument.
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

#include "ascendo/opt/ascent_program.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/vehicle/vehicle.hpp"

namespace ascendo::cli {

/// A CLI11 check for a decimal number (use on every option bound to a double).
CLI::Validator decimal_number();
/// A CLI11 check for an integer in [lo, hi] (use on every option bound to an integer).
CLI::Validator integer_in(long long lo, long long hi);

/// `text` as a decimal number; InputError("command line", option, ...) otherwise.
double number_value(const std::string& text, const std::string& option);
/// A comma-separated list of decimal numbers; an empty item is refused.
std::vector<double> number_list(const std::string& text, const std::string& option);

/// The KEY=VALUE items of a repeatable option (`option`, e.g. "--target"), in order:
/// each split at its first '=', no key given twice, each value a strict decimal
/// number (InputError naming "OPTION KEY").
std::vector<std::pair<std::string, double>> key_values(const std::vector<std::string>& items,
                                                       const std::string& option);

/// The azimuths of `--azimuths`: START:STOP:STEP or a list A,B,C, each in (-360, 360]
/// deg, at most 1000 of them (InputError naming `--azimuths` otherwise).
std::vector<double> azimuth_list(const std::string& text);
/// An azimuth in (-360, 360] deg; InputError("command line", option, ...) otherwise.
void check_azimuth(double azimuth_deg, const char* option);

/// Minimum burns per stage (s; 0: burns to depletion) from `--cutoff STAGE=MIN_S` items
/// (stages 1-based) and `--cutoff-min` for the last stage (`last_stage_min_s`, 0: not
/// given); empty when neither is. A stage given twice, a stage the vehicle does not
/// have or a malformed item is an InputError naming the option.
/// Sets the throttle bounds of the stages named by `--throttle STAGE=MIN:MAX` items
/// (stages 1-based); InputError (command line, --throttle) for a malformed item, a
/// stage the vehicle does not have, one given twice, or bounds Vehicle refuses.
void set_throttle_bounds(const std::vector<std::string>& items, Vehicle& vehicle);
std::vector<double> stage_cutoffs(const std::vector<std::string>& items, double last_stage_min_s, std::size_t stages);

/// The options that shape the program Ipopt is given.
struct ProgramForm {
  std::string transcription = "separated", sparsity = "dense", collocation = "hermite-simpson";
  static constexpr int kNotGiven = -2147483647;
  int radau_points = kNotGiven;  ///< 3 with radau when not given
};
/// Adds `--transcription separated|compressed`, `--sparsity dense|structural`,
/// `--collocation hermite-simpson|radau` and `--radau-points K` to `cmd`.
void add_program_form_options(CLI::App* cmd, ProgramForm& form);
/// Sets the solver's transcription and sparsity and the program's collocation from
/// those options' values; InputError (command line, the option) for any other value,
/// for compressed with radau (a Radau program has no midpoints to eliminate), and for
/// --radau-points without radau.
void set_program_form(const ProgramForm& form, opt::SolverOptions& solver, opt::ProgramOptions& program);

/// True when `s` is well-formed UTF-8 (no overlong forms, surrogates or code
/// points above U+10FFFF).
bool is_valid_utf8(const std::string& s);

/// Adds a check refusing the empty string and text that is not valid UTF-8 to
/// every option and positional argument that takes a value, in `app` and all its
/// subcommands (an empty case path would otherwise silently select the embedded
/// case; a non-UTF-8 path would make the JSON output fail after the work).
void refuse_empty_values(CLI::App& app);

}  // namespace ascendo::cli
