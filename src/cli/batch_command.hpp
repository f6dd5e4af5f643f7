// `tiltsim batch JOBS`: many runs from one process. Each line of the jobs file holds the arguments
// of one `tiltsim run` (blank lines and lines starting with '#' are skipped); the jobs run on N
// worker processes forked once (-j; by default the number of cores), each taking the next job as it
// finishes one, so a sweep pays the program's start once per worker instead of once per run. Each
// job writes what `tiltsim run` with its arguments writes, byte for byte.
// --status FILE records each finished job as it ends (so an interrupted batch shows what finished);
// --logs sends each job's stderr to a file beside its CSV.
// Every line is checked completely before any job runs (batch_jobs.hpp): a bad line, or two jobs
// writing one file, is reported at its line and nothing runs (exit 2). --dry-run stops there and
// prints each job's input hash (config/input_hash.hpp), as scripts/sweep_gains.sh uses to find
// stale results. The workers die with the batch (batch_workers.hpp).
// Exit code: the largest of the jobs' (0 ok, 1 a run failed, 2 bad input, 3 internal error or a
// job whose worker was killed); 2 with nothing run when a line of the jobs file is bad; 128 + N
// when the batch was stopped by signal N (SIGINT, SIGTERM, SIGHUP: forwarded to the workers first).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "exit_code.hpp"

namespace tiltsim::cli {

struct BatchOptions {
  std::string jobs_path;
  int workers = 0;          // -j: 0 = the number of cores
  bool quiet = false;       // -q: as -q on every job, and no batch summary line
  std::string status_path;  // --status: one line "LINE EXIT OUTPUT" per finished job ("": none)
  bool logs = false;        // --logs: each job's stderr to its output path, .csv -> .log
  bool keep_going = false;  // --keep-going: a bad line is a job that exits 2; the others run
  bool dry_run = false;     // --dry-run: check every line, print "LINE INPUT_HASH OUTPUT", run none
};

CLI::App* add_batch_subcommand(CLI::App& app, BatchOptions& options);

ExitCode batch_command(const BatchOptions& options);

}  // namespace tiltsim::cli
