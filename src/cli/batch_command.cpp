#include "batch_command.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <thread>
#include <vector>

#include "help_text.hpp"
#include "run_arguments.hpp"
#include "run_command.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/io/input_file.hpp"

namespace tiltsim::cli {
namespace {

// [bytes] The largest jobs file read (16 MiB: about 100,000 job lines of 150 characters).
constexpr std::uint64_t kMaxJobsFileBytes = std::uint64_t{16} << 20;

struct Job {
  long line = 0;  // 1-based line in the jobs file
  RunOptions options;
  std::string output;  // the CSV it writes: -o, else <scenario name>.csv as `tiltsim run` names it
};

// Where a finished job is recorded (--status, --logs); shared by the workers.
struct JobRecords {
  int status_fd = -1;  // the --status file, opened for appending; -1: none
  bool logs = false;   // each job's stderr to log_path(job)
};

// Every job of the file, each line parsed as `tiltsim run` arguments. Throws InputError, located
// at the line (file:line:1: option: problem), for an unreadable file or a malformed line.
std::vector<Job> read_jobs(const std::string& path, bool quiet) {
  // Through the input guard (tiltsim/io/input_file.hpp): a directory, a device or a FIFO is
  // refused before it is read, a file above kMaxJobsFileBytes at once.
  std::string contents;
  try {
    contents = read_input_file(path, kMaxJobsFileBytes);
  } catch (const InputFileError& e) {
    throw InputError(fmt::format("{}: cannot read the jobs file: {}", printable(path), e.reason()));
  }
  std::istringstream in(contents);
  std::vector<Job> jobs;
  std::map<std::string, long> written;  // output path -> line that writes it
  auto claim = [&](const std::string& file, const char* option, long line) {
    if (file.empty()) return;
    const auto [it, fresh] = written.emplace(file, line);
    if (!fresh) {
      throw InputError(fmt::format("{}:{}:1: {}: {} is also written by line {}", path, line, option,
                                   file, it->second));
    }
  };
  std::string text;
  for (long line = 1; std::getline(in, text); ++line) {
    const std::size_t first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos || text[first] == '#') continue;
    if (text.find('\0') != std::string::npos) {
      throw InputError(fmt::format("{}:{}:1: the line holds a NUL byte", path, line));
    }
    CLI::App app{"one batch job: the arguments of tiltsim run"};
    RunArguments args;
    add_run_options(app, args);
    Job job;
    job.line = line;
    try {
      app.parse(text, false);
      job.options = finish_run_options(args);
    } catch (const CLI::ParseError& e) {
      throw InputError(fmt::format("{}:{}:1: {}", path, line, e.what()));
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}:{}:1: {}", path, line, e.what()));
    }
    if (job.options.output_path == "-") {
      throw InputError(
          fmt::format("{}:{}:1: --output: a batch job cannot write its CSV to stdout (give a file)",
                      path, line));
    }
    job.output = job.options.output_path.empty()
                     ? std::filesystem::path(job.options.scenario_path).stem().string() + ".csv"
                     : job.options.output_path;
    claim(job.options.output_path, "--output", line);
    claim(job.options.summary_path, "--summary", line);
    claim(job.options.dump_config_path, "--dump-config", line);
    if (quiet) job.options.quiet = true;
    job.options.progress = false;  // the workers share stderr
    jobs.push_back(std::move(job));
  }
  return jobs;
}

// Runs one job as `tiltsim run` would (run_command reports its own errors, as in main); reports a
// non-zero exit with the job's line.
ExitCode run_job(const std::string& jobs_path, const Job& job) {
  const ExitCode code = run_command(job.options);
  if (code != ExitCode::kOk) {
    std::fprintf(stderr, "tiltsim: batch: %s:%ld: exit %d\n", jobs_path.c_str(), job.line,
                 exit_status(code));
  }
  return code;
}

// The job's log with --logs: its CSV's path with ".csv" replaced by ".log" (".log" appended to any
// other name).
std::string log_path(const Job& job) {
  const std::string& out = job.output;
  const bool csv = out.size() > 4 && out.compare(out.size() - 4, 4, ".csv") == 0;
  return (csv ? out.substr(0, out.size() - 4) : out) + ".log";
}

