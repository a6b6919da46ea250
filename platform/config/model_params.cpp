#include "platform/config/model_params.hpp"

#include "modules/feature_extractor/orb_config.hpp"

namespace orbvp {

ParamSet model_params(const std::vector<std::string>& sets) {
    ParamSet p;
    OrbConfig::declare(p);
    for (const auto& s : sets) p.set_assignment(s, "--set " + s);
    return p;
}

std::string sidecar_path(const std::string& csv_path) {
    const std::string ext = ".csv";
    if (csv_path.size() > ext.size() && csv_path.compare(csv_path.size() - ext.size(), ext.size(), ext) == 0)
        return csv_path.substr(0, csv_path.size() - ext.size()) + ".json";
    return csv_path + ".json";
}

}  // namespace orbvp
