// ascendo: launch-vehicle ascent design from the command line.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "ascendo/core/error.hpp"
#include "commands.hpp"

// The whole command line as a function (entry.cpp's main calls it; the CLI fuzzer calls it
// in-process): parses argv, runs the chosen command and returns the exit status.
int ascendo::cli::run(int argc, char** argv) {
  CLI::App app{"ascendo: launch-vehicle ascent design (sizing, simulation, optimisation)"};
  app.require_subcommand(1);
  ascendo::cli::add_simulate_command(app);
  ascendo::cli::add_sweep_command(app);
  ascendo::cli::add_calibrate_command(app);
  ascendo::cli::add_models_command(app);
  ascendo::cli::add_size_command(app);
  ascendo::cli::add_fit_command(app);
  ascendo::cli::add_optimize_command(app);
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
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ascendo: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
