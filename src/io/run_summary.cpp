#include "tiltsim/io/run_summary.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "tiltsim/core/unreachable.hpp"

namespace tiltsim {
namespace {

// A figure; null when it is not finite (it does not apply, or was never reached).
DocumentField number(const char* name, double value) {
  if (!std::isfinite(value)) return {name, DocumentValue::null(), ""};
  return {name, DocumentValue::of(value), ""};
}

DocumentField optional_number(const char* name, std::optional<double> value) {
  return value ? number(name, *value) : DocumentField{name, DocumentValue::null(), ""};
}

DocumentField text(const char* name, std::string value) {
  return {name, DocumentValue::of(std::move(value)), ""};
}

DocumentField boolean(const char* name, bool value) {
  return {name, DocumentValue::boolean(value), ""};
}

DocumentField null(const char* name) { return {name, DocumentValue::null(), ""}; }

// The times of the scenario's faults, ascending, joined by ';' ("6" or "2;6.5"); null without.
DocumentField fault_times(std::vector<Fault> faults) {
  if (faults.empty()) return null("fault_times_s");
  std::stable_sort(faults.begin(), faults.end(),
                   [](const Fault& a, const Fault& b) { return a.t < b.t; });
  std::string joined;
  for (const Fault& f : faults) joined += (joined.empty() ? "" : ";") + fmt::format("{}", f.t);
  return text("fault_times_s", joined);
}

std::string csv_cell(const DocumentValue& v) {
  if (v.kind == DocumentValue::Kind::kNull) return "";
  const std::string cell = scalar_text(v);
  if (v.kind != DocumentValue::Kind::kText || cell.find_first_of(",\"\n\r") == std::string::npos) {
    return cell;
  }
  std::string out = "\"";
  for (const char c : cell) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

std::optional<SummaryFormat> summary_format_for_path(const std::string& path) {
  return enum_from_name(kSummaryFormatExtensions, std::filesystem::path(path).extension().string());
}

Document run_summary_fields(const Scenario& scenario, const RunResult& result, double wall_time,
                            const std::string& input_hash) {
  const RunMetrics& m = result.metrics;
  const bool tracking = m.has_reference;
  const auto tracked = [tracking](const char* name, double value) {
    return tracking ? number(name, value) : null(name);
  };
  Document f;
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
  f.push_back(input_hash.empty() ? null("input_hash") : text("input_hash", input_hash));
  f.push_back(fault_times(scenario.faults));
  f.push_back(tracked("final_position_error_m", m.final_position_error));
  f.push_back(tracked("rms_position_error_m", m.rms_position_error));
  f.push_back(tracked("max_position_error_m", m.max_position_error));
  f.push_back(tracked("max_position_error_t_s", m.max_position_error_t));
  f.push_back(tracked("max_roll_error_deg", rad_to_deg(m.max_attitude_error.roll)));
  f.push_back(tracked("max_pitch_error_deg", rad_to_deg(m.max_attitude_error.pitch)));
  f.push_back(tracked("max_yaw_error_deg", rad_to_deg(m.max_attitude_error.yaw)));
  // Closed loop, both laws: the largest rotation angle between the attitude and its reference.
  f.push_back(tracked("max_attitude_error_deg", rad_to_deg(m.max_attitude_angle_error)));
  // ... and its RMS over every state.
  f.push_back(tracked("rms_attitude_error_deg", rad_to_deg(m.rms_attitude_error)));
  f.push_back(tracked("settling_start_s", m.settling.t_start));
  f.push_back(tracked("settling_band_m", m.settling.band));
  f.push_back(tracking ? optional_number("settling_time_s", m.settling_time)
                       : null("settling_time_s"));
  f.push_back(number("max_wind_speed_m_s", result.max_wind_speed));  // 0 without wind
  f.push_back(number("max_rotor_speed_rad_s", m.max_rotor_speed));
  f.push_back(number("max_rotor_speed_t_s", m.max_rotor_speed_t));
  f.push_back(number("rotor_speed_min_rad_s", m.rotor_limits.min));
  f.push_back(number("rotor_speed_max_rad_s", m.rotor_limits.max));  // null: no upper limit
  // law full_pose only (null otherwise): the time the wrench allocation saturated.
  f.push_back(m.tracks_allocation
                  ? number("time_allocation_saturated_s", m.time_allocation_saturated)
                  : null("time_allocation_saturated_s"));
  f.push_back(number("time_at_rotor_limit_s", m.time_at_rotor_limit));
  // Why a run stopped: the sim.abort key, tilt_domain or non_finite (divergence.hpp).
  f.push_back(result.failure ? text("diverged_limit", result.failure->limit_key.empty()
                                                          ? std::string("non_finite")
                                                          : result.failure->limit_key)
                             : null("diverged_limit"));
  // The largest vertical speed at a ground contact (sim.ground); null: never in contact.
  f.push_back(optional_number("impact_speed_m_s", result.impact_speed));
  f.push_back(number("wall_time_s", wall_time));
  return f;
}

std::vector<std::string> run_summary_columns() {
  std::vector<std::string> names;
  for (const DocumentField& f : run_summary_fields(Scenario{}, RunResult{}, 0.0))
    names.push_back(f.key);
  return names;
}

std::string format_run_summary(const Document& fields, SummaryFormat format) {
  switch (format) {
    case SummaryFormat::kYaml:
      return render_document(fields, DocumentFormat::kYaml);
    case SummaryFormat::kJson:
      return render_document(fields, DocumentFormat::kJson);
    case SummaryFormat::kCsv: {
      std::string header, row;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        header += (i > 0 ? "," : "") + fields[i].key;
        row += (i > 0 ? "," : "") + csv_cell(fields[i].value);
      }
      return header + "\n" + row + "\n";
    }
  }
  unreachable();
}

}  // namespace tiltsim
