// The feature CSV's numbers are printf's: x0 and y0 as %.2f, the angle as %.3f, whatever the
// level scale (the file's readers and earlier outputs depend on the exact characters). The
// writer formats them without printf; this checks it against snprintf on every coordinate of a
// VGA pyramid, on angles all round the circle and on values at and next to rounding ties.
#define BOOST_TEST_MODULE test_feature_csv
#include "tlm/testing/sc_test_main.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "modules/orientation/orientation_kernel.hpp"
#include "platform/report/feature_csv.hpp"

using namespace orbvp;

namespace {

std::string printf_fixed(double v, int decimals) {
    char b[64];
    std::snprintf(b, sizeof b, "%.*f", decimals, v);
    return b;
}

// The fields of each row after the header, split at commas.
std::vector<std::vector<std::string>> rows(const std::string& csv) {
    std::vector<std::vector<std::string>> out;
    std::istringstream in(csv);
    std::string line;
    std::getline(in, line);
    BOOST_REQUIRE_EQUAL(line, kFeatureCsvHeader);
    while (std::getline(in, line)) {
        std::vector<std::string> f;
        std::istringstream fields(line);
        for (std::string s; std::getline(fields, s, ',');) f.push_back(s);
        BOOST_REQUIRE_EQUAL(f.size(), 8u);
        out.push_back(f);
    }
    return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(scaled_coordinates_print_as_printf_does) {
    // ORB scales 1.2 to 2.0 over 8 levels, and values that sit on or beside a tie of %.2f
    // (x * s * 100 ending in .5 exactly, or one ulp away): those take the exact path.
    std::vector<double> scale = {1.0};
    for (double f : {1.2, 1.25, 1.5, 2.0, 1.005, 0.125, std::nextafter(0.125, 1.0), std::nextafter(0.125, 0.0)})
        for (int k = 1; k < 8; ++k) scale.push_back(std::pow(f, k));
    std::vector<Feature> features;
    for (int level = 0; level < int(scale.size()); ++level)
        for (int x = 0; x < 1920; x += 7) {
            Feature f;
            f.level = level;
            f.x = x;
            f.y = 1079 - x % 1080;
            features.push_back(f);
        }
    const auto r = rows(feature_csv(features, scale));
    BOOST_REQUIRE_EQUAL(r.size(), features.size());
    for (std::size_t i = 0; i < r.size(); ++i) {
        const Feature& f = features[i];
        BOOST_TEST(r[i][3] == printf_fixed(f.x * scale[f.level], 2), "x0 of x = " << f.x << " at level " << f.level);
        BOOST_TEST(r[i][4] == printf_fixed(f.y * scale[f.level], 2), "y0 of y = " << f.y << " at level " << f.level);
    }
}

BOOST_AUTO_TEST_CASE(angles_print_as_printf_does) {
    // Every direction of a 64-step circle of radius 2^12 (orientation.frac_bits' fixed point),
    // and the axes, where atan2 gives exact degrees.
    std::vector<Feature> features;
    for (int sx = -4096; sx <= 4096; sx += 64)
        for (int sy : {-4096, -1, 0, 1, 4096, sx / 3}) {
            Feature f;
            f.sin_q = sy;
            f.cos_q = sx;
            if (sx || sy) features.push_back(f);
        }
    const auto r = rows(feature_csv(features, {1.0}));
    for (std::size_t i = 0; i < r.size(); ++i) {
        double a = std::round(angle_degrees({features[i].sin_q, features[i].cos_q}) * 1000.0) / 1000.0;
        if (a >= 360.0) a -= 360.0;
        BOOST_TEST(r[i][6] == printf_fixed(a, 3));
        BOOST_TEST(r[i][6] != "360.000");
    }
}
