// The paper's design alternatives as a user runs them (`orbvp run --set ...` on real frames):
// input.path (ddr | camera_stream), schedule.levels (sequential | overlapped) and output.path
// (ddr | l2). Each moves latency (or the ARM's read-back) the way its structure says, shows its
// registers in the report, and keeps the features bit-identical to the default; values that
// contradict each other are refused before simulating with file:line: key.
#define BOOST_TEST_MODULE test_alternatives_cli
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"
#include "tests/cli/report_runs.hpp"

namespace fs = std::filesystem;
using orbvp::test::features;
using orbvp::test::slurp;
using orbvp::test::stall;
using Run = orbvp::test::ReportRun;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("alternatives_cli");
    return t;
}

std::string frames_folder() { return fs::absolute("scenarios/frames/tum_fr3_office").string(); }

// Two real VGA frames of the default scenario's sequence.
std::string scenario() {
    static const std::string path = [] {
        const std::string p = tmp() / "two_frames.yaml";
        std::ofstream(p) << "name: two\nframes:\n  folder: " << frames_folder() << "\n  count: 2\n";
        return p;
    }();
    return path;
}

const Run& run_with(const std::string& sets) { return orbvp::test::run_once(tmp(), scenario(), sets); }

void same_features(const Run& a, const Run& b) {
    for (int i = 0; i < 2; ++i) BOOST_TEST(features(a, i) == features(b, i), "frame " << i);
}

void refused(const std::string& name, const std::string& parameters, int line, const std::string& key,
             const std::string& why) {
    orbvp::test::refused_before_simulating(tmp(), name, parameters, line, key, why);
}

}  // namespace

BOOST_AUTO_TEST_CASE(overlapped_levels_hide_the_resize_behind_extraction) {
    const Run& seq = run_with("");
    const Run& ovl = run_with("--set schedule.levels=overlapped");
    for (int f = 0; f < 2; ++f) {
        // The command list is the same; RESIZE 1 now starts with EXTRACT 0 and ends inside it.
        const auto &ex0 = ovl.command(f, 1), &rs1 = ovl.command(f, 2), &ex1 = ovl.command(f, 3);
        BOOST_TEST(ex0["command"] == "EXTRACT");
        BOOST_TEST(rs1["command"] == "RESIZE");
        BOOST_TEST(rs1["start_cycle"].get<double>() <= ex0["start_cycle"].get<double>() + 10);
        BOOST_TEST(rs1["end_cycle"].get<double>() < ex0["end_cycle"].get<double>());
        BOOST_TEST(ex1["start_cycle"].get<double>() >= ex0["end_cycle"].get<double>());  // one set of line buffers
    }
    // What RESIZE 1 took in the sequential schedule is (nearly) gone: at least 80 % of it.
    const double resize_ms =
        (seq.command(0, 2)["end_cycle"].get<double>() - seq.command(0, 2)["start_cycle"].get<double>()) / 203e3;
    BOOST_TEST(ovl.latency() < seq.latency() - 0.8 * resize_ms);
    // Its RAM1 accesses now meet the extraction's LB1 and LB2 fills: conflicts are counted.
    BOOST_TEST(seq.report["modules"]["ram1"]["port_conflicts"] == 0);
    BOOST_TEST(ovl.report["modules"]["ram1"]["port_conflicts"].get<double>() > 0);
    BOOST_TEST(ovl.registers() > seq.registers());  // the second sequencer
    BOOST_TEST(ovl.energy() < seq.energy());        // at full rate: less static and clock-tree energy a frame
    same_features(ovl, seq);
}

