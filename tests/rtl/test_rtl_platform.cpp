// orientation.impl, fast.impl, moments.impl and descriptor.impl = rtl in the platform, as a user runs them: on real frames
// the features are bit-identical to `orbvp extract` and to the C++ model's run, the frame timing
// is the same cycle for cycle (the TLM's timing parameters are what the RTL takes), and a word
// length this build did not Verilate is refused before the simulation.
#define BOOST_TEST_MODULE rtl_platform
#include <boost/test/unit_test.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using orbvp::test::slurp;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("rtl_platform");
    return t;
}

orbvp::test::CliRun orbvp_cli(const std::string& args) { return orbvp::test::run_program(ORBVP_BIN, args, tmp()); }

const std::string kFrames[] = {"scenarios/frames/tum_fr3_office/1341847980.722988.png",
                               "scenarios/frames/tum_fr3_office/1341847990.810771.png"};

std::string scenario() {
    const std::string path = tmp() / "two_frames.yaml";
    std::ofstream(path) << "frames:\n  files:\n    - " << fs::absolute(kFrames[0]).string() << "\n    - "
                        << fs::absolute(kFrames[1]).string() << "\n";
    return path;
}

// The runs, once each: the C++ model and each Verilated block in its place.
const char* const kImpls[] = {"orientation.impl", "fast.impl", "moments.impl", "descriptor.impl"};
struct Runs {
    std::string model;
    std::map<std::string, std::string> rtl;  // impl key -> output folder
    Runs() : model(tmp() / "out_model") {
        const std::string sc = scenario();
        const auto m = orbvp_cli("run " + sc + " -o " + model);
        BOOST_TEST_REQUIRE(m.code == 0, m.output());
        for (const std::string key : kImpls) {
            const std::string out = tmp() / ("out_" + key.substr(0, key.find('.')) + "_rtl");
            const auto r = orbvp_cli("run " + sc + " -o " + out + " --set " + key + "=rtl");
            BOOST_TEST_REQUIRE(r.code == 0, r.output());
            rtl[key] = out;
        }
    }
};
const Runs& runs() {
    static const Runs r;
    return r;
}

nlohmann::json report(const std::string& outdir) {
    std::ifstream in(outdir + "/report.json");
    return nlohmann::json::parse(in);
}

}  // namespace

BOOST_AUTO_TEST_CASE(rtl_features_are_bit_identical_to_orbvp_extract) {
    for (int i = 0; i < 2; ++i) {
        const std::string csv = tmp() / ("extract_" + std::to_string(i) + ".csv");
        const auto e = orbvp_cli("extract " + kFrames[i] + " -o " + csv);
        BOOST_TEST_REQUIRE(e.code == 0, e.output());
        char name[32];
        std::snprintf(name, sizeof name, "/features/frame_%04d.csv", i);
        for (const auto& [key, out] : runs().rtl) {
            const std::string rtl = slurp(out + name);
            BOOST_TEST(rtl.size() > 10000u);
            BOOST_TEST((rtl == slurp(csv)), key << "=rtl, frame " << i << ": differs from orbvp extract");
            BOOST_TEST((rtl == slurp(runs().model + name)),
                       key << "=rtl, frame " << i << ": differs from the model run");
        }
    }
}

// The frames take the same cycles and the blocks do the same work with either implementation:
// the TLM's timing parameters are what the RTL takes (fast.pipeline_cycles, one pixel a clock;
// orientation.latency_cycles, one feature a clock).
BOOST_AUTO_TEST_CASE(rtl_takes_the_cycles_the_tlm_model_assumes) {
    const auto m = report(runs().model);
    BOOST_TEST_REQUIRE(m["frames"].size() == 2u);
    for (const auto& [key, out] : runs().rtl) {
        BOOST_TEST_CONTEXT(key) {
            const auto r = report(out);
            BOOST_TEST(r["parameters"][key] == "rtl");
            long features = 0;
            for (std::size_t i = 0; i < 2; ++i) {
                BOOST_TEST(r["frames"][i]["accelerator_cycles"] == m["frames"][i]["accelerator_cycles"]);
                for (const auto& n : r["frames"][i]["features_per_level"]) features += n.get<long>();
            }
            // One feature per clock: the block is busy one cycle per feature with either implementation.
            BOOST_TEST(r["modules"]["orientation"]["busy_cycles"].get<long>() == features);
            // Detection's busy cycles, stalls and activity (the segment tests and corners counted
            // by the RTL's own counters) equal the model's.
            BOOST_TEST(m["modules"] == r["modules"]);
        }
    }
}

