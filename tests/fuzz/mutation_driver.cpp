// A seeded mutation fuzzer for the targets in this directory, for compilers without
// libFuzzer (gcc) and for bounded runs under ctest. Deterministic: the same seed, corpus
// and dictionary give the same sequence of inputs.
//
//   fuzz_case [--runs N] [--seconds S] [--seed N] [--timeout S] [--max-len BYTES]
//             [--dict FILE] [--findings DIR] [--outcomes FILE] [--replay] PATH...
//
// PATHs are files or directories of seed inputs (read in name order). Every seed runs once
// as it is; then, until N inputs or S seconds, an input is drawn from the pool (the seeds
// plus every generated input whose outcome label was new), changed by one to four
// mutations (bit flips, byte set/insert/delete/duplicate, dictionary tokens, splices of
// two pool entries, line deletes/duplicates/swaps, numbers replaced by extreme values,
// truncation) and run. --replay runs the PATHs once each without mutation.
//
// A finding (an exception escaping the target, a crash signal, a sanitizer report, an input
// running longer than --timeout) writes the input to DIR/<target>-<hash> and makes the exit
// status non-zero: 1 after the run for exceptions, at once for crashes and time-outs.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz/fuzz_target.hpp"

#ifdef ASCENDO_FUZZ_SANITIZED
// Memory exhaustion is an outcome to report, not a reason to take the machine's memory:
// allocations the sanitizer cannot serve throw std::bad_alloc (allocator_may_return_null),
// and the process stops at 3 GiB resident. ASAN_OPTIONS from the environment still apply
// on top of these.
extern "C" const char* __asan_default_options() {
  return "allocator_may_return_null=1:hard_rss_limit_mb=3072";
}
#endif

namespace {

namespace fs = std::filesystem;
using Bytes = std::string;

// ---- state the signal handlers read (set before each input) ----------------------
int g_report_fd = 2;
const char* g_input = nullptr;
std::size_t g_input_size = 0;
char g_finding_path[4096] = {0};

void write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = write(fd, p, n);
    if (w <= 0) return;
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}
void say(const char* s) { write_all(g_report_fd, s, std::strlen(s)); }

// Async-signal-safe: open/write/close only.
void save_current_input(const char* why) {
  if (!g_input || !g_finding_path[0]) return;
  const int fd = open(g_finding_path, O_CREAT | O_WRONLY | O_TRUNC, 0644);
  if (fd >= 0) {
    write_all(fd, g_input, g_input_size);
    close(fd);
  }
  say("\nfuzz: ");
  say(why);
  say("; input saved as ");
  say(g_finding_path);
  say("\n");
}

void on_timeout(int) {
  save_current_input("time-out (the input ran longer than --timeout)");
  _exit(70);
}

void on_crash(int sig) {
  save_current_input(sig == SIGABRT ? "abort" : "crash signal");
  signal(sig, SIG_DFL);
  raise(sig);
}

#ifdef ASCENDO_FUZZ_SANITIZED
void on_sanitizer_death() { save_current_input("sanitizer report"); }
#endif

void on_terminate() {
  std::string what = "std::terminate";
  if (std::exception_ptr e = std::current_exception()) {
    try {
      std::rethrow_exception(e);
    } catch (const std::exception& x) {
      what = std::string("uncaught exception: ") + x.what();
    } catch (...) {
      what = "uncaught exception of unknown type";
    }
  }
  say(what.c_str());
  std::abort();
}

void install_handlers() {
  signal(SIGALRM, on_timeout);
  static std::vector<char> alt(1 << 16);
  stack_t ss{};
  ss.ss_sp = alt.data();
  ss.ss_size = alt.size();
  sigaltstack(&ss, nullptr);
  struct sigaction sa{};
  sa.sa_handler = on_crash;
  sa.sa_flags = SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGABRT, &sa, nullptr);
#ifdef ASCENDO_FUZZ_SANITIZED
  // The sanitizers report SEGV, BUS and FPE themselves and then call this.
  __sanitizer_set_death_callback(on_sanitizer_death);
#else
  for (int s : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) sigaction(s, &sa, nullptr);
#endif
  std::set_terminate(on_terminate);
}

