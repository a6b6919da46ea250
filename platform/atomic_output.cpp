#include "platform/atomic_output.hpp"

#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

#include "platform/image_io.hpp"
#include "platform/interrupt_cleanup.hpp"
#include "platform/output_paths.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

void write_marker(const fs::path& folder, const std::vector<std::string>& files) {
    write_text_file((folder / kOutputMarker).string(),
                    nlohmann::json{{"written_by", "orbvp"}, {"files", files}}.dump(1) + "\n");
}

// The files an earlier output's marker lists; false when there is no readable marker.
bool marker_files(const fs::path& folder, std::set<std::string>& files) {
    std::ifstream in(folder / kOutputMarker);
    if (!in) return false;
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_object() || j.value("written_by", "") != "orbvp" || !j.contains("files") || !j["files"].is_array())
        return false;
    for (const auto& f : j["files"])
        if (f.is_string()) files.insert(f.get<std::string>());
    return true;
}

// rename(2) with Linux's flags (RENAME_EXCHANGE, RENAME_NOREPLACE); 0 or an errno.
int rename_flags(const fs::path& from, const fs::path& to, unsigned flags) {
    return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0 ? 0 : errno;
}

}  // namespace

void check_replaceable_output(const fs::path& folder) {
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(folder, ec);
    if (!fs::exists(st)) return;
    const std::string name = folder.string();
    if (fs::is_symlink(st))
        throw InputError(name + ": is a symbolic link; orbvp writes only into a new folder or one it wrote before");
    if (!fs::is_directory(st)) throw InputError(name + ": exists and is not a folder; orbvp will not replace it");
    if (fs::is_empty(folder, ec)) return;
    std::set<std::string> listed;
    if (!marker_files(folder, listed))
        throw InputError(name + ": exists and is not an orbvp output (no " + kOutputMarker +
                         " marker); orbvp replaces only folders it wrote: choose a new folder");
    std::vector<std::string> foreign;
    for (const auto& f : output_paths::tree(folder))
        if (f != kOutputMarker && !listed.count(f)) foreign.push_back(f);
    if (!foreign.empty()) {
        std::string list;
        for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
        if (foreign.size() > 5) list += ", ...";
        throw InputError(name + ": an earlier orbvp output that now also holds files orbvp did not write (" + list +
                         "); orbvp will not delete them: move them out or choose another folder");
    }
}

AtomicOutput::AtomicOutput(const std::string& target) {
    const fs::path t = output_paths::normalized(target);
    target_ = t.string();
    output_paths::check_not_root_or_cwd(t);
    check_replaceable_output(t);
    created_parents_ = output_paths::make_parents(t);
    output_paths::remove_stale(t.parent_path(), kOutputMarker);
    const fs::path staging = fs::absolute(output_paths::staging_path(t));
    staging_ = staging.string();
    std::error_code ec;
    fs::remove_all(staging, ec);  // this process's own leftover, if any
    if (!fs::create_directory(staging, ec)) {
        output_paths::remove_created(created_parents_);
        throw InputError(staging.parent_path().string() + ": cannot write the output folder here (" +
                         ec.message() + ")");
    }
    InterruptCleanup::add(staging_);
    write_marker(staging, {});  // marks the staging tree as orbvp's, for the stale-tree cleanup
}

AtomicOutput::~AtomicOutput() {
    if (committed_) return;
    std::error_code ec;
    fs::remove_all(staging_, ec);
    InterruptCleanup::remove(staging_);
    output_paths::remove_created(created_parents_);
}

void AtomicOutput::commit() {
    std::vector<std::string> files = output_paths::tree(staging_);
    files.erase(std::remove(files.begin(), files.end(), kOutputMarker), files.end());
    write_marker(staging_, files);
    check_replaceable_output(target_);  // it may have changed while the run worked
    const fs::path staging(staging_), target(target_);
    {
        SignalsHeld held;
        std::error_code ec;
        const bool replace = fs::exists(fs::symlink_status(target, ec));
        int err = rename_flags(staging, target, replace ? RENAME_EXCHANGE : RENAME_NOREPLACE);
        if (err == EINVAL || err == ENOSYS || err == ENOTSUP) {
            // A file system without renameat2's flags: two renames, the earlier output parked
            // under its .orbvp-old. name, where a later run finds it if this one is killed.
            const fs::path old = output_paths::old_path(target);
            err = 0;
            if (replace && std::rename(target.c_str(), old.c_str()) != 0) err = errno;
            if (!err && std::rename(staging.c_str(), target.c_str()) != 0) {
                err = errno;
                if (replace) std::rename(old.c_str(), target.c_str());
            }
            if (!err && replace) fs::remove_all(old, ec);
        } else if (!err && replace) {
            fs::remove_all(staging, ec);  // the exchange left the earlier output here
        }
        if (err == EEXIST) throw InputError(target_ + ": appeared while orbvp was running; nothing was replaced");
        if (err) throw InputError(target_ + ": cannot put the output in place (" + std::strerror(err) + ")");
        committed_ = true;
        InterruptCleanup::remove(staging_);
    }
}

void write_text_file(const std::string& path, const std::string& text) {
    write_text_file(path, [&](std::ostream& out) { out << text; });
}

void write_text_file(const std::string& path, const std::function<void(std::ostream&)>& write) {
    std::ofstream out(path, std::ios::binary);
    write(out);
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
}

}  // namespace orbvp
