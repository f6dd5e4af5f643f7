// Buffered CSV writing: numbers in shortest round-trip form (fmt's "{}"), so the same inputs give
// the same bytes and a reader recovers the exact doubles. No per-row flush, no iostreams.
#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

namespace tiltsim {

class CsvWriter {
 public:
  // Writes to `file` (not owned). Throws OutputError naming `path` when a write fails.
  CsvWriter(std::FILE* file, std::string path);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  void header(const std::vector<std::string>& columns);
  void row(const double* values, std::size_t count);
  void flush();  // writes the buffer out; throws OutputError on failure

 private:
  // Room for `count` more bytes at buffer_.get() + size_ (grows, never shrinks).
  void reserve_more(std::size_t count);

  std::FILE* file_;
  std::string path_;
  std::unique_ptr<char[]> buffer_;  // not value-initialised: a row is written, then counted
  std::size_t size_ = 0;            // [bytes] pending in buffer_
  std::size_t capacity_ = 0;        // [bytes] allocated
};

}  // namespace tiltsim
