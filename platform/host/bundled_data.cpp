#include "platform/host/bundled_data.hpp"

#include <cstdlib>
#include <filesystem>
#include <vector>

#include "platform/host/input_error.hpp"

#ifndef ORBVP_SOURCE_DIR
#error "ORBVP_SOURCE_DIR (the source tree, for running from a build tree) must be defined by the build"
#endif

namespace orbvp::data_paths {
namespace fs = std::filesystem;
namespace {

// ORBVP_DATA_DIR when set, else "".
std::string data_dir_override() {
    const char* dir = std::getenv("ORBVP_DATA_DIR");
    return dir ? dir : "";
}

std::vector<fs::path> candidates() {
    if (!data_dir_override().empty()) return {fs::path(data_dir_override()) / "scenarios"};
    std::vector<fs::path> c;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);  // Linux: the running program
    if (!ec) c.push_back((exe.parent_path() / ".." / "share" / "orbvp" / "scenarios").lexically_normal());
    c.push_back(fs::path(ORBVP_SOURCE_DIR) / "scenarios");
    return c;
}

}  // namespace

std::string scenarios_dir() {
    std::error_code ec;
    std::string tried;
    for (const auto& d : candidates()) {
        if (fs::is_directory(d, ec)) return d.string();
        tried += (tried.empty() ? "" : ", ") + d.string();
    }
    if (!data_dir_override().empty())
        throw InputError("orbvp's bundled data is missing: ORBVP_DATA_DIR is " + data_dir_override() + ", and " +
                         tried +
                         " does not exist (set it to the folder holding scenarios/, share/orbvp of an install)");
    throw InputError("orbvp's bundled data is missing: none of " + tried + " exists (reinstall orbvp)");
}

std::string find(const std::string& relative) {
    std::error_code ec;
    for (const auto& d : candidates())
        if (fs::exists(d / relative, ec)) return (d / relative).string();
    return "";
}

std::string default_technology_file() {
    const std::string rel = "tech/stratix_v.yaml";
    const std::string f = find(rel);
    if (f.empty())
        throw InputError("power.technology: the bundled technology file " + rel + " is not in " + scenarios_dir() +
                         "; give a technology file with --set power.technology=FILE");
    return f;
}

}  // namespace orbvp::data_paths