// The iterative orientation units (orientation.rtl_style), model and RTL: the same features as
// the pipelined unit, the same frame cycles with either implementation, the unit busy its
// initiation interval per feature, and the features it kept waiting named as its stall.
BOOST_AUTO_TEST_CASE(iterative_styles_take_the_cycles_the_tlm_model_assumes) {
    const std::string sc = scenario();
    for (const char* style : {"iterative", "folded"}) {
        BOOST_TEST_CONTEXT(style) {
            std::map<std::string, nlohmann::json> reports;
            for (const char* impl : {"model", "rtl"}) {
                const std::string out = tmp() / (std::string("out_") + style + "_" + impl);
                const auto r = orbvp_cli("run " + sc + " -o " + out + " --set orientation.rtl_style=" + style +
                                         " --set orientation.impl=" + impl);
                BOOST_TEST_REQUIRE(r.code == 0, r.output());
                for (int i = 0; i < 2; ++i) {
                    char name[32];
                    std::snprintf(name, sizeof name, "/features/frame_%04d.csv", i);
                    BOOST_TEST((slurp(out + name) == slurp(runs().model + name)), impl << ", frame " << i);
                }
                reports[impl] = report(out);
            }
            const auto& m = reports["model"];
            const auto& r = reports["rtl"];
            long features = 0;
            for (std::size_t i = 0; i < 2; ++i) {
                BOOST_TEST(r["frames"][i]["accelerator_cycles"] == m["frames"][i]["accelerator_cycles"]);
                for (const auto& n : r["frames"][i]["features_per_level"]) features += n.get<long>();
            }
            BOOST_TEST(m["modules"] == r["modules"]);
            const auto& orientation = r["modules"]["orientation"];
            BOOST_TEST(orientation["busy_cycles"].get<long>() % features == 0);
            BOOST_TEST(orientation["busy_cycles"].get<long>() / features > 1);
            BOOST_TEST(orientation["stall_cycles_by_cause"].contains("previous_feature"), orientation.dump());
        }
    }
}

// A folded moments unit (moments.cycles_per_feature = 16: a feature every 16 clocks, 17 to its
// moments), model and RTL: the same features as the unfolded unit, the same frame cycles and
// module reports with either implementation, and no frame faster than the unfolded unit's.
BOOST_AUTO_TEST_CASE(a_folded_moments_unit_takes_the_cycles_the_tlm_model_assumes) {
    const std::string sc = scenario();
    std::map<std::string, nlohmann::json> reports;
    for (const char* impl : {"model", "rtl"}) {
        const std::string out = tmp() / (std::string("out_moments16_") + impl);
        const auto r =
            orbvp_cli("run " + sc + " -o " + out + " --set moments.cycles_per_feature=16 --set moments.impl=" + impl);
        BOOST_TEST_REQUIRE(r.code == 0, r.output());
        for (int i = 0; i < 2; ++i) {
            char name[32];
            std::snprintf(name, sizeof name, "/features/frame_%04d.csv", i);
            BOOST_TEST((slurp(out + name) == slurp(runs().model + name)), impl << ", frame " << i);
        }
        reports[impl] = report(out);
    }
    const auto &m = reports["model"], &r = reports["rtl"], unfolded = report(runs().model);
    for (std::size_t i = 0; i < 2; ++i) {
        BOOST_TEST(r["frames"][i]["accelerator_cycles"] == m["frames"][i]["accelerator_cycles"]);
        BOOST_TEST(r["frames"][i]["accelerator_cycles"].get<long>() >=
                   unfolded["frames"][i]["accelerator_cycles"].get<long>());
    }
    BOOST_TEST(m["modules"] == r["modules"]);
}

BOOST_AUTO_TEST_CASE(a_word_length_without_verilated_rtl_is_refused_before_simulating) {
    const std::string out = tmp() / "out_refused";
    const auto r =
        orbvp_cli("run " + scenario() + " -o " + out + " --set orientation.impl=rtl --set orientation.word_length=13");
    BOOST_TEST(r.code == 2);
    BOOST_TEST(r.output().find("orientation.impl") != std::string::npos, r.output());
    BOOST_TEST(r.output().find("orientation.word_length = 13") != std::string::npos, r.output());
    BOOST_TEST(!fs::exists(out));
}

// A build without Verilator (the same program, its RTL registries empty): any *.impl = rtl is a
// configuration error naming the key and the package, exit 2 before the simulation, nothing
// written; the model still runs.
BOOST_AUTO_TEST_CASE(without_verilator_rtl_is_refused_before_simulating) {
    const std::string ok = tmp() / "out_without_verilator";
    const auto m = orbvp::test::run_program(ORBVP_WITHOUT_VERILATOR_BIN, "run " + scenario() + " -o " + ok, tmp());
    BOOST_TEST(m.code == 0, m.output());
    for (const std::string key : kImpls) {
        const std::string out = tmp() / ("out_refused_" + key.substr(0, key.find('.')));
        const auto r = orbvp::test::run_program(ORBVP_WITHOUT_VERILATOR_BIN,
                                                "run " + scenario() + " -o " + out + " --set " + key + "=rtl", tmp());
        BOOST_TEST(r.code == 2, key);
        BOOST_TEST(r.output().find(key + " = rtl: this build has no Verilated RTL") != std::string::npos, r.output());
        BOOST_TEST(r.output().find("'verilator'") != std::string::npos, r.output());
        BOOST_TEST(!fs::exists(out), key);
    }
}
