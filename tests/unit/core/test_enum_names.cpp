// The {enumerator, name} tables (enum_names.hpp): every enum with names reads back what it writes,
// rejects other spellings, and lists its names in table order for error messages.
#include <catch2/catch.hpp>
#include <string>

#include "tiltsim/config/loader.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/core/enum_names.hpp"
#include "tiltsim/io/document_writer.hpp"
#include "tiltsim/io/run_summary.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/sim/integrators.hpp"
#include "tiltsim/trim/trim.hpp"

using namespace tiltsim;

namespace {

// Each entry reads back as its enumerator, and is its enumerator's name.
template <class Enum, std::size_t N>
void check_round_trip(const EnumNames<Enum, N>& table) {
  for (const EnumName<Enum>& entry : table) {
    INFO(std::string(entry.name));
    CHECK(enum_from_name(table, entry.name) == entry.value);
    CHECK(enum_name(table, entry.value) == entry.name);
  }
  CHECK_FALSE(enum_from_name(table, "").has_value());
  CHECK_FALSE(enum_from_name(table, "no such name").has_value());
}

}  // namespace

TEST_CASE("every enum table round-trips its names", "[enum_names]") {
  check_round_trip(kIntegratorNames);
  check_round_trip(kDynamicsModelNames);
  check_round_trip(kHoverModeNames);
  check_round_trip(kTrimFailureNames);
  check_round_trip(kConfigKindNames);
  check_round_trip(kDocumentFormatNames);
}

TEST_CASE("the names are the spellings of the files and the output", "[enum_names]") {
  CHECK(dynamics_model_from_name("rigid_body") == DynamicsModel::kRigidBody);
  CHECK(dynamics_model_name(DynamicsModel::kPaper) == "paper");
  CHECK_FALSE(dynamics_model_from_name("Paper").has_value());
  CHECK(hover_mode_name(HoverMode::kTrim) == "trim");
  CHECK(trim_failure_name(TrimFailure::kNoEquilibrium) == "no_equilibrium");
  CHECK(trim_failure_name(TrimFailure::kTiltLimit) == "tilt_limit");
  CHECK(trim_failure_name(TrimFailure::kSpeedLimit) == "speed_limit");
  CHECK(config_kind_name(ConfigKind::kGains) == "gains");
  CHECK(document_format_from_name("text") == DocumentFormat::kText);
}

TEST_CASE("a table with two names for one enumerator reads both, writes the first",
          "[enum_names]") {
  CHECK(enum_from_name(kSummaryFormatExtensions, ".yml") == SummaryFormat::kYaml);
  CHECK(enum_from_name(kSummaryFormatExtensions, ".yaml") == SummaryFormat::kYaml);
  CHECK(enum_name(kSummaryFormatExtensions, SummaryFormat::kYaml) == ".yaml");
  CHECK(enum_name(kSummaryFormatExtensions, SummaryFormat::kCsv) == ".csv");
}

TEST_CASE("name lists for messages, in table order", "[enum_names]") {
  CHECK(enum_name_list(kIntegratorNames) == "euler, rk4");
  CHECK(enum_name_list(kDynamicsModelNames) == "rigid_body, paper");
  CHECK(enum_name_list(kHoverModeNames) == "theorem, trim");
  CHECK(enum_name_list(kDocumentFormatNames, " | ") == "yaml | json | text");
  CHECK(enum_name_list(kSummaryFormatExtensions, ", ", " or ") == ".yaml, .yml, .json or .csv");
  static_assert(integrator_from_name("rk4") == Integrator::kRk4, "usable in constant expressions");
  static_assert(!lists_each_enumerator_in_order(EnumNames<Integrator, 2>{{
                    {Integrator::kRk4, "rk4"},
                    {Integrator::kEuler, "euler"},
                }}),
                "a table out of declaration order is caught");
}