BOOST_AUTO_TEST_CASE(overlapped_levels_pay_for_fewer_ram1_ports) {
    // Byte-wide ports, as the paper's 1-pixel-per-clock design: with one port the resize and
    // both line-buffer fills wait for each other, and that costs the frame time.
    const Run& two = run_with("--set schedule.levels=overlapped --set ram.port_bytes=1");
    const Run& one = run_with("--set schedule.levels=overlapped --set ram.port_bytes=1 --set ram1.ports=1");
    BOOST_TEST(one.report["modules"]["ram1"]["port_conflict_cycles"].get<double>() >
               2 * two.report["modules"]["ram1"]["port_conflict_cycles"].get<double>());
    BOOST_TEST(one.latency() > two.latency());
    BOOST_TEST(stall(one, "resize", "ram1_port") > stall(two, "resize", "ram1_port"));
    same_features(one, two);
}

BOOST_AUTO_TEST_CASE(camera_stream_overlaps_loading_with_extraction) {
    const Run& ddr = run_with("");
    const Run& cam = run_with("--set input.path=camera_stream");
    const Run& fast = run_with("--set input.path=camera_stream --set camera.fps=60");
    // 480 lines of a 525-line frame at 30 frames/s arrive over 30.48 ms.
    const double readout_ms = 480.0 / (30 * 525) * 1e3;
    for (int f = 0; f < 2; ++f) {
        const auto &load = cam.command(f, 0), &ex0 = cam.command(f, 1);
        BOOST_TEST(load["bound_by"] == "camera");
        BOOST_TEST(load["end_cycle"].get<double>() / 203e3 == readout_ms, boost::test_tools::tolerance(0.01));
        // Extraction starts on the first lines, not after the frame, and ends just after its last line.
        BOOST_TEST(ex0["start_cycle"].get<double>() < 100);
        BOOST_TEST(ex0["end_cycle"].get<double>() - load["end_cycle"].get<double>() <
                   0.02 * load["end_cycle"].get<double>());
        BOOST_TEST(ex0["bound_by"] == "camera");
    }
    // Latency counts from the camera's first line: the readout, then what follows EXTRACT 0,
    // and less than the readout plus the DDR path's whole frame.
    BOOST_TEST(cam.latency() > readout_ms);
    BOOST_TEST(cam.latency() < readout_ms + ddr.latency());
    BOOST_TEST(fast.latency() < cam.latency() - 0.45 * readout_ms);  // a 60 Hz sensor reads out in half the time
    BOOST_TEST(stall(cam, "dma", "camera") > 0);
    BOOST_TEST(stall(cam, "dma", "camera") > 100 * stall(cam, "dma", "ddr"));  // the DDR: only the records' stores
    BOOST_TEST(cam.report["modules"]["control_unit"]["input_wait_cycles"].get<double>() > 0);
    // The frame never goes through DDR: the DMA reads none of it.
    BOOST_TEST(cam.report["memory"]["ddr_read_bytes"].get<double>() <
               0.01 * ddr.report["memory"]["ddr_read_bytes"].get<double>());
    BOOST_TEST(cam.registers() > ddr.registers());            // the DMA's line counter and handshake
    BOOST_TEST(cam.energy("ddr") < 0.5 * ddr.energy("ddr"));  // neither written by the camera nor read by the DMA
    same_features(cam, ddr);
    same_features(fast, ddr);
}

