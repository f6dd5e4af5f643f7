#include "exit_code.hpp"

#include <cstdio>
#include <exception>

#include "tiltsim/core/error.hpp"
#include "tiltsim/core/printable.hpp"

namespace tiltsim::cli {

ExitCode report_errors(const std::function<ExitCode()>& command) {
  try {
    return command();
  } catch (const InputError& e) {
    // Messages escape what they quote where they are built; printable() again here (it is
    // idempotent) so that no message, whoever built it, can reach the terminal raw.
    std::fprintf(stderr, "tiltsim: error: %s\n", printable(e.what()).c_str());
    return ExitCode::kBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "tiltsim: error: %s\n", printable(e.what()).c_str());
    return ExitCode::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tiltsim: internal error: %s\n", printable(e.what()).c_str());
    return ExitCode::kInternalError;
  }
}

}  // namespace tiltsim::cli
