#include "platform/config/yaml_file.hpp"

#include <cmath>
#include <cstdlib>

#include "tlm/config/param_set.hpp"

namespace orbvp {

double yaml_number(const std::string& path, const YAML::Node& n, const std::string& key) {
    if (n.IsScalar()) {
        const std::string s = n.as<std::string>();
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (!s.empty() && end && *end == '\0' && std::isfinite(v)) return v;
    }
    throw ParamError(path + ":" + std::to_string(yaml_line(n)) + ": " + key + ": expected a number");
}

std::string yaml_text(const std::string& path, const YAML::Node& n, const std::string& key) {
    if (!n.IsScalar()) throw ParamError(path + ":" + std::to_string(yaml_line(n)) + ": " + key + ": expected text");
    return n.Scalar();
}

}  // namespace orbvp
