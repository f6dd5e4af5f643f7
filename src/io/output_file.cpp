#include "tiltsim/io/output_file.hpp"

#include <fmt/format.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "tiltsim/core/error.hpp"

namespace tiltsim {
namespace {
std::string reason() { return std::strerror(errno); }
}  // namespace

OutputFile::OutputFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") {
    is_direct_ = true;
    file_ = stdout;
    return;
  }
  struct stat info {};
  if (::stat(path_.c_str(), &info) == 0 && !S_ISREG(info.st_mode)) {
    if (S_ISDIR(info.st_mode)) {
      throw OutputError(fmt::format("{}: cannot open for writing: is a directory", path_));
    }
    is_direct_ = true;
    file_ = std::fopen(path_.c_str(), "wb");
    if (file_ == nullptr) {
      throw OutputError(fmt::format("{}: cannot open for writing: {}", path_, reason()));
    }
    return;
  }
  temp_path_ = fmt::format("{}.tmp.{}", path_, static_cast<long>(::getpid()));
  file_ = std::fopen(temp_path_.c_str(), "wb");
  if (file_ == nullptr) {
    throw OutputError(fmt::format("{}: cannot open for writing: {}", path_, reason()));
  }
}

OutputFile::~OutputFile() {
  if (file_ == nullptr || file_ == stdout) return;
  std::fclose(file_);
  if (!is_direct_) std::remove(temp_path_.c_str());
}

void OutputFile::commit() {
  if (file_ == stdout) {
    if (std::fflush(stdout) != 0) {
      throw OutputError(fmt::format("standard output: write failed: {}", reason()));
    }
    return;
  }
  std::FILE* f = file_;
  file_ = nullptr;
  const bool flushed = std::fflush(f) == 0;
  const std::string flush_reason = flushed ? "" : reason();
  const bool closed = std::fclose(f) == 0;
  if (!flushed || !closed) {
    const std::string why = !flushed ? flush_reason : reason();
    if (!is_direct_) std::remove(temp_path_.c_str());
    throw OutputError(fmt::format("{}: write failed: {}", path_, why));
  }
  if (is_direct_) return;
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = reason();
    std::remove(temp_path_.c_str());
    throw OutputError(fmt::format("{}: cannot move into place: {}", path_, why));
  }
}

}  // namespace tiltsim