// Runs one job with its records: its stderr in its log (--logs; a failure is also named, with its
// log, on the batch's stderr), then one status line "LINE EXIT OUTPUT" (--status), written by one
// write(2) to a file opened with O_APPEND, so the workers' lines never interleave.
ExitCode run_and_record(const std::string& jobs_path, const Job& job, const JobRecords& records) {
  int saved_stderr = -1;
  if (records.logs) {
    const int log = ::open(log_path(job).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (log < 0) {
      std::fprintf(stderr, "tiltsim: batch: %s:%ld: cannot write the log %s: %s\n",
                   jobs_path.c_str(), job.line, log_path(job).c_str(), std::strerror(errno));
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
                   job.line, exit_status(code), log_path(job).c_str());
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

// The jobs' exit codes, each worker taking the next unstarted job from a counter shared by all
// (an anonymous shared mapping: the workers are forked, not exec'd, and the program has no
// threads). A job whose worker died keeps kInternalError.
std::vector<ExitCode> run_on_workers(const std::string& jobs_path, const std::vector<Job>& jobs,
                                     int workers, const JobRecords& records) {
  const std::size_t n = jobs.size();
  std::vector<ExitCode> codes(n, ExitCode::kInternalError);
  // Here, one job after another: one worker, or no shared memory or no fork to be had.
  auto run_here = [&](ExitCode* out) {
    for (std::size_t i = 0; i < n; ++i) out[i] = run_and_record(jobs_path, jobs[i], records);
  };
  if (workers <= 1) {
    run_here(codes.data());
    return codes;
  }
  struct Shared {
    std::atomic<long> next{0};
  };
  static_assert(std::atomic<long>::is_always_lock_free,
                "a lock-free counter works across processes");
  const std::size_t bytes = sizeof(Shared) + n * sizeof(ExitCode);
  void* memory = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) {
    run_here(codes.data());
    return codes;
  }
  Shared* shared = new (memory) Shared;
  ExitCode* shared_codes = reinterpret_cast<ExitCode*>(static_cast<char*>(memory) + sizeof(Shared));
  std::fill(shared_codes, shared_codes + n, ExitCode::kInternalError);
  std::fflush(nullptr);  // nothing buffered is copied into the workers
  std::vector<pid_t> pids;
  for (int w = 0; w < workers; ++w) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      for (long i; (i = shared->next.fetch_add(1)) < static_cast<long>(n);) {
        shared_codes[i] = run_and_record(jobs_path, jobs[static_cast<std::size_t>(i)], records);
      }
      std::fflush(nullptr);
      ::_exit(exit_status(ExitCode::kOk));
    }
    if (pid < 0) break;  // fewer workers than asked; those started take every job
    pids.push_back(pid);
  }
  if (pids.empty()) run_here(shared_codes);
  for (const pid_t pid : pids) {
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (WIFSIGNALED(status)) {
      std::fprintf(stderr, "tiltsim: batch: a worker was killed by signal %d\n", WTERMSIG(status));
    }
  }
  std::copy(shared_codes, shared_codes + n, codes.begin());
  ::munmap(memory, bytes);
  return codes;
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
  cmd->footer(help_footer({
      {"Jobs file",
       {"Each line of JOBS holds the arguments of one `tiltsim run` ('#' comments, blank lines",
        "skipped). Every line is checked before any job runs; each job writes the files its",
        "`tiltsim run` would, byte for byte. The exit code is the largest of the jobs'."}},
      examples({"printf 'scenarios/hover.yaml -o hover.csv\\nscenarios/roll_hover.yaml -o "
                "roll.csv\\n' >runs.jobs",
                "tiltsim batch runs.jobs -j 2 --status runs.status"}),
  }));
  return cmd;
}

ExitCode batch_command(const BatchOptions& options) {
  // A malformed jobs file throws InputError: reported by main (exit 2), before any job runs.
  const std::vector<Job> jobs = read_jobs(options.jobs_path, options.quiet);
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
  const std::vector<ExitCode> codes = run_on_workers(options.jobs_path, jobs, workers, records);
  if (records.status_fd >= 0) ::close(records.status_fd);
  long ok = 0, failed = 0, bad = 0, internal = 0;
  ExitCode exit_code = ExitCode::kOk;
  for (const ExitCode code : codes) {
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
  if (!options.quiet) {
    std::string line =
        fmt::format("tiltsim: batch: {} runs from {} on {} worker{}: {} ok", jobs.size(),
                    options.jobs_path, workers, workers == 1 ? "" : "s", ok);
    if (failed > 0) line += fmt::format(", {} failed (exit 1)", failed);
    if (bad > 0) line += fmt::format(", {} bad input (exit 2)", bad);
    if (internal > 0) line += fmt::format(", {} internal error or not finished (exit 3)", internal);
    std::fprintf(stderr, "%s\n", line.c_str());
  }
  return exit_code;
}

}  // namespace tiltsim::cli
