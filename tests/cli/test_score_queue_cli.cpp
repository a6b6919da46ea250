// fast.score_per_cycle on real frames: a scorer behind a queue stalls the stream where the
// candidates cluster. The features stay bit-identical at every rate (LT and AT); the latency
// falls as the rate rises; a candidate a cycle at a pixel a clock is today's stream to the
// cycle; `orbvp explain` names the stall, fast_scorer; the Verilog unit refuses a queue.
#define BOOST_TEST_MODULE test_score_queue_cli
#include "tlm/testing/sc_test_main.hpp"

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

using orbvp::test::features;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::TwoFrameRuns& suite() {
    static const orbvp::test::TwoFrameRuns s("score_queue_cli");
    return s;
}

double frame_cycles(const Run& r, int f) { return r.report.at("frames").at(f).at("accelerator_cycles").get<double>(); }

}  // namespace

BOOST_AUTO_TEST_CASE(stalls_monotone_in_the_rate_same_features) {
    const Run& today = suite().with("");
    BOOST_TEST(!today.report.at("modules").at("feature_detection").at("stall_cycles_by_cause").contains("fast_scorer"));
    const Run& one = suite().with("--set fast.score_per_cycle=1");
    BOOST_TEST(orbvp::test::stall(one, "feature_detection", "fast_scorer") == 0);
    double before = -1;
    for (const char* rate : {"1", "0.5", "0.25"}) {
        const Run& r = suite().with(std::string("--set fast.score_per_cycle=") + rate);
        const double s = orbvp::test::stall(r, "feature_detection", "fast_scorer");
        BOOST_TEST(s >= before, "rate " << rate);
        before = s;
        BOOST_TEST(r.report.at("modules").at("feature_detection").at("activity").at("scored_candidates").get<double>() >
                   0);
        for (int f = 0; f < 2; ++f) {
            BOOST_TEST(features(r, f) == features(today, f), "rate " << rate << " frame " << f);
            BOOST_TEST(frame_cycles(r, f) >= frame_cycles(one, f), "rate " << rate << " frame " << f);
        }
    }
    BOOST_TEST(before > 0);
    for (int f = 0; f < 2; ++f) BOOST_TEST(frame_cycles(one, f) == frame_cycles(today, f));
    BOOST_TEST(suite().with("--set fast.score_per_cycle=0.25").latency() > today.latency());
}

BOOST_AUTO_TEST_CASE(approximately_timed_and_explained) {
    const Run& lt = suite().with("--set fast.score_per_cycle=0.25");
    const Run& at = suite().with("--set fast.score_per_cycle=0.25 --set timing.style=at");
    BOOST_TEST(orbvp::test::stall(at, "feature_detection", "fast_scorer") > 0);
    for (int f = 0; f < 2; ++f) BOOST_TEST(features(at, f) == features(lt, f));
    BOOST_TEST(
        lt.report.at("resources").at("blocks").at("feature_detection").at("registers").get<double>() >
        suite().with("").report.at("resources").at("blocks").at("feature_detection").at("registers").get<double>());
    const auto r = orbvp::test::run_program(ORBVP_BIN, "explain " + lt.dir, suite().scratch);
    BOOST_TEST(r.code == 0, r.output());
    BOOST_TEST(r.out.find("| feature_detection | fast_scorer |") != std::string::npos, r.out);
}

BOOST_AUTO_TEST_CASE(the_verilog_unit_refuses_a_queue) {
    const auto r = orbvp::test::run_program(ORBVP_BIN,
                                            "run " + suite().scenario + " -o " + (suite().scratch / "rtl") +
                                                " --set fast.score_per_cycle=0.5 --set fast.impl=rtl",
                                            suite().scratch);
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find("fast.score_per_cycle") != std::string::npos, r.err);
}
