// report.json `buffering`: what the choice of descriptor.buffering costs, summed from the
// blocks' own resources: the smoothed-image buffers it uses (LB2 + LB3, or LB2 + the
// whole-image RAM and the RB3 loaded from it), their BRAM bytes, M20K blocks and registers,
// the hold cycles the synchronized stream paid and the latency.
#pragma once
#include <nlohmann/json.hpp>

#include "platform/soc/soc_config.hpp"

namespace orbvp {

// `resources` is PowerModel::resources_json(); `modules` the report's modules; `frames` >= 1.
nlohmann::json buffering_report(const SocConfig& c, const nlohmann::json& resources, const nlohmann::json& modules,
                                double latency_ms, double frames);

}  // namespace orbvp
