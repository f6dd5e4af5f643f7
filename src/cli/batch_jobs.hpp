// The jobs of a `tiltsim batch` jobs file, each line checked completely before any job runs: its
// arguments parsed as `tiltsim run` parses them, then checked as the run checks them before it
// writes anything (run_command.hpp check_run: the scenario loaded with its overrides, the summary's
// format), and every file the batch will write compared with every other by what it resolves to
// (device and inode: `a.csv` and `./a.csv`, a symlink and its target, the default output of two
// jobs, one job's summary and another's CSV), the null device excepted.
#pragma once

#include <string>
#include <vector>

#include "run_command.hpp"

namespace tiltsim::cli {

struct Job {
  long line = 0;  // 1-based line in the jobs file
  RunOptions options;
  std::string output;  // the CSV it writes: -o, else <scenario name>.csv as `tiltsim run` names it
  // With --keep-going, a bad line is kept as a job that does not run: its located message (and
  // `output` as far as the line gives it: -o, else empty).
  std::string problem;
};

// One job from the text of its line, checked as above (except against other jobs); a bad line
// gives a job whose `problem` says why, unlocated (the caller prefixes "JOBS:LINE:1: ").
// `quiet`: as -q.
Job parse_job(const std::string& text, long line, bool quiet);

// The job's log with --logs: its CSV's path with ".csv" replaced by ".log" (".log" appended to any
// other name).
std::string log_path(const Job& job);

// The files the batch writes that are the same file as another of them, or as the jobs file or a
// job's scenario: one located message per clash, "JOBS:LINE:1: OPTION: PATH is also written by
// line M (OPTION PATH)". `logs`: --logs (each job's log counts); `status_path`: --status ("":
// none).
struct Clash {
  long line;  // the job's line; 0: the batch's own files (the jobs file, --status)
  std::string message;
};
std::vector<Clash> output_clashes(const std::string& jobs_path, const std::vector<Job>& jobs,
                                  bool logs, const std::string& status_path);

}  // namespace tiltsim::cli
