#include "platform/yaml_file.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "tlm/config/param_set.hpp"
#include "tlm/yaml_checks.hpp"

namespace orbvp {

YAML::Node load_yaml_file(const std::string& path, const std::string& what) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) throw ParamError(path + ": no such " + what);
    try {
        return YAML::LoadFile(path);
    } catch (const YAML::ParserException& e) {
        throw ParamError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
    }
}

double yaml_number(const std::string& path, const YAML::Node& n, const std::string& key) {
    if (n.IsScalar()) {
        const std::string s = n.as<std::string>();
        char* end = nullptr;
        const double v = std::strtod(s.c_str(), &end);
        if (!s.empty() && end && *end == '\0' && std::isfinite(v)) return v;
    }
    throw ParamError(path + ":" + std::to_string(yaml_line(n)) + ": " + key + ": expected a number");
}

}  // namespace orbvp
