// Which of the model's two Q8 kernels equals what OpenCV computes. Measured on Debian's 4.6:
//  - GaussianBlur on a standalone 8-bit Mat takes the bit-exact Q8 path: it equals exact256
//    (18,34,48,56,48,34,18) bit for bit;
//  - ORB blurs a sub-matrix of its padded pyramid in place (no BORDER_ISOLATED), so GaussianBlur
//    falls to sepFilter2D, which filters in float: it equals NEITHER Q8 set. exact256 is within
//    1 grey level of it (1.3-2.6 % of the pixels differ by 1), rounded257 (per-tap rounding, the
//    notes' expectation) differs almost everywhere (+0.8 % gain). opencv_orb_blur() (the float
//    filter written out) reproduces it bit for bit; the descriptor tests use that.
#define BOOST_TEST_MODULE opencv_gaussian
#include <boost/test/unit_test.hpp>
#include <opencv2/imgproc.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/opencv_reference.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

// OpenCV ORB's smoothing of one level: padded by 32 (REFLECT_101), the ROI blurred in place.
cv::Mat orb_blur(const cv::Mat& level) {
    cv::Mat padded;
    cv::copyMakeBorder(level, padded, 32, 32, 32, 32, cv::BORDER_REFLECT_101);
    cv::Mat roi = padded(cv::Rect(32, 32, level.cols, level.rows));
    cv::GaussianBlur(roi, roi, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
    return roi.clone();
}

cv::Mat standalone_blur(const cv::Mat& level) {
    cv::Mat out;
    cv::GaussianBlur(level, out, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
    return out;
}

int differing(const GrayImage& ours, const cv::Mat& ref) {
    BOOST_REQUIRE(ours.width == ref.cols && ours.height == ref.rows);
    return cv::countNonZero(to_mat(ours) != ref);
}

}  // namespace

BOOST_AUTO_TEST_CASE(coefficient_sets) {
    const auto e = GaussianFilter(GaussianCoefficients::Exact256).taps();
    const auto r = GaussianFilter(GaussianCoefficients::Rounded257).taps();
    BOOST_TEST(std::vector<int>(e.begin(), e.end()) == std::vector<int>({18, 34, 48, 56, 48, 34, 18}),
               boost::test_tools::per_element());
    BOOST_TEST(std::vector<int>(r.begin(), r.end()) == std::vector<int>({18, 34, 49, 55, 49, 34, 18}),
               boost::test_tools::per_element());
    // OpenCV's float kernel rounded tap by tap (what sepFilter2D's createSeparableLinearFilter does).
    const cv::Mat k = cv::getGaussianKernel(7, 2, CV_64F);
    for (int i = 0; i < 7; ++i) BOOST_TEST(cvRound(k.at<double>(i) * 256) == int(r[i]));
}

BOOST_AUTO_TEST_CASE(standalone_blur_equals_exact256_orb_blur_equals_float_filter) {
    deterministic_opencv();
    const GaussianFilter exact(GaussianCoefficients::Exact256), rounded(GaussianCoefficients::Rounded257);
    const OrbExtractor ex(config_with());
    std::vector<std::string> frames = validation_frames();
    frames.push_back("tests/data/oxford/graf/img1.png");
    for (const auto& f : frames) {
        const auto pyr = ex.build_pyramid(read_gray(f));
        for (std::size_t k = 0; k < pyr.size(); ++k) {
            const cv::Mat level = to_mat(pyr[k]);
            const cv::Mat orb = orb_blur(level), plain = standalone_blur(level);
            const int r_orb = differing(rounded.smooth(pyr[k]), orb), e_orb = differing(exact.smooth(pyr[k]), orb);
            const int e_plain = differing(exact.smooth(pyr[k]), plain),
                      r_plain = differing(rounded.smooth(pyr[k]), plain);
            const int float_orb = differing(opencv_orb_blur(pyr[k]), orb);
            cv::Mat absdiff;
            cv::absdiff(to_mat(exact.smooth(pyr[k])), orb, absdiff);
            double worst = 0;
            cv::minMaxLoc(absdiff, nullptr, &worst);
            const double n = double(level.total());
            BOOST_TEST_MESSAGE(f << " L" << k << ": ORB blur vs rounded257 " << r_orb << " px differ, vs exact256 "
                                 << e_orb << " (" << 100.0 * e_orb / n << " %, worst " << worst
                                 << "), vs float reproduction " << float_orb << "; standalone GaussianBlur vs exact256 "
                                 << e_plain << ", vs rounded257 " << r_plain);
            BOOST_TEST(e_plain == 0);     // standalone GaussianBlur == exact256, bit for bit
            BOOST_TEST(float_orb == 0);   // ORB's sub-matrix blur == the float sepFilter2D reproduction
            BOOST_TEST(r_orb > 0.5 * n);  // ... and not rounded257
            BOOST_TEST(e_orb > 0);        // ... nor exact256, though close:
            BOOST_TEST(e_orb < 0.03 * n);
            BOOST_TEST(worst <= 1);
            BOOST_TEST(r_plain > 0.5 * n);  // the two Q8 kernels really differ (257/256 gain)
        }
    }
}

BOOST_AUTO_TEST_CASE(small_and_odd_images) {
    deterministic_opencv();
    cv::RNG rng(12345);
    const GaussianFilter exact(GaussianCoefficients::Exact256), rounded(GaussianCoefficients::Rounded257);
    for (auto sz : {cv::Size(8, 8), cv::Size(7, 13), cv::Size(65, 9), cv::Size(101, 77)}) {
        cv::Mat m(sz, CV_8UC1);
        rng.fill(m, cv::RNG::UNIFORM, 0, 256);
        BOOST_TEST(differing(exact.smooth(to_gray(m)), standalone_blur(m)) == 0);
        BOOST_TEST(differing(opencv_orb_blur(to_gray(m)), orb_blur(m)) == 0);
        BOOST_TEST(differing(rounded.smooth(to_gray(m)), orb_blur(m)) > 0);
    }
}
