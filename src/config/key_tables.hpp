// The key tables of the configuration files (key_table.hpp): one Section per map, in the order
// the loader reads its keys. loader.cpp and model_keys.cpp read every key through these entries;
// schema.cpp writes the JSON Schema of a scenario, vehicle or gains file from them.
// Units follow the structs the keys fill (vehicle.hpp, gains.hpp, scenario.hpp, divergence.hpp).
#pragma once

#include "config/key_table.hpp"
#include "tiltsim/control/full_pose_controller.hpp"
#include "tiltsim/control/operating_point.hpp"
#include "tiltsim/core/frames.hpp"
#include "tiltsim/model/allocation.hpp"
#include "tiltsim/model/vehicle_model.hpp"
#include "tiltsim/model/wind.hpp"
#include "tiltsim/sim/integrators.hpp"

namespace tiltsim::config {

inline constexpr auto kIntegratorNameList = names_of(kIntegratorNames);
inline constexpr auto kDynamicsModelNameList = names_of(kDynamicsModelNames);
inline constexpr auto kHoverModeNameList = names_of(kHoverModeNames);
inline constexpr auto kControlLawNameList = names_of(kControlLawNames);
inline constexpr auto kTurbulenceModelNameList = names_of(kTurbulenceModelNames);

// Tilts and hover attitudes are given in degrees inside (-90, 90): at +-90 deg the thrust is
// horizontal, and the Theorem 1-2 hover exists only inside (allocation.hpp, frames.hpp).
inline constexpr Bounds kTiltBounds = between(-kTiltDomainDeg, kTiltDomainDeg, " degrees");
inline constexpr Bounds kAttitudeBounds =
    between(-kAttitudeDomainDeg, kAttitudeDomainDeg, " degrees");

constexpr bool kRequired = true;
constexpr bool kOptional = false;

// ---- vehicle (vehicle.hpp, actuator_params.hpp) ---------------------------------------------

inline constexpr KeySpec kVehicleKeys[] = {
    number_key("mass", kRequired, "kg", "Mass m.", above(0)),
    number_key("gravity", kRequired, "m/s^2", "Gravitational acceleration g.", above(0)),
    number_key("arm_length", kRequired, "m", "Arm length l, centre of mass to each rotor hub.",
               above(0)),
    vector_key("inertia", kRequired, "kg m^2",
               "Principal moments of inertia Ix, Iy, Iz (body axes).", 3, above(0)),
    number_key("thrust_coefficient", kRequired, "N/(rad/s)^2",
               "Thrust coefficient Kf: F_i = Kf w_i^2 (Eq. (3)).", above(0)),
    number_key("torque_coefficient", kRequired, "N m/(rad/s)^2",
               "Reaction-torque coefficient Km: M_i = Km w_i^2 (Eq. (5)).", at_least(0)),
    vector_key("linear_drag", kOptional, "N/(m/s)",
               "Linear drag C1, C2, C3, world frame (Eq. (2)); left out: none.", 3, at_least(0)),
    vector_key("angular_drag", kOptional, "N m/(rad/s)",
               "Angular drag C1', C2', C3', body frame (Eq. (4)); left out: none.", 3, at_least(0)),
    interval_key("rotor_speed_limits", kOptional, "rad/s",
                 "Rotor-speed commands are clamped into [min, max]; left out: no limit.",
                 at_least(0, " rad/s")),
    number_key("motor_time_constant", kOptional, "s",
               "First-order lag, rotor-speed command to speed; 0 or left out: ideal.", at_least(0)),
    interval_key("tilt_limits_deg", kOptional, "deg",
                 "Tilt commands are clamped into [min, max]; left out: no limit.", kTiltBounds),
    number_key("tilt_rate_limit_deg_s", kOptional, "deg/s",
               "Servo slew-rate limit; left out: no limit.",
               above(0, " deg/s", "; leave the key out for no limit")),
    number_key("servo_time_constant", kOptional, "s",
               "First-order lag, tilt command to tilt; 0 or left out: ideal.", at_least(0)),
    number_key("rotor_inertia", kOptional, "kg m^2",
               "Inertia Jr of each rotor about its spin axis; 0 or left out: no gyroscopic terms.",
               at_least(0)),
    number_key("rotor_drag_coefficient", kOptional, "N/((m/s)(rad/s))",
               "Rotor drag (H-force) k_h: -k_h w_i times rotor i's in-plane airspeed "
               "(docs/model.md Eq. (W13)); 0 or left out: none.",
               at_least(0)),
};
inline constexpr Section kVehicleSection = {
    "vehicle",
    "Physical parameters of the tilting-rotor quadcopter (docs/model.md); the actuator keys "
    "default to the paper's ideal actuators.",
    span_of(kVehicleKeys),
    {}};

// ---- gains (gains.hpp) ----------------------------------------------------------------------

constexpr KeySpec gain(std::string_view key, std::string_view unit, std::string_view what) {
  return number_key(key, kRequired, unit, what, at_least(0));
}
inline constexpr KeySpec kGainsKeys[] = {
    gain("kp_x", "1/s^2", "Position gain k_{p,1}, Eq. (23)."),
    gain("kd_x", "1/s", "Velocity gain k_{d,1}, Eq. (23)."),
    gain("kp_y", "1/s^2", "Position gain k_{p,2}, Eq. (23)."),
    gain("kd_y", "1/s", "Velocity gain k_{d,2}, Eq. (23)."),
    gain("kp_z", "1/s^2", "Position gain k_{p,3}, Eq. (23)."),
    gain("kd_z", "1/s", "Velocity gain k_{d,3}, Eq. (23)."),
    gain("kp_phi", "(rad/s)/rad", "Roll gain k_{p,phi}, Eq. (20)."),
    gain("kd_phi", "(rad/s)/(rad/s)", "Roll-rate gain k_{d,phi}, Eq. (20)."),
    gain("kp_theta", "(rad/s)/rad", "Pitch gain k_{p,theta}, Eq. (20)."),
    gain("kd_theta", "(rad/s)/(rad/s)", "Pitch-rate gain k_{d,theta}, Eq. (20)."),
    gain("kp_psi", "(rad/s)/rad", "Yaw gain k_{p,psi}, Eq. (20)."),
    gain("kd_psi", "(rad/s)/(rad/s)", "Yaw-rate gain k_{d,psi}, Eq. (20)."),
    gain("kp_phi_h", "rad/rad", "Tilt gain k_{p,phi_h}, Eq. (22)."),
    gain("kd_phi_h", "rad/(rad/s)", "Tilt-rate gain k_{d,phi_h}, Eq. (22)."),
    gain("kp_theta_h", "rad/rad", "Tilt gain k_{p,theta_h}, Eq. (22)."),
    gain("kd_theta_h", "rad/(rad/s)", "Tilt-rate gain k_{d,theta_h}, Eq. (22)."),
    number_key("max_attitude_correction_deg", kRequired, "deg",
               "Bound on the attitude correction of Eq. (24)-(25) (not in the paper).",
               between(0, kAttitudeDomainDeg, " degrees")),
};
inline constexpr Section kGainsSection = {
    "gains",
    "Gains of the paper's PD controller (Sec. III), named after its symbols.",
    span_of(kGainsKeys),
    {}};

// ---- full-pose gains (full_pose_controller.hpp, docs/control.md §2) -------------------------

inline constexpr KeySpec kFullPoseGainsKeys[] = {
    vector_key("kp_position", kRequired, "1/s^2",
               "Position gains per world axis x, y, z, Eq. (C10).", 3, above(0)),
    vector_key("kd_position", kRequired, "1/s", "Velocity gains per world axis x, y, z, Eq. (C10).",
               3, above(0)),
    vector_key("kp_attitude", kRequired, "1/s^2",
               "Attitude gains per body axis, normalised by the inertia (K_R = J diag(kp)), "
               "Eq. (C13).",
               3, above(0)),
    vector_key("kd_attitude", kRequired, "1/s",
               "Body-rate gains per body axis, normalised by the inertia (K_w = J diag(kd)), "
               "Eq. (C13).",
               3, above(0)),
};
inline constexpr Section kFullPoseGainsSection = {
    "gains_full_pose",
    "Gains of the full-pose controller (controller.law: full_pose; docs/control.md, section 2).",
    span_of(kFullPoseGainsKeys),
    {}};

// ---- scenario sections (scenario.hpp, divergence.hpp) ---------------------------------------

inline constexpr KeySpec kControllerKeys[] = {
    name_key("law", kOptional,
             "The control law: paper (the paper's PD controller, the default) or full_pose "
             "(position and attitude tracked separately, four independent tilts; "
             "docs/control.md). It chooses the form of gains.",
             span_of(kControlLawNameList), "control law",
             "with full_pose, every attitude of reference.attitude must be allocatable at rest "
             "within the vehicle's limits"),
    name_key("hover", kOptional,
             "Feedforward of the hover attitude: theorem (Theorems 1-2, the default) or trim (the "
             "exact trim, docs/trim.md). Law paper only.",
             span_of(kHoverModeNameList), "hover mode",
             "with trim, every attitude of reference.attitude must have a trim; not allowed with "
             "law full_pose"),
    boolean_key("fault_aware", kOptional,
                "Law full_pose: from each rotor fault's time the allocation rescales that rotor's "
                "columns by its effectiveness and re-allocates (default false: the controller "
                "does not know; docs/faults.md)."),
};
inline constexpr Section kControllerSection = {
    "controller", "The closed-loop controller.", span_of(kControllerKeys), {}};

inline constexpr KeySpec kAbortKeys[] = {
    number_key("max_tilt_deg", kOptional, "deg",
               "Stop when the body tilts further from vertical (default 80).",
               {BoundKind::kExclusive, 0, BoundKind::kInclusive, 180, " degrees", {}}),
    number_key("max_rate", kOptional, "rad/s", "Stop when |p|, |q| or |r| exceeds it (default 50).",
               above(0)),
    number_key("min_altitude", kOptional, "m", "Stop below this z (default -0.1)."),
    number_key("max_speed", kOptional, "m/s", "Stop when |v| exceeds it (default 100).", above(0)),
    number_key("max_distance", kOptional, "m",
               "Stop when the distance from the origin exceeds it (default 10000).", above(0)),
    number_key("max_impact_speed", kOptional, "m/s",
               "With sim.ground, stop when the vehicle hits the ground faster (default 3).",
               above(0)),
};
inline constexpr Section kAbortSection = {
    "sim.abort",
    "When a run is stopped as diverged (divergence.hpp); each key replaces its own default.",
    span_of(kAbortKeys),
    {}};

inline constexpr KeySpec kSimKeys[] = {
    number_key("dt", kRequired, "s", "Time step.", above(0), "it must not exceed sim.duration"),
    number_key("duration", kRequired, "s", "Simulated time.", above(0),
               "it must be a whole number of steps of sim.dt"),
    name_key("integrator", kOptional, "Integration scheme (default euler).",
             span_of(kIntegratorNameList), "integrator"),
    name_key("model", kOptional,
             "Equations of motion: rigid_body (the default) or paper (Eq. (8)-(9)).",
             span_of(kDynamicsModelNameList), "model"),
    boolean_key("ground", kOptional, "Ground contact at z = 0 (default true)."),
    section_key("abort", ValueKind::kMap, kOptional, "Divergence limits.", kAbortSection),
};
inline constexpr Section kSimSection = {
    "sim", "Time grid, integrator and model.", span_of(kSimKeys), {}};

inline constexpr KeySpec kOutputKeys[] = {
    whole_number_key("every", kOptional, "Write every N-th step to the CSV (default 1).",
                     at_least(1)),
    boolean_key("measured", kOptional,
                "Closed loop: add the controller's sample as the _meas columns (default false)."),
};
inline constexpr Section kOutputSection = {
    "output", "What the CSV holds.", span_of(kOutputKeys), {}};

inline constexpr KeySpec kInitialKeys[] = {
    vector_key("position", kOptional, "m", "Initial position p_WB (world frame, z up).", 3, {},
               "with sim.ground true, z must be >= 0"),
    vector_key("velocity", kOptional, "m/s", "Initial velocity v_WB (world frame).", 3),
    vector_key("attitude_deg", kOptional, "deg", "Initial roll, pitch, yaw.", 3),
    vector_key("body_rates", kOptional, "rad/s", "Initial body rates p, q, r.", 3),
    vector_key("rotor_speeds", kOptional, "rad/s", "Initial speeds of rotors 1-4.", 4, at_least(0)),
    vector_key("tilt_deg", kOptional, "deg", "Initial tilts of rotors 1-4.", 4, kTiltBounds),
};
inline constexpr Section kInitialSection = {
    "initial",
    "The initial state (default: at rest at the origin, level); tiltsim checks that it lies "
    "inside sim.abort.",
    span_of(kInitialKeys),
    {}};

inline constexpr KeySpec kWaypointKeys[] = {
    number_key("t", kRequired, "s", "Time of the waypoint.", at_least(0),
               "times must be strictly increasing"),
    vector_key("position", kRequired, "m", "Position reference (world frame).", 3),
};
inline constexpr Section kWaypointSection = {
    "reference.waypoints[]", "A position waypoint.", span_of(kWaypointKeys), {}};

inline constexpr KeySpec kAttitudeKeyKeys[] = {
    number_key("t", kRequired, "s", "Time of the entry.", at_least(0),
               "times must be strictly increasing"),
    number_key("roll_deg", kOptional, "deg", "Hover roll reference (default 0).", kAttitudeBounds),
    number_key("pitch_deg", kOptional, "deg", "Hover pitch reference (default 0).",
               kAttitudeBounds),
    number_key("yaw_deg", kOptional, "deg", "Yaw reference (default 0)."),
};
inline constexpr Section kAttitudeKeySection = {
    "reference.attitude[]", "A hover-attitude reference entry.", span_of(kAttitudeKeyKeys), {}};

inline constexpr KeySpec kReferenceKeys[] = {
    section_key("waypoints", ValueKind::kMapList, kRequired,
                "Position waypoints: minimum-jerk between them, held after the last.",
                kWaypointSection),
    section_key("attitude", ValueKind::kMapList, kOptional,
                "Hover-attitude reference, linear between entries (default: level).",
                kAttitudeKeySection),
};
inline constexpr Section kReferenceSection = {
    "reference", "The closed loop's reference.", span_of(kReferenceKeys), {}};

inline constexpr KeySpec kOpenLoopKeys[] = {
    number_key("t", kRequired, "s", "Time from which the entry holds.", at_least(0),
               "the first entry must be at t = 0, and times strictly increasing"),
    vector_key("rotor_speeds", kRequired, "rad/s", "Commanded speeds of rotors 1-4.", 4,
               at_least(0)),
    vector_key("tilt_deg", kRequired, "deg", "Commanded tilts of rotors 1-4.", 4, kTiltBounds),
};
inline constexpr Section kOpenLoopSection = {
    "open_loop[]", "An open-loop command entry.", span_of(kOpenLoopKeys), {}};

// ---- environment (wind.hpp) -----------------------------------------------------------------

inline constexpr KeySpec kGustKeys[] = {
    number_key("t", kRequired, "s", "Start t0 of the gust.", at_least(0)),
    number_key("duration", kRequired, "s",
               "Duration d of the whole 1 - cos gust (peak at t0 + d/2).", above(0)),
    vector_key("amplitude", kRequired, "m/s", "Peak gust velocity A (world frame).", 3),
};
inline constexpr Section kGustSection = {
    "environment.wind.gusts[]",
    "A 1 - cos gust, v = A/2 (1 - cos(2 pi (t - t0)/d)) for t0 <= t <= t0 + d (docs/model.md "
    "Eq. (W3), after MIL-F-8785C 3.7.4).",
    span_of(kGustKeys),
    {}};

inline constexpr std::string_view kTurbulenceGivenKeys[] = {"sigma", "length_scale"};
inline constexpr std::string_view kTurbulenceLowAltitudeKeys[] = {"w20"};
inline constexpr std::string_view kTurbulenceLowAltitudeOnly[] = {"w20", "altitude"};
inline constexpr Variant kTurbulenceVariants[] = {
    {"Intensities and scale lengths given.", span_of(kTurbulenceGivenKeys),
     span_of(kTurbulenceLowAltitudeOnly)},
    {"MIL-F-8785C low altitude from w20 (and altitude).", span_of(kTurbulenceLowAltitudeKeys),
     span_of(kTurbulenceGivenKeys)},
};
inline constexpr KeySpec kTurbulenceKeys[] = {
    name_key("model", kRequired, "Turbulence model: dryden (MIL-F-8785C, docs/model.md Eq. (W4)).",
             span_of(kTurbulenceModelNameList), "turbulence model"),
    vector_key("sigma", kOptional, "m/s", "Intensities sigma_u, sigma_v, sigma_w.", 3, at_least(0),
               "given together with length_scale, not with w20"),
    vector_key("length_scale", kOptional, "m", "Scale lengths L_u, L_v, L_w.", 3, above(0),
               "given together with sigma, not with w20"),
    number_key("w20", kOptional, "m/s",
               "Wind speed at 20 ft (6.1 m): MIL-F-8785C low-altitude sigma and L (light 15 kt = "
               "7.7 m/s, moderate 30 kt = 15.4 m/s, severe 45 kt = 23.2 m/s).",
               at_least(0), "not with sigma and length_scale"),
    number_key("altitude", kOptional, "m",
               "Altitude h of the low-altitude formulas, clamped into [10, 1000] ft = [3.048, "
               "304.8] m (default 3.048).",
               at_least(0), "only with w20"),
    number_key("airspeed", kOptional, "m/s",
               "Speed V of the frozen-turbulence hypothesis (default: the mean wind speed, at "
               "least 1 m/s).",
               above(0)),
};
inline constexpr Section kTurbulenceSection = {
    "environment.wind.turbulence",
    "Dryden turbulence (docs/model.md, \"Wind and turbulence\"): u, v, w along the horizontal "
    "mean wind, its horizontal normal and up.",
    span_of(kTurbulenceKeys), span_of(kTurbulenceVariants)};

inline constexpr KeySpec kWindKeys[] = {
    vector_key("mean", kOptional, "m/s", "Mean wind (world frame, default 0).", 3),
    section_key("gusts", ValueKind::kMapList, kOptional, "Discrete 1 - cos gusts.", kGustSection),
    section_key("turbulence", ValueKind::kMap, kOptional, "Dryden turbulence.", kTurbulenceSection),
};
inline constexpr Section kWindSection = {
    "environment.wind",
    "The wind: mean + gusts + turbulence; the drag acts on the velocity relative to it "
    "(docs/model.md Eq. (W1)-(W2)).",
    span_of(kWindKeys),
    {}};

inline constexpr KeySpec kEnvironmentKeys[] = {
    section_key("wind", ValueKind::kMap, kOptional, "The wind.", kWindSection),
};
inline constexpr Section kEnvironmentSection = {
    "environment", "The air the vehicle flies in.", span_of(kEnvironmentKeys), {}};
// ---- feedback and faults (feedback.hpp, faults.hpp; docs/faults.md) ------------------------

inline constexpr KeySpec kFeedbackNoiseKeys[] = {
    number_key("position_m", kOptional, "m", "Standard deviation of the position noise.",
               at_least(0)),
    number_key("velocity_m_s", kOptional, "m/s", "Standard deviation of the velocity noise.",
               at_least(0)),
    number_key("attitude_deg", kOptional, "deg",
               "Standard deviation of each component of the attitude noise (a body-frame "
               "rotation vector).",
               at_least(0)),
    number_key("rate_rad_s", kOptional, "rad/s", "Standard deviation of the body-rate noise.",
               at_least(0)),
    number_key("gyro_bias_rate_rad_s_sqrt_s", kOptional, "rad/s/sqrt(s)",
               "Gyro-bias random walk: the bias's standard deviation grows as this times sqrt(t).",
               at_least(0)),
};
inline constexpr Section kFeedbackNoiseSection = {
    "feedback.noise",
    "Gaussian noise on the controller's sample (default: none).",
    span_of(kFeedbackNoiseKeys),
    {}};

inline constexpr KeySpec kFeedbackKeys[] = {
    number_key("rate_hz", kOptional, "Hz",
               "The controller's rate (default: every step); commands are held in between.",
               above(0), "1 / (rate_hz sim.dt) must be a whole number of steps"),
    number_key("delay_s", kOptional, "s",
               "The controller sees the state this late (default 0); the initial state before.",
               at_least(0), "it must be a whole number of steps of sim.dt, shorter than the run"),
    section_key("noise", ValueKind::kMap, kOptional, "Measurement noise.", kFeedbackNoiseSection),
};
inline constexpr Section kFeedbackSection = {
    "feedback",
    "What the closed-loop controller sees: the state sampled at its rate, late and noisy "
    "(docs/faults.md).",
    span_of(kFeedbackKeys),
    {}};

inline constexpr Bounds kRotorNumberBounds = {
    BoundKind::kInclusive, 1, BoundKind::kInclusive, kNumRotors, {}, {}};
inline constexpr KeySpec kFaultKeys[] = {
    number_key("t", kRequired, "s", "Time from which the fault acts.", at_least(0)),
    whole_number_key("rotor", kOptional, "A rotor fault on rotor 1-4 (with effectiveness).",
                     kRotorNumberBounds),
    whole_number_key("servo", kOptional, "A servo fault on servo 1-4 (with stuck: true).",
                     kRotorNumberBounds),
    number_key("effectiveness", kOptional, "",
               "Rotor fault: the fraction of thrust and torque left (0: lost).",
               {BoundKind::kInclusive, 0, BoundKind::kInclusive, 1, {}, {}}),
    boolean_key("stuck", kOptional, "Servo fault: true, the servo freezes at its tilt at t."),
};
inline constexpr Section kFaultSection = {
    "faults[]",
    "An actuator fault: {t, rotor, effectiveness} or {t, servo, stuck: true}; each entry has "
    "exactly one of rotor and servo.",
    span_of(kFaultKeys),
    {}};

// ---- scenario (the top level) ---------------------------------------------------------------

inline constexpr std::string_view kClosedLoopKeys[] = {"gains", "reference"};
inline constexpr std::string_view kOpenLoopKey[] = {"open_loop"};
// The keys not allowed together with open_loop, in the order the loader looks for them.
inline constexpr std::string_view kClosedLoopOnly[] = {"gains", "reference", "controller",
                                                       "feedback"};
inline constexpr Variant kScenarioVariants[] = {
    {"Closed loop: gains and reference.", span_of(kClosedLoopKeys), span_of(kOpenLoopKey)},
    {"Open loop: an open_loop schedule.", span_of(kOpenLoopKey), span_of(kClosedLoopOnly)},
};

inline constexpr KeySpec kScenarioKeys[] = {
    section_key("vehicle", ValueKind::kFileOrMap, kRequired, "The vehicle.", kVehicleSection),
    section_key("sim", ValueKind::kMap, kRequired, "Time grid, integrator and model.", kSimSection),
    whole_number_key("seed", kOptional,
                     "Seed of every random stream of the run (default 0); the same seed gives "
                     "the same numbers on every build (core/random.hpp).",
                     at_least(0)),
    section_key("output", ValueKind::kMap, kOptional, "What the CSV holds.", kOutputSection),
    section_key("initial", ValueKind::kMap, kOptional, "The initial state.", kInitialSection),
    section_key("open_loop", ValueKind::kMapList, kOptional,
                "Open loop: scheduled rotor speeds and tilts, each entry held until the next.",
                kOpenLoopSection),
    section_key("gains", ValueKind::kFileOrMap, kOptional,
                "Closed loop: the controller's gains (of its controller.law).", kGainsSection,
                kFullPoseGainsSection),
    section_key("reference", ValueKind::kMap, kOptional, "Closed loop: the reference to follow.",
                kReferenceSection),
    section_key("controller", ValueKind::kMap, kOptional, "Closed loop: controller options.",
                kControllerSection),
    section_key("environment", ValueKind::kMap, kOptional, "Wind and turbulence.",
                kEnvironmentSection),
    section_key("feedback", ValueKind::kMap, kOptional,
                "Closed loop: the controller's rate, delay and measurement noise.",
                kFeedbackSection),
    section_key("faults", ValueKind::kMapList, kOptional,
                "Actuator faults: a rotor losing effectiveness, a servo stuck.", kFaultSection),
};
inline constexpr Section kScenarioSection = {
    "scenario",
    "A tiltsim scenario: a vehicle, a time grid, and either a closed loop (gains and reference) "
    "or an open-loop schedule.",
    span_of(kScenarioKeys), span_of(kScenarioVariants)};

}  // namespace tiltsim::config
