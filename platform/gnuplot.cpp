#include "platform/gnuplot.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/socket.h>
#include <unistd.h>

#include "platform/atomic_output.hpp"
#include "platform/child_process.hpp"

namespace orbvp {

void run_gnuplot(const std::string& script) {
    const ChildExit e = run_child({"gnuplot", script}, script + ".log", script + ".log");
    if (!e.error.empty() || e.code != 0)
        throw std::runtime_error("gnuplot failed on " + script + (e.error.empty() ? "" : ": " + e.error) + " (see " +
                                 script + ".log; is gnuplot installed? run ./bootstrap.sh)");
}

void plot_with_gnuplot(const std::string& script, const std::string& text) {
    write_text_file(script, text);
    run_gnuplot(script);
    std::filesystem::remove(script);
    std::filesystem::remove(script + ".log");
}

GnuplotSession::GnuplotSession(std::string log) : log_(std::move(log)) {
    // A socket rather than a pipe: send() with MSG_NOSIGNAL reports a gnuplot that died as an
    // error instead of killing orbvp with SIGPIPE.
    int fds[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
        throw std::runtime_error(std::string("gnuplot: cannot create its input (") + std::strerror(errno) + ")");
    std::string error;
    pid_ = start_child({"gnuplot"}, log_, log_, fds[1], error);
    ::close(fds[1]);
    input_ = fds[0];
    if (pid_ < 0) {
        close_input();
        throw std::runtime_error(error + " (is gnuplot installed? run ./bootstrap.sh)");
    }
}

GnuplotSession::~GnuplotSession() {
    close_input();
    if (pid_ >= 0) wait_child(pid_, "gnuplot");
}

void GnuplotSession::close_input() {
    if (input_ >= 0) ::close(input_);
    input_ = -1;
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
    if (e.error.empty() && e.code == 0 && !lost_) {
        std::filesystem::remove(log_);
        return;
    }
    std::ifstream in(log_);
    std::string said((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (said.size() > 2000) said = said.substr(0, 2000) + "...";
    throw std::runtime_error("gnuplot failed" + (e.error.empty() ? " (exit " + std::to_string(e.code) + ")" : ": " + e.error) +
                             (said.empty() ? std::string() : ": " + said));
}

}  // namespace orbvp
