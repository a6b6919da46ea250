// A long `orbvp run` does not keep what it traced of every frame: the peak resident memory of a
// run of 100 VGA frames exceeds that of 20 frames by less than a bound per extra frame. Each run
// is a child process of its own, so wait4 gives its peak alone (gnuplot's, its child, included).
//  - With power.window_us = 10000 the power windows are few and the growth left is what orbvp
//    keeps per frame: measured 0.004-0.007 MB/frame since the traces are written as the run goes
//    (0.69 MB/frame when trace.json and trace.vcd were written from records of the whole run).
//  - With the default 100 µs windows the peak was gnuplot's, drawing power.png from every window
//    of every stacked area (0.45 MB/frame); it now draws at most PowerTrace::kPlotPoints points
//    an area: measured 0.00-0.01 MB/frame (0.74 before the traces were streamed).
#define BOOST_TEST_MODULE test_run_memory
#include <boost/test/unit_test.hpp>

#include <fstream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tests/cli/cli_support.hpp"

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("run_memory");
    return t;
}

// Peak RSS in MB of `orbvp run` of the bundled frames cycled to `frames` with power windows of
// `window_us`; the run must succeed.
double peak_mb(int frames, int window_us) {
    const std::string id = std::to_string(frames) + "_" + std::to_string(window_us);
    const std::string scenario = tmp() / ("long_" + id + ".yaml");
    std::ofstream(scenario) << "name: long\nframes:\n  folder: "
                            << std::filesystem::absolute("scenarios/frames/tum_fr3_office").string()
                            << "\n  repeat: " << frames
                            << "\nparameters:\n  camera.fps: 30\n  power.window_us: " << window_us << "\n";
    const std::string out = tmp() / ("out_" + id);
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

// MB per extra frame from 20 to 100 frames.
double growth_mb_per_frame(int window_us) {
    const double short_mb = peak_mb(20, window_us), long_mb = peak_mb(100, window_us);
    const double per_frame = (long_mb - short_mb) / 80;
    BOOST_TEST_MESSAGE("power.window_us " << window_us << ": peak RSS 20 frames " << short_mb << " MB, 100 frames "
                                          << long_mb << " MB: " << per_frame << " MB/frame");
    return per_frame;
}

bool skipped() {
    if (orbvp::test::kAddressSanitizer) BOOST_TEST_MESSAGE("skipped: ASan's quarantine keeps freed memory resident");
    return orbvp::test::kAddressSanitizer;
}

}  // namespace

BOOST_AUTO_TEST_CASE(what_orbvp_keeps_per_frame_is_a_few_kilobytes) {
    if (!skipped()) BOOST_TEST(growth_mb_per_frame(10000) < 0.05);
}

BOOST_AUTO_TEST_CASE(with_the_default_windows_the_plot_of_power_is_bounded_too) {
    if (!skipped()) BOOST_TEST(growth_mb_per_frame(100) < 0.05);
}
