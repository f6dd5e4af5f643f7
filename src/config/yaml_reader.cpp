#include "config/yaml_reader.hpp"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_set>

#include "config/input_guard.hpp"
#include "config/number_syntax.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {
namespace {

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// `text` quoted, shortened to its first kMaxQuoted characters (a message names a value, it does not
// reproduce a 4 MiB scalar).
constexpr std::size_t kMaxQuoted = 60;
// Control characters and invalid UTF-8 are escaped (core/printable.hpp).
std::string excerpt(const std::string& text) {
  if (text.size() <= kMaxQuoted) return printable(text);
  std::size_t cut = kMaxQuoted;
  // Back to a UTF-8 character boundary.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return fmt::format("{}... ({} bytes)", printable(text.substr(0, cut)), text.size());
}

std::string kind_of(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Scalar:
      return fmt::format("'{}'", excerpt(node.Scalar()));
    case YAML::NodeType::Null:
      return "nothing";
    case YAML::NodeType::Undefined:
      return "an undefined value";
  }
  unreachable();
}

// A plain scalar ("?") or one explicitly tagged with one of `core_tags` (e.g. "!!float"); a quoted
// scalar ("!") or "!!str" is a string whatever it spells.
bool has_tag(const YAML::Node& node, std::initializer_list<const char*> core_tags) {
  const std::string& tag = node.Tag();
  if (tag == "?") return true;
  for (const char* t : core_tags) {
    if (tag == std::string("tag:yaml.org,2002:") + t) return true;
  }
  return false;
}

// Edits (insert, delete, substitute) between two names; more than kTypoDistance is not computed.
constexpr std::size_t kTypoDistance = 2;
std::size_t edit_distance(const std::string& a, const std::string& b) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > kTypoDistance) {
    return kTypoDistance + 1;
  }
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

[[noreturn]] void fail_at(const std::string& where, const std::string& path,
                          std::string_view problem) {
  throw KeyPathError(where, path, std::string(problem));
}

}  // namespace

KeyPathError::KeyPathError(std::string where, std::string key_path, std::string problem)
    : InputError(fmt::format("{}{}: {}", printable(where),
                             key_path.empty() ? "(document)" : printable(key_path),
                             printable(problem))),
      where_(printable(where)),
      key_path_(std::move(key_path)),
      problem_(printable(problem)) {}

std::string location(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return file + ": ";
  return fmt::format("{}:{}:{}: ", file, mark.line + 1, mark.column + 1);
}

void YamlValue::fail(std::string_view problem) const {
  if (node.IsNull() && !key_mark.is_null()) {
    fail_at(fmt::format("{}:{}:{}: ", file, key_mark.line + 1, key_mark.column + 1), path, problem);
  }
  fail_at(location(file, node), path, problem);
}

double YamlValue::as_double() const {
  if (!node.IsScalar()) fail(fmt::format("expected a number, got {}", kind_of(node)));
  if (node.Tag() == "!") {
    fail(fmt::format("expected a number, got the quoted string {}", kind_of(node)));
  }
  if (!has_tag(node, {"float", "int"})) {
    fail(fmt::format("expected a number, got {} tagged {}", kind_of(node), node.Tag()));
  }
  double value = 0.0;
  const config::NumberCheck check = config::check_number(node.Scalar(), value);
  if (!check.syntax_ok) fail(fmt::format("expected a number, got {}", kind_of(node)));
  if (check.problem == "not finite") {
    fail(fmt::format("must be a finite number (got {})", kind_of(node)));
  }
  if (!check.problem.empty()) fail(fmt::format("{}: {}", kind_of(node), check.problem));
  return value;
}

