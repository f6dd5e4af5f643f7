#include "tiltsim/io/csv_writer.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "tiltsim/core/error.hpp"

namespace tiltsim {
namespace {
constexpr std::size_t kFlushThreshold = 1 << 16;  // [bytes]
// Longest shortest-round-trip double: 24 characters ("-2.2250738585072014e-308"); with margin.
constexpr std::size_t kMaxNumberChars = 32;
}  // namespace

CsvWriter::CsvWriter(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}

CsvWriter::~CsvWriter() = default;  // the owner calls flush(); a destructor must not throw

void CsvWriter::reserve_more(std::size_t count) {
  if (size_ + count <= capacity_) return;
  const std::size_t capacity =
      std::max(2 * capacity_, std::max(size_ + count, kFlushThreshold * 2));
  std::unique_ptr<char[]> grown(new char[capacity]);
  if (size_ > 0) std::memcpy(grown.get(), buffer_.get(), size_);
  buffer_ = std::move(grown);
  capacity_ = capacity;
}

void CsvWriter::header(const std::vector<std::string>& columns) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    reserve_more(columns[i].size() + 2);
    if (i > 0) buffer_[size_++] = ',';
    std::memcpy(buffer_.get() + size_, columns[i].data(), columns[i].size());
    size_ += columns[i].size();
  }
  reserve_more(1);
  buffer_[size_++] = '\n';
}

void CsvWriter::row(const double* values, std::size_t count) {
  // Formats straight into the buffer, made long enough for the longest row first, through fmt's
  // compiled "{}": the same shortest round-trip writer as the run-time "{}", without its format
  // parsing and per-character output iterator.
  reserve_more(count * (kMaxNumberChars + 1) + 1);
  char* const begin = buffer_.get() + size_;
  char* p = begin;
  for (std::size_t i = 0; i < count; ++i) {
    if (i > 0) *p++ = ',';
    // + 0.0 turns -0 into 0 (the only value it changes), so a sign of zero never shows as "-0".
    p = fmt::format_to(p, FMT_COMPILE("{}"), values[i] + 0.0);
  }
  *p++ = '\n';
  size_ += static_cast<std::size_t>(p - begin);
  if (size_ >= kFlushThreshold) flush();
}

void CsvWriter::flush() {
  if (size_ == 0) return;
  errno = 0;
  const std::size_t written = std::fwrite(buffer_.get(), 1, size_, file_);
  if (written != size_) {
    throw OutputError(fmt::format("{}: write failed: {}", path_,
                                  errno != 0 ? std::strerror(errno) : "short write"));
  }
  size_ = 0;
}

}  // namespace tiltsim
