// Feature extractor: the composition of the blocks, capacity (dropped features counted),
// determinism, frame-size checks and exact feature counts on a real frame.
#define BOOST_TEST_MODULE extractor
#include <boost/test/unit_test.hpp>

#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

bool same(const Feature& a, const Feature& b) {
    return a.level == b.level && a.x == b.x && a.y == b.y && a.score == b.score && a.m10 == b.m10 && a.m01 == b.m01 &&
           a.sin_q == b.sin_q && a.cos_q == b.cos_q && a.descriptor == b.descriptor;
}

bool same(const ExtractResult& a, const ExtractResult& b) {
    if (a.levels.size() != b.levels.size()) return false;
    for (std::size_t k = 0; k < a.levels.size(); ++k) {
        const auto &x = a.levels[k], &y = b.levels[k];
        if (x.image.pixels != y.image.pixels || x.smoothed.pixels != y.smoothed.pixels || x.detected != y.detected ||
            x.dropped != y.dropped || x.features.size() != y.features.size())
            return false;
        for (std::size_t i = 0; i < x.features.size(); ++i)
            if (!same(x.features[i], y.features[i])) return false;
    }
    return true;
}

const std::string kFrame = "scenarios/frames/tum_fr3_office/1341847980.722988.png";

}  // namespace

BOOST_AUTO_TEST_CASE(counts_on_a_real_frame) {
    const ExtractResult r = OrbExtractor(config_with()).extract(read_gray(kFrame));
    BOOST_REQUIRE_EQUAL(r.levels.size(), 2u);
    BOOST_TEST(r.levels[0].image.width == 640);
    BOOST_TEST(r.levels[1].image.width == 533);
    BOOST_TEST(r.levels[1].image.height == 400);
    BOOST_TEST(r.levels[0].detected == 1101);  // = cv::FAST(t 20, nms) inside the 31-pixel border
    BOOST_TEST(r.levels[1].detected == 808);
    BOOST_TEST(r.total_features() == 1909);
    BOOST_TEST(r.total_dropped() == 0);
    for (const auto& l : r.levels)
        for (const auto& f : l.features) {
            BOOST_TEST_REQUIRE((f.x >= 31 && f.x < l.image.width - 31 && f.y >= 31 && f.y < l.image.height - 31));
            BOOST_TEST_REQUIRE(f.score >= 20);
        }
}

BOOST_AUTO_TEST_CASE(composition_of_the_blocks) {
    const OrbConfig cfg = config_with();
    const OrbExtractor ex(cfg);
    const GrayImage frame = read_gray(kFrame);
    const ExtractResult r = ex.extract(frame);
    const auto pyr = ex.build_pyramid(frame);
    const FastDetector fast(20);
    const GaussianFilter g(GaussianCoefficients::Exact256);
    for (int k = 0; k < 2; ++k) {
        const auto& l = r.levels[k];
        BOOST_TEST(l.image.pixels == pyr[k].pixels);
        BOOST_TEST(l.smoothed.pixels == g.smooth(pyr[k]).pixels);
        const auto corners = fast.detect(pyr[k], 31);
        BOOST_REQUIRE_EQUAL(corners.size(), l.features.size());
        for (std::size_t i = 0; i < corners.size(); ++i) {
            const Feature& f = l.features[i];
            BOOST_TEST_REQUIRE(
                (f.level == k && f.x == corners[i].x && f.y == corners[i].y && f.score == corners[i].score));
            const Moments m = disc_moments(pyr[k], f.x, f.y);
            BOOST_TEST_REQUIRE((f.m10 == m.m10 && f.m01 == m.m01));
            const SinCos sc = orientation(m.m10, m.m01, cfg.orientation);
            BOOST_TEST_REQUIRE((f.sin_q == sc.sin_q && f.cos_q == sc.cos_q));
            const auto pts = rotate_pattern(cfg.pattern, sc, 14, RotationSense::Steer);
            BOOST_TEST_REQUIRE(f.descriptor == describe(l.smoothed, f.x, f.y, pts, BitPolarity::Paper));
            BOOST_TEST_REQUIRE(f.descriptor == ex.describe_feature(l.smoothed, f));
        }
    }
}

