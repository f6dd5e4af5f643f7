// The guard every file tiltsim reads goes through (the YAML configuration files, the CSVs of
// `tiltsim diff`, the jobs file of `tiltsim batch`), so that no input can block, never end or
// exhaust memory before its message:
//   - only regular files: a directory is "is a directory"; a device (/dev/zero, a terminal), a
//     named pipe or a socket is refused by stat() before it is opened (a FIFO with no writer
//     would block the open, a device may never end). The file is then opened with O_NONBLOCK
//     and checked again with fstat(), so one swapped in between is refused too. Process
//     substitution (<(...)) and /dev/stdin are therefore not accepted: write the data to a file.
//   - a size limit per kind of file, checked on st_size before reading (a sparse 10 GB file is
//     refused at once) and again while reading (a file that grows, or reports size 0 as /proc
//     files do, stops one byte past the limit).
// NUL bytes and encodings are the readers' business (config's input_guard.hpp for YAML,
// csv_reader.cpp for CSV), which locate them by line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "tiltsim/core/error.hpp"

namespace tiltsim {

// The failure to read an input file: what() is "PATH: cannot read: REASON" or "PATH: file is too
// large (more than N bytes; the limit is L)", PATH escaped (core/printable.hpp); path() and
// reason() ("is a directory", "No such file or directory", "file is too large (...)") let a caller
// say it in its own words ("'PATH': cannot read: ..." at the key that named the file).
class InputFileError : public InputError {
 public:
  InputFileError(std::string path, std::string reason, bool unreadable);
  const std::string& path() const { return path_; }
  const std::string& reason() const { return reason_; }
  bool unreadable() const { return unreadable_; }  // "cannot read: REASON" (else: too large)

 private:
  std::string path_;
  std::string reason_;
  bool unreadable_;
};

// "4 MiB", "4 GiB": a limit as the messages and docs state it.
std::string byte_limit_text(std::uint64_t bytes);

// An input file opened for reading after the checks above. Reads are unbuffered (read(2)); use
// large buffers.
class InputFile {
 public:
  InputFile(const std::string& path, std::uint64_t max_bytes);  // throws InputFileError
  ~InputFile();
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  // Up to `size` bytes into `buffer`, 0 at the end of the file. Throws InputFileError on a read
  // error, or when more than max_bytes have been read in all.
  std::size_t read(char* buffer, std::size_t size);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::uint64_t max_bytes_;
  std::uint64_t bytes_read_ = 0;
  int fd_ = -1;
};

// The whole file (at most max_bytes), through InputFile.
std::string read_input_file(const std::string& path, std::uint64_t max_bytes);

}  // namespace tiltsim
