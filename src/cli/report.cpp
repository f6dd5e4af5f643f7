#include "report.hpp"

#include "tiltsim/io/run_summary.hpp"

#include <fmt/format.h>

#include <iterator>

namespace tiltsim::cli {
namespace {

// Shortest round-trip; + 0.0 turns -0 into 0, as the CSV writer does.
std::string number(double x) { return fmt::format("{}", x + 0.0); }

std::string numbers(const std::vector<double>& xs) {
  std::string out = "[";
  for (std::size_t i = 0; i < xs.size(); ++i) out += (i > 0 ? ", " : "") + number(xs[i]);
  return out + "]";
}


std::string scalar(const ReportValue& v, bool quote_text) {
  switch (v.kind) {
    case ReportValue::Kind::kNull:
      return "null";
    case ReportValue::Kind::kBool:
      return v.flag ? "true" : "false";
    case ReportValue::Kind::kNumber:
      return number(v.number);
    case ReportValue::Kind::kNumbers:
      return numbers(v.numbers);
    case ReportValue::Kind::kText:
      return quote_text ? json_string(v.text) : v.text;
    case ReportValue::Kind::kMap:
      break;
  }
  return "";
}

void yaml(const ReportMap& map, int indent, std::string& out) {
  for (const ReportField& f : map) {
    out += std::string(static_cast<std::size_t>(indent), ' ') + f.key + ":";
    if (f.value.kind == ReportValue::Kind::kMap) {
      if (!f.unit.empty()) out += "  # " + f.unit;
      out += "\n";
      yaml(f.value.map, indent + 2, out);
      continue;
    }
    out += " " + scalar(f.value, true);
    if (!f.unit.empty()) out += "  # " + f.unit;
    out += "\n";
  }
}

void json(const ReportMap& map, int indent, std::string& out) {
  out += "{\n";
  for (std::size_t i = 0; i < map.size(); ++i) {
    const ReportField& f = map[i];
    out += std::string(static_cast<std::size_t>(indent + 2), ' ') + json_string(f.key) + ": ";
    if (f.value.kind == ReportValue::Kind::kMap) {
      json(f.value.map, indent + 2, out);
    } else {
      out += scalar(f.value, true);
    }
    out += i + 1 < map.size() ? ",\n" : "\n";
  }
  out += std::string(static_cast<std::size_t>(indent), ' ') + "}";
}

void text(const ReportMap& map, int indent, std::string& out) {
  for (const ReportField& f : map) {
    const std::string key = std::string(static_cast<std::size_t>(indent), ' ') + f.key;
    if (f.value.kind == ReportValue::Kind::kMap) {
      out += key + (f.unit.empty() ? "" : " (" + f.unit + ")") + "\n";
      text(f.value.map, indent + 2, out);
      continue;
    }
    out += fmt::format("{:<26} {}{}\n", key, scalar(f.value, false),
                       f.unit.empty() ? "" : " " + f.unit);
  }
}

}  // namespace

std::optional<ReportFormat> report_format_from_name(std::string_view name) {
  if (name == "yaml") return ReportFormat::kYaml;
  if (name == "json") return ReportFormat::kJson;
  if (name == "text") return ReportFormat::kText;
  return std::nullopt;
}

ReportValue ReportValue::boolean(bool b) {
  ReportValue v;
  v.kind = Kind::kBool;
  v.flag = b;
  return v;
}

ReportValue ReportValue::of(double x) {
  ReportValue v;
  v.kind = Kind::kNumber;
  v.number = x;
  return v;
}

ReportValue ReportValue::of(std::vector<double> xs) {
  ReportValue v;
  v.kind = Kind::kNumbers;
  v.numbers = std::move(xs);
  return v;
}

ReportValue ReportValue::of(std::string s) {
  ReportValue v;
  v.kind = Kind::kText;
  v.text = std::move(s);
  return v;
}

ReportValue ReportValue::of(ReportMap m) {
  ReportValue v;
  v.kind = Kind::kMap;
  v.map = std::move(m);
  return v;
}

std::string render_report(const ReportMap& document, ReportFormat format) {
  std::string out;
  switch (format) {
    case ReportFormat::kJson:
      json(document, 0, out);
      out += "\n";
      break;
    case ReportFormat::kText:
      text(document, 0, out);
      break;
    case ReportFormat::kYaml:
    default:
      yaml(document, 0, out);
      break;
  }
  return out;
}

}  // namespace tiltsim::cli