// ---- deterministic PRNG (splitmix64) ----------------------------------------------
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(next() % n); }
  bool chance(int one_in) { return below(static_cast<std::size_t>(one_in)) == 0; }
};

std::uint64_t fnv1a(const Bytes& b) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  return h;
}

// ---- inputs -------------------------------------------------------------------------
Bytes read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<Bytes> read_inputs(const std::vector<std::string>& paths) {
  std::vector<Bytes> out;
  for (const auto& p : paths) {
    if (fs::is_directory(p)) {
      std::vector<fs::path> files;
      for (const auto& e : fs::directory_iterator(p)) {
        if (e.is_regular_file()) files.push_back(e.path());
      }
      std::sort(files.begin(), files.end());
      for (const auto& f : files) out.push_back(read_file(f));
    } else if (fs::is_regular_file(p)) {
      out.push_back(read_file(p));
    } else {
      std::fprintf(stderr, "fuzz: no such input '%s'\n", p.c_str());
      std::exit(2);
    }
  }
  return out;
}

// libFuzzer's dictionary format: one "token" per line (optionally name="token"), with
// \\, \" and \xNN escapes; '#' starts a comment line.
std::vector<Bytes> read_dictionary(const std::string& path) {
  std::vector<Bytes> out;
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "fuzz: cannot read the dictionary '%s'\n", path.c_str());
    std::exit(2);
  }
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t a = line.find('"'), b = line.rfind('"');
    if (line.empty() || line[0] == '#' || a == std::string::npos || b <= a) continue;
    Bytes tok;
    for (std::size_t i = a + 1; i < b; ++i) {
      if (line[i] == '\\' && i + 1 < b) {
        const char e = line[++i];
        if (e == 'x' && i + 2 < b) {
          tok += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
          i += 2;
        } else {
          tok += e;
        }
      } else {
        tok += line[i];
      }
    }
    if (!tok.empty()) out.push_back(tok);
  }
  return out;
}

// ---- mutations ----------------------------------------------------------------------
const char* const kNumbers[] = {"0",     "-0",     "-1",    "1e308",  "-1e308", "1e-300", "5e-324",
                                "nan",   "inf",    "-inf",  "1e999",  "0x7fffffff", "9223372036854775807",
                                "-9223372036854775808", "18446744073709551616", "1e6", "0.5",
                                "100000000", "4294967296", "1_000", "+1", "1.", ".5"};
const char kBytes[] = {'\0', '\n', '\r', '\t', '"', '\'', '[', ']', '{', '}', '=', '.', ',', '#',
                       '\\', ':', '-', '0', 'e', ' ', '\x7f', '\xff', '\xc3', '@'};

struct Mutator {
  Rng& rng;
  const std::vector<Bytes>& dict;
  const std::vector<Bytes>& pool;
  std::size_t max_len;

  std::size_t pos(const Bytes& b) { return rng.below(b.size() + 1); }

  // A position at the start of a line half the time (TOML keys and tables start there).
  std::size_t line_pos(const Bytes& b) {
    std::size_t p = pos(b);
    if (rng.chance(2)) {
      while (p > 0 && b[p - 1] != '\n') --p;
    }
    return p;
  }

