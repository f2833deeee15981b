#pragma once
// Subcommands of the `ascendo` executable. Each add_* registers its options and a
// callback on the given CLI11 app; the callback throws ascendo::InputError for bad
// input (main turns it into a message on stderr and exit status 2).

#include <CLI/CLI.hpp>

namespace ascendo::cli {

void add_models_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_disperse_command(CLI::App& app);
void add_calibrate_command(CLI::App& app);
void add_size_command(CLI::App& app);
void add_fit_command(CLI::App& app);
void add_optimize_command(CLI::App& app);
void add_payload_map_command(CLI::App& app);
void add_schema_command(CLI::App& app);

/// The `ascendo` program: registers every command, parses argv, runs the chosen one and
/// returns the exit status (0 success, 2 bad input, 3 solver failure, 1 anything else).
int run(int argc, char** argv);

}  // namespace ascendo::cli
