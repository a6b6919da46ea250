#include "platform/host/child_process.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <stdexcept>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace orbvp {

std::string self_executable() {
    char buf[4096];
    const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    if (n <= 0) throw std::runtime_error(std::string("/proc/self/exe: cannot read (") + std::strerror(errno) + ")");
    return std::string(buf, std::size_t(n));
}

int start_child(const std::vector<std::string>& argv, const std::string& stdout_file, const std::string& stderr_file,
                int stdin_fd, std::string& error, const std::string& cwd) {
    if (argv.empty()) {
        error = "no program given";
        return -1;
    }
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    if (stdin_fd >= 0) posix_spawn_file_actions_adddup2(&actions, stdin_fd, STDIN_FILENO);
    else posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    if (!stdout_file.empty())
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
    if (!stderr_file.empty() && stderr_file == stdout_file)  // one log, in the order written
        posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    else if (!stderr_file.empty())
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                         0644);
    if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
    std::vector<char*> args;
    for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    pid_t pid = 0;
    const int rc = argv[0].find('/') == std::string::npos
                       ? posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ)
                       : posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        error = argv[0] + ": cannot start (" + std::strerror(rc) + ")";
        return -1;
    }
    return int(pid);
}

ChildExit wait_child(int pid, const std::string& program) {
    ChildExit r;
    int status = 0;
    rusage usage{};
    while (::wait4(pid_t(pid), &status, 0, &usage) < 0)
        if (errno != EINTR) {
            r.error = program + ": lost track of the process (" + std::strerror(errno) + ")";
            return r;
        }
    r.cpu_s = double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
              1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
    if (WIFEXITED(status)) {
        r.code = WEXITSTATUS(status);
        // posix_spawnp reports a missing program as exit 127 of the child
        if (r.code == 127) r.error = program + ": not found or not executable";
    } else if (WIFSIGNALED(status)) {
        r.error = program + ": killed by signal " + std::to_string(WTERMSIG(status)) + " (" +
                  strsignal(WTERMSIG(status)) + ")";
    }
    return r;
}

ChildExit run_child(const std::vector<std::string>& argv, const std::string& stdout_file,
                    const std::string& stderr_file) {
    ChildExit r;
    const int pid = start_child(argv, stdout_file, stderr_file, -1, r.error);
    if (pid < 0) return r;
    return wait_child(pid, argv[0]);
}

}  // namespace orbvp
