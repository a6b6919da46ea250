#include "tlm/config/input_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace orbvp {
namespace {

std::string located(const std::string& file, int line, const std::string& key, const std::string& problem) {
    return file + (line > 0 ? ":" + std::to_string(line) : "") + (key.empty() ? "" : ": '" + printable(key) + "'") +
           ": " + problem;
}

// What a file that is not a regular one is, for the message.
const char* kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a folder";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

std::string system_reason(int err, const std::string& what) {
    return err == ENOENT ? "no such " + what : std::string("cannot read (") + std::strerror(err) + ")";
}

std::string mode_problem(mode_t mode) { return S_ISREG(mode) ? "" : std::string("is ") + kind_of(mode); }

template <class Bytes>
Bytes read_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
    const auto fail = [&](const std::string& why) { return FileError(path, 0, "", why); };
    if (const std::string why = input_file_problem(path, what); !why.empty()) throw fail(why);
    // O_NONBLOCK: should the path have become a FIFO since it was looked at, opening it still returns at once.
    const Fd f{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)};
    struct stat st {};
    if (f.fd < 0) throw fail(system_reason(errno, what));
    if (::fstat(f.fd, &st) != 0) throw fail(system_reason(errno, what));
    if (const std::string why = mode_problem(st.st_mode); !why.empty()) throw fail(why);
    const auto too_big = [&] {
        return fail("larger than " + std::to_string(max_bytes) + " bytes, the most a " + what + " may have");
    };
    if (std::uintmax_t(st.st_size) > max_bytes) throw too_big();
    Bytes out(std::size_t(st.st_size), 0);
    std::size_t have = 0;
    char more[65536];
    for (;;) {  // its size at fstat, then whatever it grew by since, up to the cap
        const bool sized = have < out.size();
        const ssize_t n = sized ? ::read(f.fd, reinterpret_cast<char*>(&out[0]) + have, out.size() - have)
                                : ::read(f.fd, more, sizeof more);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) throw fail(system_reason(errno, what));
        if (n == 0) break;
        if (!sized) out.insert(out.end(), more, more + n);
        have += std::size_t(n);
        if (have > max_bytes) throw too_big();
    }
    out.resize(have);
    return out;
}

}  // namespace

FileError::FileError(const std::string& file_, int line_, const std::string& key_, const std::string& problem_)
    : ParamError(located(file_, line_, key_, problem_)), file(file_), key(key_), problem(problem_), line(line_) {}

std::string input_file_problem(const std::string& path, const std::string& what) {
    struct stat st {};
    return ::stat(path.c_str(), &st) != 0 ? system_reason(errno, what) : mode_problem(st.st_mode);
}

std::string read_input_file(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
    return read_file<std::string>(path, what, max_bytes);
}

std::vector<unsigned char> read_input_bytes(const std::string& path, const std::string& what,
                                            std::uintmax_t max_bytes) {
    return read_file<std::vector<unsigned char>>(path, what, max_bytes);
}

}  // namespace orbvp
