// An output file that appears under its real name only when complete: writes go to a temporary
// file beside the target ("PATH.tmp.PID"), renamed into place by commit(). Destroyed without
// commit(), it removes the temporary. Only a process killed by SIGKILL (or a machine losing power)
// leaves the temporary behind; the real name then holds its previous contents or nothing.
// "-" means standard output; a target that exists and is not a regular file or a directory (a
// device such as /dev/null or /dev/full, a named pipe) is written directly too: renaming onto it
// would replace the device node with a file. A directory is refused.
#pragma once

#include <cstdio>
#include <string>

namespace tiltsim {

class OutputFile {
 public:
  explicit OutputFile(std::string path);  // throws OutputError (path and reason)
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::FILE* get() const { return file_; }
  const std::string& path() const { return path_; }
  // The temporary written to; empty when writing directly (stdout, a device, a pipe).
  const std::string& temp_path() const { return temp_path_; }
  void commit();  // flushes, closes and renames into place; throws OutputError

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool is_direct_ = false;  // stdout or a special file: no temporary, no rename
};

}  // namespace tiltsim
