#include "platform/sweep/sweep_outdir.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "platform/host/input_error.hpp"
#include "platform/output/atomic_files.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/output/output_lock.hpp"
#include "platform/output/output_paths.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

// orbvp's own temporary names (a staging tree or file of a killed write, a lock file), cleaned up
// by the next write of the same name.
bool orbvp_temporary(const std::string& name) {
    return !name.empty() && name[0] == '.' &&
           (name.find(".orbvp-tmp.") != std::string::npos || name.find(".orbvp-old.") != std::string::npos ||
            output_paths::is_lock_name(name));
}

void refuse(const fs::path& dir, const std::string& written_by, const std::vector<std::string>& foreign) {
    std::string list;
    for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
    if (foreign.size() > 5) list += ", ...";
    throw InputError(dir.string() + ": an earlier " + written_by +
                     " output that now also holds what orbvp did not write (" + list +
                     "); orbvp will not delete it: move it out or choose another folder");
}

}  // namespace

std::unique_ptr<OutputLock> claim_sweep_outdir(const std::string& outdir, const SweepSpec& spec, bool write,
                                               const std::vector<std::string>& extra) {
    std::set<std::string> names{"sweep.json",   "runs",        "plots",      "slurm",      "results.csv",
                                "results.json", "answer.json", "pareto.png", "frame-cache"};
    for (const auto& k : spec.varied_keys()) names.insert(k + ".png");
    names.insert(extra.begin(), extra.end());
    return claim_points_outdir(outdir, {"orbvp sweep", "results.csv", names}, write);
}

std::unique_ptr<OutputLock> claim_points_outdir(const std::string& outdir, const PointsOutdir& kind, bool write) {
    const std::string& written_by = kind.written_by;
    const fs::path dir(outdir);
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(dir, ec);
    std::set<std::string> listed;
    if (fs::exists(st)) {
        if (fs::is_symlink(st))
            throw InputError(outdir + ": is a symbolic link; " + written_by + " writes only into a folder");
        if (!fs::is_directory(st)) throw InputError(outdir + ": exists and is not a folder");
        const std::optional<OutputMarker> marker = read_output_marker(dir);
        if (!fs::is_empty(dir, ec) && !marker)
            throw InputError(outdir + ": exists and is not an " + written_by + " output (no " + kOutputMarker +
                             " marker of " + written_by + "); orbvp writes only into a new folder or one " +
                             written_by + " wrote: choose another");
        check_marker_owner(dir, marker, written_by, kind.signature);
        if (marker) listed = marker->files;
        std::vector<std::string> foreign;
        for (const auto& e : fs::directory_iterator(dir)) {
            const std::string name = e.path().filename().string();
            if (name != kOutputMarker && !listed.count(name) && !orbvp_temporary(name)) foreign.push_back(name);
        }
        if (fs::is_directory(dir / "runs", ec))
            for (const auto& e : fs::directory_iterator(dir / "runs")) {
                const std::string name = e.path().filename().string();
                const bool run_folder = e.is_directory() && fs::is_regular_file(e.path() / kOutputMarker, ec);
                const bool log = e.is_regular_file() && e.path().extension() == ".log";
                if (!run_folder && !log && !orbvp_temporary(name)) foreign.push_back("runs/" + name);
            }
        if (!foreign.empty()) refuse(dir, written_by, foreign);
    }
    if (!write) return nullptr;
    std::unique_ptr<OutputLock> lock;
    try {
        fs::create_directories(fs::absolute(dir).parent_path());
        lock = std::make_unique<OutputLock>(dir);
        fs::create_directories(dir / "runs");
    } catch (const fs::filesystem_error& e) {
        throw InputError(outdir + ": cannot create it (" + e.code().message() + ")");
    }
    listed.insert(kind.names.begin(), kind.names.end());
    AtomicFiles marker({{(dir / kOutputMarker).string(), rewritten_by_sweep}}, {});
    write_text_file(marker.staging(0), nlohmann::json{{"written_by", written_by},
                                                      {"files", std::vector<std::string>(listed.begin(), listed.end())}}
                                               .dump(1) +
                                           "\n");
    marker.commit();
    return lock;
}

}  // namespace orbvp
