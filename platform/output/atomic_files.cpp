#include "platform/output/atomic_files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "platform/host/input_error.hpp"
#include "platform/host/interrupt_cleanup.hpp"
#include "platform/output/output_paths.hpp"

namespace orbvp {
namespace fs = std::filesystem;

bool starts_with_line(const fs::path& file, const std::string& first_line) {
    std::ifstream in(file, std::ios::binary);
    std::string line;
    return in && std::getline(in, line) && line == first_line;
}

AtomicFiles::AtomicFiles(std::vector<File> files, const std::vector<std::string>& inputs) {
    std::error_code ec;
    for (const auto& f : files) {
        const fs::path t = output_paths::normalized(f.path);
        const std::string name = t.string();
        const fs::file_status st = fs::symlink_status(t, ec);
        for (const auto& in : inputs)
            if (fs::exists(st) && fs::equivalent(t, in, ec))
                throw InputError(name + ": is the input " + in + "; give the output another name");
        if (fs::is_directory(st))
            throw InputError(name + ": is a folder; give a file name, e.g. " + name + "/features.csv");
        if (fs::is_symlink(st)) throw InputError(name + ": is a symbolic link; orbvp will not replace it");
        if (fs::exists(st) && !fs::is_regular_file(st)) throw InputError(name + ": is not a regular file");
        if (fs::exists(st) && !f.written_by_orbvp(t))
            throw InputError(name + ": exists and was not written by orbvp; it is left alone: choose another name");
        for (const auto& other : targets_)
            if (other == name) throw InputError(name + ": named twice as an output");
        targets_.push_back(name);
    }
    for (const auto& t : targets_) {
        const auto made = output_paths::make_parents(t);
        created_parents_.insert(created_parents_.end(), made.begin(), made.end());
        output_paths::remove_stale(fs::path(t).parent_path(), "");
    }
    for (const auto& t : targets_) {
        const std::string s = fs::absolute(output_paths::staging_path(t)).string();
        std::FILE* probe = std::fopen(s.c_str(), "wb");  // proves the folder writable before any work
        if (!probe) {
            const std::string why = std::strerror(errno);
            for (const auto& done : staging_) fs::remove(done, ec);
            output_paths::remove_created(created_parents_);
            throw InputError(fs::path(t).parent_path().string() + ": cannot write " + fs::path(t).filename().string() +
                             " here (" + why + ")");
        }
        std::fclose(probe);
        staging_.push_back(s);
        InterruptCleanup::add(s);
    }
}

AtomicFiles::~AtomicFiles() {
    if (committed_) return;
    std::error_code ec;
    for (const auto& s : staging_) {
        fs::remove(s, ec);
        InterruptCleanup::remove(s);
    }
    output_paths::remove_created(created_parents_);
}

void AtomicFiles::commit() {
    SignalsHeld held;  // the files land together: no signal between the renames
    for (std::size_t i = 0; i < targets_.size(); ++i)
        if (std::rename(staging_[i].c_str(), targets_[i].c_str()) != 0)
            throw InputError(targets_[i] + ": cannot put the output in place (" + std::strerror(errno) + ")");
    committed_ = true;
    for (const auto& s : staging_) InterruptCleanup::remove(s);
}

}  // namespace orbvp
