// File identities: which file a path names (device + inode), so that two spellings of one file
// ("a.csv", "./a.csv", a hard link, a symbolic link to it) compare equal, and which file a write to
// an output path would reach, before anything is written.
//
// An output path resolves as OutputFile writes it (output_file.hpp):
//   - an existing regular file, symbolic links followed: that file (kExisting, its own identity);
//   - a name that does not exist yet: (its real directory's identity, its final name) (kNew);
//   - "-" (standard output), "/dev/stdout", "/dev/stderr", "/dev/fd/N", "/proc/self/fd/N": that
//     descriptor of the process, whatever it is open on (kSpecial, written directly);
//   - a character device (/dev/null), a named pipe or a socket: the
//     special file itself (kSpecial); only a character device may be shared by several outputs
//     (writing /dev/null twice is harmless, two writers on one pipe interleave);
//   - refused with OutputError ("PATH: cannot open for writing: REASON"): a directory, a missing
//     directory, a dangling symbolic link (creating the file it names is how a link planted in a
//     shared directory redirects a write), a symbolic link that the kernel's protected_symlinks
//     rule forbids following (in a sticky world-writable directory, owned neither by the caller nor
//     by the directory's owner), a block device.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>
#include <vector>

namespace tiltsim {

struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  bool operator==(const FileIdentity& other) const {
    return device == other.device && inode == other.inode;
  }
  bool operator!=(const FileIdentity& other) const { return !(*this == other); }
};

// The identity of the file `path` names, symbolic links followed; nullopt when it does not exist
// or cannot be reached (the reader reports that itself).
std::optional<FileIdentity> file_identity(const std::string& path);

enum class OutputKind {
  kExisting,  // a regular file that exists: written through a temporary renamed over it
  kNew,       // does not exist yet: created through a temporary renamed to it
  kSpecial,   // a device, pipe, socket or standard output: written directly, never renamed over
};

struct OutputIdentity {
  OutputKind kind = OutputKind::kNew;
  std::string real_path;          // absolute, links resolved; "-" for standard output
  FileIdentity file;              // kExisting, kSpecial: the file; kNew: its directory
  std::string name;               // kNew: the final name inside that directory; otherwise empty
  bool character_device = false;  // kSpecial only: may be shared by several outputs
};

// The descriptor a path names when it is one of the process's own ("-" and "/dev/stdout" -> 1,
// "/dev/stderr" -> 2, "/dev/fd/N", "/proc/self/fd/N" -> N); -1 otherwise.
int process_descriptor(const std::string& path);

// Resolves an output path ("-" is standard output); throws OutputError.
OutputIdentity output_identity(const std::string& path);

// True when writing `a` and `b` reaches the same file (a character device excepted: false).
bool same_file(const OutputIdentity& a, const OutputIdentity& b);
// True when writing `output` would replace or write into the input file `input`.
bool same_file(const OutputIdentity& output, const FileIdentity& input);

// A path and how messages name it: {"-o", "a.csv"} reads "-o a.csv"; an empty option reads as
// the path alone ("the input scenarios/x.yaml").
struct NamedPath {
  std::string option;  // "-o", "--summary", ... or a phrase: "the input"
  std::string path;
};

// Resolves every output of one command and checks, before anything runs, that no two reach the
// same file (a character device excepted) and that none reaches one of `inputs`. Returns the
// outputs' identities in order; throws OutputError (exit 2, nothing written):
//   "-o a.csv and --summary ./a.csv are the same file (/abs/a.csv): each output needs its own"
//   "-o x.yaml would overwrite the input x.yaml (/abs/x.yaml)"
// and output_identity's refusals.
std::vector<OutputIdentity> check_outputs(const std::vector<NamedPath>& outputs,
                                          const std::vector<NamedPath>& inputs);

}  // namespace tiltsim