long YamlValue::as_long() const {
  if (!node.IsScalar()) fail(fmt::format("expected a whole number, got {}", kind_of(node)));
  if (node.Tag() == "!") {
    fail(fmt::format("expected a whole number, got the quoted string {}", kind_of(node)));
  }
  if (!has_tag(node, {"int"})) {
    fail(fmt::format("expected a whole number, got {} tagged {}", kind_of(node), node.Tag()));
  }
  long value = 0;
  const config::NumberCheck check = config::check_whole_number(node.Scalar(), value);
  if (!check.syntax_ok) fail(fmt::format("expected a whole number, got {}", kind_of(node)));
  if (!check.problem.empty()) fail(fmt::format("{}: {}", kind_of(node), check.problem));
  return value;
}

bool YamlValue::as_bool() const {
  bool value = false;
  if (!node.IsScalar() || !has_tag(node, {"bool"}) || !YAML::convert<bool>::decode(node, value)) {
    fail(fmt::format("expected true or false, got {}", kind_of(node)));
  }
  return value;
}

std::string YamlValue::as_string() const {
  if (!node.IsScalar()) fail(fmt::format("expected a string, got {}", kind_of(node)));
  // A NUL ("\0" in a double-quoted scalar) would cut a path at the C boundary: refused.
  const std::size_t nul = node.Scalar().find('\0');
  if (nul != std::string::npos) {
    fail(fmt::format("a NUL character (\\0) is not allowed in a string (at character {} of {})",
                     nul + 1, kind_of(node)));
  }
  return node.Scalar();
}

std::vector<YamlValue> YamlValue::as_sequence() const {
  if (!node.IsSequence()) fail(fmt::format("expected a sequence, got {}", kind_of(node)));
  if (node.size() == 0) fail("must not be empty");
  std::vector<YamlValue> items;
  items.reserve(node.size());
  std::size_t i = 0;
  for (const YAML::Node& item : node) {
    items.push_back({item, file, fmt::format("{}[{}]", path, i++)});
  }
  return items;
}

namespace {
template <int N>
Eigen::Matrix<double, N, 1> as_vector(const YamlValue& v) {
  if (!v.node.IsSequence()) {
    v.fail(fmt::format("expected a sequence of {} numbers, got {}", N, kind_of(v.node)));
  }
  if (v.node.size() != static_cast<std::size_t>(N)) {
    v.fail(fmt::format("expected {} numbers, got {}", N, v.node.size()));
  }
  Eigen::Matrix<double, N, 1> out;
  for (int i = 0; i < N; ++i) {
    out[i] =
        YamlValue{v.node[static_cast<std::size_t>(i)], v.file, fmt::format("{}[{}]", v.path, i)}
            .as_double();
  }
  return out;
}
}  // namespace

Eigen::Vector3d YamlValue::as_vector3() const { return as_vector<3>(*this); }
Eigen::Vector4d YamlValue::as_vector4() const { return as_vector<4>(*this); }

MapReader::MapReader(YamlValue map) : map_(std::move(map)) {
  if (!map_.node.IsMap()) map_.fail(fmt::format("expected a map, got {}", kind_of(map_.node)));
  std::unordered_set<std::string> seen;  // a hash set: a map may have 10^5 keys (input_guard.hpp)
  for (const auto& entry : map_.node) {
    const YamlValue key{entry.first, map_.file, map_.path};
    if (!entry.first.IsScalar()) key.fail("keys must be plain names");
    const std::string& name = entry.first.Scalar();
    if (!seen.insert(name).second) {
      fail_at(location(map_.file, entry.first), join_path(map_.path, excerpt(name)),
              "duplicate key");
    }
  }
}

bool MapReader::has(const std::string& key) const {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  for (const auto& entry : map_.node) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return true;
  }
  return false;
}

YamlValue MapReader::child(const std::string& key) const {
  for (const auto& entry : map_.node) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      return {entry.second, map_.file, join_path(map_.path, key), entry.first.Mark()};
    }
  }
  fail_at(location(map_.file, map_.node), join_path(map_.path, key), "missing required key");
}

YamlValue MapReader::required(const std::string& key) {
  taken_.push_back(key);
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  return child(key);
}

