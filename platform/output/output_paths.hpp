// Where an output may go, and the temporary names orbvp writes beside it. Shared by the folder
// outputs (AtomicOutput) and the file outputs (AtomicFiles) so both follow the same rules.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace orbvp::output_paths {

// "out/" -> "out", "a//b/." -> "a/b": a trailing slash names the same thing. Throws InputError
// for an empty path.
std::filesystem::path normalized(const std::string& given);

// Throws InputError when `target` is the root folder or the current folder or one above it:
// orbvp replaces an output whole, which it cannot do to a folder it is standing in.
void check_not_root_or_cwd(const std::filesystem::path& target);

// Creates the missing folders above `target`; returns those it created, innermost last.
// Throws InputError naming the folder that cannot be made (not a folder, no permission).
std::vector<std::filesystem::path> make_parents(const std::filesystem::path& target);
// Removes folders make_parents created, innermost first, as long as they are empty.
void remove_created(const std::vector<std::filesystem::path>& created);

// `.NAME.orbvp-tmp.PID` beside `target`: where a run writes before the swap.
std::filesystem::path staging_path(const std::filesystem::path& target);
// `.NAME.orbvp-old.PID`: where an earlier output waits during a two-rename swap.
std::filesystem::path old_path(const std::filesystem::path& target);
// `.NAME.orbvp-lock`: the lock file of the live writer of `target` (OutputLock).
std::filesystem::path lock_path(const std::filesystem::path& target);
// True for a lock file's name (what lock_path puts beside an output).
bool is_lock_name(const std::string& entry);

// Removes the temporary outputs that runs killed beyond cleanup (SIGKILL, power loss) left in
// `folder`: only orbvp's temporary names, only of processes that no longer exist, and a folder
// only when it holds orbvp's marker. An earlier output left in its `.orbvp-old.` name by a
// killed swap is renamed back when its place is free.
void remove_stale(const std::filesystem::path& folder, const std::string& marker);

// `folder`'s entries below it, as sorted relative paths ("features", "features/frame_0000.csv").
std::vector<std::string> tree(const std::filesystem::path& folder);

}  // namespace orbvp::output_paths
