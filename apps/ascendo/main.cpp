// ascendo: launch-vehicle ascent design from the command line.
#include <cstdio>
#include <exception>
#include <iostream>

#include <CLI/CLI.hpp>

#include "ascendo/core/error.hpp"
#include "cli_input.hpp"
#include "commands.hpp"

// The whole command line as a function (entry.cpp's main calls it; the CLI fuzzer calls it
// in-process): parses argv, runs the chosen command and returns the exit status.
int ascendo::cli::run(int argc, char** argv) {
  CLI::App app{"ascendo: launch-vehicle ascent design (sizing, simulation, optimisation)"};
  app.require_subcommand(1);
  app.footer(
      "Exit status:\n"
      "  0  success (for optimize: solved and verified by the CVODE re-flight)\n"
      "  1  unexpected error (a broken internal invariant aborts instead)\n"
      "  2  bad input: a case file, table, fit file or option (the message names the file and key)\n"
      "  3  solver failure: not converged, no orbit reached, no root found\n"
      "  4  verification failure: optimize's re-flight misses the target (status reflight_mismatch)");
  ascendo::cli::add_simulate_command(app);
  ascendo::cli::add_sweep_command(app);
  ascendo::cli::add_calibrate_command(app);
  ascendo::cli::add_models_command(app);
  ascendo::cli::add_size_command(app);
  ascendo::cli::add_fit_command(app);
  ascendo::cli::add_optimize_command(app);
  ascendo::cli::add_schema_command(app);
  ascendo::cli::refuse_empty_values(app);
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
