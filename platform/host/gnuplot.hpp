// gnuplot in a private folder of its own, so that no path, name or label a user typed ever
// reaches gnuplot's command language (where a quote or a backtick in a file name would run a
// command or truncate a file): orbvp writes the data there under fixed names, gnuplot runs there
// and writes its pictures there under fixed names, and orbvp moves them into place.
#pragma once
#include <string>

namespace orbvp {

// `text` as the inside of a gnuplot single-quoted string: printable ASCII but for quotes, the
// backslash, the backtick, '$' and '@'; any other byte becomes '?'. For labels only: every
// label orbvp draws is its own (block, parameter and figure names), this keeps it so.
std::string gnuplot_text(const std::string& text);

// One gnuplot process that reads its commands as they are sent: started before the work whose
// results it plots, so its start-up (libraries, fonts: about a fifth of its time) overlaps that
// work, and each plot is drawn on another core while the caller goes on.
class GnuplotSession {
public:
    // Makes the private folder (under the system's temporary folder) and starts gnuplot in it;
    // throws std::runtime_error when either cannot be done.
    GnuplotSession();
    // Closes gnuplot's input, waits for it and removes the private folder, so neither outlives
    // the session.
    ~GnuplotSession();
    GnuplotSession(const GnuplotSession&) = delete;
    GnuplotSession& operator=(const GnuplotSession&) = delete;

    // Where orbvp writes the data file `name` that a script reads as 'name'; a fixed name of
    // orbvp's (fixed_name; std::logic_error otherwise).
    std::string file(const std::string& name) const;
    // Letters, digits, '_', '-' and '.' only, not starting with '.'.
    static bool fixed_name(const std::string& name);
    // Commands (whole lines); gnuplot runs them while the caller goes on.
    void send(const std::string& commands);
    // Waits until everything sent is drawn; throws std::runtime_error with gnuplot's messages when
    // it reported an error or died.
    void finish();
    // After finish(): moves the picture the scripts wrote as 'name' to `destination`; false when
    // gnuplot wrote no such file.
    bool take(const std::string& name, const std::string& destination) const;

private:
    void close_input();
    void stop();

    std::string folder_, log_;
    int pid_ = -1, input_ = -1;
    bool lost_ = false;  // a send found gnuplot gone: finish() says why
};

}  // namespace orbvp
