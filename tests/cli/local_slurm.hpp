// A real single-node Slurm that a test starts itself: munged, slurmctld and slurmd on localhost
// with everything (key, sockets, state, spool, logs, pid files) in a scratch folder and ports of
// their own, stopped afterwards by their pid files. SLURM_CONF points sbatch and orbvp at it.
#pragma once
#include <boost/test/unit_test.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include "platform/host/child_process.hpp"
#include "tests/cli/cli_support.hpp"

namespace orbvp::test {

namespace fs = std::filesystem;

inline int run_daemon(const std::vector<std::string>& argv, const std::string& log) {
    return orbvp::run_child(argv, log, log).code;
}

// The cluster: started by the constructor, stopped (by pid file) by its stopper.
// Stops the daemons whose pid files are in `dir`. A member, not LocalSlurm's destructor, so it
// also runs when LocalSlurm's constructor fails half-way (a failed BOOST_REQUIRE throws).
struct DaemonStopper {
    fs::path dir;
    ~DaemonStopper() {
        for (const char* daemon : {"slurmd", "slurmctld", "munged"}) {
            std::ifstream in(dir / (std::string(daemon) + ".pid"));
            pid_t pid = 0;
            if (in >> pid && pid > 1) {
                ::kill(pid, SIGTERM);
                for (int i = 0; i < 50 && ::kill(pid, 0) == 0; ++i)
                    std::this_thread::sleep_for(std::chrono::milliseconds(100));
            }
        }
    }
};

struct LocalSlurm {
    fs::path dir;
    DaemonStopper stopper{dir};
    std::string conf = (dir / "slurm.conf").string();
    bool up = false;

    explicit LocalSlurm(fs::path where) : dir(std::move(where)) {
        fs::create_directories(dir / "state");
        fs::create_directories(dir / "spool");
        std::mt19937 rng{unsigned(::getpid())};  // braces: clang reads the parenthesised form as a function declaration
        std::string key(1024, '\0');
        for (auto& c : key) c = char(rng());
        const std::string keyfile = (dir / "munge.key").string();
        std::ofstream(keyfile, std::ios::binary) << key;
        fs::permissions(keyfile, fs::perms::owner_read | fs::perms::owner_write);
        const std::string d = dir.string();
        BOOST_REQUIRE_MESSAGE(run_daemon({"munged", "--force", "--socket=" + d + "/munge.sock", "--key-file=" + keyfile,
                                          "--pid-file=" + d + "/munged.pid", "--log-file=" + d + "/munged.log",
                                          "--seed-file=" + d + "/munged.seed"},
                                         d + "/munged.out") == 0,
                              "munged did not start: " << slurp(d + "/munged.out") << slurp(d + "/munged.log"));
        const int port = 20000 + int(::getpid() % 20000) * 2;  // two ports of our own
        std::ofstream(conf) << "ClusterName=orbvptest\nSlurmctldHost=localhost\nSlurmctldPort=" << port
                            << "\nSlurmdPort=" << port + 1 << "\nSlurmUser=root\nSlurmdUser=root\nAuthType=auth/munge\n"
                            << "AuthInfo=socket=" << d << "/munge.sock\nCredType=cred/munge\n"
                            << "StateSaveLocation=" << d << "/state\nSlurmdSpoolDir=" << d << "/spool\n"
                            << "SlurmctldPidFile=" << d << "/slurmctld.pid\nSlurmdPidFile=" << d << "/slurmd.pid\n"
                            << "SlurmctldLogFile=" << d << "/slurmctld.log\nSlurmdLogFile=" << d << "/slurmd.log\n"
                            << "ProctrackType=proctrack/linuxproc\nTaskPlugin=task/none\nSelectType=select/cons_tres\n"
                            << "SelectTypeParameters=CR_CPU\nReturnToService=2\n"
                            << "NodeName=localhost CPUs=2 State=UNKNOWN\n"
                            << "PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP\n";
        ::setenv("SLURM_CONF", conf.c_str(), 1);  // for sbatch/sinfo here and in orbvp sweep
        BOOST_REQUIRE_MESSAGE(run_daemon({"slurmctld", "-f", conf}, d + "/slurmctld.out") == 0, slurp(d + "/slurmctld."
                                                                                                          "log"));
        BOOST_REQUIRE_MESSAGE(run_daemon({"slurmd", "-f", conf, "-N", "localhost"}, d + "/slurmd.out") == 0,
                              slurp(d + "/slurm"
                                        "d."
                                        "log"));
        for (int i = 0; i < 60 && !up; ++i) {  // idle within a few seconds
            run_daemon({"sinfo", "-h", "-o", "%T"}, d + "/sinfo.out");
            up = slurp(d + "/sinfo.out").find("idle") != std::string::npos;
            if (!up) std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
        BOOST_REQUIRE_MESSAGE(up,
                              "the node did not come up: " << slurp(d + "/slurmctld.log") << slurp(d + "/slurmd.log"));
    }
};

}  // namespace orbvp::test
