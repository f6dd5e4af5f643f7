#include <fmt/format.h>

#include <cctype>
#include <optional>

#include "config/applied_overrides.hpp"
#include "config/scenario_document.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {
namespace {

// One step of a key path: a map key or a sequence index.
struct PathStep {
  std::string key;  // empty for an index
  std::size_t index = 0;
  bool is_index() const { return key.empty(); }
};

// The message escapes what it quotes (core/printable.hpp): an argument may hold any byte.
[[noreturn]] void fail(const Override& o, const std::string& path, const std::string& problem) {
  throw InputError(
      printable(fmt::format("{}: {}{}", o.argument, path.empty() ? "" : path + ": ", problem)));
}

bool is_key_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// "a.b[1].c" -> a, b, [1], c. Keys are letters, digits and '_'.
std::vector<PathStep> parse_key_path(const Override& o) {
  const std::string& s = o.key_path;
  std::vector<PathStep> steps;
  std::size_t i = 0;
  const auto bad = [&](const std::string& why) {
    fail(o, "", fmt::format("bad key path '{}': {}", s, why));
  };
  while (true) {
    const std::size_t start = i;
    while (i < s.size() && is_key_char(s[i])) ++i;
    if (i == start) bad(fmt::format("expected a key at position {}", start + 1));
    steps.push_back({s.substr(start, i - start), 0});
    while (i < s.size() && s[i] == '[') {
      const std::size_t digits = ++i;
      while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i])) != 0) ++i;
      if (i == digits || i >= s.size() || s[i] != ']') bad("expected [N] with a whole number N");
      if (i - digits > 9) bad("index too large");
      steps.push_back({"", std::stoul(s.substr(digits, i - digits))});
      ++i;
    }
    if (i == s.size()) break;
    if (s[i] != '.') bad(fmt::format("unexpected '{}' at position {}", s[i], i + 1));
    ++i;
  }
  return steps;
}

std::string child_path(const std::string& parent, const PathStep& step) {
  if (step.is_index()) return fmt::format("{}[{}]", parent, step.index);
  return parent.empty() ? step.key : parent + "." + step.key;
}

std::string kind_of(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Scalar:
      return fmt::format("the value '{}'", printable(node.Scalar()));
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return "empty";
  }
  unreachable();
}

bool has_key(const YAML::Node& map, const std::string& key) {
  for (const auto& entry : map) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) return true;
  }
  return false;
}

// A value is one line of YAML flow text: a control character (a newline above all, which could
// start a second document with "---" that yaml-cpp would silently drop) or invalid UTF-8 is
// refused before parsing, so what is applied is exactly what the argument shows.
YAML::Node parse_value(const Override& o) {
  if (printable(o.value) != o.value) {
    fail(o, "",
         fmt::format("the value holds a control character or invalid UTF-8 ('{}'): a value is one "
                     "line of YAML flow text",
                     printable(o.value)));
  }
  try {
    return YAML::Load(o.value);
  } catch (const YAML::Exception& e) {
    fail(o, "", fmt::format("malformed value '{}': {}", o.value, e.msg));
  }
}

// Sets `value` at `steps[first..]` below `target` (whose own key path is `at`). Returns the
// topmost map it had to create, if any.
std::optional<std::string> set_at(const Override& o, YAML::Node target, std::string at,
                                  const std::vector<PathStep>& steps, std::size_t first,
                                  const YAML::Node& value) {
  std::optional<std::string> created;
  YAML::Node cur;
  cur.reset(target);  // reset() rebinds the handle; assignment would overwrite the node
  for (std::size_t i = first; i < steps.size(); ++i) {
    const PathStep& step = steps[i];
    const bool last = i + 1 == steps.size();
    const std::string path = child_path(at, step);
    YAML::Node next;
    if (step.is_index()) {
      if (!cur.IsSequence())
        fail(o, at, fmt::format("is {}, not a sequence (cannot set {})", kind_of(cur), path));
      const std::size_t size = cur.size();
      if (last && step.index == size) {
        cur.push_back(value);
        if (!created) created = path;
        return created;
      }
      if (step.index >= size) {
        fail(o, at,
             fmt::format("has {} entries, so index {} is out of range (indices 0..{}; {} appends)",
                         size, step.index, size == 0 ? 0 : size - 1, size));
      }
      if (last) {
        cur[step.index] = value;
        return created;
      }
      next.reset(cur[step.index]);
    } else {
      if (cur.IsNull()) cur = YAML::Node(YAML::NodeType::Map);  // `initial:` left empty
      if (!cur.IsMap())
        fail(o, at, fmt::format("is {}, not a map (cannot set {})", kind_of(cur), path));
      const bool exists = has_key(cur, step.key);
      if (last) {
        cur[step.key] = value;
        if (!exists && !created) created = path;
        return created;
      }
      if (!exists) {
        cur[step.key] = YAML::Node(YAML::NodeType::Map);
        if (!created) created = path;
      }
      next.reset(cur[step.key]);
    }
    cur.reset(next);
    at = path;
  }
  return created;
}

