// Strict, located reading of YAML nodes (used by loader.cpp). Every error names
// "FILE:LINE:COL: key.path: what is wrong"; a missing key is reported at its parent's position.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "tiltsim/core/error.hpp"

namespace tiltsim {

// The InputError every YamlValue / MapReader failure throws, with its three parts kept apart so a
// caller can attribute it to something other than a file position (overrides.hpp does, for values
// that came from --set). what() is "<where><key_path>: <problem>".
class KeyPathError : public InputError {
 public:
  KeyPathError(std::string where, std::string key_path, std::string problem);
  const std::string& where() const { return where_; }        // "FILE:LINE:COL: " or "FILE: "
  const std::string& key_path() const { return key_path_; }  // "" for the whole document
  const std::string& problem() const { return problem_; }

 private:
  std::string where_;
  std::string key_path_;
  std::string problem_;
};

// A YAML node with where it came from.
struct YamlValue {
  YAML::Node node;
  std::string file;  // the file the node was read from
  std::string path;  // dotted key path, e.g. "reference.waypoints[2].t"
  // Where the value's key is: an empty value ("mass:") has yaml-cpp's position of the next token,
  // so errors about it are reported here instead.
  YAML::Mark key_mark = YAML::Mark::null_mark();

  [[noreturn]] void fail(std::string_view problem) const;

  double as_double() const;  // finite number
  long as_long() const;      // whole number
  bool as_bool() const;
  std::string as_string() const;  // a scalar
  Eigen::Vector3d as_vector3() const;
  Eigen::Vector4d as_vector4() const;
  std::vector<YamlValue> as_sequence() const;  // a non-empty sequence
  bool is_map() const { return node.IsMap(); }
  bool is_scalar() const { return node.IsScalar(); }
};

// Reads one map: each key is taken at most once; finish() rejects keys nobody asked for.
class MapReader {
 public:
  explicit MapReader(YamlValue map);  // fails unless the node is a map; rejects duplicate keys

  YamlValue required(const std::string& key);
  bool has(const std::string& key) const;      // also records `key` as accepted
  YamlValue optional(const std::string& key);  // call only when has(key)
  // Fails on the first key not taken, listing the accepted ones (taken or asked about by has())
  // and naming the likely intended one when the key is a typo (two edits or fewer).
  void finish() const;
  const YamlValue& self() const { return map_; }

 private:
  YamlValue child(const std::string& key) const;

  YamlValue map_;
  std::vector<std::string> taken_;          // keys read
  mutable std::vector<std::string> known_;  // keys asked about (read or not): the accepted ones
};

// yaml-cpp 0.7 stops at this nesting depth (DeepRecursion); a deeper document is reported as such.
constexpr int kMaxNestingDepth = 500;

// Parses `text` as the contents of `file` (a real or virtual path, used in messages): first the
// checks of input_guard.hpp, then exactly one YAML document. Fails with the parser's position on
// malformed YAML; `key_prefix` names the document in messages ("vehicle"; empty at top level).
YamlValue parse_yaml_text(std::string_view text, const std::string& file,
                          const std::string& key_prefix);

// Reads `path` (read_input_file) and parses it (parse_yaml_text).
YamlValue load_yaml_file(const std::string& path, const std::string& key_prefix);

// "FILE:LINE:COL: " for a node (1-based), or "FILE: " when the node has no position.
std::string location(const std::string& file, const YAML::Node& node);

}  // namespace tiltsim