  std::vector<std::pair<std::size_t, std::size_t>> lines(const Bytes& b) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= b.size(); ++i) {
      if (i == b.size() || b[i] == '\n') {
        out.emplace_back(start, std::min(i + 1, b.size()) - start);
        start = i + 1;
      }
    }
    return out;
  }

  void once(Bytes& b) {
    switch (rng.below(12)) {
      case 0:  // flip one bit
        if (!b.empty()) b[rng.below(b.size())] ^= static_cast<char>(1u << rng.below(8));
        break;
      case 1:  // set a byte to a structural or random value
        if (!b.empty()) {
          b[rng.below(b.size())] = rng.chance(2) ? kBytes[rng.below(sizeof kBytes)]
                                                 : static_cast<char>(rng.below(256));
        }
        break;
      case 2:  // insert bytes
        b.insert(pos(b), rng.below(4) + 1, kBytes[rng.below(sizeof kBytes)]);
        break;
      case 3:  // delete a range
        if (!b.empty()) {
          const std::size_t p = rng.below(b.size());
          b.erase(p, rng.below(std::min<std::size_t>(32, b.size() - p)) + 1);
        }
        break;
      case 4:  // duplicate a range, sometimes many times
        if (!b.empty()) {
          const std::size_t p = rng.below(b.size());
          const Bytes piece = b.substr(p, rng.below(64) + 1);
          const std::size_t times = rng.chance(8) ? rng.below(500) + 1 : 1;
          Bytes rep;
          for (std::size_t i = 0; i < times && rep.size() < max_len; ++i) rep += piece;
          b.insert(pos(b), rep);
        }
        break;
      case 5:  // insert a dictionary token
      case 6:
        if (!dict.empty()) b.insert(line_pos(b), dict[rng.below(dict.size())]);
        break;
      case 7:  // replace a range with a dictionary token
        if (!dict.empty() && !b.empty()) {
          const std::size_t p = rng.below(b.size());
          b.replace(p, rng.below(std::min<std::size_t>(16, b.size() - p)) + 1,
                    dict[rng.below(dict.size())]);
        }
        break;
      case 8: {  // splice: a head of this input and a tail of another
        const Bytes& o = pool[rng.below(pool.size())];
        b = b.substr(0, pos(b)) + o.substr(rng.below(o.size() + 1));
        break;
      }
      case 9: {  // delete, duplicate or swap whole lines
        auto ls = lines(b);
        if (ls.size() < 2) break;
        const auto x = ls[rng.below(ls.size())], y = ls[rng.below(ls.size())];
        const Bytes lx = b.substr(x.first, x.second), ly = b.substr(y.first, y.second);
        const std::size_t op = rng.below(3);
        if (op == 0) {
          b.erase(x.first, x.second);
        } else if (op == 1) {
          b.insert(y.first, lx);
        } else if (x.first < y.first) {
          b.replace(y.first, y.second, lx);
          b.replace(x.first, x.second, ly);
        }
        break;
      }
      case 10: {  // replace a number with an extreme or odd one
        std::vector<std::size_t> starts;
        for (std::size_t i = 0; i < b.size(); ++i) {
          if (std::isdigit(static_cast<unsigned char>(b[i])) &&
              (i == 0 || !std::isalnum(static_cast<unsigned char>(b[i - 1])))) {
            starts.push_back(i);
          }
        }
        if (starts.empty()) break;
        const std::size_t s = starts[rng.below(starts.size())];
        std::size_t e = s;
        while (e < b.size() && (std::isalnum(static_cast<unsigned char>(b[e])) || b[e] == '.' ||
                                b[e] == '_' || b[e] == '-' || b[e] == '+')) {
          ++e;
        }
        b.replace(s, e - s, kNumbers[rng.below(std::size(kNumbers))]);
        break;
      }
      default:  // truncate
        if (!b.empty()) b.resize(rng.below(b.size()));
        break;
    }
  }

  Bytes operator()(Bytes b) {
    const std::size_t n = rng.below(4) + 1;
    for (std::size_t i = 0; i < n; ++i) once(b);
    if (b.size() > max_len) b.resize(max_len);
    return b;
  }
};

struct Options {
  long runs = 100000;
  double seconds = 30;
  std::uint64_t seed = 1;
  unsigned timeout = 20;
  std::size_t max_len = 1 << 16;
  std::string dict, findings = "fuzz-findings", outcomes;
  bool replay = false;
  std::vector<std::string> paths;
};

