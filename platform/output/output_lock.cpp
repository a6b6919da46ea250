#include "platform/output/output_lock.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "platform/host/input_error.hpp"
#include "platform/host/interrupt_cleanup.hpp"
#include "platform/output/output_paths.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

// The pid a lock file names, for the message; empty when it names none.
std::string holder(int fd) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string s(buf, n > 0 ? std::size_t(n) : 0);
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s.find_first_not_of("0123456789") == std::string::npos ? s : std::string();
}

}  // namespace

OutputLock::OutputLock(const fs::path& target) {
    const fs::path abs = fs::absolute(target);
    path_ = output_paths::lock_path(abs).string();
    // A holder removes the file when it is done: a lock taken on a file already unlinked (or
    // replaced) is no lock, so take it again on the file now at the path.
    for (int attempt = 0; attempt < 100; ++attempt) {
        fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
        if (fd_ < 0)
            throw InputError(abs.parent_path().string() + ": cannot write the output's lock file here (" +
                             std::strerror(errno) + ")");
        if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
            const std::string pid = holder(fd_);
            ::close(fd_);
            fd_ = -1;
            throw InputError(target.string() + ": another orbvp" + (pid.empty() ? "" : " (pid " + pid + ")") +
                             " is writing this output now; wait for it to end or choose another output");
        }
        struct stat held {
        }, now{};
        if (::fstat(fd_, &held) == 0 && ::lstat(path_.c_str(), &now) == 0 && held.st_ino == now.st_ino &&
            held.st_dev == now.st_dev) {
            const std::string pid = std::to_string(::getpid()) + "\n";
            const bool noted =
                ::ftruncate(fd_, 0) == 0 && ::pwrite(fd_, pid.data(), pid.size(), 0) == ssize_t(pid.size());
            (void)noted;  // the pid only makes the message of a refused second writer clearer
            InterruptCleanup::add(path_);
            return;
        }
        ::close(fd_);
        fd_ = -1;
    }
    throw InputError(target.string() + ": its lock file keeps changing; is another orbvp writing it?");
}

OutputLock::~OutputLock() {
    InterruptCleanup::remove(path_);
    ::unlink(path_.c_str());  // while still held: a process waiting on the old file then retries
    ::close(fd_);
}

}  // namespace orbvp
