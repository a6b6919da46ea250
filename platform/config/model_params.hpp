// The reference model's parameter set with command-line overrides applied.
#pragma once
#include <string>
#include <vector>

#include "tlm/config/param_set.hpp"

namespace orbvp {

ParamSet model_params(const std::vector<std::string>& sets);

// OUT.csv -> OUT.json: where the parameters in force are recorded beside a CSV.
std::string sidecar_path(const std::string& csv_path);

}  // namespace orbvp
