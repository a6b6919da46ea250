// Where orbvp finds the data it ships (the technology file, the bundled scenarios and their
// frames), so that it runs from any folder. One place decides:
//   - $ORBVP_DATA_DIR/scenarios/ alone when the environment variable is set and not empty (a
//     program of one's own linked with orbvp, or data kept apart: share/orbvp of an install or
//     a source tree);
//   - otherwise the first that exists of
//     1. <folder of the executable>/../share/orbvp/scenarios/  (an installed orbvp: the
//        install tree mirrors the repository's scenarios/ folder there, wherever it was moved)
//     2. the source tree's scenarios/ folder                    (a build tree)
#pragma once
#include <string>

namespace orbvp::data_paths {

// The first of the folders above that exists; throws InputError naming both when neither does.
std::string scenarios_dir();

// A file of the bundled data by its path below scenarios/ ("tech/stratix_v.yaml"), or "" when
// no candidate folder has it.
std::string find(const std::string& relative);

// The technology file used when `power.technology` is empty; throws InputError when missing.
std::string default_technology_file();

}  // namespace orbvp::data_paths
