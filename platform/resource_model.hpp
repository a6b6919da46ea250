// FPGA resources of each block as functions of the parameters (the coefficients come from the
// technology file's `resources` section; storage is counted exactly from the block sizes).
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "platform/soc.hpp"

namespace orbvp {

// {"blocks": {name: {aluts, registers, bram_bytes, dsps}}, "total": {...}}
nlohmann::json resource_estimate(const Soc& soc, const std::string& technology_file);

}  // namespace orbvp
