// ascendo: launch-vehicle ascent design from the command line.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include "ascendo/core/error.hpp"
#include "ascendo/fit/spline_fit.hpp"
#include "ascendo/opt/solver.hpp"
#include "ascendo/sim/simulator.hpp"
#include "ascendo_version.hpp"
#include "cli_input.hpp"
#include "commands.hpp"

namespace ascendo::cli {
namespace {

#define ASCENDO_STR2(x) #x
#define ASCENDO_STR(x) ASCENDO_STR2(x)

std::string version_text() {
  return std::string("ascendo ") + ASCENDO_VERSION_TEXT + " (commit " + ASCENDO_GIT_COMMIT + ")\nbuilt with Ipopt " +
         opt::ipopt_version() + ", SUNDIALS " + sundials_version() + ", Ceres " + ceres_version() + ", Eigen " +
         ASCENDO_STR(EIGEN_WORLD_VERSION) "." ASCENDO_STR(EIGEN_MAJOR_VERSION) "." ASCENDO_STR(EIGEN_MINOR_VERSION);
}

// What exit status 3 means for each command (the others mean the same everywhere).
std::string exit_status_text(const std::string& command) {
  std::string solver_failure = "the integrator (SUNDIALS), Ipopt, a root search or a Ceres fit failed";
  if (command == "simulate" || command == "sweep") solver_failure = "the integrator (SUNDIALS) failed";
  if (command == "disperse") solver_failure = "the integrator (SUNDIALS) failed on the nominal flight";
  if (command == "calibrate") solver_failure = "no kick angle found (no bracket, or the root search did not converge)";
  if (command == "fit") solver_failure = "the Ceres fit failed";
  if (command == "optimize")
    solver_failure = "Ipopt did not converge (the --json document is still printed), or the integrator failed";
  std::string text =
      "Exit status:\n"
      "  0  success" + std::string(command == "optimize" ? ": solved and verified by the CVODE re-flight" : "") + "\n"
      "  1  unexpected error (a broken internal invariant aborts instead)\n"
      "  2  bad input: a case file, table, fit file, option or command (the message names the file and key)\n"
      "  3  solver failure: " + solver_failure;
  if (command.empty() || command == "optimize")
    text += "\n  4  verification failure: optimize's re-flight misses the target (status reflight_mismatch) or exceeds a "
            "path limit (status path_limit_exceeded)";
  return text;
}

// Optimal string alignment distance: insertions, deletions, substitutions and swaps
// of two neighbouring letters each count 1 ("simualte" is 1 from "simulate").
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

// The command word of argv: the first argument that is not an option (the top level
// has only flags, so no option value comes before it); empty when there is none.
std::string command_word(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") return i + 1 < argc ? argv[i + 1] : "";
    if (arg.empty() || arg[0] != '-') return arg;
  }
  return "";
}

// Exit status 2 with a message when argv names no command or one that does not exist;
// -1 when the command exists (or only options were given, which CLI11 handles).
int check_command(const CLI::App& app, int argc, char** argv) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) names.push_back(sub->get_name());
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  if (argc < 2) {
    std::fprintf(stderr, "ascendo: error: no command given\ncommands: %s (ascendo --help, ascendo COMMAND --help)\n",
                 list.c_str());
    return 2;
  }
  const std::string word = command_word(argc, argv);
  if (word.empty() || std::find(names.begin(), names.end(), word) != names.end()) return -1;
  // The nearest command; a prefix of a command counts as near ("calib").
  std::string nearest;
  std::size_t best = std::string::npos;
  for (const std::string& n : names) {
    const std::size_t d = n.rfind(word, 0) == 0 && word.size() >= 2 ? 1 : edit_distance(word, n);
    if (d < best) {
      best = d;
      nearest = n;
    }
  }
  const std::string shown = is_valid_utf8(word) ? word : std::string("(not UTF-8)");
  if (best <= 2)
    std::fprintf(stderr, "ascendo: error: '%s' is not a command; did you mean '%s'?\n", shown.c_str(), nearest.c_str());
  else
    std::fprintf(stderr, "ascendo: error: '%s' is not a command (the nearest is '%s')\n", shown.c_str(), nearest.c_str());
  std::fprintf(stderr, "commands: %s (ascendo --help)\n", list.c_str());
  return 2;
}

}  // namespace
}  // namespace ascendo::cli

// The whole command line as a function (entry.cpp's main calls it; the CLI fuzzer calls it
// in-process): parses argv, runs the chosen command and returns the exit status.
int ascendo::cli::run(int argc, char** argv) {
  CLI::App app{"ascendo: launch-vehicle ascent design (sizing, simulation, optimisation)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", &version_text, "Print the ascendo version and commit and the libraries' versions");
  ascendo::cli::add_simulate_command(app);
  ascendo::cli::add_sweep_command(app);
  ascendo::cli::add_disperse_command(app);
  ascendo::cli::add_calibrate_command(app);
  ascendo::cli::add_models_command(app);
  ascendo::cli::add_size_command(app);
  ascendo::cli::add_fit_command(app);
  ascendo::cli::add_optimize_command(app);
  ascendo::cli::add_payload_map_command(app);
  ascendo::cli::add_schema_command(app);
  ascendo::cli::refuse_empty_values(app);
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
    const std::string own = sub->get_footer();
    sub->footer(own + (own.empty() ? "" : "\n\n") + exit_status_text(sub->get_name()));
  }
  // After the commands: a subcommand starts with its parent's footer.
  app.footer(exit_status_text(""));
  if (const int rc = check_command(app, argc, argv); rc >= 0) return rc;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const ascendo::InputError& e) {
    std::fprintf(stderr, "ascendo: error: %s\n", e.what());
    return 2;
  } catch (const ascendo::SolveError& e) {
    std::fprintf(stderr, "ascendo: solve failed: %s\n", e.what());
    return 3;
  } catch (const ascendo::VerificationError& e) {
    std::fprintf(stderr, "ascendo: verification failed: %s\n", e.what());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ascendo: error: %s\n", e.what());
    return 1;
  }
  // Output that could not be written (a full disk, a closed pipe) is a failure.
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) || !std::cout) {
    std::fprintf(stderr, "ascendo: error: cannot write the standard output\n");
    return 2;
  }
  return 0;
}
