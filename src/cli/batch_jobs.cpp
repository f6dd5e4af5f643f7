#include "batch_jobs.hpp"

#include <fmt/format.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstring>
#include <map>
#include <tuple>

#include "run_arguments.hpp"
#include "tiltsim/core/error.hpp"

namespace tiltsim::cli {
namespace {

// What a path resolves to: the device and inode of the file, or, for a file not yet there, of its
// directory and its name in it. Two paths with the same identity are the same file.
struct FileKey {
  dev_t device = 0;
  ino_t inode = 0;
  std::string name;  // the last component, for a file that does not exist yet; "" otherwise
  bool operator<(const FileKey& o) const {
    return std::tie(device, inode, name) < std::tie(o.device, o.inode, o.name);
  }
};

struct Resolved {
  FileKey key;
  bool null_device = false;  // /dev/null (by its device number): written by any number of jobs
};

dev_t null_device_number() {
  struct stat st {};
  return ::stat("/dev/null", &st) == 0 && S_ISCHR(st.st_mode) ? st.st_rdev : dev_t(-1);
}

// Throws InputError when neither the file nor its directory exists.
Resolved resolve(const std::string& path, const char* option) {
  Resolved r;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    r.key = {st.st_dev, st.st_ino, ""};
    r.null_device = S_ISCHR(st.st_mode) && st.st_rdev == null_device_number();
    return r;
  }
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  if (::stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw InputError(fmt::format("{}: {}: its directory {} does not exist", option, path, dir));
  }
  r.key = {st.st_dev, st.st_ino, name};
  return r;
}

}  // namespace

Job parse_job(const std::string& text, long line, bool quiet) {
  CLI::App app{"one batch job: the arguments of tiltsim run"};
  RunArguments args;
  add_run_options(app, args);
  Job job;
  job.line = line;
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
  job.options = finish_run_options(args);
  if (job.options.output_path == "-") {
    throw InputError("--output: a batch job cannot write its CSV to stdout (give a file)");
  }
  job.output = check_run(job.options).output;
  if (quiet) job.options.quiet = true;
  job.options.progress = false;  // the workers share stderr
  return job;
}

std::string log_path(const Job& job) {
  const std::string& out = job.output;
  const bool csv = out.size() > 4 && out.compare(out.size() - 4, 4, ".csv") == 0;
  return (csv ? out.substr(0, out.size() - 4) : out) + ".log";
}

std::vector<std::string> output_clashes(const std::string& jobs_path, const std::vector<Job>& jobs,
                                        bool logs, const std::string& status_path) {
  struct Owner {
    long line;  // 0: the batch itself (the jobs file, --status)
    std::string what;
    bool read;  // an input (the jobs file, a scenario), not an output
  };
  std::vector<std::string> clashes;
  std::map<FileKey, Owner> owners;  // every file read or written, by identity
  auto claim = [&](long line, const char* option, const std::string& path, bool read) {
    Resolved r;
    try {
      r = resolve(path, option);
    } catch (const InputError& e) {
      // An input is there (it was read); --status is opened, with its own message, later.
      if (line > 0) clashes.push_back(fmt::format("{}:{}:1: {}", jobs_path, line, e.what()));
      return;
    }
    if (r.null_device) return;
    const std::string what = fmt::format("{} {}", option, path);
    const auto [it, fresh] = owners.emplace(r.key, Owner{line, what, read});
    if (fresh || read) return;
    const Owner& first = it->second;
    const std::string by = first.line == 0 ? fmt::format("the batch ({})", first.what)
                           : first.line == line
                               ? fmt::format("this line's {}", first.what)
                               : fmt::format("line {} ({})", first.line, first.what);
    const std::string where = line > 0 ? fmt::format("{}:{}:1", jobs_path, line) : jobs_path;
    clashes.push_back(fmt::format("{}: {}: {} is also {} by {}", where, option, path,
                                  first.read ? "read" : "written", by));
  };
  // What is read first: the jobs file and the scenarios (an output onto one of them would change
  // the input of a later job, or of a rerun).
  claim(0, "jobs file", jobs_path, true);
  for (const Job& job : jobs) claim(job.line, "scenario", job.options.scenario_path, true);
  if (!status_path.empty()) claim(0, "--status", status_path, false);
  for (const Job& job : jobs) {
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
