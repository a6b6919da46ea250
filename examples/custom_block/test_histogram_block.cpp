// The example block in the platform: `orbvp run`'s flow on two real frames (tests/data) with a
// task whose command list adds HISTOGRAM k after each level is built. The bins of each level
// equal a histogram computed here from the frame (level 0) and from the resize kernel's level 1;
// report.json has the block's busy cycles, activity, stalls, energy and resources, and its
// commands in each frame's timeline. (The only simulation of this test process.)
#define BOOST_TEST_MODULE test_histogram_block
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/custom_block/histogram_module.hpp"
#include "modules/common/image_io.hpp"
#include "platform/run/run_command.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;
using namespace orbvp;

namespace {
const char* const kFrames[] = {"tests/data/tum_fr1_desk/01.png", "tests/data/tum_fr1_desk/02.png"};

HistogramModule::Bins histogram_of(const GrayImage& g) {
    HistogramModule::Bins bins{};
    for (const std::uint8_t px : g.pixels) ++bins[px];
    return bins;
}

// The standard command list with HISTOGRAM k once level k is in RAM1.
std::vector<std::uint32_t> program_with_histograms(int levels) {
    std::vector<std::uint32_t> p;
    for (const std::uint32_t word : standard_program(levels)) {
        p.push_back(word);
        if (command_opcode(word) == Opcode::LoadFrame || command_opcode(word) == Opcode::Resize)
            p.push_back(encode_command(HistogramModule::kOpcode, command_level(word)));
    }
    return p;
}
}  // namespace

BOOST_AUTO_TEST_CASE(histogram_block_runs_in_the_platform) {
    const test::ScratchDir tmp("histogram_block");
    const fs::path sc = tmp.dir / "two.yaml";
    std::ofstream(sc) << "frames:\n  files:\n    - " << fs::absolute(kFrames[0]).string() << "\n    - "
                      << fs::absolute(kFrames[1]).string() << "\nparameters:\n  pyramid.levels: 2\n";
    const fs::path out = tmp.dir / "out";
    std::vector<std::vector<HistogramModule::Bins>> got;  // per frame, per level
    std::vector<LevelSize> sizes;
    ResizeRule rule{};
    double scale = 0;
    std::uint64_t work = 0;  // a frame's streaming line cycles over its levels
    const int code = run_scenario({sc.string(), out.string(), {}, {}, {}, {}}, [&](TaskContext& t) {
        const auto* block = dynamic_cast<const HistogramModule*>(sc_core::sc_find_object("soc.orb.histogram"));
        BOOST_REQUIRE(block);
        const int levels = t.standard.job.levels;
        sizes = pyramid_sizes(t.standard.job.width, t.standard.job.height, levels, t.config.accel.orb.pyramid_scale);
        rule = t.config.accel.orb.pyramid_rule;
        scale = t.config.accel.orb.pyramid_scale;
        for (const LevelSize& s : sizes) work += std::uint64_t(s.height) * t.config.accel.streaming_row_cycles(s.width);
        sw::OrbDriver orb = t.driver();
        sw::CameraDriver camera = t.camera();
        sw::SlamFrontend frontend = t.frontend();
        orb.probe();
        orb.load_program(program_with_histograms(levels));
        for (int i = 0; i < t.standard.frames; ++i) {
            const sw::CameraFrame frame = camera.next();
            sw::OrbFrameJob job = t.standard.job;
            job.frame_addr = frame.buffer_addr;
            const sw::FrameReport r =
                sw::process_frame(t.io, orb, camera, frontend, job, t.standard.frontend_cost, frame.index);
            BOOST_TEST((r.status == sw::FrameStatus::Ok));
            t.record(r);
            got.emplace_back();
            for (int k = 0; k < levels; ++k) got.back().push_back(block->bins(k));
        }
    });
    BOOST_REQUIRE(code == 0);
    BOOST_REQUIRE(got.size() == 2u);
    BOOST_REQUIRE(sizes.size() == 2u);

    for (std::size_t f = 0; f < got.size(); ++f) {
        const GrayImage l0 = load_gray_image(kFrames[f]);
        const GrayImage l1 =
            BilinearResizer(l0.width, l0.height, sizes[1].width, sizes[1].height, rule, scale).resize(l0);
        BOOST_TEST((got[f][0] == histogram_of(l0)), "frame " << f << " level 0");
        BOOST_TEST((got[f][1] == histogram_of(l1)), "frame " << f << " level 1");
    }

    nlohmann::json report;
    std::ifstream(out / "report.json") >> report;
    const nlohmann::json& m = report.at("modules").at("histogram");
    const std::uint64_t pixels =
        std::uint64_t(sizes[0].width) * sizes[0].height + std::uint64_t(sizes[1].width) * sizes[1].height;
    BOOST_TEST(m.at("activity").at("pixels").get<std::uint64_t>() == 2 * pixels);
    BOOST_TEST(m.at("activity").at("lines_read").get<std::uint64_t>() == 2u * (sizes[0].height + sizes[1].height));
    // Each line takes a streaming line's cycles, or longer when its RAM1 read does (a stall).
    BOOST_TEST(m.at("busy_cycles").get<std::uint64_t>() ==
               2 * work + m.at("stall_cycles_by_cause").at("ram1_port").get<std::uint64_t>());
    BOOST_TEST(m.at("energy_per_frame_mj").get<double>() > 0.0);
    BOOST_TEST(report.at("resources").at("blocks").contains("histogram"));
    int commands = 0;
    for (const nlohmann::json& frame : report.at("frames"))
        for (const nlohmann::json& c : frame.at("commands")) commands += c.at("command") == "HISTOGRAM";
    BOOST_TEST(commands == 4);
}
