// Orientation against OpenCV's ORB angle (ICAngles + fastAtan2) for every keypoint both find.
// With orientation.word_length=20 no moment bit is dropped, so the only differences are
// fastAtan2's error (documented as about 0.3 deg) and the Q1.14 sin/cos.
#define BOOST_TEST_MODULE opencv_orientation
#include <boost/test/unit_test.hpp>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "tests/model/opencv_reference.hpp"

using namespace orbvp;
using namespace orbvp::test;

namespace {

struct AngleStats {
    int matched = 0, unmatched = 0;
    double sum = 0, worst = 0;
    double mean() const { return matched ? sum / matched : 0; }
};

AngleStats compare_angles(int word_length) {
    deterministic_opencv();
    const OrbExtractor ex(config_with({"orientation.word_length=" + std::to_string(word_length)}));
    AngleStats st;
    for (const auto& f : validation_frames()) {
        const cv::Mat frame = read_gray_mat(f);
        const ExtractResult r = ex.extract(to_gray(frame));
        std::vector<cv::KeyPoint> kps;
        cv::Mat desc;
        project_orb(r.total_features())->detectAndCompute(frame, cv::noArray(), kps, desc);
        const OrbKeypointMap ref = orb_keypoints(kps);
        for (const auto& l : r.levels)
            for (const auto& ft : l.features) {
                auto it = ref.find({ft.level, ft.x, ft.y});
                if (it == ref.end()) {
                    ++st.unmatched;
                    continue;
                }
                const double d = angle_difference(angle_degrees({ft.sin_q, ft.cos_q}), it->second.angle);
                ++st.matched;
                st.sum += d;
                st.worst = std::max(st.worst, d);
            }
    }
    BOOST_TEST_MESSAGE("orientation.word_length=" << word_length << ": " << st.matched << " keypoints matched ("
                                                  << st.unmatched << " not kept by OpenCV), mean |dangle| " << st.mean()
                                                  << " deg, worst " << st.worst << " deg");
    return st;
}

}  // namespace

BOOST_AUTO_TEST_CASE(lossless_word_length_within_fastatan2_error) {
    const AngleStats st = compare_angles(20);
    BOOST_TEST(st.matched > 5000);
    BOOST_TEST(st.worst <= 0.3);
    BOOST_TEST(st.worst < 0.02);  // measured 0.011 deg: 4.6's fastAtan2 is far better than its documented 0.3
}

BOOST_AUTO_TEST_CASE(paper_word_length_8_error_reported) {
    const AngleStats st = compare_angles(8);
    BOOST_TEST(st.matched > 5000);
    // N = 8 keeps 7 magnitude bits of the larger moment: a step of about 1/128 rad (0.45 deg),
    // so the error grows, but stays a fraction of a degree on average.
    BOOST_TEST(st.mean() < 0.15);  // measured 0.103 deg
    BOOST_TEST(st.worst < 0.6);    // measured 0.424 deg
}
