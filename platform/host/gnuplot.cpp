#include "platform/host/gnuplot.hpp"

#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

#include "platform/host/child_process.hpp"
#include "platform/host/interrupt_cleanup.hpp"

namespace orbvp {
namespace fs = std::filesystem;

std::string gnuplot_text(const std::string& text) {
    std::string s;
    for (const char c : text) {
        const bool plain = c >= ' ' && c <= '~' && !std::strchr("'\"\\`$@", c);
        s += plain ? c : '?';
    }
    return s;
}

bool GnuplotSession::fixed_name(const std::string& name) {
    if (name.empty() || name[0] == '.') return false;
    for (const char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
    return true;
}

namespace {

std::string private_folder() {
    std::error_code ec;
    fs::path base = fs::temp_directory_path(ec);
    if (ec) base = "/tmp";
    std::string t = (fs::absolute(base, ec) / "orbvp-gnuplot.XXXXXX").string();
    if (!::mkdtemp(t.data()))
        throw std::runtime_error("gnuplot: cannot make a private folder in " + base.string() + " (" +
                                 std::strerror(errno) + ")");
    return t;
}

}  // namespace

GnuplotSession::GnuplotSession() : folder_(private_folder()), log_(folder_ + "/gnuplot.log") {
    InterruptCleanup::add(folder_);
    // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a gnuplot that died as an
    // error instead of killing orbvp with SIGPIPE.
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
        const int err = errno;
        stop();
        throw std::runtime_error(std::string("gnuplot: cannot create its input (") + std::strerror(err) + ")");
    }
    std::string error;
    pid_ = start_child({"gnuplot"}, log_, log_, fds[1], error, folder_);
    ::close(fds[1]);
    input_ = fds[0];
    if (pid_ < 0) {
        stop();
        throw std::runtime_error(error + " (is gnuplot installed? run ./bootstrap.sh)");
    }
}

GnuplotSession::~GnuplotSession() { stop(); }

void GnuplotSession::stop() {
    close_input();
    if (pid_ >= 0) wait_child(pid_, "gnuplot");
    pid_ = -1;
    std::error_code ec;
    fs::remove_all(folder_, ec);
    InterruptCleanup::remove(folder_);
}

void GnuplotSession::close_input() {
    if (input_ >= 0) ::close(input_);
    input_ = -1;
}

std::string GnuplotSession::file(const std::string& name) const {
    if (!fixed_name(name)) throw std::logic_error("gnuplot: not a fixed file name: " + name);
    return folder_ + "/" + name;
}

void GnuplotSession::send(const std::string& commands) {
    for (std::size_t done = 0; done < commands.size() && !lost_;) {
        const ssize_t n = ::send(input_, commands.data() + done, commands.size() - done, MSG_NOSIGNAL);
        if (n > 0) done += std::size_t(n);
        else if (errno != EINTR) lost_ = true;  // gnuplot has gone; finish() reports its exit
    }
}

void GnuplotSession::finish() {
    close_input();  // end of input: gnuplot draws what it has and exits
    const ChildExit e = wait_child(pid_, "gnuplot");
    pid_ = -1;
    if (e.error.empty() && e.code == 0 && !lost_) return;
    std::ifstream in(log_);
    std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (said.size() > 2000) said = said.substr(0, 2000) + "...";
    throw std::runtime_error("gnuplot failed" +
                             (e.error.empty() ? " (exit " + std::to_string(e.code) + ")" : ": " + e.error) +
                             (said.empty() ? std::string() : ": " + said));
}

bool GnuplotSession::take(const std::string& name, const std::string& destination) const {
    const std::string from = file(name);
    std::error_code ec;
    if (!fs::is_regular_file(from, ec)) return false;
    fs::rename(from, destination, ec);
    if (ec == std::errc::cross_device_link)  // the temporary folder is often another file system
        fs::copy_file(from, destination, fs::copy_options::overwrite_existing, ec);
    if (ec) throw std::runtime_error(destination + ": cannot write (" + ec.message() + ")");
    return true;
}

}  // namespace orbvp
