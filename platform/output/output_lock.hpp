// One writer per output: a lock file `.NAME.orbvp-lock` beside the output, held with flock(2) by
// the live process that writes NAME. The kernel drops the lock when its process dies, however it
// dies, so a lock file left by a killed run is simply taken over by the next.
#pragma once
#include <filesystem>
#include <string>

namespace orbvp {

class OutputLock {
public:
    // Takes the lock of `target` (its parent folder exists), or throws InputError naming the
    // target and the process writing it.
    explicit OutputLock(const std::filesystem::path& target);
    ~OutputLock();  // removes the lock file and releases it
    OutputLock(const OutputLock&) = delete;
    OutputLock& operator=(const OutputLock&) = delete;

private:
    std::string path_;
    int fd_ = -1;
};

}  // namespace orbvp
