#include "run_arguments.hpp"

namespace tiltsim::cli {

void add_run_options(CLI::App& app, RunArguments& args) {
  RunOptions& run = args.options;
  app.add_option("scenario", run.scenario_path, "Scenario YAML file")->required();
  app.add_option("-o,--output", run.output_path,
                 "Output CSV (default: <scenario name>.csv here; '-' for stdout)");
  app.add_option("--set", args.sets,
                 "Override a value: KEY.PATH=VALUE (repeatable), e.g. sim.dt=0.002, "
                 "gains.kp_phi=1500, vehicle.mass=0.5, initial.position=[0,0,1], "
                 "reference.waypoints[1].t=2")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)  // one KEY=VALUE per --set, so a positional may follow
      ->take_all();
  args.integrator_option =
      app.add_option("--integrator", args.integrator, "Same as --set sim.integrator=euler|rk4");
  args.dt_option = app.add_option("--dt", args.dt, "Same as --set sim.dt=S [s]");
  args.seed_option = app.add_option("--seed", args.seed, "Same as --set seed=N");
  app.add_option("--summary", run.summary_path,
                 "Write the run's summary record (format from the extension: .yaml, .json, .csv)");
  app.add_option("--dump-config", run.dump_config_path,
                 "Write the effective configuration (after overrides, vehicle and gains inlined) "
                 "as YAML that replays the run");
  app.add_flag("-q,--quiet", run.quiet, "No summary line and no progress line on stderr");
}

RunOptions finish_run_options(const RunArguments& args) {
  RunOptions run = args.options;
  run.overrides.clear();
  for (const std::string& s : args.sets) run.overrides.push_back(parse_set_argument(s));
  if (args.dt_option != nullptr && *args.dt_option) {
    run.overrides.push_back({"--dt " + args.dt, "sim.dt", args.dt});
  }
  if (args.integrator_option != nullptr && *args.integrator_option) {
    run.overrides.push_back({"--integrator " + args.integrator, "sim.integrator", args.integrator});
  }
  if (args.seed_option != nullptr && *args.seed_option) {
    run.overrides.push_back({"--seed " + args.seed, "seed", args.seed});
  }
  return run;
}

}  // namespace tiltsim::cli