BOOST_AUTO_TEST_CASE(capacity_drops_and_counts) {
    const GrayImage frame = read_gray(kFrame);
    const ExtractResult full = OrbExtractor(config_with()).extract(frame);
    const ExtractResult capped = OrbExtractor(config_with({"features.max_per_level=500"})).extract(frame);
    BOOST_TEST(capped.levels[0].detected == 1101);
    BOOST_TEST(capped.levels[0].features.size() == 500u);
    BOOST_TEST(capped.levels[0].dropped == 601);
    BOOST_TEST(capped.levels[1].detected == 808);
    BOOST_TEST(capped.levels[1].features.size() == 500u);
    BOOST_TEST(capped.levels[1].dropped == 308);
    BOOST_TEST(capped.total_dropped() == 909);
    BOOST_TEST(capped.total_features() == 1000);
    // The first 500 in raster order are kept, unchanged.
    for (int k = 0; k < 2; ++k)
        for (std::size_t i = 0; i < 500; ++i)
            BOOST_TEST_REQUIRE(same(capped.levels[k].features[i], full.levels[k].features[i]));
    const ExtractResult roomy = OrbExtractor(config_with({"features.max_per_level=1101"})).extract(frame);
    BOOST_TEST(roomy.levels[0].dropped == 0);
    BOOST_TEST(roomy.total_dropped() == 0);
}

BOOST_AUTO_TEST_CASE(deterministic) {
    const GrayImage frame = read_gray(fr1_desk_frames()[0]);
    const OrbExtractor a(config_with()), b(config_with());
    const ExtractResult r1 = a.extract(frame), r2 = a.extract(frame), r3 = b.extract(frame);
    BOOST_TEST(same(r1, r2));
    BOOST_TEST(same(r1, r3));
    BOOST_TEST(r1.total_features() > 1000);
}

BOOST_AUTO_TEST_CASE(parameters_change_the_output) {
    const GrayImage frame = read_gray(kFrame);
    const ExtractResult base = OrbExtractor(config_with()).extract(frame);
    const ExtractResult t30 = OrbExtractor(config_with({"fast.threshold=30"})).extract(frame);
    BOOST_TEST(t30.total_features() < base.total_features());
    const ExtractResult three = OrbExtractor(config_with({"pyramid.levels=3"})).extract(frame);
    BOOST_REQUIRE_EQUAL(three.levels.size(), 3u);
    BOOST_TEST(three.levels[2].image.width == 444);
    BOOST_TEST(three.levels[2].image.height == 333);
    BOOST_TEST(same(ExtractResult{{three.levels[0], three.levels[1]}}, base));
    const ExtractResult cv = OrbExtractor(config_with({"descriptor.polarity=opencv"})).extract(frame);
    for (std::size_t i = 0; i < base.levels[0].features.size(); ++i)
        for (int j = 0; j < 32; ++j)
            BOOST_TEST_REQUIRE(int(std::uint8_t(~base.levels[0].features[i].descriptor[j])) ==
                               int(cv.levels[0].features[i].descriptor[j]));
}

BOOST_AUTO_TEST_CASE(frame_size_checks) {
    const OrbConfig cfg = config_with();
    BOOST_CHECK_NO_THROW(check_frame_size(640, 480, cfg));
    BOOST_CHECK_NO_THROW(check_frame_size(64, 64, cfg));
    BOOST_CHECK_NO_THROW(check_frame_size(8192, 64, cfg));
    auto message = [&](int w, int h, const OrbConfig& c) {
        try {
            check_frame_size(w, h, c);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    BOOST_TEST(message(32, 32, cfg) == "image is 32x32, expected each side in [64, 8192]");
    BOOST_TEST(message(9000, 64, cfg) == "image is 9000x64, expected each side in [64, 8192]");
    const std::string deep = message(64, 64, config_with({"pyramid.levels=16"}));
    BOOST_TEST(deep.find("pyramid.levels = 16") != std::string::npos, deep);
    BOOST_CHECK_THROW(OrbExtractor(cfg).extract(GrayImage(32, 32)), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(level0_coordinates) {
    const OrbExtractor ex(config_with());
    BOOST_TEST(ex.to_level0(0, 17) == 17.0);
    BOOST_TEST(ex.to_level0(1, 10) == 10.0 * double(1.2f));  // OpenCV multiplies by the float scale
}

BOOST_AUTO_TEST_CASE(flat_frame_has_no_features) {
    const ExtractResult r = OrbExtractor(config_with()).extract(GrayImage(200, 150, 128));
    BOOST_TEST(r.total_features() == 0);
    BOOST_TEST(r.total_dropped() == 0);
}
