#include "schema_command.hpp"

#include <cstdio>
#include <stdexcept>
#include <vector>

#include "help_text.hpp"
#include "tiltsim/config/schema.hpp"
#include "tiltsim/core/error.hpp"

namespace tiltsim::cli {

CLI::App* add_schema_subcommand(CLI::App& app, SchemaOptions& options) {
  CLI::App* cmd =
      app.add_subcommand("schema", "Print the JSON Schema of a scenario, vehicle or gains file");
  std::vector<std::string> kinds;
  for (const auto& entry : kConfigKindNames) kinds.emplace_back(entry.name);
  cmd->add_option("kind", options.kind, "scenario, vehicle, gains or gains_full_pose")
      ->required()
      ->check(CLI::IsMember(kinds));
  cmd->footer(help_footer({
      {"Editors",
       {"The schemas of the shipped files are in schemas/; each shipped file names its own in a",
        "first line '# yaml-language-server: $schema=...' (VS Code, Neovim: completion, errors)."}},
      examples({"tiltsim schema scenario > scenario.schema.json"}),
  }));
  return cmd;
}

ExitCode schema_command(const SchemaOptions& options) {
  const std::optional<ConfigKind> kind = enum_from_name(kConfigKindNames, options.kind);
  if (!kind) throw std::logic_error("the kind was checked by the parser");
  const std::string text = config_schema_json(*kind);
  if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size() || std::fflush(stdout) != 0) {
    throw OutputError("stdout: cannot write the schema");
  }
  return ExitCode::kOk;
}

}  // namespace tiltsim::cli
