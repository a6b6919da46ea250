// `orbvp diff OUT_A OUT_B [--json]`: what an alternative changes, from two `orbvp run` output
// folders: the parameters that differ (with where each was set) and the figures side by side
// with their absolute and relative change (docs/file-formats.md).
#pragma once
#include <string>

namespace orbvp {

struct DiffOptions {
    std::string a, b;   // `orbvp run` output folders
    bool json = false;  // JSON instead of Markdown
};
int run_diff(const DiffOptions& o);

}  // namespace orbvp
