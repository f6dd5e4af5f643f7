#include "validate_command.hpp"

#include <algorithm>
#include <cstdio>

#include "help_text.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/printable.hpp"

namespace tiltsim::cli {

CLI::App* add_validate_subcommand(CLI::App& app, ValidateOptions& options) {
  CLI::App* cmd =
      app.add_subcommand("validate", "Check scenario, vehicle and gains files (exit 0 or 2)");
  cmd->add_option("files", options.paths, "YAML files")->required();
  cmd->footer(help_footer({
      {"Kinds",
       {"Recognised from the keys: sim is a scenario, mass a vehicle, kp_phi gains. The same",
        "strict readers as `tiltsim run`: each file 'ok (KIND)' or its located errors."}},
      examples({"tiltsim validate configs/*.yaml scenarios/*.yaml"}),
  }));
  return cmd;
}

ExitCode validate_command(const ValidateOptions& options) {
  ExitCode status = ExitCode::kOk;
  for (const std::string& path : options.paths) {
    const ExitCode file_status = report_errors([&path] {
      const ConfigKind kind = validate_config_file(path);
      std::fprintf(stderr, "%s: ok (%s)\n", printable(path).c_str(),
                   std::string(config_kind_name(kind)).c_str());
      return ExitCode::kOk;
    });
    status = std::max(status, file_status);
  }
  return status;
}

}  // namespace tiltsim::cli
