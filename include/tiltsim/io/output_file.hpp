// An output file that appears under its real name only when complete. The path is resolved first
// (output_identity, file_identity.hpp: links followed, a dangling link, a directory or a block
// device refused); writes then go to a temporary beside the REAL target, renamed over it by
// commit():
//   - the temporary is ".tiltsim-PID-RANDOM" (16 random letters and digits from getrandom), created
//     with O_CREAT | O_EXCL | O_NOFOLLOW: a link or file planted at any name cannot redirect it,
//     and its short name fits beside any legal final name (up to 255 bytes);
//   - a symbolic link is written through: the link stays a link, its target gets the new bytes;
//   - an existing file keeps its permission bits (and owner and group where the caller may set
//     them); a new file gets 0666 & ~umask, as a plain open would; an existing file the caller
//     may not write (mode 444 for a user) is refused, as a plain open would;
//   - commit() flushes, fsyncs the file, renames it over the target and fsyncs the directory.
// Destroyed without commit(), it removes the temporary. Only a process killed by SIGKILL (or a
// machine losing power) leaves the temporary behind; the real name then holds its previous contents
// or nothing.
// "-" means standard output; "/dev/stdout", "/dev/stderr", "/dev/fd/N" and "/proc/self/fd/N" mean
// that descriptor of the process (duplicated, so a shell's `>` or `>>` keeps its meaning); a
// character device (/dev/null, /dev/full), a named pipe or a socket is opened O_WRONLY and written
// directly: never created, truncated or renamed over.
#pragma once

#include <cstdio>
#include <string>

#include "tiltsim/io/file_identity.hpp"

namespace tiltsim {

class OutputFile {
 public:
  explicit OutputFile(std::string path);  // throws OutputError (path and reason)
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* get() const { return file_; }
  const std::string& path() const { return path_; }
  // The temporary written to (absolute); empty when writing directly (stdout, a device, a pipe).
  const std::string& temp_path() const { return temp_path_; }
  const OutputIdentity& identity() const { return identity_; }
  void commit();  // flushes, fsyncs, closes and renames into place; throws OutputError

 private:
  void open_temporary();
  void discard();  // closes and removes the temporary

  std::string path_;
  OutputIdentity identity_;
  std::string temp_path_;
  std::string temp_name_;    // the temporary's name inside the target's directory
  std::string target_name_;  // the target's name inside that directory
  int directory_fd_ = -1;    // the target's directory (renameat, fsync)
  std::FILE* file_ = nullptr;
  bool is_stdout_ = false;  // "-": stdout itself, never closed
};

}  // namespace tiltsim
