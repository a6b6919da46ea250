// Descriptor block: pattern generation and loading, fixed-point rotation (both senses), the
// intensity tests, bit polarity and the byte layout (against OpenCV: test_opencv_descriptor).
#define BOOST_TEST_MODULE descriptor
#include <boost/test/unit_test.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "modules/descriptor/descriptor_kernel.hpp"

using namespace orbvp;
namespace fs = std::filesystem;

namespace {

struct TempFile {
    std::string path;
    explicit TempFile(const std::string& text) {
        static int n = 0;
        path = (fs::temp_directory_path() /
                ("orbvp_pattern_" + std::to_string(::getpid()) + "_" + std::to_string(n++) + ".txt"))
                   .string();
        std::ofstream(path) << text;
    }
    ~TempFile() { fs::remove(path); }
};

std::string pattern_text(const BriefPattern& p) {
    std::string s;
    for (const auto& q : p)
        s += std::to_string(q.x1) + " " + std::to_string(q.y1) + " " + std::to_string(q.x2) + " " +
             std::to_string(q.y2) + "\n";
    return s;
}

std::string message_of(const std::string& path) {
    try {
        load_pattern(path);
    } catch (const std::runtime_error& e) {
        return e.what();
    }
    return "";
}

const SinCos kZero{0, 16384}, kQuarter{16384, 0};

}  // namespace

BOOST_AUTO_TEST_CASE(gaussian_pattern_properties) {
    const BriefPattern p = gaussian_pattern();
    BOOST_REQUIRE_EQUAL(p.size(), 256u);
    double sum = 0, sq = 0;
    for (const auto& q : p) {
        for (int c : {q.x1, q.y1, q.x2, q.y2}) {
            BOOST_TEST_REQUIRE((c >= -15 && c <= 15));
            sum += c;
            sq += double(c) * c;
        }
        BOOST_TEST_REQUIRE(!(q.x1 == q.x2 && q.y1 == q.y2));
    }
    const double mean = sum / 1024, sd = std::sqrt(sq / 1024 - mean * mean);
    BOOST_TEST_MESSAGE("default pattern: coordinate mean " << mean << ", sd " << sd << " (sigma 31/5 = 6.2), radius "
                                                           << pattern_radius(p));
    BOOST_TEST(std::fabs(mean) < 0.6);
    BOOST_TEST(sd > 5.5);
    BOOST_TEST(sd < 6.5);
    BOOST_TEST(pattern_radius(p) > 15.0);  // the square's corners are used
    BOOST_TEST(pattern_radius(p) <= 15.0 * std::sqrt(2.0));
    // The disc variant stays in the radius-15 circle, so it fits the paper's 31-line LB3.
    BOOST_TEST(pattern_radius(gaussian_pattern(kDefaultPatternSeed, PatternRegion::Disc)) <= 15.0);
    // Fixed table: the same on every call, different for another seed.
    const BriefPattern again = gaussian_pattern(kDefaultPatternSeed), other = gaussian_pattern(1);
    BOOST_TEST(pattern_text(again) == pattern_text(p));
    BOOST_TEST(pattern_text(other) != pattern_text(p));
}

BOOST_AUTO_TEST_CASE(pattern_radius_exact) {
    BriefPattern p(256, PointPair{1, 1, -1, -1});
    p[7] = {3, -4, 0, 0};
    BOOST_TEST(pattern_radius(p) == 5.0);
}

BOOST_AUTO_TEST_CASE(load_pattern_round_trip_with_comments) {
    const BriefPattern p = gaussian_pattern();
    TempFile f("# header comment\n\n" + pattern_text(p) + "   # trailing comment\n");
    const BriefPattern q = load_pattern(f.path);
    BOOST_TEST(pattern_text(q) == pattern_text(p));
}

BOOST_AUTO_TEST_CASE(load_pattern_errors_name_file_and_line) {
    BOOST_TEST(message_of("/nonexistent/p.txt").find("/nonexistent/p.txt: no such BRIEF pattern file") !=
               std::string::npos);
    {
        TempFile f("1 2 3 4\n");
        BOOST_TEST(message_of(f.path).find("1 point pairs, expected 256") != std::string::npos);
    }
    {
        TempFile f("1 2 3 4\n1 2 3\n");
        BOOST_TEST(message_of(f.path).find(f.path + ":2: expected four integers") != std::string::npos);
    }
    {
        TempFile f("1 2 3 4 5\n");
        BOOST_TEST(message_of(f.path).find(f.path + ":1: expected four integers") != std::string::npos);
    }
    {
        TempFile f("1 2 3 4\n0 0 16 0\n");
        const std::string m = message_of(f.path);
        BOOST_TEST(m.find(f.path + ":2: coordinate 16 outside") != std::string::npos, m);
    }
    {
        TempFile f("a b c d\n");
        BOOST_TEST(message_of(f.path).find(":1: expected four integers") != std::string::npos);
    }
}

