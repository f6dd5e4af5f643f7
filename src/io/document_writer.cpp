#include "tiltsim/io/document_writer.hpp"

#include <fmt/format.h>

#include <cmath>

#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {
namespace {

// Shortest round-trip; + 0.0 turns -0 into 0, as the CSV writer does.
std::string number(double x) { return std::isfinite(x) ? fmt::format("{}", x + 0.0) : "null"; }

std::string numbers(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i > 0 ? ", " : "") + number(xs[i]);
  return out + "]";
}

std::string scalar(const DocumentValue& v, bool quote_text) {
  switch (v.kind) {
    case DocumentValue::Kind::kNull:
      return "null";
    case DocumentValue::Kind::kBool:
      return v.flag ? "true" : "false";
    case DocumentValue::Kind::kNumber:
      return number(v.number);
    case DocumentValue::Kind::kNumbers:
      return numbers(v.numbers);
    case DocumentValue::Kind::kText:
      return quote_text ? json_string(v.text) : v.text;
    case DocumentValue::Kind::kMap:
      return "";  // written by the format's own nesting
  }
  unreachable();
}

std::string spaces(int count) { return std::string(static_cast<std::size_t>(count), ' '); }

void yaml(const Document& map, int indent, std::string& out) {
  for (const DocumentField& f : map) {
    out += spaces(indent) + f.key + ":";
    const bool nested = f.value.kind == DocumentValue::Kind::kMap;
    if (!nested) out += " " + scalar(f.value, true);
    if (!f.comment.empty()) out += "  # " + f.comment;
    out += "\n";
    if (nested) yaml(f.value.map, indent + 2, out);
  }
}

void json(const Document& map, int indent, std::string& out) {
  out += "{\n";
  for (std::size_t i = 0; i < map.size(); ++i) {
    const DocumentField& f = map[i];
    out += spaces(indent + 2) + json_string(f.key) + ": ";
    if (f.value.kind == DocumentValue::Kind::kMap) {
      json(f.value.map, indent + 2, out);
    } else {
      out += scalar(f.value, true);
    }
    out += i + 1 < map.size() ? ",\n" : "\n";
  }
  out += spaces(indent) + "}";
}

void text(const Document& map, int indent, std::string& out) {
  for (const DocumentField& f : map) {
    const std::string key = spaces(indent) + f.key;
    if (f.value.kind == DocumentValue::Kind::kMap) {
      out += key + (f.comment.empty() ? "" : " (" + f.comment + ")") + "\n";
      text(f.value.map, indent + 2, out);
      continue;
    }
    out += fmt::format("{:<26} {}{}\n", key, scalar(f.value, false),
                       f.comment.empty() ? "" : " " + f.comment);
  }
}

}  // namespace

DocumentValue DocumentValue::boolean(bool b) {
  DocumentValue v;
  v.kind = Kind::kBool;
  v.flag = b;
  return v;
}

DocumentValue DocumentValue::of(double x) {
  DocumentValue v;
  v.kind = Kind::kNumber;
  v.number = x;
  return v;
}

DocumentValue DocumentValue::of(std::vector<double> xs) {
  DocumentValue v;
  v.kind = Kind::kNumbers;
  v.numbers = std::move(xs);
  return v;
}

DocumentValue DocumentValue::of(std::string s) {
  DocumentValue v;
  v.kind = Kind::kText;
  v.text = std::move(s);
  return v;
}

DocumentValue DocumentValue::of(Document m) {
  DocumentValue v;
  v.kind = Kind::kMap;
  v.map = std::move(m);
  return v;
}

std::string render_document(const Document& document, DocumentFormat format) {
  std::string out;
  switch (format) {
    case DocumentFormat::kYaml:
      yaml(document, 0, out);
      return out;
    case DocumentFormat::kJson:
      json(document, 0, out);
      return out + "\n";
    case DocumentFormat::kText:
      text(document, 0, out);
      return out;
  }
  unreachable();
}

std::string scalar_text(const DocumentValue& value) { return scalar(value, false); }

std::string json_string(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') {
      out += "\\\"";
    } else if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += fmt::format("\\u{:04x}", static_cast<int>(c));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

}  // namespace tiltsim
