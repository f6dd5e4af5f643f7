#include "config/scenario_document.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"
#include "tiltsim/io/input_file.hpp"

namespace tiltsim {
namespace {

// Flow style for short leaves (sequences of scalars, maps inside sequences whose values are all
// scalars or flow sequences), block style elsewhere: reads like the shipped scenario files.
bool is_flat(const YAML::Node& node) {
  if (node.IsScalar() || node.IsNull()) return true;
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) {
      if (!item.IsScalar()) return false;
    }
    return true;
  }
  return false;
}

void set_styles(YAML::Node node, bool inside_sequence) {
  if (node.IsSequence()) {
    node.SetStyle(is_flat(node) ? YAML::EmitterStyle::Flow : YAML::EmitterStyle::Block);
    for (YAML::Node item : node) set_styles(item, true);
  } else if (node.IsMap()) {
    bool flat = true;
    for (const auto& entry : node) flat = flat && is_flat(entry.second);
    node.SetStyle(inside_sequence && flat ? YAML::EmitterStyle::Flow : YAML::EmitterStyle::Block);
    for (auto entry : node) set_styles(entry.second, false);
  }
}

}  // namespace

ScenarioDocument load_scenario_document(const std::string& path) {
  ScenarioDocument doc;
  doc.root = load_yaml_file(path, "");
  return doc;
}

bool is_includable_section(const std::string& key) { return key == "vehicle" || key == "gains"; }

YamlValue load_section(const YamlValue& value, const std::string& including_file) {
  if (!value.is_scalar()) return value;
  const std::filesystem::path relative = value.as_string();
  const std::filesystem::path base = std::filesystem::path(including_file).parent_path();
  const std::string resolved = (relative.is_absolute() ? relative : base / relative).string();
  try {
    return load_yaml_file(resolved, value.path);
  } catch (const InputFileError& e) {
    // Locate the failure at the reference when the file itself could not be read (or is too
    // large); a malformed file keeps its own position.
    value.fail(
        fmt::format("'{}': {}{}", resolved, e.unreadable() ? "cannot read: " : "", e.reason()));
  } catch (const InputError& e) {
    // An empty file has no position of its own either.
    const std::string what = e.what();
    const std::string empty = printable(resolved) + ": file is empty";
    if (what.rfind(empty, 0) == 0) {
      value.fail(fmt::format("'{}': {}", resolved, what.substr(empty.size() - 13)));
    }
    throw;
  }
}

std::optional<YamlValue> document_section(const ScenarioDocument& doc, const std::string& key) {
  if (key == "vehicle" && doc.vehicle) return doc.vehicle;
  if (key == "gains" && doc.gains) return doc.gains;
  if (!doc.root.node.IsMap()) return std::nullopt;
  for (const auto& entry : doc.root.node) {
    if (entry.first.IsScalar() && entry.first.Scalar() == key) {
      return load_section(YamlValue{entry.second, doc.root.file, key}, doc.root.file);
    }
  }
  return std::nullopt;
}

std::string effective_config_yaml(const ScenarioDocument& doc,
                                  const std::vector<std::string>& header_comment) {
  YAML::Node root = YAML::Clone(doc.root.node);
  if (root.IsMap()) {
    for (const char* key : {"vehicle", "gains"}) {
      if (const std::optional<YamlValue> section = document_section(doc, key)) {
        root[key] = YAML::Clone(section->node);
      }
    }
  }
  set_styles(root, false);
  YAML::Emitter out;
  out.SetIndent(2);
  out << root;
  if (!out.good())
    throw InputError(
        fmt::format("{}: cannot write as YAML: {}", doc.root.file, out.GetLastError()));
  std::string text;
  // Escaped (core/printable.hpp): a newline in a --set value or a file name cannot end the
  // comment, so the dump always replays.
  for (const std::string& line : header_comment) text += "# " + printable(line) + "\n";
  text += out.c_str();
  text += "\n";
  return text;
}

}  // namespace tiltsim
