// `ascendo schema`: the JSON Schema (draft 2020-12) of the case format, for editors
// and validators, or with --keys the key table it is made from.
#include <iostream>
#include <memory>

#include "ascendo/io/case_keys.hpp"
#include "commands.hpp"

namespace ascendo::cli {

void add_schema_command(CLI::App& app) {
  auto keys = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand(
      "schema",
      "Print the JSON Schema (draft 2020-12) of the case-file format: every key with its type, unit, "
      "default and range (docs/case-file.md). Validate a case with it after converting the TOML to JSON");
  cmd->add_flag("--keys", *keys,
                "Print instead the key table the schema and the case reader are built from, as a JSON array "
                "(section, key, type, required, unit, default, range, example, description)");
  cmd->callback([keys] { std::cout << (*keys ? case_keys_json() : case_schema_json()); });
}

}  // namespace ascendo::cli
