#pragma once
/// \file
/// ascendo's three tiers of failure:
///  1. bad user input  -> ascendo::InputError (names the file, the key, the problem);
///     a numerical procedure that fails -> ascendo::SolveError; an answer that its
///     independent check contradicts -> ascendo::VerificationError;
///  2. broken internal invariant -> ASCENDO_CHECK aborts with a message;
///  3. debug-only assumptions -> assert().
/// Code inside solver callbacks returns false instead of throwing.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace ascendo {

/// Invalid input from a user: a case file, a table, a command-line option or an
/// argument to a public function. `what()` reads "FILE: KEY: PROBLEM".
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string problem)
      : std::runtime_error(compose(file, key, problem)),
        file_(std::move(file)), key_(std::move(key)), problem_(std::move(problem)) {}

  const std::string& file() const noexcept { return file_; }
  const std::string& key() const noexcept { return key_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  static std::string compose(const std::string& f, const std::string& k,
                             const std::string& p) {
    std::string s;
    if (!f.empty()) s += f + ": ";
    if (!k.empty()) s += k + ": ";
    return s + p;
  }
  std::string file_, key_, problem_;
};

/// A numerical procedure that could not produce a result (integrator failure,
/// root find without a bracket, ...). Carries a plain message.
class SolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A result that was computed but failed its independent check (an optimised
/// ascent whose CVODE re-flight misses the target). Carries the failed checks.
class VerificationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {
[[noreturn]] inline void check_failed(const char* expr, const char* file, int line,
                                      const char* msg) {
  std::fprintf(stderr, "ascendo internal error at %s:%d: %s (%s)\n", file, line, msg,
               expr);
  std::abort();
}
}  // namespace detail

}  // namespace ascendo

/// Internal invariant: aborts in every build type when `cond` is false.
#define ASCENDO_CHECK(cond, msg) \
  ((cond) ? static_cast<void>(0) \
          : ::ascendo::detail::check_failed(#cond, __FILE__, __LINE__, (msg)))
