#include "tiltsim/io/input_file.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tiltsim/core/printable.hpp"

namespace tiltsim {
namespace {

constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;
constexpr std::uint64_t kGiB = std::uint64_t{1} << 30;

std::string file_kind(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISCHR(mode)) return "not a regular file (a character device)";
  if (S_ISBLK(mode)) return "not a regular file (a block device)";
  if (S_ISFIFO(mode)) return "not a regular file (a named pipe)";
  if (S_ISSOCK(mode)) return "not a regular file (a socket)";
  return "not a regular file";
}

[[noreturn]] void unreadable(const std::string& path, const std::string& reason) {
  throw InputFileError(path, reason, true);
}

[[noreturn]] void too_large(const std::string& path, std::uint64_t max_bytes) {
  throw InputFileError(path,
                       fmt::format("file is too large (more than {} bytes; the limit is {})",
                                   max_bytes, byte_limit_text(max_bytes)),
                       false);
}

}  // namespace

InputFileError::InputFileError(std::string path, std::string reason, bool is_unreadable)
    : InputError(is_unreadable ? fmt::format("{}: cannot read: {}", printable(path), reason)
                               : fmt::format("{}: {}", printable(path), reason)),
      path_(std::move(path)),
      reason_(std::move(reason)),
      unreadable_(is_unreadable) {}

std::string byte_limit_text(std::uint64_t bytes) {
  if (bytes % kGiB == 0) return fmt::format("{} GiB", bytes / kGiB);
  if (bytes % kMiB == 0) return fmt::format("{} MiB", bytes / kMiB);
  return fmt::format("{} bytes", bytes);
}

InputFile::InputFile(const std::string& path, std::uint64_t max_bytes)
    : path_(path), max_bytes_(max_bytes) {
  if (path.find('\0') != std::string::npos) unreadable(path, "the name holds a NUL byte");
  // stat() first: a FIFO or a device is refused without being opened.
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) unreadable(path, std::strerror(errno));
  if (!S_ISREG(info.st_mode)) unreadable(path, file_kind(info.st_mode));
  if (static_cast<std::uint64_t>(info.st_size) > max_bytes) too_large(path, max_bytes);
  fd_ = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd_ < 0) unreadable(path, std::strerror(errno));
  // The file opened may not be the one stat() saw (replaced in between): check it again.
  if (::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode) ||
      static_cast<std::uint64_t>(info.st_size) > max_bytes) {
    const int saved = errno;
    ::close(fd_);
    fd_ = -1;
    if (S_ISREG(info.st_mode) && static_cast<std::uint64_t>(info.st_size) > max_bytes) {
      too_large(path, max_bytes);
    }
    unreadable(path, S_ISREG(info.st_mode) ? std::strerror(saved) : file_kind(info.st_mode));
  }
  // A regular file never blocks; clear O_NONBLOCK anyway so reads behave as plain reads.
  const int flags = ::fcntl(fd_, F_GETFL);
  if (flags >= 0) ::fcntl(fd_, F_SETFL, flags & ~O_NONBLOCK);
}

InputFile::~InputFile() {
  if (fd_ >= 0) ::close(fd_);
}

std::size_t InputFile::read(char* buffer, std::size_t size) {
  while (true) {
    const ssize_t n = ::read(fd_, buffer, size);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) unreadable(path_, std::strerror(errno));
    bytes_read_ += static_cast<std::uint64_t>(n);
    if (bytes_read_ > max_bytes_) too_large(path_, max_bytes_);
    return static_cast<std::size_t>(n);
  }
}

std::string read_input_file(const std::string& path, std::uint64_t max_bytes) {
  InputFile file(path, max_bytes);
  std::string text;
  char chunk[1 << 16];
  while (const std::size_t n = file.read(chunk, sizeof chunk)) text.append(chunk, n);
  return text;
}

}  // namespace tiltsim