BOOST_AUTO_TEST_CASE(rotation_senses) {
    const BriefPattern p(1, PointPair{5, 2, -3, 7});
    auto r = rotate_pattern(p, kZero, 14, RotationSense::Steer);
    BOOST_TEST((r[0].dx == 5 && r[0].dy == 2 && r[1].dx == -3 && r[1].dy == 7));
    // +90 deg (steer, as OpenCV): (x, y) -> (-y, x); the paper's literal form: (x, y) -> (y, -x).
    r = rotate_pattern(p, kQuarter, 14, RotationSense::Steer);
    BOOST_TEST((r[0].dx == -2 && r[0].dy == 5 && r[1].dx == -7 && r[1].dy == -3));
    r = rotate_pattern(p, kQuarter, 14, RotationSense::PaperLiteral);
    BOOST_TEST((r[0].dx == 2 && r[0].dy == -5 && r[1].dx == 7 && r[1].dy == 3));
}

BOOST_AUTO_TEST_CASE(rotation_rounds_half_up) {
    // sin = cos = 0.5: (1, 0) -> (0.5, 0.5) -> (1, 1); (-1, 0) -> (-0.5, -0.5) -> (0, 0).
    const SinCos half{8192, 8192};
    const BriefPattern p(1, PointPair{1, 0, -1, 0});
    const auto r = rotate_pattern(p, half, 14, RotationSense::Steer);
    BOOST_TEST((r[0].dx == 1 && r[0].dy == 1));
    BOOST_TEST((r[1].dx == 0 && r[1].dy == 0));
    // 30 deg in Q1.14, (10, 0) -> (8.66, 5.0) -> (9, 5)
    const SinCos thirty{8192, 14189};
    const auto t = rotate_pattern(BriefPattern(1, PointPair{10, 0, 0, 10}), thirty, 14, RotationSense::Steer);
    BOOST_TEST((t[0].dx == 9 && t[0].dy == 5));
    BOOST_TEST((t[1].dx == -5 && t[1].dy == 9));
}

BOOST_AUTO_TEST_CASE(rotation_is_the_fixed_point_formula_at_every_angle_and_width) {
    // rotate_pattern takes AVX2's 16-bit multiply-adds where sin/cos fit 16 bits (frac_bits <=
    // 14) and the scalar loop elsewhere and for a pattern's last pairs: point for point the
    // Q.F formula, on the default pattern and on one whose length is no multiple of four.
    const BriefPattern full = gaussian_pattern();
    const BriefPattern patterns[] = {full, BriefPattern(full.begin(), full.begin() + 7)};
    int mismatches = 0, checked = 0;
    for (const BriefPattern& p : patterns)
        for (int f : {6, 8, 14, 15, 20})
            for (int a = 0; a < 360; a += 7)
                for (RotationSense sense : {RotationSense::Steer, RotationSense::PaperLiteral}) {
                    const double r = a * 3.14159265358979 / 180, one = double(1 << f);
                    const SinCos sc{std::int32_t(std::lround(std::sin(r) * one)),
                                    std::int32_t(std::lround(std::cos(r) * one))};
                    const auto out = rotate_pattern(p, sc, f, sense);
                    const std::int32_t c = sc.cos_q, s = sense == RotationSense::Steer ? sc.sin_q : -sc.sin_q,
                                       h = 1 << (f - 1);
                    for (std::size_t i = 0; i < p.size(); ++i) {
                        const int xs[2] = {p[i].x1, p[i].x2}, ys[2] = {p[i].y1, p[i].y2};
                        for (int k = 0; k < 2; ++k, ++checked) {
                            const PixelOffset& o = out[2 * i + std::size_t(k)];
                            if (o.dx != (xs[k] * c - ys[k] * s + h) >> f || o.dy != (xs[k] * s + ys[k] * c + h) >> f)
                                ++mismatches;
                        }
                    }
                }
    BOOST_TEST(mismatches == 0);
    BOOST_TEST(checked > 100000);
}

