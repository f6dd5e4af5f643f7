// File identities: spellings of one file compare equal, new names by (directory, name), devices
// shareable, refusals (directories, dangling links, missing directories) with their messages.
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/file_identity.hpp"

using namespace tiltsim;
namespace fs = std::filesystem;

namespace {

struct ScratchDir {
  fs::path path;
  ScratchDir() {
    path = fs::weakly_canonical(tiltsim::test::scratch_root() /
                                ("tiltsim_id_" + std::to_string(static_cast<long>(::getpid()))));
    fs::create_directories(path);
  }
  ~ScratchDir() { fs::remove_all(path); }
};

}  // namespace

TEST_CASE("spellings of one existing file have one identity") {
  ScratchDir dir;
  const fs::path a = dir.path / "a.csv";
  { std::ofstream(a) << "x\n"; }
  fs::create_directory(dir.path / "sub");
  fs::create_hard_link(a, dir.path / "hard.csv");
  fs::create_symlink(a, dir.path / "link.csv");
  const OutputIdentity plain = output_identity(a.string());
  CHECK(plain.kind == OutputKind::kExisting);
  CHECK(plain.real_path == a.string());
  for (const fs::path& other : {dir.path / "." / "a.csv", dir.path / "sub" / ".." / "a.csv",
                                dir.path / "hard.csv", dir.path / "link.csv"}) {
    const OutputIdentity id = output_identity(other.string());
    CHECK(same_file(plain, id));
    CHECK(same_file(id, *file_identity(a.string())));
  }
  // A link resolves to its target's real path: the temporary goes beside the target.
  CHECK(output_identity((dir.path / "link.csv").string()).real_path == a.string());
  CHECK_FALSE(file_identity((dir.path / "missing").string()));
}

TEST_CASE("a new name is its directory and its final name") {
  ScratchDir dir;
  const std::string a = (dir.path / "new.csv").string();
  const std::string b = (dir.path / "sub" / ".." / "new.csv").string();
  fs::create_directory(dir.path / "sub");
  const OutputIdentity id_a = output_identity(a);
  CHECK(id_a.kind == OutputKind::kNew);
  CHECK(id_a.name == "new.csv");
  CHECK(id_a.real_path == a);
  CHECK(same_file(id_a, output_identity(b)));
  CHECK_FALSE(same_file(id_a, output_identity((dir.path / "other.csv").string())));
  // A new name never equals an existing input.
  CHECK_FALSE(same_file(id_a, *file_identity(dir.path.string())));
  CHECK_FALSE(fs::exists(a));  // resolving creates nothing
}

TEST_CASE("character devices are shareable; standard output is special") {
  const OutputIdentity null = output_identity("/dev/null");
  CHECK(null.kind == OutputKind::kSpecial);
  CHECK(null.character_device);
  CHECK_FALSE(same_file(null, output_identity("/dev/null")));
  CHECK(output_identity("-").kind == OutputKind::kSpecial);
  CHECK(output_identity("-").real_path == "-");
}

TEST_CASE("directories, missing directories and dangling links are refused") {
  ScratchDir dir;
  const std::string d = dir.path.string();
  CHECK_THROWS_WITH(output_identity(d), d + ": cannot open for writing: is a directory");
  const std::string missing = d + "/no/out.csv";
  CHECK_THROWS_WITH(output_identity(missing),
                    missing + ": cannot open for writing: No such file or directory");
  const std::string dangling = d + "/dangling.csv";
  fs::create_symlink(dir.path / "nowhere.csv", dangling);
  CHECK_THROWS_WITH(output_identity(dangling),
                    dangling + ": cannot open for writing: a symbolic link to " +
                        (dir.path / "nowhere.csv").string() +
                        ", which does not exist (tiltsim does not create files through a "
                        "dangling link)");
  CHECK_FALSE(fs::exists(dir.path / "nowhere.csv"));
  CHECK(fs::is_symlink(dangling));
}

TEST_CASE("check_outputs names both clashing outputs, or the output and the input") {
  ScratchDir dir;
  const std::string a = (dir.path / "a.csv").string();
  const std::string a2 = (dir.path / "." / "a.csv").string();
  const std::string input = (dir.path / "in.yaml").string();
  { std::ofstream(input) << "x: 1\n"; }
  CHECK_THROWS_WITH(check_outputs({{"-o", a}, {"--summary", a2}}, {}),
                    "-o " + a + " and --summary " + a2 + " are the same file (" + a +
                        "): each output needs its own");
  CHECK_THROWS_WITH(
      check_outputs({{"-o", a}, {"--dump-config", input}}, {{"the scenario", input}}),
      "--dump-config " + input + " would overwrite the scenario " + input + " (" + input + ")");
  const std::vector<OutputIdentity> ids =
      check_outputs({{"-o", a}, {"--summary", "/dev/null"}, {"--dump-config", "/dev/null"}},
                    {{"the scenario", input}});
  CHECK(ids.size() == 3);
  CHECK_FALSE(fs::exists(a));
}
