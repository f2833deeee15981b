// The progress line of the long-running commands (progress.hpp).
#include "progress.hpp"

#include <cstdarg>
#include <cstdio>
#include <utility>

#include <unistd.h>

namespace ascendo::cli {

void add_progress_options(CLI::App* cmd, ProgressChoice& choice) {
  auto* on = cmd->add_flag("--progress", choice.on,
                           "Show a progress line on stderr even when it is not a terminal (default: only on a terminal)");
  auto* off = cmd->add_flag("--no-progress", choice.off, "Show no progress line");
  on->excludes(off);
}

ProgressLine::ProgressLine(const ProgressChoice& choice, std::string name)
    : name_(std::move(name)), terminal_(isatty(STDERR_FILENO) == 1) {
  enabled_ = choice.on || (!choice.off && terminal_);
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::show(const char* format, ...) {
  if (!enabled_) return;
  char text[256];
  va_list args;
  va_start(args, format);
  std::vsnprintf(text, sizeof text, format, args);
  va_end(args);
  // On a terminal: back to the start of the line, the text, and the rest of the
  // previous (possibly longer) text erased.
  if (terminal_)
    std::fprintf(stderr, "\r%s: %s\033[K", name_.c_str(), text);
  else
    std::fprintf(stderr, "%s: %s\n", name_.c_str(), text);
  std::fflush(stderr);
  open_ = terminal_;
}

void ProgressLine::finish() {
  if (!open_) return;
  std::fputc('\n', stderr);
  std::fflush(stderr);
  open_ = false;
}

}  // namespace ascendo::cli
