// Fuzz target: the checks every output path (-o) goes through (platform/output/output_paths.hpp):
// normalized, check_not_root_or_cwd, and the temporary names beside the target. Only what reads
// the file system is called, nothing that creates or removes. The input is the path as given.
// A path that names the root, the current folder or one above it must be refused; the
// temporary names must lie beside the target and differ from it. Refusals are InputError;
// anything else escaping, or a memory error, is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "platform/host/input_error.hpp"
#include "platform/output/output_paths.hpp"

namespace op = orbvp::output_paths;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string given(reinterpret_cast<const char*>(data), size);
    std::filesystem::path target;
    try {
        target = op::normalized(given);
    } catch (const orbvp::InputError&) {
        if (!given.empty()) __builtin_trap();
        return 0;
    }
    const std::string t = target.string();
    if (t.empty() || (t.size() > 1 && t.back() == '/')) __builtin_trap();
    bool refused = false;
    try {
        op::check_not_root_or_cwd(target);
    } catch (const orbvp::InputError&) {
        refused = true;
    }
    if (!refused && (t == "/" || t == "." || t == "..")) __builtin_trap();
    const auto staging = op::staging_path(target), old = op::old_path(target);
    if (staging == target || old == target || staging == old) __builtin_trap();
    if (staging.parent_path() != target.parent_path() || old.parent_path() != target.parent_path()) __builtin_trap();
    return 0;
}
