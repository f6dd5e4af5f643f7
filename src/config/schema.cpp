#include "tiltsim/config/schema.hpp"

#include <fmt/format.h>

#include <utility>
#include <vector>

#include "config/key_tables.hpp"
#include "tiltsim/core/unreachable.hpp"
#include "tiltsim/io/document_writer.hpp"

namespace tiltsim {
namespace {

using config::BoundKind;
using config::Bounds;
using config::KeySpec;
using config::Section;
using config::ValueKind;

// A JSON value: the document emitter (document_writer.hpp) has no lists of strings or of maps,
// so the schema has this small tree of its own; strings are escaped by json_string.
struct Json {
  enum class Kind { kObject, kArray, kLiteral };
  Kind kind = Kind::kObject;
  std::string literal;                               // kLiteral: JSON text (a string is quoted)
  std::vector<std::pair<std::string, Json>> fields;  // kObject, in order
  std::vector<Json> items;                           // kArray

  static Json text(std::string_view s) { return {Kind::kLiteral, json_string(s), {}, {}}; }
  static Json number(double x) { return {Kind::kLiteral, fmt::format("{}", x), {}, {}}; }
  static Json boolean(bool b) { return {Kind::kLiteral, b ? "true" : "false", {}, {}}; }
  static Json array() { return {Kind::kArray, {}, {}, {}}; }
  Json& set(std::string key, Json value) {
    fields.emplace_back(std::move(key), std::move(value));
    return *this;
  }
};

// Objects one field a line; an array of literals on one line.
void render(const Json& j, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  switch (j.kind) {
    case Json::Kind::kLiteral:
      out += j.literal;
      return;
    case Json::Kind::kArray: {
      bool flat = true;
      for (const Json& item : j.items) flat = flat && item.kind == Json::Kind::kLiteral;
      out += "[";
      for (std::size_t i = 0; i < j.items.size(); ++i) {
        out += i == 0 ? "" : ",";
        out += flat ? (i == 0 ? "" : " ") : "\n" + pad;
        render(j.items[i], indent + 2, out);
      }
      if (!flat && !j.items.empty())
        out += "\n" + std::string(static_cast<std::size_t>(indent), ' ');
      out += "]";
      return;
    }
    case Json::Kind::kObject: {
      out += "{";
      for (std::size_t i = 0; i < j.fields.size(); ++i) {
        out += (i == 0 ? "\n" : ",\n") + pad + json_string(j.fields[i].first) + ": ";
        render(j.fields[i].second, indent + 2, out);
      }
      if (!j.fields.empty()) out += "\n" + std::string(static_cast<std::size_t>(indent), ' ');
      out += "}";
      return;
    }
  }
  unreachable();
}

Json names(config::Span<std::string_view> list) {
  Json a = Json::array();
  for (const std::string_view n : list) a.items.push_back(Json::text(n));
  return a;
}

void add_bounds(Json& j, const Bounds& b) {
  if (b.lower != BoundKind::kNone) {
    j.set(b.lower == BoundKind::kExclusive ? "exclusiveMinimum" : "minimum", Json::number(b.min));
  }
  if (b.upper != BoundKind::kNone) {
    j.set(b.upper == BoundKind::kExclusive ? "exclusiveMaximum" : "maximum", Json::number(b.max));
  }
}

// "[kg] Mass m." with what only tiltsim checks.
std::string describe(const KeySpec& spec) {
  std::string d = spec.unit.empty() ? "" : fmt::format("[{}] ", spec.unit);
  d += spec.description;
  if (spec.kind == ValueKind::kInterval) d += " Written [min, max]; min < max.";
  std::string later(spec.code_checks);
  if (spec.kind == ValueKind::kInterval) later = "min < max" + (later.empty() ? "" : "; " + later);
  if (!later.empty()) d += fmt::format(" (Checked by tiltsim, not by this schema: {})", later);
  return d;
}

Json object_schema(const Section& section, std::string_view description);

Json numbers_schema(const KeySpec& spec, int length) {
  Json item;
  item.set("type", Json::text("number"));
  add_bounds(item, spec.bounds);
  Json j;
  j.set("description", Json::text(describe(spec)));
  j.set("type", Json::text("array"));
  j.set("items", std::move(item));
  j.set("minItems", Json::number(length));
  j.set("maxItems", Json::number(length));
  return j;
}

Json key_schema(const KeySpec& spec) {
  Json j;
  switch (spec.kind) {
    case ValueKind::kNumber:
    case ValueKind::kWholeNumber:
      j.set("description", Json::text(describe(spec)));
      j.set("type", Json::text(spec.kind == ValueKind::kNumber ? "number" : "integer"));
      add_bounds(j, spec.bounds);
      return j;
    case ValueKind::kBoolean:
      j.set("description", Json::text(describe(spec)));
      j.set("type", Json::text("boolean"));
      return j;
    case ValueKind::kName:
      j.set("description", Json::text(describe(spec)));
      j.set("type", Json::text("string"));
      j.set("enum", names(spec.names));
      return j;
    case ValueKind::kVector:
      return numbers_schema(spec, spec.length);
    case ValueKind::kInterval:
      return numbers_schema(spec, 2);
    case ValueKind::kMap:
      return object_schema(*spec.section, describe(spec));
    case ValueKind::kMapList:
      j.set("description", Json::text(describe(spec)));
      j.set("type", Json::text("array"));
      j.set("minItems", Json::number(1));
      j.set("items", object_schema(*spec.section, spec.section->description));
      return j;
    case ValueKind::kFileOrMap: {
      Json path;
      path.set("description", Json::text(fmt::format("Path of a {} file, relative to this file.",
                                                     spec.section->title)));
      path.set("type", Json::text("string"));
      Json forms = Json::array();
      forms.items.push_back(std::move(path));
      forms.items.push_back(object_schema(*spec.section, spec.section->description));
      if (spec.other_section != nullptr) {
        forms.items.push_back(object_schema(*spec.other_section, spec.other_section->description));
      }
      j.set("description", Json::text(describe(spec) + " A file path, or the map inline."));
      j.set("oneOf", std::move(forms));
      return j;
    }
  }
  unreachable();
}

Json object_schema(const Section& section, std::string_view description) {
  Json properties;
  Json required = Json::array();
  for (const KeySpec& spec : section.keys) {
    properties.set(std::string(spec.key), key_schema(spec));
    if (spec.required) required.items.push_back(Json::text(spec.key));
  }
  Json j;
  j.set("description", Json::text(description));
  j.set("type", Json::text("object"));
  j.set("properties", std::move(properties));
  if (!required.items.empty()) j.set("required", std::move(required));
  j.set("additionalProperties", Json::boolean(false));
  if (!section.variants.empty()) {
    Json forms = Json::array();
    for (const config::Variant& v : section.variants) {
      Json form;
      form.set("description", Json::text(v.description));
      form.set("required", names(v.required));
      Json forbidden;
      for (const std::string_view key : v.forbidden) {
        forbidden.set(std::string(key), Json::boolean(false));
      }
      form.set("properties", std::move(forbidden));
      forms.items.push_back(std::move(form));
    }
    j.set("oneOf", std::move(forms));
  }
  return j;
}

const Section& section_of(ConfigKind kind) {
  switch (kind) {
    case ConfigKind::kScenario:
      return config::kScenarioSection;
    case ConfigKind::kVehicle:
      return config::kVehicleSection;
    case ConfigKind::kGains:
      return config::kGainsSection;
    case ConfigKind::kGainsFullPose:
      return config::kFullPoseGainsSection;
  }
  unreachable();
}

}  // namespace

std::string config_schema_json(ConfigKind kind) {
  const Section& section = section_of(kind);
  Json top = object_schema(
      section, fmt::format("{} Generated by `tiltsim schema {}` from the key tables of tiltsim's "
                           "loader; tiltsim also checks that every number is finite, and the "
                           "checks named in the descriptions.",
                           section.description, config_kind_name(kind)));
  Json head;
  head.set("$schema", Json::text("https://json-schema.org/draft/2020-12/schema"));
  head.set("title", Json::text(fmt::format("tiltsim {} file", config_kind_name(kind))));
  for (auto& field : top.fields) head.fields.push_back(std::move(field));
  std::string out;
  render(head, 0, out);
  return out + "\n";
}

}  // namespace tiltsim