YamlValue MapReader::optional(const std::string& key) { return required(key); }

void MapReader::finish() const {
  // The accepted keys: those read, then those asked about (optional keys absent here).
  std::vector<std::string> accepted = taken_;
  for (const std::string& k : known_) {
    if (std::find(accepted.begin(), accepted.end(), k) == accepted.end()) accepted.push_back(k);
  }
  for (const auto& entry : map_.node) {
    const std::string& name = entry.first.Scalar();
    if (std::find(taken_.begin(), taken_.end(), name) != taken_.end()) continue;
    std::string list;
    std::string suggestion;  // the closest accepted key, or one the name is a prefix of ("roll")
    std::size_t best = kTypoDistance + 1;
    for (const std::string& k : accepted) {
      list += (list.empty() ? "" : ", ") + k;
      const std::size_t d = k.rfind(name + "_", 0) == 0 ? 1 : edit_distance(name, k);
      if (d < best) {
        best = d;
        suggestion = k;
      }
    }
    const std::string hint =
        suggestion.empty() ? "" : fmt::format("did you mean '{}'? ", suggestion);
    fail_at(location(map_.file, entry.first), join_path(map_.path, excerpt(name)),
            fmt::format("unknown key ({}expected one of: {})", hint, list));
  }
}

namespace {

// Counts documents without building nodes and remembers where the second one starts.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark second_start = YAML::Mark::null_mark();

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_start = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

}  // namespace

YamlValue parse_yaml_text(std::string_view text, const std::string& file,
                          const std::string& key_prefix) {
  check_input_text(text, file, key_prefix);
  const std::string document = key_prefix.empty() ? "(document)" : key_prefix;
  const std::string shown = printable(file);
  auto where = [&](const YAML::Mark& mark) {
    return mark.is_null() ? shown + ": "
                          : fmt::format("{}:{}:{}: ", shown, mark.line + 1, mark.column + 1);
  };
  const std::string owned(text);
  YAML::Node root;
  try {
    // First pass, events only: at most two documents. Not YAML::LoadAll: on a token no document
    // can start with (a stray ',' at top level) yaml-cpp 0.7 makes an empty document without
    // consuming it, so LoadAll loops forever, allocating (found by fuzzing,
    // fuzz/corpus/hang_loadall_stray_comma.yaml).
    DocumentCounter counter;
    {
      std::istringstream stream(owned);
      YAML::Parser parser(stream);
      for (int i = 0; i < 2 && parser.HandleNextDocument(counter); ++i) {
      }
    }
    if (counter.documents == 0) {
      throw InputError(fmt::format("{}: file is empty (no YAML document)", shown));
    }
    if (counter.documents > 1) {
      const YAML::Mark& m = counter.second_start;
      const bool marker = owned.compare(static_cast<std::size_t>(m.pos), 3, "---") == 0;
      fail_at(where(m), document,
              marker ? std::string("a second YAML document starts here; a tiltsim file holds "
                                   "exactly one")
                     : fmt::format("unexpected '{}' after the end of the document",
                                   excerpt(owned.substr(static_cast<std::size_t>(m.pos), 1))));
    }
    // Second pass: the nodes, with their positions.
    root = YAML::Load(owned);
  } catch (const YAML::DeepRecursion& e) {
    // yaml-cpp 0.7's DepthGuard; its own message says "bad file".
    throw InputError(
        fmt::format("{}{}: malformed YAML: nested too deeply (yaml-cpp stops at {} levels)",
                    where(e.mark), document, kMaxNestingDepth));
  } catch (const YAML::Exception& e) {
    throw InputError(
        fmt::format("{}{}: malformed YAML: {}", where(e.mark), document, printable(e.msg)));
  }
  return {root, file, key_prefix};
}

YamlValue load_yaml_file(const std::string& path, const std::string& key_prefix) {
  return parse_yaml_text(read_input_file(path), path, key_prefix);
}

}  // namespace tiltsim
