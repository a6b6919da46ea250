#include "platform/output/atomic_output.hpp"

#include <cerrno>
#include <cstdio>
#include <fcntl.h>
#include <fstream>
#include <nlohmann/json.hpp>
#include <iostream>
#include <set>
#include <stdexcept>
#include <unistd.h>

#include "platform/host/input_error.hpp"
#include "platform/host/interrupt_cleanup.hpp"
#include "platform/output/output_lock.hpp"
#include "platform/output/output_paths.hpp"
#include "tlm/config/input_file.hpp"

namespace orbvp {
namespace fs = std::filesystem;
namespace {

// A marker lists every file of its output: a run of 100 000 frames lists about 3 MB.
constexpr std::uintmax_t kMaxMarkerBytes = 64u << 20;

void write_marker(const fs::path& folder, const std::string& command, const std::vector<std::string>& files) {
    write_text_file((folder / kOutputMarker).string(),
                    nlohmann::json{{"written_by", command}, {"files", files}}.dump(1) + "\n");
}

// rename(2) with Linux's flags (RENAME_EXCHANGE, RENAME_NOREPLACE); 0 or an errno.
int rename_flags(const fs::path& from, const fs::path& to, unsigned flags) {
    return ::renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), flags) == 0 ? 0 : errno;
}

}  // namespace

std::optional<OutputMarker> read_output_marker(const fs::path& folder) {
    std::error_code ec;
    if (!fs::is_regular_file(fs::symlink_status(folder / kOutputMarker, ec))) return std::nullopt;
    std::string text;
    try {
        text = read_input_file((folder / kOutputMarker).string(), "output marker", kMaxMarkerBytes);
    } catch (const FileError&) {
        return std::nullopt;  // unreadable or oversized: no marker orbvp could have written
    }
    const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (!j.is_object() || !j.contains("written_by") || !j["written_by"].is_string() || !j.contains("files") ||
        !j["files"].is_array())
        return std::nullopt;
    OutputMarker m{j["written_by"].get<std::string>(), {}};
    if (m.written_by != "orbvp" && m.written_by.rfind("orbvp ", 0) != 0) return std::nullopt;
    for (const auto& f : j["files"])
        if (f.is_string()) m.files.insert(f.get<std::string>());
    return m;
}

void check_marker_owner(const fs::path& folder, const std::optional<OutputMarker>& marker, const std::string& command,
                        const std::string& signature) {
    if (!marker || marker->written_by == command) return;
    if (marker->written_by == "orbvp" && marker->files.count(signature)) return;
    const std::string by = marker->written_by == "orbvp" ? "an orbvp command other than `" + command + "`"
                                                         : "`" + marker->written_by + "`";
    throw InputError(folder.string() + ": was written by " + by + "; `" + command +
                     "` replaces only its own outputs: choose another folder");
}

void AtomicOutput::check_replaceable() const {
    const fs::path folder(target_);
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(folder, ec);
    if (!fs::exists(st)) return;
    if (fs::is_symlink(st))
        throw InputError(target_ + ": is a symbolic link; orbvp writes only into a new folder or one it wrote before");
    if (!fs::is_directory(st)) throw InputError(target_ + ": exists and is not a folder; orbvp will not replace it");
    if (fs::is_empty(folder, ec)) return;
    const std::optional<OutputMarker> marker = read_output_marker(folder);
    if (!marker)
        throw InputError(target_ + ": exists and is not an orbvp output (no " + kOutputMarker +
                         " marker); orbvp replaces only folders it wrote: choose a new folder");
    check_marker_owner(folder, marker, command_, signature_);
    // Replacing the earlier output removes it: whether it can be is checked now, not after the swap.
    std::vector<std::string> foreign;
    fs::path read_only;  // the first folder in it that cannot be emptied, the folder itself last
    for (const auto& f : output_paths::tree(folder)) {
        if (f != kOutputMarker && !marker->files.count(f)) foreign.push_back(f);
        const fs::path p = folder / f;
        if (read_only.empty() && fs::is_directory(fs::symlink_status(p, ec)) && ::access(p.c_str(), W_OK) != 0)
            read_only = p;
    }
    if (read_only.empty() && ::access(folder.c_str(), W_OK) != 0) read_only = folder;
    if (!foreign.empty()) {
        std::string list;
        for (std::size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
        if (foreign.size() > 5) list += ", ...";
        throw InputError(target_ + ": an earlier orbvp output that now also holds files orbvp did not write (" + list +
                         "); orbvp will not delete them: move them out or choose another folder");
    }
    if (!read_only.empty())
        throw InputError(read_only.string() +
                         ": is read-only, so orbvp could not remove the earlier output it would replace: "
                         "make it writable (chmod -R u+w) or choose another folder");
}

AtomicOutput::AtomicOutput(const std::string& target, const std::string& command, const std::string& signature)
    : command_(command), signature_(signature) {
    const fs::path t = output_paths::normalized(target);
    target_ = t.string();
    output_paths::check_not_root_or_cwd(t);
    check_replaceable();
    created_parents_ = output_paths::make_parents(t);
    if (!created_parents_.empty())
        InterruptCleanup::add_folders(created_parents_.back().string(), created_parents_.front().string());
    try {
        lock_ = std::make_unique<OutputLock>(t);
        check_replaceable();  // under the lock: what a writer that just ended left
    } catch (...) {
        lock_.reset();
        forget_parents();
        throw;
    }
    output_paths::remove_stale(t.parent_path(), kOutputMarker);
    const fs::path staging = fs::absolute(output_paths::staging_path(t));
    staging_ = staging.string();
    std::error_code ec;
    fs::remove_all(staging, ec);  // this process's own leftover, if any
    if (!fs::create_directory(staging, ec)) {
        lock_.reset();
        forget_parents();
        throw InputError(staging.parent_path().string() + ": cannot write the output folder here (" + ec.message() +
                         ")");
    }
    InterruptCleanup::add(staging_);
    write_marker(staging, command_, {});  // marks the staging tree as orbvp's, for the stale-tree cleanup
}

void AtomicOutput::forget_parents() {
    if (created_parents_.empty()) return;
    InterruptCleanup::remove(created_parents_.back().string());
    output_paths::remove_created(created_parents_);
    created_parents_.clear();
}

AtomicOutput::~AtomicOutput() {
    if (!committed_) {
        std::error_code ec;
        fs::remove_all(staging_, ec);
        InterruptCleanup::remove(staging_);
    }
    lock_.reset();
    if (!committed_) forget_parents();
    else if (!created_parents_.empty()) InterruptCleanup::remove(created_parents_.back().string());
}

void AtomicOutput::commit() {
    std::vector<std::string> files = output_paths::tree(staging_);
    files.erase(std::remove(files.begin(), files.end(), kOutputMarker), files.end());
    write_marker(staging_, command_, files);
    check_replaceable();  // it may have changed while the run worked (by hand: writers hold the lock)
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
            if (ec)                       // the new output is in place; say what is left rather than leave it unsaid
                std::cerr << "orbvp: warning: the earlier output of " << target_ << " could not be removed ("
                          << ec.message() << "); it is left as " << staging_ << "\n";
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
