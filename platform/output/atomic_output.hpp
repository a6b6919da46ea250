// An output folder (OUTDIR) that never costs the user a file:
// - a command replaces only a folder it wrote before: every OUTDIR gets a marker file
//   (kOutputMarker) naming the command and listing what it put there. An existing OUTDIR without
//   the marker, with another command's marker, holding anything the marker does not list, or
//   that cannot be removed whole (a read-only folder in it), is refused (InputError) before any
//   work starts; an empty folder is taken as new;
// - one writer at a time: a live command holds the OUTDIR's lock (OutputLock) from the check to
//   the swap, so a second one into the same OUTDIR is refused instead of replacing its output;
// - the new tree is written beside the target under a temporary name (staging()) and swapped in
//   with renames only (an atomic exchange where the file system has it), so a failed or killed
//   run leaves the earlier output as it was;
// - SIGINT/SIGTERM/SIGHUP remove the temporary tree, the lock and the parent folders the command
//   created (InterruptCleanup); trees left by runs that were killed beyond that are removed by
//   the next run into the same folder.
#pragma once
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace orbvp {

class OutputLock;

// The marker's name in every OUTDIR; a JSON object {"written_by": "orbvp run", "files": [...]}.
inline constexpr const char* kOutputMarker = ".orbvp-output";

// What a folder's marker says: the command that wrote the folder ("orbvp run", "orbvp sweep",
// ...; "orbvp" from versions that did not say which) and what it wrote there.
struct OutputMarker {
    std::string written_by;
    std::set<std::string> files;
};
// `folder`'s marker, or nothing when it has none that orbvp could have written.
std::optional<OutputMarker> read_output_marker(const std::filesystem::path& folder);
// Throws InputError unless `folder` has no marker or one of `command`'s: the message names
// the command that wrote it. A marker of the versions that named no command counts as
// `command`'s when it lists `signature`, the file only that command writes.
void check_marker_owner(const std::filesystem::path& folder, const std::optional<OutputMarker>& marker,
                        const std::string& command, const std::string& signature);

class AtomicOutput {
public:
    // Checks `target` for `command` ("orbvp run"; `signature` as for check_marker_owner; see
    // above; also refuses "/", the current folder and a trailing file), takes its lock and
    // creates the staging folder: throws InputError naming the path and what is wrong.
    AtomicOutput(const std::string& target, const std::string& command, const std::string& signature);
    ~AtomicOutput();
    AtomicOutput(const AtomicOutput&) = delete;
    AtomicOutput& operator=(const AtomicOutput&) = delete;

    const std::string& target() const { return target_; }    // normalised: no trailing slash
    const std::string& staging() const { return staging_; }  // write here (the folder exists)
    void commit();                                           // swap staging in for target

private:
    void check_replaceable() const;
    void forget_parents();  // removes the parent folders this created, as long as they are empty

    std::string target_, staging_, command_, signature_;
    std::vector<std::filesystem::path> created_parents_;
    std::unique_ptr<OutputLock> lock_;
    bool committed_ = false;
};

// Writes text to a file or throws std::runtime_error naming it.
void write_text_file(const std::string& path, const std::string& text);
// The same for a file whose text `write` streams out (a long run's traces are too large to build
// in memory first).
void write_text_file(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace orbvp
