// extractor.engine=arm with cpu.model=iss: ORB in software as ARM machine code, the reference
// model's kernels built for the Cortex-A9 (sw/firmware/software_orb_main.cpp), on the bundled
// frames. Its features equal the reference model's bit for bit (the task model's
// extractor.engine=arm runs the reference model on the host), every configuration key reaches
// the kernels, each frame reports each stage's instructions per level, the summary the
// sw_orb.* counts they make, and what the firmware cannot run is refused before simulating.
#define BOOST_TEST_MODULE test_iss_software_orb
#include <boost/test/unit_test.hpp>

#include "tests/cli/schema_subset.hpp"
#include "tests/iss/iss_runs.hpp"

namespace fs = std::filesystem;
using orbvp::test::CliRun;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("iss_software_orb");
    return t;
}

const std::string kKrait = "scenarios/fang2017_krait.yaml";

// The task model and the ISS on the same frames and keys: their frames equal.
fs::path same_as_reference(const std::string& tag, const std::string& sets) {
    const fs::path iss = orbvp::test::run_ok(tmp(), kKrait, tag + "_iss", sets + " --set cpu.model=iss");
    orbvp::test::same_frames(orbvp::test::run_ok(tmp(), kKrait, tag + "_task", sets), iss);
    return iss;
}

}  // namespace

BOOST_AUTO_TEST_CASE(arm_orb_equals_the_reference_model_and_measures_its_stages) {
    const fs::path iss = same_as_reference("krait", "--set frames.count=2");
    const nlohmann::json rep = orbvp::test::read_report(iss);
    for (const nlohmann::json& f : rep.at("frames")) {
        const nlohmann::json& levels = f.at("cpu_stage_instructions");
        BOOST_TEST_REQUIRE(levels.size() == 2u);
        BOOST_TEST(levels[0].at("pixels") == 640 * 480);
        BOOST_TEST(levels[1].at("pixels") == 533 * 400);
        BOOST_TEST(levels[0].at("pyramid") == 0);  // level 0 is the frame itself
        long long stages = 0;
        for (const nlohmann::json& l : levels) {
            BOOST_TEST(l.at("features") > 0);
            for (const char* s : {"fast", "gaussian", "moments", "orientation", "descriptor"})
                BOOST_TEST(l.at(s).get<long long>() > 0, s);
            for (const char* s : {"pyramid", "fast", "gaussian", "moments", "orientation", "descriptor"})
                stages += l.at(s).get<long long>();
        }
        BOOST_TEST(levels[1].at("pyramid").get<long long>() > 0);
        // The stages are most of the frame's instructions; the rest is the copy from DDR and tracking.
        const long long all = f.at("cpu_instructions").get<long long>();
        BOOST_TEST(stages < all);
        BOOST_TEST(stages > all / 2);
    }
    orbvp::test::SchemaSubset checker(nlohmann::json::parse(orbvp::test::slurp("docs/report.schema.json")));
    const bool valid = checker.validate(rep);
    BOOST_TEST(valid, (checker.errors.empty() ? "" : checker.errors.front()));
    BOOST_TEST(checker.undescribed.empty());
    const nlohmann::json& measured = rep.at("summary").at("software_orb_measured");
    BOOST_TEST(measured.size() == 6u);
    for (const auto& [key, value] : measured.items()) BOOST_TEST(value.get<double>() > 0, key);
    const std::string c = orbvp::test::slurp(iss / "console.log");
    BOOST_TEST(c.find("orbvp software ORB firmware: 2 frames of 640x480, 2 levels\n") != std::string::npos, c);
    BOOST_TEST(c.find("orbvp firmware: done, 0 frames skipped\n") != std::string::npos, c);
}

// Every key of the reference model the firmware's job carries, away from its default.
BOOST_AUTO_TEST_CASE(every_configuration_key_reaches_the_kernels) {
    same_as_reference("keys",
                      "--set frames.count=1 --set pyramid.levels=3 --set pyramid.scale=1.3 --set pyramid.rule=hw_step "
                      "--set fast.threshold=14 --set features.border=22 --set features.max_per_level=400 "
                      "--set orientation.word_length=13 --set orientation.frac_bits=12 "
                      "--set gaussian.kernel=rounded257 --set descriptor.rotation=rs_brief "
                      "--set descriptor.polarity=opencv --set descriptor.pattern_region=square");
    const nlohmann::json rep = orbvp::test::read_report(tmp().dir / "keys_iss");
    BOOST_TEST(rep.at("frames").at(0).at("dropped_per_level").at(0).get<int>() > 0);  // the capacity applied
    same_as_reference("paper_sense", "--set frames.count=1 --set descriptor.rotation=paper");
}

BOOST_AUTO_TEST_CASE(refuses_what_the_firmware_cannot_run) {
    const CliRun r = orbvp::test::run_program(ORBVP_BIN,
                                              "run " + kKrait + " -o " + (tmp() / "top_n") +
                                                  " --set cpu.model=iss --set features.selection=top_n "
                                                  "--set descriptor.buffering=whole_image",
                                              tmp());
    BOOST_TEST(r.code == 2, r.output());
    BOOST_TEST(r.err.find("features.selection") != std::string::npos, r.err);
    BOOST_TEST(r.err.find("extractor.engine=arm") != std::string::npos, r.err);
    BOOST_TEST(!fs::exists(tmp().dir / "top_n"));
    const CliRun missing = orbvp::test::run_program(
        ORBVP_BIN, "run " + kKrait + " -o " + (tmp() / "missing") + " --set cpu.model=iss --set cpu.firmware=nope.elf",
        tmp());
    BOOST_TEST(missing.code == 2, missing.output());
    BOOST_TEST(missing.err.find("cpu.firmware") != std::string::npos, missing.err);
    BOOST_TEST(!fs::exists(tmp().dir / "missing"));
    // Frames whose levels do not fit the core's local RAM: refused before simulating.
    const CliRun big = orbvp::test::run_program(ORBVP_BIN,
                                                "run " + kKrait + " -o " + (tmp() / "big") +
                                                    " --set cpu.model=iss --set frames.resize=2560x1920 "
                                                    "--set frame.max_width=2560 --set frame.max_height=1920",
                                                tmp());
    BOOST_TEST(big.code == 2, big.output());
    BOOST_TEST(big.err.find("2560x1920: ORB in software on the ISS") != std::string::npos, big.err);
    BOOST_TEST(big.err.find("local RAM") != std::string::npos, big.err);
    BOOST_TEST(!fs::exists(tmp().dir / "big"));
}
