// descriptor.buffering = decoupled on real frames: the queue and its patch buffer give the same
// features as the synchronized line buffers, bit for bit, LT and AT; a frame is never slower than
// synchronized with the same engines (the stream waits only while the queue is full); a queue of
// one shows the new stall cause, descriptor_queue, in the Gaussian stage and `orbvp explain`.
#define BOOST_TEST_MODULE test_decoupled_cli
#include "tlm/testing/sc_test_main.hpp"

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

using orbvp::test::features;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::TwoFrameRuns& suite() {
    static const orbvp::test::TwoFrameRuns s("decoupled_cli");
    return s;
}

double frame_ms(const Run& r, int f) { return r.report["frames"][f]["latency_ms"].get<double>(); }

}  // namespace

BOOST_AUTO_TEST_CASE(never_slower_than_synchronized_same_features) {
    for (const std::string engine :
         {"", " --set descriptor.tests_per_cycle=1", " --set descriptor.engines=2",
          " --set descriptor.tests_per_cycle=1 --set descriptor.queue_depth=1", " --set timing.style=at"}) {
        const Run& sync = suite().with(engine);
        const Run& dec = suite().with("--set descriptor.buffering=decoupled" + engine);
        for (int f = 0; f < 2; ++f) {
            BOOST_TEST(features(dec, f) == features(sync, f), engine << " frame " << f);
            BOOST_TEST(frame_ms(dec, f) <= frame_ms(sync, f), engine << " frame " << f);
        }
    }
    // With one test a cycle the descriptor bounds the synchronized stream; decoupled hides most of it.
    const std::string slow = " --set descriptor.tests_per_cycle=1";
    BOOST_TEST(suite().with("--set descriptor.buffering=decoupled" + slow).latency() <
               0.95 * suite().with(slow).latency());
}

BOOST_AUTO_TEST_CASE(a_full_queue_is_the_new_stall_cause) {
    const Run& q1 = suite().with(
        "--set descriptor.buffering=decoupled --set descriptor.tests_per_cycle=1 --set descriptor.queue_depth=1");
    BOOST_TEST(orbvp::test::stall(q1, "gaussian", "descriptor_queue") > 0);
    BOOST_TEST(q1.report["buffering"]["descriptor.buffering"] == "decoupled");
    BOOST_TEST(q1.report["resources"]["blocks"]["patch_buffer"]["bram_bytes"].get<double>() > 0);
    const auto r = orbvp::test::run_program(ORBVP_BIN, "explain " + q1.dir, suite().scratch);
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(r.out.find("| gaussian | descriptor_queue |") != std::string::npos, r.out);
}
