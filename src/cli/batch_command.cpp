#include "batch_command.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string_view>
#include <thread>
#include <vector>

#include "batch_jobs.hpp"
#include "batch_workers.hpp"
#include "help_text.hpp"
#include "run_command.hpp"
#include "tiltsim/config/input_hash.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/io/input_file.hpp"

namespace tiltsim::cli {
namespace {

// [bytes] The largest jobs file read (16 MiB: about 100,000 job lines of 150 characters).
constexpr std::uint64_t kMaxJobsFileBytes = std::uint64_t{16} << 20;

// Where a finished job is recorded (--status, --logs); shared by the workers.
struct JobRecords {
  int status_fd = -1;  // the --status file, opened for appending; -1: none
  bool logs = false;   // each job's stderr to log_path(job)
};

// The jobs of the file and the problems found in it: each line parsed and checked as `tiltsim run`
// would check it (batch_jobs.hpp), then the files they write against each other. Each problem is
// located at its line (JOBS:LINE:1: option: problem). Throws InputError for a file the input guard
// refuses.
struct JobFile {
  std::vector<Job> jobs;              // with --keep-going, the bad lines too (Job::problem)
  std::vector<std::string> problems;  // the located messages, in the order found
  bool batch_problem = false;         // one of the batch's own files (--status) clashes
};

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
constexpr std::size_t kProblemsShown = 50;  // more bad lines are counted, not listed

JobFile read_jobs(const std::string& path, const BatchOptions& options) {
  // Through the input guard (tiltsim/io/input_file.hpp): a directory, a device or a FIFO is
  // refused before it is read, a file above kMaxJobsFileBytes at once.
  std::string contents;
  try {
    contents = read_input_file(path, kMaxJobsFileBytes);
  } catch (const InputFileError& e) {
    throw InputError(fmt::format("{}: cannot read the jobs file: {}", printable(path), e.reason()));
  }
  std::istringstream in(contents);
  JobFile file;
  std::string text;
  for (long line = 1; std::getline(in, text); ++line) {
    // A UTF-8 byte-order mark (as some editors save) is not part of the first path; a CR before
    // the LF (a file saved with CRLF line ends) is not part of the last argument.
    if (line == 1 && text.compare(0, kUtf8Bom.size(), kUtf8Bom) == 0)
      text.erase(0, kUtf8Bom.size());
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    Job job;
    if (text.find('\0') != std::string::npos) {
      job.line = line;
      job.problem = "the line holds a NUL byte";
    } else {
      job = parse_job(text, line, options.quiet);
    }
    if (!job.problem.empty()) {
      job.problem = fmt::format("{}:{}:1: {}", path, line, job.problem);
      file.problems.push_back(job.problem);
    }
    file.jobs.push_back(std::move(job));
  }
  for (Clash& clash : output_clashes(path, file.jobs, options.logs, options.status_path)) {
    if (clash.line == 0) file.batch_problem = true;
    for (Job& job : file.jobs) {
      if (job.line == clash.line && job.problem.empty()) job.problem = clash.message;
    }
    file.problems.push_back(std::move(clash.message));
  }
  return file;
}

// Runs one job as `tiltsim run` would (run_command reports its own errors, as in main); reports a
// non-zero exit with the job's line.
ExitCode run_job(const std::string& jobs_path, const Job& job) {
  if (!job.problem.empty()) {
    std::fprintf(stderr, "tiltsim: error: %s\n", printable(job.problem).c_str());
  }
  const ExitCode code = job.problem.empty() ? run_command(job.options) : ExitCode::kBadInput;
  if (code != ExitCode::kOk) {
    std::fprintf(stderr, "tiltsim: batch: %s:%ld: exit %d\n", jobs_path.c_str(), job.line,
                 exit_status(code));
  }
  return code;
}

// Runs one job with its records: its stderr in its log (--logs; a failure is also named, with its
// log, on the batch's stderr), then one status line "LINE EXIT OUTPUT" (--status), written by one
// write(2) to a file opened with O_APPEND, so the workers' lines never interleave.
ExitCode run_and_record(const std::string& jobs_path, const Job& job, const JobRecords& records) {
  int saved_stderr = -1;
  if (records.logs && !job.output.empty()) {
    const int log = ::open(log_path(job).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) {
      std::fprintf(stderr, "tiltsim: batch: %s:%ld: cannot write the log %s: %s\n",
                   jobs_path.c_str(), job.line, printable(log_path(job)).c_str(),
                   std::strerror(errno));
    } else {
      std::fflush(stderr);
      saved_stderr = ::dup(STDERR_FILENO);
      ::dup2(log, STDERR_FILENO);
      ::close(log);
    }
  }
  const ExitCode code = run_job(jobs_path, job);
  if (saved_stderr >= 0) {
    std::fflush(stderr);
    ::dup2(saved_stderr, STDERR_FILENO);
    ::close(saved_stderr);
    if (code != ExitCode::kOk) {
      std::fprintf(stderr, "tiltsim: batch: %s:%ld: exit %d (stderr in %s)\n", jobs_path.c_str(),
                   job.line, exit_status(code), printable(log_path(job)).c_str());
    }
  }
  if (records.status_fd >= 0) {
    const std::string line = fmt::format("{} {} {}\n", job.line, exit_status(code), job.output);
    if (::write(records.status_fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
      std::fprintf(stderr, "tiltsim: batch: %s:%ld: cannot write the status line: %s\n",
                   jobs_path.c_str(), job.line, std::strerror(errno));
    }
  }
  return code;
}

// --dry-run: "LINE INPUT_HASH OUTPUT" per good job on stdout, in the file's order.
void print_plan(const std::vector<Job>& jobs) {
  for (const Job& job : jobs) {
    if (!job.problem.empty()) continue;
    const std::string hash = input_hash(job.options.scenario_path, job.options.overrides);
    std::printf("%ld %s %s\n", job.line, hash.c_str(), job.output.c_str());
  }
}

}  // namespace

CLI::App* add_batch_subcommand(CLI::App& app, BatchOptions& options) {
  CLI::App* cmd = app.add_subcommand("batch", "Run many scenarios from a jobs file in one process");
  cmd->add_option("JOBS", options.jobs_path, "Jobs file, one run per line")->required();
  cmd->add_option("-j,--jobs", options.workers, "Worker processes (default: the number of cores)")
      ->check(CLI::Range(1, 4096));
  cmd->add_flag("-q,--quiet", options.quiet,
                "As -q on every job (no summary lines), and no batch summary line");
  cmd->add_option("--status", options.status_path,
                  "Record each job as it ends: one line 'LINE EXIT OUTPUT' (its line in JOBS, its "
                  "exit code, the CSV it wrote) appended to FILE, which is emptied first; a job "
                  "not listed did not finish")
      ->type_name("FILE");
  cmd->add_flag("--logs", options.logs,
                "Each job's stderr to its own file: its CSV's path with .csv replaced by .log");
  cmd->add_flag("--keep-going", options.keep_going,
                "Run the good lines even if some are bad: each bad line is a job that exits 2 "
                "without running (its message in its --logs log, its line in --status)");
  cmd->add_flag("--dry-run", options.dry_run,
                "Check every line and run nothing: print 'LINE INPUT_HASH OUTPUT' per good job "
                "(the input_hash its --summary would hold); the bad lines on stderr, exit 2");
  cmd->footer(help_footer({
      {"Jobs file",
       {"Each line of JOBS holds the arguments of one `tiltsim run` ('#' comments, blank lines",
        "skipped; a UTF-8 byte-order mark and CRLF line ends are allowed). Every line is checked",
        "before any job runs (its scenario loaded with its overrides, its options, and every file",
        "the batch writes against the others by device and inode, a character device such as",
        "/dev/null excepted): a bad line is named as JOBS:LINE:1 and nothing runs (exit 2;",
        "--keep-going runs the others). Each job writes the files its `tiltsim run` would, byte",
        "for byte. The exit code is the largest of the jobs' (3: a job whose worker was killed,",
        "its line named). SIGINT, SIGTERM and SIGHUP are passed on to the workers, which also",
        "die with the batch if it is killed; then 128 + the signal."}},
      examples({"printf 'scenarios/hover.yaml -o hover.csv\\nscenarios/roll_hover.yaml -o "
                "roll.csv\\n' >runs.jobs",
                "tiltsim batch runs.jobs -j 2 --status runs.status"}),
  }));
  return cmd;
}

ExitCode batch_command(const BatchOptions& options) {
  // A malformed jobs file (InputError) is reported by main (exit 2); a bad line is reported here,
  // each at its line, before any job runs (exit 2, nothing run).
  const JobFile file = read_jobs(options.jobs_path, options);
  // The jobs file's name as the messages show it, escaped (core/printable.hpp).
  const std::string shown_path = printable(options.jobs_path);
  const std::vector<Job>& jobs = file.jobs;
  if (options.dry_run) print_plan(jobs);
  if (!file.problems.empty() && (!options.keep_going || options.dry_run || file.batch_problem)) {
    const std::size_t shown =
        options.dry_run ? file.problems.size() : std::min(file.problems.size(), kProblemsShown);
    for (std::size_t i = 0; i < shown; ++i) {
      std::fprintf(stderr, "tiltsim: error: %s\n", printable(file.problems[i]).c_str());
    }
    if (shown < file.problems.size()) {
      std::fprintf(stderr, "tiltsim: error: %s: %zu more problems not listed\n", shown_path.c_str(),
                   file.problems.size() - shown);
    }
    if (!options.dry_run) {
      std::fprintf(stderr, "tiltsim: batch: %s: nothing run (%zu problem%s)\n", shown_path.c_str(),
                   file.problems.size(), file.problems.size() == 1 ? "" : "s");
    }
    return ExitCode::kBadInput;
  }
  if (options.dry_run) return ExitCode::kOk;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const int asked = options.workers > 0 ? options.workers : static_cast<int>(cores);
  const int workers = static_cast<int>(std::min<std::size_t>(
      static_cast<std::size_t>(asked), std::max<std::size_t>(jobs.size(), 1)));
  JobRecords records;
  records.logs = options.logs;
  if (!options.status_path.empty()) {
    records.status_fd = ::open(options.status_path.c_str(),
                               O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (records.status_fd < 0) {
      std::fprintf(stderr, "tiltsim: error: --status: %s: %s\n", options.status_path.c_str(),
                   std::strerror(errno));
      return ExitCode::kBadInput;
    }
  }
  std::vector<long> lines;
  for (const Job& job : jobs) lines.push_back(job.line);
  const WorkerResult result = run_on_workers(shown_path, lines, workers, [&](std::size_t i) {
    return run_and_record(shown_path, jobs[i], records);
  });
  if (records.status_fd >= 0) ::close(records.status_fd);
  long ok = 0, failed = 0, bad = 0, internal = 0;
  ExitCode exit_code = ExitCode::kOk;
  for (const ExitCode code : result.codes) {
    exit_code = std::max(exit_code, code);
    if (code == ExitCode::kOk)
      ++ok;
    else if (code == ExitCode::kFailure)
      ++failed;
    else if (code == ExitCode::kBadInput)
      ++bad;
    else
      ++internal;
  }
  if (result.stop_signal != 0) {
    // Stopped: the workers got the signal too and are gone; the batch ends by it (128 + N).
    std::fprintf(stderr, "tiltsim: batch: %s: stopped by %s: %ld of %zu runs finished\n",
                 shown_path.c_str(), signal_name(result.stop_signal).c_str(), ok + failed + bad,
                 jobs.size());
    end_by_signal(result.stop_signal);
  }
  if (!options.quiet) {
    std::string line = fmt::format("tiltsim: batch: {} runs from {} on {} worker{}: {} ok",
                                   jobs.size(), shown_path, workers, workers == 1 ? "" : "s", ok);
    if (failed > 0) line += fmt::format(", {} failed (exit 1)", failed);
    if (bad > 0) line += fmt::format(", {} bad input (exit 2)", bad);
    if (internal > 0) line += fmt::format(", {} internal error or not finished (exit 3)", internal);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  return exit_code;
}

}  // namespace tiltsim::cli
