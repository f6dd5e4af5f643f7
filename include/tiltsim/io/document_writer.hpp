// The one emitter of tiltsim's structured output (the `tiltsim trim` report, the `run --summary`
// record): an ordered document of keys to null, booleans, numbers, number lists, strings and
// nested maps, written as YAML, JSON or aligned plain text. Numbers are written in shortest
// round-trip form (fmt's "{}", -0 as 0), as in the CSV files, and a non-finite number as null;
// strings are double-quoted with json_string, so every YAML value is also its JSON value (JSON
// value syntax is YAML flow syntax).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tiltsim/core/enum_names.hpp"

namespace tiltsim {

enum class DocumentFormat { kYaml, kJson, kText };

inline constexpr EnumNames<DocumentFormat, 3> kDocumentFormatNames = {{
    {DocumentFormat::kYaml, "yaml"},
    {DocumentFormat::kJson, "json"},
    {DocumentFormat::kText, "text"},
}};
static_assert(lists_each_enumerator_in_order(kDocumentFormatNames));

constexpr std::optional<DocumentFormat> document_format_from_name(std::string_view name) {
  return enum_from_name(kDocumentFormatNames, name);
}

struct DocumentField;
using Document = std::vector<DocumentField>;  // a map: its fields in order

struct DocumentValue {
  enum class Kind { kNull, kBool, kNumber, kNumbers, kText, kMap };
  Kind kind = Kind::kNull;
  bool flag = false;            // kBool
  double number = 0.0;          // kNumber
  std::vector<double> numbers;  // kNumbers, written as a flow list "[1, 2]"
  std::string text;             // kText
  Document map;                 // kMap

  static DocumentValue null() { return {}; }
  static DocumentValue boolean(bool b);
  static DocumentValue of(double x);
  static DocumentValue of(std::vector<double> xs);
  static DocumentValue of(std::string s);
  static DocumentValue of(Document m);
};

struct DocumentField {
  std::string key;
  DocumentValue value;
  std::string comment;  // e.g. the unit: a YAML "  # comment", after the value in text; not in JSON
};

// The document, ending in a newline. YAML and text nest maps by two spaces; JSON is indented by
// two spaces per level, one field a line.
std::string render_document(const Document& document, DocumentFormat format);

// A value other than a map as plain text writes it: strings unquoted, null and non-finite numbers
// "null", booleans "true" / "false".
std::string scalar_text(const DocumentValue& value);

// `s` as a double-quoted string, valid in both JSON and YAML (control characters escaped).
std::string json_string(std::string_view s);

}  // namespace tiltsim