std::string canonical_path(const std::vector<PathStep>& steps) {
  std::string path;
  for (const PathStep& step : steps) path = child_path(path, step);
  return path;
}

std::optional<YamlValue>& section_cache(ScenarioDocument& doc, const std::string& key) {
  return key == "vehicle" ? doc.vehicle : doc.gains;
}

AppliedOverride apply_one(ScenarioDocument& doc, const Override& o) {
  const std::vector<PathStep> steps = parse_key_path(o);
  const YAML::Node value = parse_value(o);
  if (!doc.root.node.IsMap())
    fail(o, "", fmt::format("{}: the scenario is not a map", doc.root.file));

  AppliedOverride applied{o, canonical_path(steps), true};
  const std::string& head = steps.front().key;
  std::optional<std::string> created;
  if (is_includable_section(head) && steps.size() > 1) {
    // vehicle.* / gains.*: edit the section's own tree (the file it names, or the inline map).
    std::optional<YamlValue>& cache = section_cache(doc, head);
    if (!cache) cache = document_section(doc, head);
    if (!cache) {
      doc.root.node[head] = YAML::Node(YAML::NodeType::Map);
      cache = YamlValue{doc.root.node[head], doc.root.file, head};
      created = head;
    }
    const std::optional<std::string> below = set_at(o, cache->node, head, steps, 1, value);
    if (!created) created = below;
  } else {
    created = set_at(o, doc.root.node, "", steps, 0, value);
    if (is_includable_section(head) && steps.size() == 1) {
      section_cache(doc, head).reset();               // replaced: resolve the new value when read
      applied.blame_descendants = !value.IsScalar();  // a file's own errors stay located in it
    }
  }
  if (created) applied.blame_path = *created;
  return applied;
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.size() >= prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

bool blames(const AppliedOverride& a, const std::string& path) {
  if (path == a.blame_path) return true;
  return a.blame_descendants &&
         (starts_with(path, a.blame_path + ".") || starts_with(path, a.blame_path + "["));
}

std::string section_of(const std::string& path) { return path.substr(0, path.find_first_of(".[")); }

bool is_inside(const std::string& path, const std::string& ancestor) {
  return starts_with(path, ancestor + ".") || starts_with(path, ancestor + "[");
}

// One meaning for the order of overrides: each applies to the tree the earlier ones left, so a
// later value for the same key wins; a later value for a whole subtree (--set vehicle=FILE) after
// an earlier key inside it (--set vehicle.mass=0.5) would silently drop that key, and is refused.
void check_order(const std::vector<Override>& overrides) {
  std::vector<std::string> paths;
  for (const Override& o : overrides) {
    const std::string path = canonical_path(parse_key_path(o));
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (is_inside(paths[i], path)) {
        fail(o, path,
             fmt::format("would replace all of {}, inside which the earlier {} set {}: give the "
                         "whole {} first and the keys inside it after",
                         path, overrides[i].argument, paths[i], path));
      }
    }
    paths.push_back(path);
  }
}

}  // namespace

Override parse_set_argument(const std::string& text) {
  const std::string argument = "--set " + text;
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError(
        fmt::format("{}: expected KEY=VALUE (e.g. --set sim.dt=0.002)", printable(argument)));
  }
  return Override{argument, text.substr(0, eq), text.substr(eq + 1)};
}

void apply_overrides(ScenarioDocument& doc, const std::vector<Override>& overrides) {
  check_order(overrides);
  for (const Override& o : overrides) doc.overrides.push_back(apply_one(doc, o));
}

KeyPathError attribute_error(const KeyPathError& error,
                             const std::vector<AppliedOverride>& applied) {
  for (auto it = applied.rbegin(); it != applied.rend(); ++it) {
    if (blames(*it, error.key_path())) {
      return KeyPathError(it->override.argument + ": ", error.key_path(), error.problem());
    }
  }
  std::string related;
  const std::string section = section_of(error.key_path());
  for (const AppliedOverride& a : applied) {
    if (!section.empty() && section_of(a.override.key_path) == section) {
      related += (related.empty() ? "" : ", ") + a.override.argument;
    }
  }
  if (related.empty()) return error;
  return KeyPathError(error.where(), error.key_path(),
                      fmt::format("{} (with {})", error.problem(), related));
}

}  // namespace tiltsim
