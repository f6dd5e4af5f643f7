#include "batch_jobs.hpp"

#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <map>
#include <optional>
#include <tuple>

#include "run_arguments.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/file_identity.hpp"

namespace tiltsim::cli {
namespace {

// What a path resolves to (io/file_identity.hpp): the device and inode of the file, or, for a file
// not yet there, of its real directory and its name in it. Two paths with one key are one file.
struct FileKey {
  dev_t device = 0;
  ino_t inode = 0;
  std::string name;  // the last component, for a file that does not exist yet; "" otherwise
  bool operator<(const FileKey& o) const {
    return std::tie(device, inode, name) < std::tie(o.device, o.inode, o.name);
  }
};

// An output's key; nullopt for a character device (/dev/null: any number of jobs may write it, as
// same_file() has it). Throws OutputError for an output that cannot be written.
std::optional<FileKey> output_key(const std::string& path) {
  const OutputIdentity id = output_identity(path);
  if (id.kind == OutputKind::kSpecial && id.character_device) return std::nullopt;
  return FileKey{id.file.device, id.file.inode, id.kind == OutputKind::kNew ? id.name : ""};
}

std::optional<FileKey> input_key(const std::string& path) {
  const std::optional<FileIdentity> id = file_identity(path);
  if (!id) return std::nullopt;
  return FileKey{id->device, id->inode, ""};
}

}  // namespace

namespace {

// Fills `job` from the line as far as it is good; throws InputError at the first problem.
void parse_and_check(const std::string& text, Job& job) {
  CLI::App app{"one batch job: the arguments of tiltsim run"};
  RunArguments args;
  add_run_options(app, args);
  try {
    app.parse(text, false);
  } catch (const CLI::CallForHelp&) {
    throw InputError(
        "-h/--help: a job line holds the arguments of one `tiltsim run` and cannot ask for help "
        "(see tiltsim run --help)");
  } catch (const CLI::CallForAllHelp&) {
    throw InputError("--help-all: a job line cannot ask for help (see tiltsim run --help)");
  } catch (const CLI::ParseError& e) {
    throw InputError(e.what());
  }
  job.options = args.options;
  job.options = finish_run_options(args);
  if (job.options.output_path == "-") {
    throw InputError("--output: a batch job cannot write its CSV to stdout (give a file)");
  }
  job.output = check_run(job.options).output;
}

}  // namespace

Job parse_job(const std::string& text, long line, bool quiet) {
  Job job;
  job.line = line;
  try {
    parse_and_check(text, job);
  } catch (const InputError& e) {
    job.problem = e.what();
  } catch (const OutputError& e) {  // an output refused (output_identity, check_outputs)
    job.problem = e.what();
  }
  if (!job.problem.empty() && job.output.empty() && job.options.output_path != "-") {
    job.output = job.options.output_path;
  }
  if (quiet) job.options.quiet = true;
  job.options.progress = false;  // the workers share stderr
  return job;
}

std::string log_path(const Job& job) {
  const std::string& out = job.output;
  const bool csv = out.size() > 4 && out.compare(out.size() - 4, 4, ".csv") == 0;
  return (csv ? out.substr(0, out.size() - 4) : out) + ".log";
}

std::vector<Clash> output_clashes(const std::string& jobs_path, const std::vector<Job>& jobs,
                                  bool logs, const std::string& status_path) {
  struct Owner {
    long line;  // 0: the batch itself (the jobs file, --status)
    std::string what;
    bool read;  // an input (the jobs file, a scenario), not an output
  };
  std::vector<Clash> clashes;
  std::map<FileKey, Owner> owners;  // every file read or written, by identity
  auto claim = [&](long line, const char* option, const std::string& path, bool read) {
    std::optional<FileKey> key;
    try {
      key = read ? input_key(path) : output_key(path);
    } catch (const OutputError& e) {
      // --status is opened, with its own message, before the jobs run.
      if (line > 0)
        clashes.push_back(
            {line, fmt::format("{}:{}:1: {}: {}", jobs_path, line, option, e.what())});
      return;
    }
    if (!key) return;
    const std::string what = fmt::format("{} {}", option, path);
    const auto [it, fresh] = owners.emplace(*key, Owner{line, what, read});
    if (fresh || read) return;
    const Owner& first = it->second;
    const std::string by = first.line == 0 ? fmt::format("the batch ({})", first.what)
                           : first.line == line
                               ? fmt::format("this line's {}", first.what)
                               : fmt::format("line {} ({})", first.line, first.what);
    const std::string where = line > 0 ? fmt::format("{}:{}:1", jobs_path, line) : jobs_path;
    clashes.push_back({line, fmt::format("{}: {}: {} is also {} by {}", where, option, path,
                                         first.read ? "read" : "written", by)});
  };
  // What is read first: the jobs file and the scenarios (an output onto one of them would change
  // the input of a later job, or of a rerun).
  claim(0, "jobs file", jobs_path, true);
  for (const Job& job : jobs) {
    if (job.problem.empty()) claim(job.line, "scenario", job.options.scenario_path, true);
  }
  if (!status_path.empty()) claim(0, "--status", status_path, false);
  for (const Job& job : jobs) {
    if (!job.problem.empty()) continue;
    claim(job.line, "--output", job.output, false);
    if (!job.options.summary_path.empty())
      claim(job.line, "--summary", job.options.summary_path, false);
    if (!job.options.dump_config_path.empty())
      claim(job.line, "--dump-config", job.options.dump_config_path, false);
    if (logs) claim(job.line, "--logs", log_path(job), false);
  }
  return clashes;
}

}  // namespace tiltsim::cli
