// Values of the YAML input files (read by tlm/yaml_checks.hpp's load_yaml_file): a bad one is a
// ParamError naming the file, the line and the key, as every bad input is.
#pragma once
#include <string>
#include <yaml-cpp/yaml.h>

#include "tlm/yaml_checks.hpp"

namespace orbvp {

// The number node `n` of file `path` holds (a decimal or scientific literal, finite), or a
// ParamError "path:line: key: expected a number".
double yaml_number(const std::string& path, const YAML::Node& n, const std::string& key);

// The text node `n` holds (a scalar), or a ParamError "path:line: key: expected text".
std::string yaml_text(const std::string& path, const YAML::Node& n, const std::string& key);

}  // namespace orbvp
