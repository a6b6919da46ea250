// `orbvp sweep --backend slurm` through a real single-node Slurm that this test starts itself
// (local_slurm.hpp). The results equal a local sweep of the same spec; --no-wait then --collect
// gives them too.
#define BOOST_TEST_MODULE test_sweep_slurm
#include "tlm/testing/sc_test_main.hpp"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <thread>
#include <unistd.h>

#include "platform/host/child_process.hpp"
#include "tests/cli/cli_support.hpp"
#include "tests/cli/local_slurm.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("sweep_slurm");
    return t;
}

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
    orbvp::test::LocalSlurm cluster(tmp().dir / "slurm");
    // The node's partition, a time limit and both its CPUs per task: each task runs its two points at once.
    const std::string out =
        sweep(s + " -o " + slurm.string() + " --backend slurm --chunk 2 --partition local --time 10 --cpus-per-task 2");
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

// --uncertainty: the points' studies go to a job array of their own (uncertainty0.sbatch) beside
// the points' (batch0), and give what a local sweep gives, waited for or collected.
BOOST_AUTO_TEST_CASE(studied_sweep_through_job_arrays) {
    spec();  // two.yaml
    const std::string s = tmp() / "studied.yaml";
    std::ofstream(s) << "scenario: two.yaml\ngrid:\n  clock.hz: [100e6, 203e6]\nuncertainty: {samples: 3}\n";
    const fs::path local = tmp().dir / "studied_local", slurm = tmp().dir / "studied_slurm",
                   later = tmp().dir / "studied_later";
    sweep(s + " -o " + local.string() + " -j 2");
    const auto studies = [](const fs::path& out) {
        std::map<std::string, std::string> m;
        for (const auto& e : fs::directory_iterator(out / "uncertainty"))
            m[e.path().filename().string()] = slurp(e.path() / "uncertainty.json");
        return m;
    };
    orbvp::test::LocalSlurm cluster(tmp().dir / "slurm_studied");
    sweep(s + " -o " + slurm.string() + " --backend slurm --chunk 4");
    BOOST_TEST(fs::exists(slurm / "slurm" / "uncertainty0.sbatch"));
    BOOST_TEST(slurp(slurm / "results.csv") == slurp(local / "results.csv"));
    BOOST_TEST(studies(slurm) == studies(local));

    const std::string submitted = sweep(s + " -o " + later.string() + " --backend slurm --no-wait --chunk 4");
    BOOST_TEST(submitted.find(" and ") != std::string::npos, submitted);  // two job ids
    // the points' and the samples' run folders (a sample's is named after its technology file
    // variant's path, under its OUTDIR: not the local sweep's names)
    const auto reports = [](const fs::path& out) {
        std::size_t n = 0;
        for (const auto& e : fs::directory_iterator(out / "runs")) n += fs::exists(e.path() / "report.json") ? 1 : 0;
        return n;
    };
    bool done = false;
    for (int i = 0; i < 120 && !done; ++i) {
        done = reports(later) == reports(local);
        if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    BOOST_REQUIRE(done);
    sweep("--collect " + later.string());
    BOOST_TEST(slurp(later / "results.csv") == slurp(local / "results.csv"));
    BOOST_TEST(studies(later) == studies(local));
}
