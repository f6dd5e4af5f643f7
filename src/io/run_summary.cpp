#include "tiltsim/io/run_summary.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

namespace tiltsim {
namespace {

SummaryField number(const char* name, double value) {
  if (!std::isfinite(value)) return {name, SummaryField::Kind::kNull, ""};
  return {name, SummaryField::Kind::kNumber, fmt::format("{}", value + 0.0)};
}

SummaryField optional_number(const char* name, std::optional<double> value) {
  return value ? number(name, *value) : SummaryField{name, SummaryField::Kind::kNull, ""};
}

SummaryField text(const char* name, std::string value) {
  return {name, SummaryField::Kind::kString, std::move(value)};
}

SummaryField boolean(const char* name, bool value) {
  return {name, SummaryField::Kind::kBool, value ? "true" : "false"};
}

SummaryField null(const char* name) { return {name, SummaryField::Kind::kNull, ""}; }


std::string csv_cell(const SummaryField& f) {
  if (f.kind == SummaryField::Kind::kNull) return "";
  if (f.kind != SummaryField::Kind::kString ||
      f.text.find_first_of(",\"\n\r") == std::string::npos) {
    return f.text;
  }
  std::string out = "\"";
  for (const char c : f.text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

// JSON value syntax is also valid YAML flow syntax.
std::string json_value(const SummaryField& f) {
  switch (f.kind) {
    case SummaryField::Kind::kNull:
      return "null";
    case SummaryField::Kind::kString:
      return json_string(f.text);
    default:
      return f.text;
  }
}

}  // namespace

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04x}", static_cast<int>(c));
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

std::optional<SummaryFormat> summary_format_for_path(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".yaml" || ext == ".yml") return SummaryFormat::kYaml;
  if (ext == ".json") return SummaryFormat::kJson;
  if (ext == ".csv") return SummaryFormat::kCsv;
  return std::nullopt;
}

std::vector<SummaryField> run_summary_fields(const Scenario& scenario, const RunResult& result,
                                             double wall_time) {
  const RunMetrics& m = result.metrics;
  const bool tracking = m.has_reference;
  const auto tracked = [tracking](const char* name, double value) {
    return tracking ? number(name, value) : null(name);
  };
  std::vector<SummaryField> f;
  f.push_back(text("scenario", scenario.name));
  f.push_back(text("control", tracking ? "closed_loop" : "open_loop"));
  f.push_back(text("integrator", std::string(integrator_name(scenario.sim.integrator))));
  f.push_back(number("dt_s", scenario.sim.dt));
  f.push_back(number("duration_s", scenario.sim.duration));
  f.push_back(number("steps", static_cast<double>(result.steps_completed)));
  f.push_back(number("t_end_s", result.t_end));
  f.push_back(boolean("diverged", result.failure.has_value()));
  f.push_back(result.failure ? number("diverged_t_s", result.failure->t) : null("diverged_t_s"));
  f.push_back(result.failure ? text("diverged_variable", result.failure->variable)
                             : null("diverged_variable"));
  f.push_back(tracked("final_position_error_m", m.final_position_error));
  f.push_back(tracked("rms_position_error_m", m.rms_position_error));
  f.push_back(tracked("max_position_error_m", m.max_position_error));
  f.push_back(tracked("max_position_error_t_s", m.max_position_error_t));
  f.push_back(tracked("max_roll_error_deg", rad_to_deg(m.max_attitude_error.roll)));
  f.push_back(tracked("max_pitch_error_deg", rad_to_deg(m.max_attitude_error.pitch)));
  f.push_back(tracked("max_yaw_error_deg", rad_to_deg(m.max_attitude_error.yaw)));
  f.push_back(tracked("settling_start_s", m.settling.t_start));
  f.push_back(tracked("settling_band_m", m.settling.band));
  f.push_back(tracking ? optional_number("settling_time_s", m.settling_time)
                       : null("settling_time_s"));
  f.push_back(number("max_rotor_speed_rad_s", m.max_rotor_speed));
  f.push_back(number("max_rotor_speed_t_s", m.max_rotor_speed_t));
  f.push_back(number("rotor_speed_min_rad_s", m.rotor_limits.min));
  f.push_back(number("rotor_speed_max_rad_s", m.rotor_limits.max));  // null: no upper limit
  f.push_back(number("time_at_rotor_limit_s", m.time_at_rotor_limit));
  f.push_back(number("wall_time_s", wall_time));
  return f;
}

std::vector<std::string> run_summary_columns() {
  std::vector<std::string> names;
  for (const SummaryField& f : run_summary_fields(Scenario{}, RunResult{}, 0.0))
    names.push_back(f.name);
  return names;
}

std::string format_run_summary(const std::vector<SummaryField>& fields, SummaryFormat format) {
  std::string out;
  switch (format) {
    case SummaryFormat::kYaml:
      for (const SummaryField& f : fields) out += fmt::format("{}: {}\n", f.name, json_value(f));
      break;
    case SummaryFormat::kJson:
      out = "{\n";
      for (std::size_t i = 0; i < fields.size(); ++i) {
        out += fmt::format("  {}: {}{}\n", json_string(fields[i].name), json_value(fields[i]),
                           i + 1 < fields.size() ? "," : "");
      }
      out += "}\n";
      break;
    case SummaryFormat::kCsv: {
      std::string header, row;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        header += (i > 0 ? "," : "") + fields[i].name;
        row += (i > 0 ? "," : "") + csv_cell(fields[i]);
      }
      out = header + "\n" + row + "\n";
      break;
    }
  }
  return out;
}

}  // namespace tiltsim
