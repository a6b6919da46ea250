// An output folder (OUTDIR) that never costs the user a file:
// - orbvp replaces only a folder it wrote before: every OUTDIR gets a marker file
//   (kOutputMarker) listing what orbvp put there. An existing OUTDIR without the marker, or
//   holding anything the marker does not list, is refused (InputError) before any work starts;
//   an empty folder is taken as new;
// - the new tree is written beside the target under a temporary name (staging()) and swapped in
//   with renames only (an atomic exchange where the file system has it), so a failed or killed
//   run leaves the earlier output as it was;
// - SIGINT/SIGTERM/SIGHUP remove the temporary tree (InterruptCleanup); trees left by runs that
//   were killed beyond that are removed by the next run into the same folder.
#pragma once
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace orbvp {

// The marker's name in every OUTDIR; a JSON object {"written_by": "orbvp", "files": [...]}.
inline constexpr const char* kOutputMarker = ".orbvp-output";

class AtomicOutput {
public:
    // Checks `target` (see above; also refuses "/", the current folder and a trailing file)
    // and creates the staging folder: throws InputError naming the path and what is wrong.
    explicit AtomicOutput(const std::string& target);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::string& target() const { return target_; }    // normalised: no trailing slash
    const std::string& staging() const { return staging_; }  // write here (the folder exists)
    void commit();                                           // swap staging in for target

private:
    std::string target_, staging_;
    std::vector<std::filesystem::path> created_parents_;
    bool committed_ = false;
};

// Throws InputError unless `folder` is absent, empty, or an orbvp output holding only the files
// its marker lists.
void check_replaceable_output(const std::filesystem::path& folder);

// Writes text to a file or throws std::runtime_error naming it.
void write_text_file(const std::string& path, const std::string& text);
// The same for a file whose text `write` streams out (a long run's traces are too large to build
// in memory first).
void write_text_file(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace orbvp
