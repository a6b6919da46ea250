// The bundled architectures' matching quality on the Oxford pairs (graf and boat, 1->2 and
// 1->3): each scenario file's own parameters (levels, pattern, rotation, selection, RAM3's
// capacity) in the reference model, whose features the platform reproduces bit for bit, against
// OpenCV's ORB with as many features over as many levels. Prints a line per scenario and pair
// (run with --log_level=message: the README's architecture table takes its accuracy from it).
#define BOOST_TEST_MODULE opencv_architectures
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>

#include "platform/config/scenario.hpp"
#include "platform/soc/soc_config.hpp"
#include "tests/model/oxford_matching.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

struct Pair {
    const char* scene;
    int to;
};
constexpr Pair kPairs[] = {{"graf", 2}, {"graf", 3}, {"boat", 2}, {"boat", 3}};

// orbvp's correct matches over OpenCV's on one pair, the scenario's configuration.
double ratio(const OrbConfig& cfg, const Pair& p, const std::string& name) {
    const std::string dir = std::string("tests/data/oxford/") + p.scene + "/";
    const cv::Mat i1 = read_gray_mat(dir + "img1.png"), i2 = read_gray_mat(dir + "img" + std::to_string(p.to) + ".png");
    const Eigen::Matrix3d h = read_homography(dir + "H1to" + std::to_string(p.to) + "p");
    const OrbExtractor ex(cfg);
    const Detections o1 = orbvp_detections(ex, ex.extract(to_gray(i1))),
                     o2 = orbvp_detections(ex, ex.extract(to_gray(i2)));
    const int levels = cfg.pyramid_levels;
    const Detections c1 = opencv_detect(i1, int(o1.pts.size()), levels),
                     c2 = opencv_detect(i2, int(o2.pts.size()), levels);
    const int ours = correct_matches(o1, o2, h), theirs = correct_matches(c1, c2, h);
    BOOST_TEST_MESSAGE(name << " " << p.scene << " 1->" << p.to << ": orbvp " << o1.pts.size() << "/" << o2.pts.size()
                            << " features, " << ours << " correct; OpenCV (" << levels << " levels) " << theirs
                            << " correct; ratio " << double(ours) / theirs);
    BOOST_TEST(theirs > 0);
    return double(ours) / theirs;
}

}  // namespace

BOOST_AUTO_TEST_CASE(every_architecture_matches) {
    deterministic_opencv();
    int scenarios = 0;
    for (const char* name : {"fang2017", "minimal", "streamed"}) {
        const std::string path = std::string("scenarios/") + name + ".yaml";
        if (!std::filesystem::exists(path)) continue;  // a family not bundled yet
        ++scenarios;
        const OrbConfig cfg = OrbConfig::from(load_scenario(path, {}, &SocConfig::declare).params);
        double sum = 0;
        for (const Pair& p : kPairs) {
            const double r = ratio(cfg, p, name);
            // Every design keeps a good share of OpenCV's correct matches: with every corner kept
            // the worst alternative, rs_brief, has 0.57; a small RAM3 drops corners in raster order.
            BOOST_TEST(r >= 0.45, name << " " << p.scene << " 1->" << p.to << ": " << r);
            sum += r;
        }
        BOOST_TEST_MESSAGE(name << ": mean ratio " << sum / 4);
    }
    BOOST_TEST(scenarios >= 2);
}
