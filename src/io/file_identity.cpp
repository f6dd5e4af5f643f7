#include "tiltsim/io/file_identity.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "file_path.hpp"
#include "tiltsim/core/error.hpp"

namespace tiltsim {
namespace {

FileIdentity identity_of(const struct stat& info) { return {info.st_dev, info.st_ino}; }

[[noreturn]] void refuse(const std::string& path, const std::string& why) {
  throw OutputError(fmt::format("{}: cannot open for writing: {}", path, why));
}

// An open descriptor that closes itself.
struct Descriptor {
  int fd = -1;
  explicit Descriptor(int f) : fd(f) {}
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
};

// The absolute path of what `fd` is open on (the kernel's own resolution, so the same rules as an
// open() of the path); falls back to realpath(`path`) without /proc.
std::string real_path_of(int fd, const std::string& path) {
  char buffer[PATH_MAX + 1];
  const std::string link = fmt::format("/proc/self/fd/{}", fd);
  const ssize_t n = ::readlink(link.c_str(), buffer, PATH_MAX);
  if (n > 0 && buffer[0] == '/') return std::string(buffer, static_cast<std::size_t>(n));
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (resolved == nullptr) return path;
  std::string result(resolved);
  std::free(resolved);
  return result;
}

// The kernel's fs.protected_symlinks rule, applied whatever the sysctl says: a symbolic link in a
// sticky world-writable directory (/tmp) is followed only when the caller or the directory's
// owner owns it — so a link another user planted cannot redirect the output.
void check_link_owner(const std::string& path, const struct stat& link) {
  const std::string directory = io::parent_directory(path);
  struct stat dir {};
  if (::stat(directory.c_str(), &dir) != 0) return;  // the open below reports it
  const bool shared = (dir.st_mode & S_ISVTX) != 0 && (dir.st_mode & S_IWOTH) != 0;
  if (shared && link.st_uid != ::geteuid() && link.st_uid != dir.st_uid) {
    refuse(path,
           "a symbolic link owned by another user in a shared (sticky, world-writable) "
           "directory");
  }
}

OutputIdentity new_file(const std::string& path) {
  const std::string name = io::final_name(path);
  if (name.empty() || name == "." || name == "..") refuse(path, "is a directory");
  const std::string directory = io::parent_directory(path);
  Descriptor dir(::open(directory.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC));
  if (dir.fd < 0) refuse(path, std::strerror(errno));
  struct stat info {};
  if (::fstat(dir.fd, &info) != 0) refuse(path, std::strerror(errno));
  OutputIdentity id;
  id.kind = OutputKind::kNew;
  const std::string real_dir = real_path_of(dir.fd, directory);
  id.real_path = real_dir == "/" ? "/" + name : real_dir + "/" + name;
  id.file = identity_of(info);
  id.name = name;
  return id;
}

OutputIdentity process_file(const std::string& path, int fd) {
  struct stat info {};
  if (::fstat(fd, &info) != 0) refuse(path, std::strerror(errno));
  OutputIdentity id;
  id.kind = OutputKind::kSpecial;
  id.real_path = path;
  id.file = identity_of(info);
  id.character_device = S_ISCHR(info.st_mode);
  return id;
}

}  // namespace

int process_descriptor(const std::string& path) {
  if (path == "-" || path == "/dev/stdout") return STDOUT_FILENO;
  if (path == "/dev/stderr") return STDERR_FILENO;
  for (const std::string_view prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    if (path.size() <= prefix.size() || path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = path.substr(prefix.size());
    if (digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos) {
      return -1;
    }
    return std::stoi(digits);
  }
  return -1;
}

std::optional<FileIdentity> file_identity(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) return std::nullopt;
  return identity_of(info);
}

OutputIdentity output_identity(const std::string& path) {
  if (const int fd = process_descriptor(path); fd >= 0) return process_file(path, fd);
  if (path.empty()) refuse(path, std::strerror(ENOENT));
  struct stat link {};
  if (::lstat(path.c_str(), &link) != 0) {
    if (errno != ENOENT) refuse(path, std::strerror(errno));
    return new_file(path);
  }
  if (S_ISLNK(link.st_mode)) {
    check_link_owner(path, link);
    struct stat target {};
    if (::stat(path.c_str(), &target) != 0) {
      if (errno != ENOENT) refuse(path, std::strerror(errno));
      char target_path[PATH_MAX + 1];
      const ssize_t n = ::readlink(path.c_str(), target_path, PATH_MAX);
      const std::string names = n > 0 ? std::string(target_path, static_cast<std::size_t>(n)) : "";
      refuse(path, fmt::format("a symbolic link to {}, which does not exist (tiltsim does not "
                               "create files through a dangling link)",
                               names));
    }
  }
  Descriptor file(::open(path.c_str(), O_PATH | O_CLOEXEC));
  if (file.fd < 0) refuse(path, std::strerror(errno));
  struct stat info {};
  if (::fstat(file.fd, &info) != 0) refuse(path, std::strerror(errno));
  if (S_ISDIR(info.st_mode)) refuse(path, "is a directory");
  if (S_ISBLK(info.st_mode)) refuse(path, "is a block device");
  OutputIdentity id;
  id.real_path = real_path_of(file.fd, path);
  id.file = identity_of(info);
  if (S_ISREG(info.st_mode)) {
    id.kind = OutputKind::kExisting;
  } else {
    id.kind = OutputKind::kSpecial;
    id.character_device = S_ISCHR(info.st_mode);
  }
  return id;
}

bool same_file(const OutputIdentity& a, const OutputIdentity& b) {
  if (a.character_device || b.character_device) return false;
  if ((a.kind == OutputKind::kNew) != (b.kind == OutputKind::kNew)) return false;
  return a.file == b.file && a.name == b.name;
}

bool same_file(const OutputIdentity& output, const FileIdentity& input) {
  if (output.character_device || output.kind == OutputKind::kNew) return false;
  return output.file == input;
}

namespace {
std::string spelled(const NamedPath& p) {
  return p.option.empty() ? p.path : p.option + " " + p.path;
}
}  // namespace

std::vector<OutputIdentity> check_outputs(const std::vector<NamedPath>& outputs,
                                          const std::vector<NamedPath>& inputs) {
  std::vector<OutputIdentity> ids;
  ids.reserve(outputs.size());
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    ids.push_back(output_identity(outputs[i].path));
    for (std::size_t j = 0; j < i; ++j) {
      if (same_file(ids[j], ids[i])) {
        throw OutputError(fmt::format("{} and {} are the same file ({}): each output needs its own",
                                      spelled(outputs[j]), spelled(outputs[i]), ids[j].real_path));
      }
    }
    for (const NamedPath& input : inputs) {
      const std::optional<FileIdentity> id = file_identity(input.path);
      if (id && same_file(ids[i], *id)) {
        throw OutputError(fmt::format("{} would overwrite {} ({})", spelled(outputs[i]),
                                      spelled(input), ids[i].real_path));
      }
    }
  }
  return ids;
}

}  // namespace tiltsim
