// A long `orbvp run` does not keep every line of every frame: the peak resident memory of a run
// of 100 VGA frames exceeds that of 20 frames by less than kMaxGrowthMbPerFrame per extra frame.
// (Measured: 1.02 MB/frame when the traces were built in memory and the records were copied at
// each doubling; 0.73 MB/frame since they are streamed.) Each run is a child process of its
// own, so wait4 gives its peak alone.
#define BOOST_TEST_MODULE test_run_memory
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/cli_support.hpp"

namespace {

constexpr double kMaxGrowthMbPerFrame = 0.85;

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("run_memory");
    return t;
}

// Peak RSS in MB of `orbvp run` of the bundled frames cycled to `frames`; the run must succeed.
double peak_mb(int frames) {
    const std::string scenario = tmp() / ("long_" + std::to_string(frames) + ".yaml");
    std::ofstream(scenario) << "name: long\nframes:\n  folder: "
                            << std::filesystem::absolute("scenarios/frames/tum_fr3_office").string()
                            << "\n  repeat: " << frames << "\nparameters:\n  camera.fps: 30\n";
    const std::string out = tmp() / ("out_" + std::to_string(frames));
    const pid_t pid = fork();
    if (pid == 0) {
        execl(ORBVP_BIN, ORBVP_BIN, "run", scenario.c_str(), "-o", out.c_str(), "-q", static_cast<char*>(nullptr));
        _exit(127);
    }
    int status = 0;
    rusage u{};
    BOOST_REQUIRE(wait4(pid, &status, 0, &u) == pid);
    BOOST_REQUIRE_MESSAGE(WIFEXITED(status) && WEXITSTATUS(status) == 0, "orbvp run of " << frames << " frames failed");
    return double(u.ru_maxrss) / 1024;  // KB
}

}  // namespace

BOOST_AUTO_TEST_CASE(peak_memory_grows_slowly_with_the_frame_count) {
    if (orbvp::test::kAddressSanitizer) {
        BOOST_TEST_MESSAGE("skipped: ASan's quarantine keeps freed memory resident");
        return;
    }
    const double short_mb = peak_mb(20), long_mb = peak_mb(100);
    const double per_frame = (long_mb - short_mb) / 80;
    BOOST_TEST_MESSAGE("peak RSS: 20 frames " << short_mb << " MB, 100 frames " << long_mb << " MB: " << per_frame << " MB/frame");
    BOOST_TEST(per_frame < kMaxGrowthMbPerFrame);
}
