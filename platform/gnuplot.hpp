// gnuplot, started without a shell: on a script file, or as a session fed through a socket.
#pragma once
#include <string>

namespace orbvp {

// Runs gnuplot on `script`, its messages into script + ".log"; throws std::runtime_error naming
// the script when gnuplot fails or is missing.
void run_gnuplot(const std::string& script);

// Writes `text` to the script file, runs gnuplot on it, then removes the script and its log.
void plot_with_gnuplot(const std::string& script, const std::string& text);

// One gnuplot process that reads its commands as they are sent: started before the work whose
// results it plots, so its start-up (libraries, fonts: about a fifth of its time) overlaps that
// work, and each plot is drawn on another core while the caller goes on. Its messages go to
// `log`. The destructor closes its input and waits for it, so no process outlives the session.
class GnuplotSession {
public:
    explicit GnuplotSession(std::string log);  // throws std::runtime_error when gnuplot cannot start
    ~GnuplotSession();
    GnuplotSession(const GnuplotSession&) = delete;
    GnuplotSession& operator=(const GnuplotSession&) = delete;

    // Commands (whole lines); gnuplot runs them while the caller goes on.
    void send(const std::string& commands);
    // Waits until everything sent is drawn; throws std::runtime_error with gnuplot's messages when
    // it reported an error or died. Removes the log when it succeeded.
    void finish();

private:
    void close_input();

    std::string log_;
    int pid_ = -1, input_ = -1;
    bool lost_ = false;  // a send found gnuplot gone: finish() says why
};

}  // namespace orbvp
