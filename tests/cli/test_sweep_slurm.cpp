// `orbvp sweep --backend slurm` through a real single-node Slurm that this test starts itself:
// munged, slurmctld and slurmd on localhost with everything (key, sockets, state, spool, logs,
// pid files) in a scratch folder and ports of its own, stopped afterwards by their pid files.
// The results equal a local sweep of the same spec; --no-wait then --collect gives them too.
#define BOOST_TEST_MODULE test_sweep_slurm
#include "tlm/testing/sc_test_main.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <thread>
#include <unistd.h>

#include "platform/host/child_process.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("sweep_slurm");
    return t;
}

int run(const std::vector<std::string>& argv, const std::string& log) { return orbvp::run_child(argv, log, log).code; }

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
    fs::path dir = tmp().dir / "slurm";
    DaemonStopper stopper{dir};
    std::string conf = (dir / "slurm.conf").string();
    bool up = false;

    LocalSlurm() {
        fs::create_directories(dir / "state");
        fs::create_directories(dir / "spool");
        std::mt19937 rng{unsigned(::getpid())};  // braces: clang reads the parenthesised form as a function declaration
        std::string key(1024, '\0');
        for (auto& c : key) c = char(rng());
        const std::string keyfile = (dir / "munge.key").string();
        std::ofstream(keyfile, std::ios::binary) << key;
        fs::permissions(keyfile, fs::perms::owner_read | fs::perms::owner_write);
        const std::string d = dir.string();
        BOOST_REQUIRE_MESSAGE(run({"munged", "--force", "--socket=" + d + "/munge.sock", "--key-file=" + keyfile,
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
        BOOST_REQUIRE_MESSAGE(run({"slurmctld", "-f", conf}, d + "/slurmctld.out") == 0, slurp(d + "/slurmctld.log"));
        BOOST_REQUIRE_MESSAGE(run({"slurmd", "-f", conf, "-N", "localhost"}, d + "/slurmd.out") == 0, slurp(d + "/slurm"
                                                                                                                "d."
                                                                                                                "log"));
        for (int i = 0; i < 60 && !up; ++i) {  // idle within a few seconds
            run({"sinfo", "-h", "-o", "%T"}, d + "/sinfo.out");
            up = slurp(d + "/sinfo.out").find("idle") != std::string::npos;
            if (!up) std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
        BOOST_REQUIRE_MESSAGE(up,
                              "the node did not come up: " << slurp(d + "/slurmctld.log") << slurp(d + "/slurmd.log"));
    }
};

std::string sweep(const std::string& args) {
    const auto r = orbvp::test::run_program(ORBVP_BIN, "sweep " + args, tmp());
    BOOST_TEST_INFO("orbvp sweep " << args << ": " << r.output());
    BOOST_TEST(r.code == 0);
    return r.output();
}

std::string spec() {
    std::ofstream(tmp() / "two.yaml") << "frames:\n  files: [" << orbvp::test::bundled_frame(0) << ", "
                                      << orbvp::test::bundled_frame(1) << "]\n";
    const std::string p = tmp() / "spec.yaml";
    std::ofstream(p) << "scenario: two.yaml\ngrid:\n  clock.hz: [100e6, 150e6, 203e6]\n";
    return p;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sweep_through_a_job_array) {
    const std::string s = spec();
    const fs::path local = tmp().dir / "local", slurm = tmp().dir / "slurm_out", later = tmp().dir / "later";
    sweep(s + " -o " + local.string() + " -j 2");
    LocalSlurm cluster;
    const std::string out = sweep(s + " -o " + slurm.string() + " --backend slurm --chunk 2");
    BOOST_TEST(out.find("job array of 2 tasks") != std::string::npos, out);
    BOOST_TEST(slurp(slurm / "results.csv") == slurp(local / "results.csv"));
    BOOST_TEST(fs::exists(slurm / "slurm" / "batch0_1.log"));  // the second array task ran

    const std::string submitted = sweep(s + " -o " + later.string() + " --backend slurm --no-wait");
    BOOST_TEST(submitted.find("orbvp sweep --collect") != std::string::npos, submitted);
    BOOST_TEST(!fs::exists(later / "results.csv"));
    bool done = false;
    for (int i = 0; i < 120 && !done; ++i) {  // all three run folders appear as the tasks finish
        done = true;
        for (const auto& e : fs::directory_iterator(local / "runs"))
            if (e.is_directory()) done = done && fs::exists(later / "runs" / e.path().filename() / "report.json");
        if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    BOOST_REQUIRE(done);
    sweep("--collect " + later.string());
    BOOST_TEST(slurp(later / "results.csv") == slurp(local / "results.csv"));
}