BOOST_AUTO_TEST_CASE(tests_read_with_gathers_give_the_same_bits) {
    // describe() gathers its pixels (AVX2) when told how far it may read, and loads them one by
    // one otherwise: the same descriptor on noise at every angle, both polarities, a full
    // pattern and a short one, and at the buffer's very end (the farthest pixel 3 bytes from it).
    GrayImage noise(96, 96);
    std::uint32_t state = 12345;
    for (auto& p : noise.pixels) p = std::uint8_t((state = state * 1664525u + 1013904223u) >> 24);
    const BriefPattern full = gaussian_pattern();
    const BriefPattern patterns[] = {full, BriefPattern(full.begin(), full.begin() + 77)};
    const std::uint8_t* end = noise.pixels.data() + noise.pixels.size();
    int differ = 0, compared = 0;
    for (const BriefPattern& p : patterns)
        for (int a = 0; a < 360; a += 5) {
            const double r = a * 3.14159265358979 / 180;
            const SinCos sc{std::int32_t(std::lround(std::sin(r) * 16384)),
                            std::int32_t(std::lround(std::cos(r) * 16384))};
            const auto pts = rotate_pattern(p, sc, 14, RotationSense::Steer);
            for (BitPolarity pol : {BitPolarity::Paper, BitPolarity::OpenCv}) {
                const std::uint8_t* c = noise.row(48) + 48;
                differ += describe(c, 96, pts, pol) != describe(c, 96, pts, pol, end);
                int reach = 0;  // the farthest pixel as an offset: place it 3 bytes before the end
                for (const PixelOffset& o : pts) reach = std::max(reach, o.dy * 96 + o.dx);
                const std::uint8_t* last = end - 4 - reach;
                differ += describe(last, 96, pts, pol) != describe(last, 96, pts, pol, end);
                compared += 2;
            }
        }
    BOOST_TEST(differ == 0);
    BOOST_TEST(compared == 576);
}

BOOST_AUTO_TEST_CASE(tests_polarity_and_byte_layout) {
    // Horizontal ramp: I(x) = x. Pair i compares (1, 0) with (-1, 0) only for i = 9, elsewhere
    // the two points are equal (I(A) == I(B)).
    GrayImage ramp(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) ramp.at(x, y) = std::uint8_t(x);
    BriefPattern p(256, PointPair{0, 0, 0, 5});  // same column: equal intensities
    p[9] = {1, 0, -1, 0};                        // I(A) > I(B)
    p[200] = {-2, 0, 3, 0};                      // I(A) < I(B)
    const auto pts = rotate_pattern(p, kZero, 14, RotationSense::Steer);
    const Descriptor paper = describe(ramp, 32, 32, pts, BitPolarity::Paper);
    const Descriptor cv = describe(ramp, 32, 32, pts, BitPolarity::OpenCv);
    // Paper: bit = I(A) >= I(B): 1 everywhere except bit 200.
    for (int i = 0; i < 32; ++i) BOOST_TEST(int(paper[i]) == (i == 25 ? 0xFE : 0xFF));
    // OpenCV: bit = I(A) < I(B): only bit 200 (byte 25, bit 0).
    for (int i = 0; i < 32; ++i) BOOST_TEST(int(cv[i]) == (i == 25 ? 0x01 : 0x00));
    for (int i = 0; i < 32; ++i) BOOST_TEST(int(std::uint8_t(~paper[i])) == int(cv[i]));
}

BOOST_AUTO_TEST_CASE(rotated_sampling_follows_the_image) {
    // A vertical ramp I(y) = y. Unrotated, pair (0,-3)/(0,3) gives I(A) < I(B); turned by +90 deg
    // (steer) the points become (3, 0)/(-3, 0): equal intensities.
    GrayImage ramp(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) ramp.at(x, y) = std::uint8_t(4 * y);
    BriefPattern p(256, PointPair{0, -3, 0, 3});
    const Descriptor d0 =
        describe(ramp, 32, 32, rotate_pattern(p, kZero, 14, RotationSense::Steer), BitPolarity::OpenCv);
    const Descriptor d90 =
        describe(ramp, 32, 32, rotate_pattern(p, kQuarter, 14, RotationSense::Steer), BitPolarity::OpenCv);
    for (int i = 0; i < 32; ++i) {
        BOOST_TEST(int(d0[i]) == 0xFF);
        BOOST_TEST(int(d90[i]) == 0x00);
    }
}
