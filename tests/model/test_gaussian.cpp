// Gaussian block: the two Q8 coefficient sets, gain, impulse response, REFLECT_101 borders and
// the streaming interface (which of them equals OpenCV: test_opencv_gaussian).
#define BOOST_TEST_MODULE gaussian
#include <boost/test/unit_test.hpp>
#include <random>

#include "modules/gaussian/gaussian_kernel.hpp"

using namespace orbvp;

BOOST_AUTO_TEST_CASE(taps_and_sums) {
    const auto e = GaussianFilter(GaussianCoefficients::Exact256).taps();
    const auto r = GaussianFilter(GaussianCoefficients::Rounded257).taps();
    int se = 0, sr = 0;
    for (int i = 0; i < kGaussianTaps; ++i) {
        se += e[i];
        sr += r[i];
        BOOST_TEST(e[i] == e[6 - i]);
    }
    BOOST_TEST(se == 256);
    BOOST_TEST(sr == 257);
    BOOST_TEST(e[3] == 56);
    BOOST_TEST(r[3] == 55);
}

BOOST_AUTO_TEST_CASE(flat_image_gain) {
    const GrayImage flat(40, 30, 200);
    for (auto p : GaussianFilter(GaussianCoefficients::Exact256).smooth(flat).pixels) BOOST_TEST_REQUIRE(int(p) == 200);
    // 200 * 257^2 / 2^16 = 201.56 -> 202, and 255 saturates.
    for (auto p : GaussianFilter(GaussianCoefficients::Rounded257).smooth(flat).pixels)
        BOOST_TEST_REQUIRE(int(p) == 202);
    for (auto p : GaussianFilter(GaussianCoefficients::Rounded257).smooth(GrayImage(20, 20, 255)).pixels)
        BOOST_TEST_REQUIRE(int(p) == 255);
}

BOOST_AUTO_TEST_CASE(impulse_response) {
    GrayImage img(21, 21, 0);
    img.at(10, 10) = 100;
    const GrayImage out = GaussianFilter(GaussianCoefficients::Exact256).smooth(img);
    auto expect = [](int kx, int ky) { return (100 * kx * ky + 32768) >> 16; };
    BOOST_TEST(int(out.at(10, 10)) == expect(56, 56));  // 5
    BOOST_TEST(int(out.at(11, 10)) == expect(48, 56));  // 4
    BOOST_TEST(int(out.at(10, 13)) == expect(56, 18));  // 2
    BOOST_TEST(int(out.at(13, 13)) == expect(18, 18));  // 0
    BOOST_TEST(int(out.at(10, 10)) == 5);
    BOOST_TEST(int(out.at(14, 10)) == 0);
}

BOOST_AUTO_TEST_CASE(reflect_101_borders) {
    BOOST_TEST(GaussianFilter::source_line(0, 0, 10) == 3);  // -3 -> 3
    BOOST_TEST(GaussianFilter::source_line(0, 2, 10) == 1);
    BOOST_TEST(GaussianFilter::source_line(9, 6, 10) == 6);  // 12 -> 6
    BOOST_TEST(GaussianFilter::source_line(9, 4, 10) == 8);
    // Smoothing an image equals the centre of smoothing it padded by explicit reflection.
    std::mt19937 rng(11);
    GrayImage img(23, 17), pad(23 + 12, 17 + 12);
    for (auto& p : img.pixels) p = std::uint8_t(rng());
    auto refl = [](int i, int n) { return i < 0 ? -i : i >= n ? 2 * n - 2 - i : i; };
    for (int y = 0; y < pad.height; ++y)
        for (int x = 0; x < pad.width; ++x) pad.at(x, y) = img.at(refl(refl(x - 6, 23), 23), refl(refl(y - 6, 17), 17));
    for (auto c : {GaussianCoefficients::Exact256, GaussianCoefficients::Rounded257}) {
        const GaussianFilter g(c);
        const GrayImage a = g.smooth(img), b = g.smooth(pad);
        for (int y = 0; y < 17; ++y)
            for (int x = 0; x < 23; ++x) BOOST_TEST_REQUIRE(a.at(x, y) == b.at(x + 6, y + 6));
    }
}

BOOST_AUTO_TEST_CASE(streaming_passes_equal_smooth) {
    std::mt19937 rng(5);
    GrayImage img(53, 29);
    for (auto& p : img.pixels) p = std::uint8_t(rng());
    const GaussianFilter g(GaussianCoefficients::Exact256);
    const GrayImage whole = g.smooth(img);
    std::vector<std::vector<std::uint16_t>> h(29, std::vector<std::uint16_t>(53));
    for (int y = 0; y < 29; ++y) g.horizontal(img, y, h[y].data());
    std::vector<std::uint8_t> out(53);
    for (int y = 0; y < 29; ++y) {
        const std::uint16_t* lines[kGaussianTaps];
        for (int j = 0; j < kGaussianTaps; ++j) lines[j] = h[GaussianFilter::source_line(y, j, 29)].data();
        g.vertical(lines, 53, out.data());
        BOOST_TEST_REQUIRE(std::equal(out.begin(), out.end(), whole.row(y)));
    }
}

BOOST_AUTO_TEST_CASE(tiny_images) {
    // Narrower than the kernel: reflection still defined (OpenCV's REFLECT_101 needs n >= 2... and 1 maps to 0).
    for (int w : {1, 2, 3, 4, 7}) {
        GrayImage img(w, 5, 90);
        const GrayImage out = GaussianFilter(GaussianCoefficients::Exact256).smooth(img);
        for (auto p : out.pixels) BOOST_TEST_REQUIRE(int(p) == 90);
    }
}
