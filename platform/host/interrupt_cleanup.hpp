// What a Ctrl-C or a kill must not leave behind: the temporary output trees of a run, its lock
// file and the folders it created to hold them. While a path is registered, SIGINT, SIGTERM and
// SIGHUP remove it (trees and files first, then the folders, innermost first, if empty) and then
// end the process with the signal's default action (so the shell still sees "killed by SIGINT"). SIGKILL cannot be caught:
// the next run removes what such a run left (see AtomicOutput).
#pragma once
#include <csignal>
#include <string>

namespace orbvp {

class InterruptCleanup {
public:
    // Registers an absolute path for removal at a signal; installs the handlers on first use.
    static void add(const std::string& path);
    // Registers the folders orbvp created from `outermost` down to `innermost` (a folder below
    // it), each to be removed, innermost first, only when empty. remove(innermost) unregisters.
    static void add_folders(const std::string& innermost, const std::string& outermost);
    static void remove(const std::string& path);

private:
    static void add_slot(const std::string& path, std::size_t folders_from);
};

// Holds SIGINT, SIGTERM and SIGHUP back for its lifetime, so a signal cannot split a sequence of
// renames that must happen together; a signal that arrives meanwhile is delivered at the end.
class SignalsHeld {
public:
    SignalsHeld();
    ~SignalsHeld();
    SignalsHeld(const SignalsHeld&) = delete;
    SignalsHeld& operator=(const SignalsHeld&) = delete;

private:
    sigset_t old_;
};

}  // namespace orbvp
