// The Verilated FAST unit (modules/feature_detection/rtl/fast_unit.v) against the golden kernel
// (FastDetector of modules/feature_detection/fast_kernel.cpp): every keypoint and score of every
// pyramid level of real frames, the activity counters, and the pipeline's measured timing
// against the TLM's feature-detection parameters.
#define BOOST_TEST_MODULE fast_rtl
#include <boost/test/unit_test.hpp>
#include <string>
#include <vector>

#include "modules/accelerator/accel_config.hpp"
#include "modules/feature_detection/rtl/fast_rtl.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "modules/common/image_io.hpp"
#include "tlm/config/param_set.hpp"

using namespace orbvp;

namespace {

const std::vector<std::string> kFrames = {
    "scenarios/frames/tum_fr3_office/1341847980.722988.png",
    "tests/data/tum_fr1_desk/01.png",
    "tests/data/oxford/graf/img1.png",
};

AccelConfig default_config() {
    ParamSet params;
    AccelConfig::declare(params);
    return AccelConfig::from(params);
}

bool same(const std::vector<Corner>& a, const std::vector<Corner>& b, const std::string& what) {
    if (a.size() != b.size()) {
        BOOST_TEST_MESSAGE(what << ": rtl " << a.size() << " corners, kernel " << b.size());
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].score != b[i].score) {
            BOOST_TEST_MESSAGE(what << ": corner " << i << " rtl (" << a[i].x << ", " << a[i].y << ", " << a[i].score
                                    << "), kernel (" << b[i].x << ", " << b[i].y << ", " << b[i].score << ")");
            return false;
        }
    return true;
}

}  // namespace

// Every level of the pyramid of real frames, at the default threshold and at two others (a low
// one gives many more corners and ties in the NMS), streamed line after line back to back.
BOOST_AUTO_TEST_CASE(every_keypoint_and_score_equals_the_kernel_on_real_frames) {
    const OrbConfig orb;
    const OrbExtractor ex{orb};
    FastRtl rtl;
    std::size_t total = 0;
    for (const auto& path : kFrames) {
        const auto pyramid = ex.build_pyramid(load_gray_image(path));
        for (int level = 0; level < int(pyramid.size()); ++level)
            for (int threshold : {orb.fast_threshold, 7, 60}) {
                const GrayImage& img = pyramid[std::size_t(level)];
                const FastDetector kernel(threshold);
                const auto want = kernel.detect(img, orb.features_border);
                // The RTL scores every line of the level (as the platform streams them), detect()
                // only those its NMS needs: the activity is the kernel's on every line.
                FastActivity want_act, got_act;
                std::vector<int> scores(std::size_t(img.width));
                for (int y = 3; y < img.height - 3; ++y) kernel.score_row(img, y, scores.data(), &want_act);
                FastRtlTiming timing;
                const auto got = rtl.detect(img, threshold, orb.features_border, timing, got_act);
                const std::string what = path + " level " + std::to_string(level) + " t " + std::to_string(threshold);
                BOOST_TEST(same(got, want, what), what);
                BOOST_TEST(got_act.full_tests == want_act.full_tests, what);
                BOOST_TEST(got_act.corners == want_act.corners, what);
                BOOST_TEST(got_act.pixels_tested == want_act.pixels_tested, what);
                total += got.size();
            }
    }
    BOOST_TEST_MESSAGE(total << " keypoints compared");
    BOOST_TEST(total > 20000u);
}

// The feature-detection TLM (FeatureDetectionParams: a line takes ceil(width / pixels_per_clock)
// + fast.pipeline_cycles clocks) against what the RTL takes. Tolerance: 0 cycles, since the
// parameter is the RTL's stage count and the rate one pixel a clock; a difference is a bug in one
// of them.
BOOST_AUTO_TEST_CASE(tlm_timing_equals_the_measured_rtl_depth_and_rate) {
    const AccelConfig cfg = default_config();
    BOOST_TEST_REQUIRE(cfg.pipeline_pixels_per_clock == 1.0);
    const OrbConfig orb;
    const auto pyramid = OrbExtractor{orb}.build_pyramid(load_gray_image(kFrames[0]));
    const GrayImage& img = pyramid[0];
    FastRtl rtl;
    FastActivity act;
    FastRtlTiming t;
    const auto corners = rtl.detect(img, orb.fast_threshold, orb.features_border, t, act);
    BOOST_TEST_REQUIRE(corners.size() > 100u);
    // Every decision comes out the same number of clocks after the column completing it.
    BOOST_TEST(t.depth_min == cfg.feature_detection.fast_pipeline_cycles);
    BOOST_TEST(t.depth_max == cfg.feature_detection.fast_pipeline_cycles);
    // Back to back, the lines take one clock a pixel and the depth once.
    BOOST_TEST(t.columns == std::uint64_t(img.width) * std::uint64_t(img.height));
    BOOST_TEST(t.total_cycles == t.columns + std::uint64_t(cfg.feature_detection.fast_pipeline_cycles));

    // One line alone, as the platform's DetectRow streams it: what the TLM charges a line.
    rtl.begin_level(img.width, orb.fast_threshold, orb.features_border);
    std::vector<Corner> out;
    const int y = 100;
    const std::uint64_t alone = rtl.line(img.row(y - 3), true, true, y - 1, out, act);
    BOOST_TEST(alone == std::uint64_t(cfg.feature_detection.row_cycles(img.width, cfg.pipeline_pixels_per_clock)));
}

BOOST_AUTO_TEST_CASE(a_line_beyond_the_units_range_is_refused) {
    FastRtl rtl;
    BOOST_CHECK_THROW(rtl.begin_level(kFastRtlMaxWidth + 1, 20, 31), std::invalid_argument);
    BOOST_CHECK_THROW(rtl.begin_level(640, 20, 3), std::invalid_argument);
    BOOST_CHECK_THROW(rtl.begin_level(640, 256, 31), std::invalid_argument);
}
