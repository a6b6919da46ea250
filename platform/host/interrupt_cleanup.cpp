#include "platform/host/interrupt_cleanup.hpp"

#include <cerrno>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
#include <pthread.h>
#include <mutex>
#include <stdexcept>
#include <sys/syscall.h>
#include <unistd.h>

namespace orbvp {
namespace {

constexpr int kSlots = 16;
constexpr std::size_t kPathMax = 4096;
constexpr int kMaxDepth = 8;  // orbvp's trees are 2 deep; anything deeper is left to the next run
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

// The handler may only read what is fully written: a slot's path is filled before `used` is set.
struct Slot {
    char path[kPathMax];
    volatile std::sig_atomic_t used;
    // Not 0: `path` is the innermost of folders to remove when empty, up to its first
    // `folders_from` characters (the outermost).
    std::size_t folders_from;
};
Slot g_slots[kSlots];
std::mutex g_mutex;  // between registering threads; the handler never takes it
bool g_installed = false;

// Linux's directory record as getdents64 returns it.
struct Dirent64 {
    unsigned long long d_ino;
    long long d_off;
    unsigned short d_reclen;
    unsigned char d_type;
    char d_name[1];
};

// A recursive delete that a signal handler may run: std::filesystem and nftw allocate, so this
// uses only system calls (openat, getdents64, unlinkat, close), and a static buffer per depth.
bool remove_tree(int parent, const char* name, int depth) {
    if (::unlinkat(parent, name, 0) == 0) return true;  // a file or a link
    const int fd = ::openat(parent, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return false;
    static char buffers[kMaxDepth][2048];
    char* buf = buffers[depth];
    for (;;) {
        ::lseek(fd, 0, SEEK_SET);
        const long n = ::syscall(SYS_getdents64, fd, buf, sizeof buffers[0]);
        if (n <= 0) break;
        bool removed = false, seen = false;
        for (long off = 0; off < n;) {
            const auto* e = reinterpret_cast<const Dirent64*>(buf + off);
            off += e->d_reclen;
            if (std::strcmp(e->d_name, ".") == 0 || std::strcmp(e->d_name, "..") == 0) continue;
            seen = true;
            if (e->d_type == DT_DIR || e->d_type == DT_UNKNOWN) {
                if (depth + 1 < kMaxDepth && remove_tree(fd, e->d_name, depth + 1)) removed = true;
            } else if (::unlinkat(fd, e->d_name, 0) == 0) {
                removed = true;
            }
        }
        if (!seen || !removed) break;
    }
    ::close(fd);
    return ::unlinkat(parent, name, AT_REMOVEDIR) == 0;
}

extern "C" void on_signal(int sig) {
    const int saved = errno;
    for (auto& s : g_slots)
        if (s.used && !s.folders_from) remove_tree(AT_FDCWD, s.path, 0);
    for (auto& s : g_slots) {
        if (!s.used || !s.folders_from) continue;
        // Each folder, then the one holding it: cut the path at its last '/' (in place: the
        // process ends after this).
        for (std::size_t n = std::strlen(s.path);
             n >= s.folders_from && ::unlinkat(AT_FDCWD, s.path, AT_REMOVEDIR) == 0;) {
            while (n > 0 && s.path[n - 1] != '/') --n;
            if (n == 0) break;
            s.path[--n] = '\0';
        }
    }
    // The signal is blocked while its handler runs: restoring the default action and raising it
    // ends the process as the signal would have, once this returns.
    std::signal(sig, SIG_DFL);
    ::raise(sig);
    errno = saved;
}

sigset_t held_signals() {
    sigset_t set;
    sigemptyset(&set);
    for (int s : kSignals) sigaddset(&set, s);
    return set;
}

}  // namespace

void InterruptCleanup::add(const std::string& path) { add_slot(path, 0); }

void InterruptCleanup::add_folders(const std::string& innermost, const std::string& outermost) {
    if (outermost.empty() || innermost.compare(0, outermost.size(), outermost) != 0)
        throw std::logic_error("InterruptCleanup: " + innermost + " is not below " + outermost);
    add_slot(innermost, outermost.size());
}

void InterruptCleanup::add_slot(const std::string& path, std::size_t folders_from) {
    if (path.empty() || path[0] != '/' || path.size() >= kPathMax)
        throw std::logic_error("InterruptCleanup: needs an absolute path: " + path);
    std::lock_guard<std::mutex> lock(g_mutex);
    if (!g_installed) {
        struct sigaction sa {};
        sa.sa_handler = on_signal;
        sa.sa_mask = held_signals();
        for (int s : kSignals) {
            struct sigaction old {};
            ::sigaction(s, nullptr, &old);
            if (old.sa_handler == SIG_IGN) continue;  // started with the signal ignored (nohup): keep it so
            ::sigaction(s, &sa, nullptr);
        }
        g_installed = true;
    }
    for (auto& s : g_slots)
        if (!s.used) {
            std::memcpy(s.path, path.c_str(), path.size() + 1);
            s.folders_from = folders_from;
            s.used = 1;
            return;
        }
    throw std::logic_error("InterruptCleanup: too many temporary outputs at once");
}

void InterruptCleanup::remove(const std::string& path) {
    std::lock_guard<std::mutex> lock(g_mutex);
    for (auto& s : g_slots)
        if (s.used && path == s.path) s.used = 0;
}

SignalsHeld::SignalsHeld() {
    const sigset_t set = held_signals();
    ::pthread_sigmask(SIG_BLOCK, &set, &old_);
}

SignalsHeld::~SignalsHeld() { ::pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

}  // namespace orbvp
