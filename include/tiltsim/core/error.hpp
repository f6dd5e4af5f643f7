// The two kinds of failure that reach the user: bad input (exit 2) and a failed run (exit 1).
#pragma once

#include <stdexcept>
#include <string>

namespace tiltsim {

// Bad input: a file, a value or an argument that cannot be used. what() is the complete,
// located message, e.g. "scenarios/x.yaml:4:9: sim.dt: must be > 0 (got -1)".
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output that cannot be written (path, reason).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace tiltsim
