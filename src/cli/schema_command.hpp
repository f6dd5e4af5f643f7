// `tiltsim schema scenario|vehicle|gains|gains_full_pose`: prints the JSON Schema of that kind of
// file (schema.hpp), the one shipped as schemas/KIND.schema.json for editors.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct SchemaOptions {
  std::string kind;  // scenario | vehicle | gains
};

// Registers the subcommand on `app`, filling `options` when parsed.
CLI::App* add_schema_subcommand(CLI::App& app, SchemaOptions& options);

// The schema on stdout; kOk.
ExitCode schema_command(const SchemaOptions& options);

}  // namespace tiltsim::cli
