// debug.dmi on real frames: the loosely-timed platform reaching its on-chip memories through DMI
// gives the report of the transaction path figure for figure (cycles, stalls by cause, RAM1
// port conflicts, activity, energy, resources) and the same features, in every alternative the
// DMI path crosses, with the protocol checker attached and with an injected DMA error.
#define BOOST_TEST_MODULE test_dmi_cli
#include "tlm/testing/sc_test_main.hpp"

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

using orbvp::test::features;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("dmi_cli");
    return t;
}

// Two real VGA frames of the default scenario's sequence.
std::string scenario() {
    static const std::string path = orbvp::test::tum_scenario(tmp(), "two_frames.yaml", "two", 2);
    return path;
}

// The report without what measures the host (wall times) and without debug.dmi itself.
nlohmann::json figures(const orbvp::test::ReportRun& r) {
    nlohmann::json j = r.report;
    for (const char* k : orbvp::test::host_timing_keys()) {
        BOOST_TEST_REQUIRE(j["summary"].contains(k), k);
        j["summary"].erase(k);
    }
    j["parameters"].erase("debug.dmi");
    j["parameter_origins"].erase("debug.dmi");
    return j;
}

void same_as_transactions(const std::string& sets) {
    const auto& dmi = orbvp::test::run_once(tmp(), scenario(), sets);
    const auto& txn = orbvp::test::run_once(tmp(), scenario(), sets + " --set debug.dmi=off");
    BOOST_TEST(dmi.report["parameters"]["debug.dmi"] == "on");
    BOOST_TEST(txn.report["parameters"]["debug.dmi"] == "off");
    const nlohmann::json a = figures(dmi), b = figures(txn);
    BOOST_TEST((a == b), sets << ": the reports differ:\n" << nlohmann::json::diff(b, a).dump(1));
    for (int f = 0; f < 2; ++f)
        if (a["frames"][f]["status"] == "ok") BOOST_TEST(features(dmi, f) == features(txn, f), sets << " frame " << f);
}

}  // namespace

BOOST_AUTO_TEST_CASE(default_alternatives) { same_as_transactions(""); }
BOOST_AUTO_TEST_CASE(overlapped_levels) { same_as_transactions("--set schedule.levels=overlapped"); }
BOOST_AUTO_TEST_CASE(whole_image_buffering) { same_as_transactions("--set descriptor.buffering=whole_image"); }
BOOST_AUTO_TEST_CASE(camera_stream_and_l2) {
    same_as_transactions("--set input.path=camera_stream --set output.path=l2");
}
BOOST_AUTO_TEST_CASE(one_ram1_port_contended) { same_as_transactions("--set ram1.ports=1"); }
BOOST_AUTO_TEST_CASE(protocol_checker_and_a_dma_fault) {
    same_as_transactions("--set debug.protocol_check=on --set fault.dma_error_frame=1");
}
BOOST_AUTO_TEST_CASE(approximately_timed_ignores_it) {
    // AT keeps every access a transaction: debug.dmi changes nothing there.
    same_as_transactions("--set timing.style=at");
}
