// Fuzz target: bytes -> argv -> ascendo::cli::run, the whole command line in-process.
//
// The input is one argument per line (after the program name). Allowed exit statuses are
// those the program documents for handled outcomes (0 success, 2 bad input, 3 solver
// failure, 4 an answer that failed its verification); status 1 (an exception none of the
// commands turned into a message of its own), a crash or a hang is a finding.
//
// Bounds, so that every input is cheap and nothing outside the scratch directory is
// written:
//  - inputs naming `optimize`, `fit`, `sweep` or `calibrate` are skipped unless they ask
//    for help (these commands run seconds to minutes by design: an optimisation, Ceres
//    fits, several simulations per input); `simulate`, `size` and `models` run in full;
//  - an argument containing '/' or ".." is not passed on (the input is skipped); "@NAME" expands to
//    the committed file NAME from data/cases, tests/data/cases, data/aero, data/fits or
//    tests/fuzz/{corpus,crashes}/case (hostile case files among them), "@fits" to
//    data/fits, so inputs can still name real case files;
//  - the working directory is a scratch directory (fuzz-cli-scratch/, emptied every few
//    hundred inputs), where relative output paths (--csv DIR, --toml ...) land;
//  - stdout and stderr go to a scratch file; sanitizer reports still reach the original
//    stderr.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "fuzz/fuzz_target.hpp"

namespace ascendo_fuzz {
void set_outcome(const std::string& label);
}

namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxArgs = 48;

struct Sandbox {
  int out_fd = -1;      // scratch file that receives the program's stdout and stderr
  int stdout_fd = -1;   // the original stdout and stderr, restored after each input
  int stderr_fd = -1;
  fs::path scratch;
  long calls = 0;

  Sandbox() {
    scratch = fs::absolute("fuzz-cli-scratch");
    fs::create_directories(scratch);
    fs::current_path(scratch);
    std::FILE* f = std::tmpfile();
    out_fd = dup(fileno(f));
    stdout_fd = dup(1);
    stderr_fd = dup(2);
#ifdef ASCENDO_FUZZ_SANITIZED
    __sanitizer_set_report_fd(reinterpret_cast<void*>(static_cast<std::intptr_t>(stderr_fd)));
#endif
  }

  void enter() {
    if (++calls % 256 == 0) {
      std::error_code ec;
      for (const auto& e : fs::directory_iterator(scratch, ec)) fs::remove_all(e.path(), ec);
    }
    std::fflush(stdout);
    std::fflush(stderr);
    if (ftruncate(out_fd, 0) != 0 || lseek(out_fd, 0, SEEK_SET) != 0) std::perror("fuzz sandbox");
    dup2(out_fd, 1);
    dup2(out_fd, 2);
  }

  // Restores stdout/stderr and returns the last line the program wrote that says what happened.
  std::string leave() {
    std::cout.flush();
    std::cerr.flush();
    std::fflush(stdout);
    std::fflush(stderr);
    dup2(stdout_fd, 1);
    dup2(stderr_fd, 2);
    const off_t end = lseek(out_fd, 0, SEEK_END);
    const off_t from = end > 512 ? end - 512 : 0;
    std::string tail(static_cast<std::size_t>(end - from), '\0');
    if (pread(out_fd, tail.data(), tail.size(), from) < 0) tail.clear();
    // CLI11 ends its parse errors with a line pointing at --help; the line before says what.
    for (int i = 0; i < 2; ++i) {
      while (!tail.empty() && tail.back() == '\n') tail.pop_back();
      const std::size_t nl = tail.rfind('\n');
      const std::string line = nl == std::string::npos ? tail : tail.substr(nl + 1);
      if (line.rfind("Run with --help", 0) != 0 || nl == std::string::npos) return line;
      tail.erase(nl);
    }
    return tail;
  }
};

std::string expand(const std::string& arg) {
  if (arg == "@fits") return ASCENDO_SOURCE_DIR "/data/fits";
  if (arg.size() > 1 && arg[0] == '@' && arg.find('/') == std::string::npos) {
    for (const char* dir : {"/data/cases/", "/tests/data/cases/", "/data/aero/", "/data/fits/",
                            "/tests/fuzz/corpus/case/", "/tests/fuzz/crashes/case/"}) {
      const std::string p = std::string(ASCENDO_SOURCE_DIR) + dir + arg.substr(1);
      std::error_code ec;  // a name too long for the file system is simply not a match
      if (fs::is_regular_file(p, ec)) return p;
    }
  }
  return arg;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static Sandbox sandbox;
  std::vector<std::string> args{"ascendo"};
  std::string cur;
  for (std::size_t i = 0; i <= size; ++i) {
    if (i == size || data[i] == '\n') {
      if (i < size || !cur.empty()) {
        // Only "@NAME" may become a path: a raw '/' or ".." could reach outside the
        // scratch directory (e.g. --csv=..).
        if (cur.find('/') != std::string::npos || cur.find("..") != std::string::npos) {
          ascendo_fuzz::set_outcome("skipped: path");
          return 0;
        }
        args.push_back(expand(cur));
      }
      cur.clear();
      if (args.size() > kMaxArgs) break;
    } else {
      cur += static_cast<char>(data[i]);
    }
  }
  bool costly = false, help = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "optimize" || a == "fit" || a == "sweep" || a == "calibrate") costly = true;
    if (a == "-h" || a == "--help" || a == "--help-all") help = true;
  }
  if (costly && !help) {
    ascendo_fuzz::set_outcome("skipped: costly command");
    return 0;
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  sandbox.enter();
  int status = -1;
  try {
    status = ascendo::cli::run(static_cast<int>(args.size()), argv.data());
  } catch (...) {
    sandbox.leave();
    throw;
  }
  const std::string last = sandbox.leave();
  if (status != 0 && status != 2 && status != 3 && status != 4) {
    throw ascendo_fuzz::Finding("exit status " + std::to_string(status) + ": " + last);
  }
  if (status == 0) {
    ascendo_fuzz::set_outcome("success");
  } else {
    // "ascendo: error: FILE: KEY: PROBLEM" -> "KEY: PROBLEM" cut after a few words: the
    // file name (often a mutated argument) would make every input look new.
    // CLI11's own parse errors have no file part.
    std::string msg = last;
    for (const char* prefix : {"ascendo: error: ", "ascendo: solve failed: "}) {
      if (msg.rfind(prefix, 0) != 0) continue;
      msg.erase(0, std::string(prefix).size());
      if (const std::size_t colon = msg.find(": "); colon != std::string::npos) msg.erase(0, colon + 2);
    }
    // Values follow a quote, '=' or ':' in the messages; the words before say what failed.
    std::size_t cut = msg.find_first_of("'\"=:");
    for (std::size_t i = 0, sp = 0; i < 5 && sp != std::string::npos; ++i) {
      sp = msg.find(' ', sp + 1);
      if (i == 4) cut = std::min(cut, sp);
    }
    const char* kind = status == 2 ? "bad input: " : status == 3 ? "solve failure: " : "not verified: ";
    ascendo_fuzz::set_outcome(kind + msg.substr(0, cut));
  }
  return 0;
}
