// A scenario file (YAML): which frames, and any parameter. Format:
//   name: default                       # optional
//   description: ...                    # optional
//   frames:
//     folder: frames/tum_fr3_office     # .png/.jpg files in name order; relative to this file
//     files: [a.png, b.png]             # ... or a list (one of folder/files)
//     count: 8                          # optional: the first N
//   parameters:                         # any parameter key (orbvp params lists them)
//     camera.fps: 30
//     fast.threshold: 20
// Errors name the file, the line and the key.
#pragma once
#include <string>
#include <vector>

#include "tlm/config/param_set.hpp"

namespace orbvp {

struct Scenario {
    std::string path, name;
    std::vector<std::string> frames;  // image files, in order
    ParamSet params;                  // declared, scenario values applied, then --set
};

// `declare` adds every key a run knows; throws ParamError with file:line: key on any problem.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& sets, void (*declare)(ParamSet&));

}  // namespace orbvp
