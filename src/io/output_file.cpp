#include "tiltsim/io/output_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>

#include "file_path.hpp"
#include "tiltsim/core/error.hpp"

namespace tiltsim {
namespace {

constexpr int kTemporaryAttempts = 64;      // names tried before giving up (each one is random)
constexpr std::size_t kRandomLetters = 16;  // 62^16 names: about 95 bits
constexpr mode_t kNewFileMode = 0666;       // as open(2) or fopen(3): the umask applies
constexpr mode_t kPermissionBits = 0777;    // kept from a replaced file (no set-id, no sticky)

std::string reason() { return std::strerror(errno); }

// kRandomLetters letters and digits from the kernel's generator (getrandom, else /dev/urandom);
// without either, from the clock (still safe: the name is created with O_EXCL).
std::string random_letters() {
  static constexpr char kAlphabet[] =
      "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  constexpr unsigned kAlphabetSize = sizeof kAlphabet - 1;
  unsigned char bytes[kRandomLetters] = {};
  ssize_t got = ::getrandom(bytes, sizeof bytes, GRND_NONBLOCK);
  if (got != static_cast<ssize_t>(sizeof bytes)) {
    const int fd = ::open("/dev/urandom", O_RDONLY | O_CLOEXEC);
    got = fd >= 0 ? ::read(fd, bytes, sizeof bytes) : -1;
    if (fd >= 0) ::close(fd);
  }
  if (got != static_cast<ssize_t>(sizeof bytes)) {
    auto seed = static_cast<unsigned long long>(
        std::chrono::high_resolution_clock::now().time_since_epoch().count());
    for (unsigned char& b : bytes) {
      seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;  // Knuth's MMIX LCG
      b = static_cast<unsigned char>(seed >> 56);
    }
  }
  std::string letters;
  for (const unsigned char b : bytes) letters += kAlphabet[b % kAlphabetSize];
  return letters;
}

[[noreturn]] void cannot_open(const std::string& path, const std::string& why) {
  throw OutputError(fmt::format("{}: cannot open for writing: {}", path, why));
}

// Why a file cannot be created in `directory` (errno from the failed open), in words that name the
// directory: its permission, not the file's, is what refuses.
std::string create_failure(const std::string& directory) {
  const int error = errno;
  if (error == EACCES || error == EPERM) {
    return fmt::format("{}: the directory {} is not writable", std::strerror(error), directory);
  }
  if (error == EROFS) {
    return fmt::format("{}: the directory {} is on a read-only file system", std::strerror(error),
                       directory);
  }
  return fmt::format("cannot create a file in {}: {}", directory, std::strerror(error));
}

}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    identity_ = output_identity(path_);
    is_stdout_ = true;
    file_ = stdout;
    return;
  }
  identity_ = output_identity(path_);  // throws: a directory, a dangling link, ...
  if (identity_.kind == OutputKind::kSpecial) {
    const int own = process_descriptor(path_);
    const int fd = own >= 0 ? ::fcntl(own, F_DUPFD_CLOEXEC, 0)
                            : ::open(path_.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
    if (fd < 0) cannot_open(path_, reason());
    file_ = ::fdopen(fd, "wb");
    if (file_ == nullptr) {
      ::close(fd);
      cannot_open(path_, reason());
    }
    return;
  }
  open_temporary();
}

void OutputFile::open_temporary() {
  const std::string directory = io::parent_directory(identity_.real_path);
  target_name_ = io::final_name(identity_.real_path);
  struct stat old {};
  const bool replacing = identity_.kind == OutputKind::kExisting;
  if (replacing) {
    // As a plain open would: a file the caller may not write is not replaced behind its back.
    if (::faccessat(AT_FDCWD, identity_.real_path.c_str(), W_OK, AT_EACCESS) != 0) {
      cannot_open(path_, errno == EACCES
                             ? std::string(std::strerror(EACCES)) + ": the file is read-only"
                             : reason());
    }
    if (::stat(identity_.real_path.c_str(), &old) != 0) cannot_open(path_, reason());
  }
  directory_fd_ = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (directory_fd_ < 0)
    directory_fd_ = ::open(directory.c_str(), O_PATH | O_DIRECTORY | O_CLOEXEC);
  if (directory_fd_ < 0) cannot_open(path_, reason());
  int fd = -1;
  for (int attempt = 0; attempt < kTemporaryAttempts && fd < 0; ++attempt) {
    temp_name_ = fmt::format(".tiltsim-{}-{}", static_cast<long>(::getpid()), random_letters());
    fd = ::openat(directory_fd_, temp_name_.c_str(),
                  O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, kNewFileMode);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) {
    const std::string why = create_failure(directory);
    ::close(directory_fd_);
    directory_fd_ = -1;
    cannot_open(path_, why);
  }
  temp_path_ = directory == "/" ? "/" + temp_name_ : directory + "/" + temp_name_;
  if (replacing) {
    // Owner and group first (fchown clears set-id bits), then the old permission bits; a user may
    // only give the file a group of their own: failures leave the caller's owner and group.
    if (::fchown(fd, old.st_uid, old.st_gid) != 0)
      (void)::fchown(fd, static_cast<uid_t>(-1), old.st_gid);
    if (::fchmod(fd, old.st_mode & kPermissionBits) != 0) {
      const std::string why = reason();
      ::close(fd);
      discard();
      cannot_open(path_, why);
    }
  }
  file_ = ::fdopen(fd, "wb");
  if (file_ == nullptr) {
    const std::string why = reason();
    ::close(fd);
    discard();
    cannot_open(path_, why);
  }
}

void OutputFile::discard() {
  if (file_ != nullptr && !is_stdout_) std::fclose(file_);
  file_ = nullptr;
  if (!temp_name_.empty() && directory_fd_ >= 0) ::unlinkat(directory_fd_, temp_name_.c_str(), 0);
  temp_name_.clear();
  if (directory_fd_ >= 0) ::close(directory_fd_);
  directory_fd_ = -1;
}

OutputFile::~OutputFile() {
  if (is_stdout_) return;
  discard();
}

void OutputFile::commit() {
  if (is_stdout_) {
    if (std::fflush(stdout) != 0) {
      throw OutputError(fmt::format("standard output: write failed: {}", reason()));
    }
    return;
  }
  std::FILE* f = file_;
  file_ = nullptr;
  const bool flushed = std::fflush(f) == 0;
  std::string why = flushed ? "" : reason();
  // A regular file's bytes reach the disk before its name does (a device or a pipe has nothing
  // to sync).
  const bool synced = !flushed || temp_name_.empty() || ::fsync(::fileno(f)) == 0;
  if (!synced) why = reason();
  const bool closed = std::fclose(f) == 0;
  if (flushed && synced && !closed) why = reason();
  if (!flushed || !synced || !closed) {
    discard();
    throw OutputError(fmt::format("{}: write failed: {}", path_, why));
  }
  if (temp_name_.empty()) return;
  if (::renameat(directory_fd_, temp_name_.c_str(), directory_fd_, target_name_.c_str()) != 0) {
    why = reason();
    discard();
    throw OutputError(fmt::format("{}: cannot move into place: {}", path_, why));
  }
  temp_name_.clear();
  // The rename itself reaches the disk; a directory opened O_PATH (no read permission) cannot be
  // synced, and some file systems refuse to sync a directory (EINVAL): neither is a failure of
  // the write.
  if (::fsync(directory_fd_) != 0 && errno == EIO) {
    why = reason();
    discard();
    throw OutputError(fmt::format("{}: write failed: {}", path_, why));
  }
  discard();
}

}  // namespace tiltsim
