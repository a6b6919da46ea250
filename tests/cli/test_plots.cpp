// The pictures a run and a sweep draw, rendered by gnuplot from small real runs: each PNG has
// its size, is not blank, and power.png shows the blocks in their own colours above the grey
// run-long base (static, DDR, ARM) rather than split by it.
#define BOOST_TEST_MODULE test_plots
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;

namespace {

const orbvp::test::ScratchDir& tmp() {
    static const orbvp::test::ScratchDir t("plots");
    return t;
}

struct Picture {
    int width = 0, height = 0;
    double inked = 0;         // share of pixels that are not white
    std::size_t colours = 0;  // distinct colours
    std::size_t vivid = 0;    // pixels far from grey left of the key: the plot in palette colours
    // Up column `x` from the bottom, past white and the axes' dark lines: whether the first
    // drawn pixel is grey and a palette colour comes above it.
    bool grey_under_colour = false;
};

bool is_grey(const cv::Vec3b& c) { return std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}) < 12; }

Picture look_at(const fs::path& png, double column = 0.3) {
    const cv::Mat m = cv::imread(png.string(), cv::IMREAD_COLOR);
    BOOST_TEST_REQUIRE(!m.empty(), png << " does not decode");
    Picture p{m.cols, m.rows};
    std::set<int> colours;
    std::size_t inked = 0;
    for (int y = 0; y < m.rows; ++y)
        for (int x = 0; x < m.cols; ++x) {
            const cv::Vec3b c = m.at<cv::Vec3b>(y, x);
            colours.insert(c[0] << 16 | c[1] << 8 | c[2]);
            inked += c != cv::Vec3b(255, 255, 255);
            const int hi = std::max({c[0], c[1], c[2]}), lo = std::min({c[0], c[1], c[2]});
            p.vivid += hi - lo > 60 && x < m.cols * 3 / 4;
        }
    p.inked = double(inked) / double(m.total());
    const int x = int(column * m.cols);
    int first_grey = -1;
    for (int y = m.rows - 1; y >= 0; --y) {
        const cv::Vec3b c = m.at<cv::Vec3b>(y, x);
        if (c == cv::Vec3b(255, 255, 255) || (is_grey(c) && c[0] < 100)) continue;
        if (first_grey < 0 && !is_grey(c)) break;
        if (first_grey < 0) first_grey = y;
        if (!is_grey(c)) {
            p.grey_under_colour = true;
            break;
        }
    }
    p.colours = colours.size();
    return p;
}

void drawn(const fs::path& png, int width, int height) {
    const Picture p = look_at(png);
    BOOST_TEST(p.width == width, png);
    BOOST_TEST(p.height == height, png);
    BOOST_TEST(p.inked > 0.02, png << ": " << p.inked << " of it inked");
    BOOST_TEST(p.colours > 8u, png << ": " << p.colours << " colours");
}

}  // namespace

BOOST_AUTO_TEST_CASE(a_runs_timeline_and_power) {
    const std::string scenario = orbvp::test::tum_scenario(tmp(), "two.yaml", "two", 2);
    const fs::path out = tmp().dir / "run";
    const auto r = orbvp::test::run_program(ORBVP_BIN, "run " + scenario + " -q -o " + out.string(), tmp());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    drawn(out / "timeline.png", 1200, 548);  // 12 rows: 2 of them LB2 and LB3 held
    drawn(out / "power.png", 1100, 560);
    // The blocks in their colours on the grey base: bands across the plot between the frames,
    // not split by the static power.
    const Picture power = look_at(out / "power.png");
    BOOST_TEST(power.vivid > 5000u, power.vivid << " pixels of the plot in palette colours");
    BOOST_TEST(power.grey_under_colour);
}

BOOST_AUTO_TEST_CASE(a_sweeps_plots) {
    orbvp::test::tum_scenario(tmp(), "one.yaml", "one", 1);
    const fs::path spec = tmp().dir / "grid.yaml";
    std::ofstream(spec) << "scenario: one.yaml\ngrid:\n  clock.hz: [100e6, 200e6]\n  fast.threshold: [20, 30]\n"
                           "objectives: [latency_ms, energy_per_frame_mj]\n";
    const fs::path out = tmp().dir / "sweep";
    const auto r = orbvp::test::run_program(ORBVP_BIN, "sweep " + spec.string() + " -q -j 2 -o " + out.string(), tmp());
    BOOST_TEST_REQUIRE(r.code == 0, r.output());
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(out))
        if (e.path().extension() == ".png") {
            ++pngs;
            const Picture p = look_at(e.path());
            BOOST_TEST(p.inked > 0.02, e.path() << ": " << p.inked << " of it inked");
            BOOST_TEST(p.colours > 8u, e.path() << ": " << p.colours << " colours");
        }
    BOOST_TEST(pngs >= 2);
}
