#include "tiltsim/config/input_hash.hpp"

#include "tiltsim/config/loader.hpp"
#include "tiltsim/core/fnv1a.hpp"

namespace tiltsim {

std::string input_hash(const std::string& path, const std::vector<Override>& overrides) {
  return hex64(fnv1a64(effective_config_yaml(path, overrides, {})));
}

}  // namespace tiltsim
