#include "trim_command.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "help_text.hpp"
#include "tiltsim/config/loader.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/core/error.hpp"
#include "tiltsim/io/document_writer.hpp"
#include "tiltsim/trim/independent_trim.hpp"
#include "tiltsim/trim/trim.hpp"

namespace tiltsim::cli {
namespace {

// An attitude angle from the command line: finite and, for roll and pitch, inside (-90, 90) deg.
double attitude_angle(const char* option, double value_deg, bool bounded) {
  if (!std::isfinite(value_deg) || (bounded && !(std::abs(value_deg) < kAttitudeDomainDeg))) {
    throw InputError(fmt::format("{}: must lie in {} (got {})", option,
                                 bounded ? fmt::format("(-{0}, {0}) degrees", kAttitudeDomainDeg)
                                         : std::string("the finite numbers"),
                                 value_deg));
  }
  return deg_to_rad(value_deg);
}

std::vector<double> values(const RotorVector& v) { return {v[0], v[1], v[2], v[3]}; }
std::vector<double> values(const Eigen::Vector3d& v) { return {v[0], v[1], v[2]}; }
std::vector<double> degrees(const RotorVector& rad) {
  return {rad_to_deg(rad[0]), rad_to_deg(rad[1]), rad_to_deg(rad[2]), rad_to_deg(rad[3])};
}
// A computed attitude [deg] on the ray from level hover to the request: roll and pitch scaled
// there, the yaw the one given (`yaw_deg`, not its round trip through radians).
std::vector<double> degrees(const EulerAngles& e, double yaw_deg) {
  return {rad_to_deg(e.roll), rad_to_deg(e.pitch), yaw_deg};
}

// The actuators and residual of a trim (or of the theorems' operating point).
Document actuator_fields(const Trim& t) {
  return {
      {"rotor_speeds", DocumentValue::of(values(t.actuators.rotor_speeds)), "rad/s, w1..w4"},
      {"tilt_deg", DocumentValue::of(degrees(t.actuators.tilts)), "theta1..theta4"},
      {"residual_force", DocumentValue::of(values(t.residual_force_W)),
       "N, R_WB f_B - m g e_z (W)"},
      {"residual_torque", DocumentValue::of(values(t.residual_torque_B)), "N m, tau_B (B)"},
      {"relative_residual", DocumentValue::of(t.relative_residual),
       "max(|force| / (m g), |torque| / (m g l))"},
  };
}

DocumentValue theorem_report(const Vehicle& vehicle, const Trim& trim) {
  const EulerAngles& a = trim.attitude;
  // Theorem 1 covers pure roll, Theorem 2 pure pitch (and both level hover).
  if (a.roll != 0.0 && a.pitch != 0.0) return DocumentValue::null();
  const Trim theorem = evaluate_trim(vehicle, a, theorem_hover(vehicle, a));
  const RotorVector speed_difference = trim.actuators.rotor_speeds - theorem.actuators.rotor_speeds;
  const RotorVector tilt_difference = trim.actuators.tilts - theorem.actuators.tilts;
  Document difference;
  difference.push_back({"rotor_speeds", DocumentValue::of(values(speed_difference)), "rad/s"});
  difference.push_back({"tilt_deg", DocumentValue::of(degrees(tilt_difference)), "deg"});
  Document fields = actuator_fields(theorem);
  fields.push_back({"difference", DocumentValue::of(std::move(difference)), "trim - theorem"});
  return DocumentValue::of(std::move(fields));
}

std::string note(const Vehicle& vehicle, const Trim& trim, TiltCoupling coupling) {
  std::vector<std::string> notes;
  if (coupling == TiltCoupling::kIndependent) {
    notes.push_back(
        "independent tilts: the equilibria form a plane (eight inputs, six equations); this is "
        "its admissible point nearest the minimum-norm one (docs/control.md, Allocation)");
  } else if (!trim.unique) {
    notes.push_back(
        "Km = 0: the thrust split between the pairs 1-3 and 2-4 is free (a one-parameter family "
        "of trims); this is its member with four equal rotor speeds, the theorems'");
  }
  if (trim.attitude.roll != 0.0 && trim.attitude.pitch != 0.0) {
    notes.push_back("Theorems 1-2 cover pure roll or pure pitch only: no theorem prediction");
  } else if (vehicle.torque_coefficient > 0.0) {
    notes.push_back(
        "Km > 0: the theorems balance forces only; their equal speeds leave the torque shown in "
        "theorem.residual_torque, which the trim balances");
  }
  std::string out;
  for (const std::string& n : notes) out += (out.empty() ? "" : "; ") + n;
  return out;
}

std::vector<std::string> coupling_names() {
  std::vector<std::string> names;
  for (const auto& entry : kTiltCouplingNames) names.emplace_back(entry.name);
  return names;
}

std::vector<std::string> format_names() {
  std::vector<std::string> names;
  for (const auto& entry : kDocumentFormatNames) names.emplace_back(entry.name);
  return names;
}

}  // namespace

CLI::App* add_trim_subcommand(CLI::App& app, TrimOptions& options) {
  CLI::App* cmd =
      app.add_subcommand("trim", "Solve the rotor speeds and pair tilts that hold an attitude");
  cmd->add_option("vehicle", options.vehicle_path, "Vehicle YAML file")->required();
  cmd->add_option("--roll-deg", options.roll_deg, "Roll [deg], in (-90, 90)")->required();
  cmd->add_option("--pitch-deg", options.pitch_deg, "Pitch [deg], in (-90, 90)")->required();
  cmd->add_option("--yaw-deg", options.yaw_deg, "Yaw [deg] (does not change the trim)");
  cmd->add_option("--format", options.format, "Output: yaml | json | text")
      ->check(CLI::IsMember(format_names()));
  cmd->add_option("--tilts", options.tilts,
                  "paired: theta3 = -theta1, theta4 = -theta2 (default) | independent: four tilts")
      ->check(CLI::IsMember(coupling_names()));
  cmd->footer(help_footer({
      {"Exit status",
       {
           "0  the exact tilted hover (zero force and torque) at that attitude, with its residual",
           "1  there is none: it says why (no equilibrium, or the limit that binds) and which",
           "   attitude nearest to the request can be held",
           "2  bad input",
       }},
      examples({"tiltsim trim configs/vehicle.yaml --roll-deg 0 --pitch-deg 18",
                "tiltsim trim configs/vehicle.yaml --roll-deg 10 --pitch-deg 12 --format json",
                "tiltsim trim configs/vehicle_actuated.yaml --roll-deg 0 --pitch-deg 30 --tilts "
                "independent"}),
  }));
  return cmd;
}

ExitCode trim_command(const TrimOptions& options) {
  const Vehicle vehicle = load_vehicle(options.vehicle_path);
  EulerAngles attitude;
  attitude.roll = attitude_angle("--roll-deg", options.roll_deg, true);
  attitude.pitch = attitude_angle("--pitch-deg", options.pitch_deg, true);
  attitude.yaw = attitude_angle("--yaw-deg", options.yaw_deg, false);
  const std::optional<DocumentFormat> format = document_format_from_name(options.format);
  if (!format) throw InputError(fmt::format("--format: unknown format '{}'", options.format));

  const std::optional<TiltCoupling> coupling = tilt_coupling_from_name(options.tilts);
  if (!coupling) throw InputError(fmt::format("--tilts: unknown coupling '{}'", options.tilts));

  const TrimResult result =
      solve_trim(vehicle, attitude, trim_limits(vehicle), TrimSearch{}, *coupling);
  Document doc = {
      {"vehicle", DocumentValue::of(options.vehicle_path), ""},
      // The degrees given, not their round trip through radians (15 would read 14.999999999999998).
      {"attitude_deg",
       DocumentValue::of(std::vector<double>{options.roll_deg, options.pitch_deg, options.yaw_deg}),
       "roll, pitch, yaw"},
      {"feasible", DocumentValue::boolean(result.trim.has_value()), ""},
  };
  if (result.trim) {
    const Trim& trim = *result.trim;
    doc.push_back({"unique", DocumentValue::boolean(trim.unique), ""});
    for (DocumentField& f : actuator_fields(trim)) doc.push_back(std::move(f));
    doc.push_back({"theorem", theorem_report(vehicle, trim), "Theorems 1-2: Eq. (14), (21)"});
    const std::string n = note(vehicle, trim, *coupling);
    if (!n.empty()) doc.push_back({"note", DocumentValue::of(n), ""});
    std::fputs(render_document(doc, *format).c_str(), stdout);
    return ExitCode::kOk;
  }

  const TrimInfeasible& why = *result.infeasible;
  doc.push_back({"failure", DocumentValue::of(std::string(trim_failure_name(why.failure))), ""});
  doc.push_back({"reason", DocumentValue::of(why.reason), ""});
  std::string nearest_text;
  if (why.nearest) {
    Document nearest = {
        {"attitude_deg", DocumentValue::of(degrees(why.nearest->attitude, options.yaw_deg)),
         "roll, pitch, yaw"},
        {"binds_beyond", DocumentValue::of(why.nearest_reason), ""},
    };
    for (DocumentField& f : actuator_fields(*why.nearest)) nearest.push_back(std::move(f));
    doc.push_back({"nearest", DocumentValue::of(nearest),
                   "nearest attitude that can be held, on the ray from level hover"});
    nearest_text = fmt::format(
        "; the nearest attitude that can be held is roll {} deg, pitch {} deg",
        rad_to_deg(why.nearest->attitude.roll), rad_to_deg(why.nearest->attitude.pitch));
  } else {
    doc.push_back({"nearest", DocumentValue::null(), why.nearest_reason});
    nearest_text = "; " + why.nearest_reason;
  }
  std::fputs(render_document(doc, *format).c_str(), stdout);
  std::fprintf(stderr, "tiltsim: error: no trim at roll %s deg, pitch %s deg: %s%s\n",
               fmt::format("{}", options.roll_deg).c_str(),
               fmt::format("{}", options.pitch_deg).c_str(), why.reason.c_str(),
               nearest_text.c_str());
  return ExitCode::kFailure;
}

}  // namespace tiltsim::cli
