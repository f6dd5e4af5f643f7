// The time step against the actuators' time constants: a step too coarse for a motor or servo lag
// with the chosen integrator (docs/model.md, "Actuators"). Checked once before a run; the CLI
// prints the warnings, the run goes on.
#pragma once

#include <string>
#include <vector>

#include "tiltsim/model/actuator_params.hpp"
#include "tiltsim/sim/integrators.hpp"

namespace tiltsim {

// Warnings for a step `dt` [s] too coarse for a time constant with this integrator: forward
// Euler's discrete lag is unstable past dt > 2 tau and oscillates past dt > tau; it is inaccurate
// past dt > tau / 5 (its time constant is then more than 10 % short). RK4 is unstable past
// dt > 2.785 tau and inaccurate past dt > tau. Each message carries the numbers.
std::vector<std::string> actuator_step_warnings(const ActuatorParams& params, double dt,
                                                Integrator integrator);

}  // namespace tiltsim
