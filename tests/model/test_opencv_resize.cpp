// Pyramid levels against OpenCV's INTER_LINEAR_EXACT resize (what ORB's detectAndCompute uses):
// every pixel of every level must be identical.
#define BOOST_TEST_MODULE opencv_resize
#include <boost/test/unit_test.hpp>
#include <opencv2/imgproc.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/test_support.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

// Levels as OpenCV's ORB builds them: each level resized from the previous one.
std::vector<cv::Mat> opencv_pyramid(const cv::Mat& frame, const std::vector<LevelSize>& sizes) {
    std::vector<cv::Mat> levels{frame};
    for (std::size_t k = 1; k < sizes.size(); ++k) {
        cv::Mat next;
        cv::resize(levels.back(), next, cv::Size(sizes[k].width, sizes[k].height), 0, 0, cv::INTER_LINEAR_EXACT);
        levels.push_back(next);
    }
    return levels;
}

// Number of differing pixels (and the largest difference) between a model level and OpenCV's.
std::pair<int, int> compare(const GrayImage& ours, const cv::Mat& ref) {
    BOOST_REQUIRE_EQUAL(ours.width, ref.cols);
    BOOST_REQUIRE_EQUAL(ours.height, ref.rows);
    int n = 0, worst = 0;
    for (int y = 0; y < ref.rows; ++y)
        for (int x = 0; x < ref.cols; ++x) {
            const int d = std::abs(int(ours.at(x, y)) - int(ref.at<std::uint8_t>(y, x)));
            n += d != 0;
            worst = std::max(worst, d);
        }
    return {n, worst};
}

void check_frame(const std::string& path, int levels) {
    const cv::Mat frame = read_gray_mat(path);
    const OrbExtractor ex(config_with({"pyramid.levels=" + std::to_string(levels)}));
    const auto ours = ex.build_pyramid(to_gray(frame));
    const auto sizes = pyramid_sizes(frame.cols, frame.rows, levels, 1.2);
    const auto ref = opencv_pyramid(frame, sizes);
    BOOST_REQUIRE_EQUAL(ours.size(), ref.size());
    for (int k = 1; k < levels; ++k) {
        const auto [n, worst] = compare(ours[k], ref[k]);
        BOOST_TEST_MESSAGE(path << " level " << k << " " << ref[k].cols << "x" << ref[k].rows << ": " << n
                                << " pixels differ, worst " << worst);
        BOOST_TEST(n == 0, path << " level " << k << ": " << n << " pixels differ (worst by " << worst << ")");
    }
}

}  // namespace

BOOST_AUTO_TEST_CASE(level_sizes_follow_opencv_rounding) {
    const auto vga = pyramid_sizes(640, 480, 3, 1.2);
    BOOST_TEST(vga[1].width == 533);
    BOOST_TEST(vga[1].height == 400);
    BOOST_TEST(vga[2].width == 444);
    BOOST_TEST(vga[2].height == 333);
    const auto graf = pyramid_sizes(800, 640, 3, 1.2);
    BOOST_TEST(graf[1].width == 667);
    BOOST_TEST(graf[1].height == 533);
}

BOOST_AUTO_TEST_CASE(vga_level1_bit_identical) {
    deterministic_opencv();
    for (const auto& f : validation_frames()) check_frame(f, 2);
}

BOOST_AUTO_TEST_CASE(non_vga_three_levels_bit_identical) {
    deterministic_opencv();
    check_frame("tests/data/oxford/graf/img1.png", 3);
    check_frame("tests/data/oxford/boat/img1.png", 3);
    check_frame(tum_office_frames()[0], 3);
}
