#pragma once
// A progress line on stderr for the commands that can run for seconds or minutes
// (sweep, calibrate, optimize). It is shown when stderr is a terminal, or always with
// --progress; --no-progress hides it. On a terminal the line is rewritten in place
// (carriage return); otherwise every update is a line of its own, so that a log keeps
// them. It never writes to stdout, which may carry a --json document.
#include <string>

#include <CLI/CLI.hpp>

namespace ascendo::cli {

/// What the command line asked for: --progress, --no-progress, or neither (then
/// whether stderr is a terminal decides).
struct ProgressChoice {
  bool on = false;
  bool off = false;
};

/// Adds --progress and --no-progress (mutually exclusive) to `cmd`.
void add_progress_options(CLI::App* cmd, ProgressChoice& choice);

class ProgressLine {
 public:
  /// `name` starts every line ("ascendo sweep").
  ProgressLine(const ProgressChoice& choice, std::string name);
  ~ProgressLine();  // ends a line left open on a terminal
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  bool enabled() const { return enabled_; }
  /// Shows "NAME: TEXT" (printf format), replacing the previous line on a terminal.
  void show(const char* format, ...) __attribute__((format(printf, 2, 3)));
  /// Ends the current line (before the command's own output on a terminal).
  void finish();

 private:
  std::string name_;
  bool enabled_ = false;
  bool terminal_ = false;
  bool open_ = false;
};

}  // namespace ascendo::cli
