// OutputFile: temporary + rename for regular files, direct writes for devices, refusals.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/output_file.hpp"

using namespace tiltsim;
namespace fs = std::filesystem;

namespace {

struct ScratchDir {
  fs::path path;
  ScratchDir() {
    path = tiltsim::test::scratch_root() /
           ("tiltsim_out_" + std::to_string(static_cast<long>(::getpid())));
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
  std::size_t entries() const {
    return static_cast<std::size_t>(
        std::distance(fs::directory_iterator(path), fs::directory_iterator()));
  }
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("a regular output appears under its name only at commit") {
  ScratchDir dir;
  const fs::path out = dir.path / "out.csv";
  OutputFile file(out.string());
  // Beside the target, short, hidden, the pid then random letters (output_file.hpp).
  const std::string prefix = ".tiltsim-" + std::to_string(static_cast<long>(::getpid())) + "-";
  REQUIRE(fs::path(file.temp_path()).parent_path() == fs::canonical(dir.path));
  REQUIRE(fs::path(file.temp_path()).filename().string().rfind(prefix, 0) == 0);
  REQUIRE(fs::path(file.temp_path()).filename().string().size() == prefix.size() + 16);
  std::fputs("a,b\n", file.get());
  std::fflush(file.get());
  CHECK_FALSE(fs::exists(out));
  CHECK(fs::exists(file.temp_path()));
  file.commit();
  CHECK(slurp(out) == "a,b\n");
  CHECK(dir.entries() == 1);  // the temporary is gone
}

TEST_CASE("an output destroyed without commit leaves nothing, and an old file untouched") {
  ScratchDir dir;
  const fs::path out = dir.path / "out.csv";
  { std::ofstream(out) << "previous\n"; }
  {
    OutputFile file(out.string());
    std::fputs("half a row", file.get());
  }
  CHECK(slurp(out) == "previous\n");
  CHECK(dir.entries() == 1);
}

TEST_CASE("a device target is written directly: /dev/null works, /dev/full fails at commit") {
  {
    OutputFile file("/dev/null");
    CHECK(file.temp_path().empty());
    std::fputs("x\n", file.get());
    file.commit();
  }
  OutputFile full("/dev/full");
  CHECK(full.temp_path().empty());
  std::fputs("x\n", full.get());
  CHECK_THROWS_WITH(full.commit(), "/dev/full: write failed: No space left on device");
  // The device node is still a device (renaming a file onto it would have replaced it).
  CHECK(fs::is_character_file("/dev/full"));
}

TEST_CASE("a directory or a missing directory as target is refused at open") {
  ScratchDir dir;
  CHECK_THROWS_WITH(OutputFile(dir.path.string()),
                    dir.path.string() + ": cannot open for writing: is a directory");
  const std::string missing = (dir.path / "no" / "out.csv").string();
  CHECK_THROWS_WITH(OutputFile(missing),
                    missing + ": cannot open for writing: No such file or directory");
  CHECK(dir.entries() == 0);
}

TEST_CASE("two outputs of one name get different, unpredictable temporaries") {
  ScratchDir dir;
  const std::string out = (dir.path / "out.csv").string();
  OutputFile a(out);
  OutputFile b(out);
  CHECK(a.temp_path() != b.temp_path());
  CHECK(dir.entries() == 2);
}

TEST_CASE("a symbolic link is written through: the link stays, the target gets the bytes") {
  ScratchDir dir;
  fs::create_directory(dir.path / "real");
  const fs::path target = dir.path / "real" / "target.csv";
  { std::ofstream(target) << "old\n"; }
  fs::permissions(target, fs::perms(0640));
  const fs::path link = dir.path / "link.csv";
  fs::create_symlink(target, link);
  OutputFile file(link.string());
  CHECK(fs::path(file.temp_path()).parent_path() == fs::canonical(dir.path / "real"));
  std::fputs("new\n", file.get());
  file.commit();
  CHECK(fs::is_symlink(link));
  CHECK(slurp(target) == "new\n");
  CHECK(fs::status(target).permissions() == fs::perms(0640));  // the old mode kept
  CHECK(dir.entries() == 2);                                   // real/ and link.csv
}

TEST_CASE("a 255-byte final name works (the temporary's name is short)") {
  ScratchDir dir;
  const fs::path out = dir.path / std::string(255, 'n');
  OutputFile file(out.string());
  std::fputs("x\n", file.get());
  file.commit();
  CHECK(slurp(out) == "x\n");
}

TEST_CASE("the process's own descriptors are duplicated, never replaced") {
  // /dev/stderr is written through descriptor 2, whatever it is open on; nothing is created.
  OutputFile file("/dev/stderr");
  CHECK(file.temp_path().empty());
  CHECK(file.identity().kind == OutputKind::kSpecial);
  file.commit();
  CHECK(fs::is_symlink("/dev/stderr"));
}