BOOST_AUTO_TEST_CASE(results_in_l2_are_read_back_fast) {
    const Run& ddr = run_with("");
    const Run& l2 = run_with("--set output.path=l2");
    for (int f = 0; f < 2; ++f)
        BOOST_TEST(l2.report["frames"][f]["readback_ms"].get<double>() <
                   0.5 * ddr.report["frames"][f]["readback_ms"].get<double>());
    // The records no longer cross the bus to DDR: the DMA's stores wait for the L2, not the DDR.
    BOOST_TEST(stall(l2, "dma", "l2") > 0);
    BOOST_TEST(l2.report["memory"]["ddr_write_bytes"].get<double>() <
               ddr.report["memory"]["ddr_write_bytes"].get<double>());
    BOOST_TEST(l2.report["l2"]["acp_bytes"].get<double>() ==
               48.0 * (l2.report["frames"][0]["features_per_level"][0].get<double>() +
                       l2.report["frames"][0]["features_per_level"][1].get<double>() +
                       l2.report["frames"][1]["features_per_level"][0].get<double>() +
                       l2.report["frames"][1]["features_per_level"][1].get<double>()));
    BOOST_TEST(l2.registers() > ddr.registers());  // the ACP write master
    // Energy moves with the records: the L2's SRAM is charged, the DDR saves more than that.
    BOOST_TEST(ddr.energy("l2") == 0.0);
    BOOST_TEST(l2.energy("l2") > 0.0);
    BOOST_TEST(ddr.energy("ddr") - l2.energy("ddr") > l2.energy("l2"));
    same_features(l2, ddr);
    // Without DMI the core reads the L2 with transactions: the same records, and the same L2
    // reads (a read through DMI counts as the hits a transaction would), so the same L2 energy.
    const Run& no_dmi = run_with("--set output.path=l2 --set cpu.dmi=off");
    same_features(no_dmi, ddr);
    BOOST_TEST(l2.report["l2"]["cpu_hits"].get<double>() > 0);
    BOOST_TEST(l2.report["l2"]["cpu_hits"] == no_dmi.report["l2"]["cpu_hits"]);
    BOOST_TEST(l2.energy("l2") == no_dmi.energy("l2"), boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(all_alternatives_agree_between_lt_and_at) {
    const std::string all = "--set input.path=camera_stream --set schedule.levels=overlapped --set output.path=l2";
    const Run& lt = run_with(all);
    const Run& at = run_with(all + " --set timing.style=at");
    BOOST_TEST(at.latency() == lt.latency(), boost::test_tools::tolerance(0.02));
    same_features(at, run_with(""));
    same_features(lt, run_with(""));
}

BOOST_AUTO_TEST_CASE(camera_stream_without_the_accelerator_is_refused) {
    refused("stream_arm", "  extractor.engine: arm\n  input.path: camera_stream\n", 6, "input.path",
            "extractor.engine=arm");
}

BOOST_AUTO_TEST_CASE(l2_output_without_the_accelerator_is_refused) {
    refused("l2_arm", "  output.path: l2\n  extractor.engine: arm\n", 5, "output.path", "extractor.engine=arm");
}

BOOST_AUTO_TEST_CASE(overlapped_without_the_accelerator_is_refused) {
    refused("ovl_arm", "  schedule.levels: overlapped\n  extractor.engine: arm\n", 5, "schedule.levels",
            "extractor.engine=arm");
}

BOOST_AUTO_TEST_CASE(overlapped_with_one_level_is_refused) {
    refused("ovl_one", "  pyramid.levels: 1\n  schedule.levels: overlapped\n", 6, "schedule.levels",
            "pyramid.levels >= 2");
}

BOOST_AUTO_TEST_CASE(an_output_buffer_larger_than_the_l2_is_refused) {
    refused("l2_small", "  l2.size_kb: 256\n  output.path: l2\n", 6, "output.path", "l2.size_kb (256 KB)");
}

BOOST_AUTO_TEST_CASE(a_camera_faster_than_the_bus_is_refused) {
    refused("cam_fast", "  input.path: camera_stream\n  bus.clock_hz: 1e6\n  bus.width_bytes: 4\n  camera.fps: 30\n", 8,
            "camera.fps", "bus.clock_hz");
}

BOOST_AUTO_TEST_CASE(an_unknown_path_is_refused) {
    refused("bad_path", "  input.path: dma\n", 5, "input.path", "camera_stream");
}

BOOST_AUTO_TEST_CASE(a_camera_overrun_without_ddr_frames_is_refused) {
    refused("stream_overrun", "  input.path: camera_stream\n  fault.camera_overrun_frame: 0\n", 6,
            "fault.camera_overrun_frame", "input.path=camera_stream");
}
