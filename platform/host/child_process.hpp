// Starting another program without a shell: argv as given (no quoting, no globbing, no
// injection), stdout and stderr into files, the exit code back.
#pragma once
#include <string>
#include <vector>

namespace orbvp {

// The running program's own executable (/proc/self/exe), so a sweep starts the same orbvp.
std::string self_executable();

struct ChildExit {
    int code = -1;      // exit code; -1 when it could not start or was killed by a signal
    std::string error;  // why it could not start, or which signal ended it
    double cpu_s = 0;   // CPU time (user + system) of the child and the children it waited for
};

// Runs argv[0] (found on PATH when it has no '/') and waits for it. An empty file name leaves
// that stream to the parent's. Thread-safe: each call waits for its own pid only.
ChildExit run_child(const std::vector<std::string>& argv, const std::string& stdout_file = "",
                    const std::string& stderr_file = "");

// The two halves of run_child, for a child that runs while the parent works: start_child
// returns its pid (-1 with `error` set when it cannot start); its stdin is `stdin_fd` (-1:
// /dev/null), a descriptor the child gets as fd 0 and the parent keeps; it runs in the folder
// `cwd` (empty: the parent's), entered after its output files are opened. wait_child reaps it.
int start_child(const std::vector<std::string>& argv, const std::string& stdout_file, const std::string& stderr_file,
                int stdin_fd, std::string& error, const std::string& cwd = "");
ChildExit wait_child(int pid, const std::string& program);

}  // namespace orbvp