Options parse_options(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fuzz: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--runs") o.runs = std::stol(value());
    else if (a == "--seconds") o.seconds = std::stod(value());
    else if (a == "--seed") o.seed = std::stoull(value());
    else if (a == "--timeout") o.timeout = static_cast<unsigned>(std::stoul(value()));
    else if (a == "--max-len") o.max_len = std::stoul(value());
    else if (a == "--dict") o.dict = value();
    else if (a == "--findings") o.findings = value();
    else if (a == "--outcomes") o.outcomes = value();
    else if (a == "--replay") o.replay = true;
    else o.paths.push_back(a);
  }
  if (o.paths.empty()) {
    std::fprintf(stderr, "usage: %s [--runs N] [--seconds S] [--seed N] [--timeout S] "
                         "[--max-len BYTES] [--dict FILE] [--findings DIR] [--outcomes FILE] [--replay] PATH...\n",
                 argv[0]);
    std::exit(2);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt = parse_options(argc, argv);
  const std::string target = fs::path(argv[0]).filename().string();
  opt.findings = fs::absolute(opt.findings).string();  // the CLI target changes directory
  fs::create_directories(opt.findings);
  g_report_fd = dup(2);
  std::FILE* report = fdopen(dup(1), "w");
  install_handlers();
#ifndef ASCENDO_FUZZ_SANITIZED
  // Without a sanitizer, a 4 GiB address-space limit turns memory exhaustion into bad_alloc.
  const rlimit as{rlim_t{4} << 30, rlim_t{4} << 30};
  setrlimit(RLIMIT_AS, &as);
#endif

  const std::vector<Bytes> seeds = read_inputs(opt.paths);
  const std::vector<Bytes> dict = opt.dict.empty() ? std::vector<Bytes>{} : read_dictionary(opt.dict);
  std::vector<Bytes> pool = seeds;
  if (pool.empty()) pool.push_back(Bytes());
  const std::size_t max_pool = pool.size() + 4096;
  Rng rng{opt.seed};
  Mutator mutate{rng, dict, pool, opt.max_len};

  std::map<std::string, long> outcomes;
  long runs = 0, findings = 0;
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };

  const long planned = opt.replay ? static_cast<long>(seeds.size()) : opt.runs;
  while (runs < planned && (runs < static_cast<long>(seeds.size()) || elapsed() < opt.seconds)) {
    const bool is_seed = runs < static_cast<long>(seeds.size());
    const Bytes input = is_seed ? seeds[runs] : mutate(pool[rng.below(pool.size())]);
    const std::uint64_t h = fnv1a(input);
    std::snprintf(g_finding_path, sizeof g_finding_path, "%s/%s-%016llx", opt.findings.c_str(),
                  target.c_str(), static_cast<unsigned long long>(h));
    g_input = input.data();
    g_input_size = input.size();
    itimerval timer{};
    timer.it_value.tv_sec = opt.timeout;
    setitimer(ITIMER_REAL, &timer, nullptr);
    std::string label;
    try {
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
      label = ascendo_fuzz::last_outcome();
    } catch (const std::exception& e) {
      label = std::string("FINDING: ") + e.what();
    } catch (...) {
      label = "FINDING: exception of unknown type";
    }
    timer.it_value.tv_sec = 0;
    setitimer(ITIMER_REAL, &timer, nullptr);
    ++runs;
    const bool finding = label.rfind("FINDING: ", 0) == 0;
    const std::string full = label;
    if (finding) {
      ++findings;
      label = label.substr(0, 120);
    }
    const bool first = ++outcomes[label] == 1;
    // Every finding in a replay, the first of each kind otherwise.
    if (finding && (first || opt.replay)) save_current_input(full.c_str());
    if (first && !finding && !is_seed && !opt.replay) {
      // A new outcome: keep the input as a seed for later mutations.
      if (pool.size() < max_pool) {
        pool.push_back(input);
      } else {
        pool[seeds.size() + rng.below(pool.size() - seeds.size())] = input;
      }
    }
  }
  g_input = nullptr;

  const double secs = elapsed();
  std::vector<std::pair<long, std::string>> sorted;
  for (const auto& [k, v] : outcomes) sorted.emplace_back(v, k);
  std::sort(sorted.rbegin(), sorted.rend());
  std::fprintf(report, "%s: %ld inputs (%zu seeds) in %.1f s, %.0f inputs/s, seed %llu; "
               "%zu distinct outcomes, pool %zu; %ld findings\n",
               target.c_str(), runs, seeds.size(), secs, runs / std::max(secs, 1e-9),
               static_cast<unsigned long long>(opt.seed), outcomes.size(), pool.size(), findings);
  for (std::size_t i = 0; i < sorted.size() && i < 25; ++i) {
    std::fprintf(report, "  %8ld  %s\n", sorted[i].first, sorted[i].second.c_str());
  }
  if (findings > 0) std::fprintf(report, "findings saved in %s\n", opt.findings.c_str());
  if (!opt.outcomes.empty()) {  // every outcome label with its count
    std::ofstream out(opt.outcomes);
    for (const auto& [n, label] : sorted) out << n << '\t' << label << '\n';
  }
  std::fflush(report);
  return findings > 0 ? 1 : 0;
}
