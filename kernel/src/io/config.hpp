// Reading a run configuration: every key of the table (io/keys.hpp), then the checks that
// need several keys at once and the derived values (t_c, e_n, dt, the run's size).
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "world/config.hpp"

namespace shearcell {

// Parses and validates; throws ConfigError naming the key.
Config parse_config(const nlohmann::json& j);
Config load_config(const std::string& path);

}  // namespace shearcell
