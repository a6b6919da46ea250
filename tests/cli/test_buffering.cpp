// descriptor.buffering on real frames: whole_image (the whole smoothed level in an on-chip
// RAM, descriptors after it) gives the same features as the synchronized line buffers, bit for
// bit; the report shows what each costs (buffers, BRAM, M20K, registers, latency, bound_by),
// and a whole-image RAM too small for the largest level is refused before the simulation.
#define BOOST_TEST_MODULE test_buffering
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::CliRun;
using nlohmann::json;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("buffering");
    return t;
}

// Three TUM frames (the default scenario's first ones), both pyramid levels.
json run(const std::string& name, const std::string& set) {
    const fs::path sc = orbvp::test::tum_scenario(tmp(), "three.yaml", "three", 3);
    const std::string out = tmp() / name;
    const CliRun r = orbvp::test::run_program(ORBVP_BIN, "run '" + sc.string() + "' -q -o '" + out + "' " + set, tmp());
    BOOST_REQUIRE_MESSAGE(r.code == 0, r.output());
    return json::parse(orbvp::test::slurp(fs::path(out) / "report.json"));
}

std::string features(const std::string& name, int frame) {
    char file[32];
    std::snprintf(file, sizeof file, "frame_%04d.csv", frame);
    return orbvp::test::slurp(fs::path(tmp() / name) / "features" / file);
}

}  // namespace

BOOST_AUTO_TEST_CASE(whole_image_and_synchronized_give_the_same_features) {
    const json sync = run("sync", "");
    const json whole = run("whole", "--set descriptor.buffering=whole_image");
    for (int i = 0; i < 3; ++i) {
        const std::string a = features("sync", i), b = features("whole", i);
        BOOST_TEST(a.size() > 10000u);  // a real frame's features, not an empty file
        BOOST_TEST((a == b), "frame " << i);
    }
    // The buffers each choice uses, from the blocks' own resources.
    const json& bs = sync["buffering"];
    const json& bw = whole["buffering"];
    BOOST_TEST(bs["descriptor.buffering"] == "synchronized");
    BOOST_TEST(bw["descriptor.buffering"] == "whole_image");
    BOOST_TEST(bs["buffers"] == json::array({"lb2", "lb3"}));
    BOOST_TEST(bw["buffers"] == json::array({"lb2", "image_ram"}));
    const json& rs = sync["resources"]["blocks"];
    const json& rw = whole["resources"]["blocks"];
    BOOST_TEST(bs["bram_bytes"].get<double>() ==
               rs["lb2"]["bram_bytes"].get<double>() + rs["lb3"]["bram_bytes"].get<double>());
    BOOST_TEST(rw["image_ram"]["bram_bytes"].get<double>() == 640.0 * 480);  // sized for the largest level
    BOOST_TEST(!rw.contains("lb3"));
    BOOST_TEST(!rs.contains("image_ram"));
    BOOST_TEST(bw["m20k_blocks"].get<double>() > 5 * bs["m20k_blocks"].get<double>());
    // The synchronized stream holds for the descriptors; the whole-image one never does, but its
    // descriptors wait for the level: later, and each level bound by the descriptor pass, whose
    // features wait for their patch from the RAM (43 lines of 43 bytes, 8 bytes a cycle) longer
    // than for their 256 tests (32 cycles + 6).
    BOOST_TEST(bs["stream_hold_cycles_per_frame"].get<double>() > 0);
    BOOST_TEST(bw["stream_hold_cycles_per_frame"].get<double>() == 0);
    BOOST_TEST(whole["modules"]["lb2"]["activity"]["holds"].get<double>() == 0);
    BOOST_TEST(bw["latency_ms"].get<double>() > bs["latency_ms"].get<double>());
    for (const json& c : whole["frames"][0]["commands"])
        if (c["command"] == "EXTRACT") BOOST_TEST(c["bound_by"] == "image_ram");
    BOOST_TEST(whole["modules"]["descriptor"]["stall_cycles_by_cause"]["image_ram"].get<double>() > 0);
    BOOST_TEST(whole["modules"]["image_ram"]["activity"]["write_bytes"].get<double>() > 3 * 640.0 * 480);
    // Energy follows: the image RAM's accesses and its 5x more M20K blocks' clock load cost more
    // than LB3's shifting saves, and the longer frame costs static power at full rate.
    const auto mj = [](const json& r, const char* key) { return r["summary"][key].get<double>(); };
    BOOST_TEST(whole["modules"]["image_ram"]["energy_per_frame_mj"].get<double>() > 0);
    BOOST_TEST(mj(whole, "energy_per_frame_mj") > mj(sync, "energy_per_frame_mj"));
    BOOST_TEST(mj(whole, "energy_per_frame_camera_rate_mj") > mj(sync, "energy_per_frame_camera_rate_mj"));
}

// The paper's 31-line LB3 (disc pattern) with one-byte RAM ports, and approximately timed.
BOOST_AUTO_TEST_CASE(same_features_with_the_disc_pattern_and_approximately_timed) {
    const std::string disc = "--set descriptor.pattern_region=disc --set ram.port_bytes=1 ";
    run("disc_sync", disc);
    const json whole = run("disc_whole", disc + "--set descriptor.buffering=whole_image");
    run("lt_sync", "");
    run("at_whole", "--set descriptor.buffering=whole_image --set timing.style=at --set debug.protocol_check=on");
    BOOST_TEST(whole["resources"]["blocks"]["descriptor"]["parts"]["rb3"]["registers"].get<double>() == 31.0 * 31 * 8);
    for (int i = 0; i < 3; ++i) {
        BOOST_TEST((features("disc_sync", i) == features("disc_whole", i)), "frame " << i);
        BOOST_TEST((features("lt_sync", i) == features("at_whole", i)), "frame " << i);
    }
}

BOOST_AUTO_TEST_CASE(a_whole_image_ram_smaller_than_the_largest_level_is_refused) {
    const fs::path sc = orbvp::test::tum_scenario(tmp(), "small_ram.yaml", "small_ram", 1,
                                                  "parameters:\n  descriptor.buffering: whole_image\n"
                                                  "  descriptor.image_ram_bytes: 300000\n");
    const std::string out = tmp() / "small_out";
    const CliRun r = orbvp::test::run_program(ORBVP_BIN, "run '" + sc.string() + "' -o '" + out + "'", tmp());
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.output().find("small_ram.yaml:7") != std::string::npos, r.output());
    BOOST_TEST(r.output().find("descriptor.image_ram_bytes") != std::string::npos, r.output());
    BOOST_TEST(r.output().find("at least 307200") != std::string::npos, r.output());
    BOOST_TEST(r.output().find("simulated in") == std::string::npos);
    BOOST_TEST(!fs::exists(out));
    // Synchronized buffering has no such RAM: the same scenario runs.
    const CliRun ok = orbvp::test::run_program(
        ORBVP_BIN, "run '" + sc.string() + "' -q -o '" + out + "' --set descriptor.buffering=synchronized", tmp());
    BOOST_TEST(ok.code == 0, ok.output());
}
