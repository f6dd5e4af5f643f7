#include "exit_code.hpp"

#include <cstdio>
#include <exception>

#include "tiltsim/core/error.hpp"

namespace tiltsim::cli {

ExitCode report_errors(const std::function<ExitCode()>& command) {
  try {
    return command();
  } catch (const InputError& e) {
    std::fprintf(stderr, "tiltsim: error: %s\n", e.what());
    return ExitCode::kBadInput;
  } catch (const OutputError& e) {
    std::fprintf(stderr, "tiltsim: error: %s\n", e.what());
    return ExitCode::kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tiltsim: internal error: %s\n", e.what());
    return ExitCode::kInternalError;
  }
}

}  // namespace tiltsim::cli
