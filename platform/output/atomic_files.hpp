// Output files that appear together or not at all (extract's OUT.csv + OUT.json), under the same
// rules as an output folder (AtomicOutput): each is written under a temporary name beside it and
// renamed into place; a folder, a symbolic link, one of the run's inputs, or an existing file
// orbvp did not write is never replaced (InputError, before any work).
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace orbvp {

class AtomicFiles {
public:
    struct File {
        std::string path;
        // true when an existing file at `path` is one orbvp wrote (it may then be replaced)
        std::function<bool(const std::filesystem::path&)> written_by_orbvp;
    };
    // `inputs`: files the run reads, never to be replaced.
    AtomicFiles(std::vector<File> files, const std::vector<std::string>& inputs);
    ~AtomicFiles();
    AtomicFiles(const AtomicFiles&) = delete;
    AtomicFiles& operator=(const AtomicFiles&) = delete;

    const std::string& target(std::size_t i) const { return targets_.at(i); }   // normalised
    const std::string& staging(std::size_t i) const { return staging_.at(i); }  // write file i here
    void commit();                                                              // rename them all

private:
    std::vector<std::string> targets_, staging_;
    std::vector<std::filesystem::path> created_parents_;
    bool committed_ = false;
};

// For the files a sweep rewrites in its own OUTDIR as points complete (results, answer).
inline bool rewritten_by_sweep(const std::filesystem::path&) { return true; }

// An existing file starts with `first_line`: how orbvp recognises a feature CSV it wrote.
bool starts_with_line(const std::filesystem::path& file, const std::string& first_line);

}  // namespace orbvp
