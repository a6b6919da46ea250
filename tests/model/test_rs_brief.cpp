// RS-BRIEF (descriptor.rotation = rs_brief): the generated pattern is closed under a turn by
// 2 pi / 32 (pair g*32+k is base pair g turned by k steps) and stays in the paper's 31-line
// patch; angle_bin is the nearest of the 32 angles; steering is the group rotation of the bits,
// so a feature's descriptor equals the unsteered tests on the pattern turned by its bin.
#define BOOST_TEST_MODULE rs_brief
#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "modules/descriptor/rs_brief.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;
using namespace orbvp::test;

BOOST_AUTO_TEST_CASE(pattern_is_closed_under_the_32_turns) {
    const BriefPattern p = rs_brief_pattern();
    BOOST_TEST_REQUIRE(p.size() == std::size_t(kDescriptorBits));
    const BriefPattern again = rs_brief_pattern();  // deterministic
    BOOST_TEST(std::equal(p.begin(), p.end(), again.begin(), [](const PointPair& a, const PointPair& b) {
        return a.x1 == b.x1 && a.y1 == b.y1 && a.x2 == b.x2 && a.y2 == b.y2;
    }));
    BOOST_TEST(pattern_radius(p) <= 15.0);
    std::set<std::tuple<int, int, int, int>> bases;
    for (int g = 0; g < kRsBriefGroups; ++g) {
        const PointPair& b = p[std::size_t(g * kRsBriefAngles)];
        bases.insert({b.x1, b.y1, b.x2, b.y2});
        BOOST_TEST(b.x1 * b.x1 + b.y1 * b.y1 <= 196);
        for (int k = 0; k < kRsBriefAngles; ++k) {
            const double a = 2 * M_PI * k / kRsBriefAngles;
            const PointPair& q = p[std::size_t(g * kRsBriefAngles + k)];
            BOOST_TEST(std::hypot(q.x1 - (b.x1 * std::cos(a) - b.y1 * std::sin(a)),
                                  q.y1 - (b.x1 * std::sin(a) + b.y1 * std::cos(a))) <= 0.71);
            // A quarter turn is exact on the pixel grid: (x, y) -> (-y, x).
            const PointPair& r = p[std::size_t(g * kRsBriefAngles + (k + 8) % kRsBriefAngles)];
            BOOST_TEST((r.x1 == -q.y1 && r.y1 == q.x1 && r.x2 == -q.y2 && r.y2 == q.x2));
        }
    }
    BOOST_TEST(bases.size() == std::size_t(kRsBriefGroups));
}

BOOST_AUTO_TEST_CASE(angle_bin_is_the_nearest_of_32) {
    const double step = 2 * M_PI / kRsBriefAngles;
    for (int i = 0; i < 3600; ++i) {
        const double a = 2 * M_PI * (i + 0.3) / 3600;
        const SinCos sc{std::int32_t(std::lround(std::sin(a) * 16384)), std::int32_t(std::lround(std::cos(a) * 16384))};
        const double frac = a / step - std::floor(a / step);
        if (std::abs(frac - 0.5) < 1e-3) continue;  // on a boundary the rounding of sin/cos decides
        BOOST_TEST_REQUIRE(angle_bin(sc) == int(std::lround(a / step)) % kRsBriefAngles, "angle " << a);
    }
    BOOST_TEST(angle_bin({0, 100}) == 0);
    BOOST_TEST(angle_bin({100, 0}) == 8);
    BOOST_TEST(angle_bin({0, -100}) == 16);
    BOOST_TEST(angle_bin({-100, 0}) == 24);
}

BOOST_AUTO_TEST_CASE(steered_bits_are_the_tests_of_the_turned_pattern) {
    // On real features: the extractor's descriptor equals the plain tests on the pattern with
    // every pair index moved by the feature's bin, pair (g, k) -> (g, k + bin).
    const OrbExtractor ex(config_with({"descriptor.rotation=rs_brief"}));
    const BriefPattern& p = ex.config().pattern;
    const ExtractResult r = ex.extract(read_gray(tum_office_frames()[0]));
    int checked = 0;
    std::set<int> bins;
    for (const LevelResult& lr : r.levels)
        for (const Feature& f : lr.features) {
            const int m = angle_bin({f.sin_q, f.cos_q});
            bins.insert(m);
            BriefPattern turned(p.size());
            for (int g = 0; g < kRsBriefGroups; ++g)
                for (int k = 0; k < kRsBriefAngles; ++k)
                    turned[std::size_t(g * kRsBriefAngles + k)] =
                        p[std::size_t(g * kRsBriefAngles + (k + m) % kRsBriefAngles)];
            const Descriptor d = describe(lr.smoothed, f.x, f.y, fixed_points(turned), BitPolarity::Paper);
            BOOST_TEST_REQUIRE((d == f.descriptor), "feature at " << f.x << "," << f.y << " bin " << m);
            ++checked;
        }
    BOOST_TEST(checked > 1000);
    BOOST_TEST(bins.size() == std::size_t(kRsBriefAngles));  // every bin occurs
}

BOOST_AUTO_TEST_CASE(a_loaded_pattern_is_refused) {
    BOOST_CHECK_EXCEPTION(
        config_with({"descriptor.rotation=rs_brief", "descriptor.pattern=some.txt"}), ParamError,
        [](const ParamError& e) { return std::string(e.what()).find("descriptor.pattern") != std::string::npos; });
}
