// Shared helpers of the reference-model tests: test frames, GrayImage <-> cv::Mat, configurations
// from dotted parameters, and a deterministic single-threaded OpenCV.
#pragma once
#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "modules/common/gray_image.hpp"
#include "modules/feature_extractor/orb_config.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp::test {

// Paths relative to the repository root (CTest runs the tests there).
inline const std::vector<std::string>& tum_office_frames() {
    static const std::vector<std::string> f = {
        "scenarios/frames/tum_fr3_office/1341847980.722988.png",
        "scenarios/frames/tum_fr3_office/1341847984.743352.png",
        "scenarios/frames/tum_fr3_office/1341847988.769740.png",
        "scenarios/frames/tum_fr3_office/1341847992.818723.png",
    };
    return f;
}

inline const std::vector<std::string>& all_tum_office_frames() {
    static const std::vector<std::string> f = {
        "scenarios/frames/tum_fr3_office/1341847980.722988.png",
        "scenarios/frames/tum_fr3_office/1341847981.726650.png",
        "scenarios/frames/tum_fr3_office/1341847982.730674.png",
        "scenarios/frames/tum_fr3_office/1341847983.738736.png",
        "scenarios/frames/tum_fr3_office/1341847984.743352.png",
        "scenarios/frames/tum_fr3_office/1341847985.746954.png",
        "scenarios/frames/tum_fr3_office/1341847986.762616.png",
        "scenarios/frames/tum_fr3_office/1341847987.758741.png",
        "scenarios/frames/tum_fr3_office/1341847988.769740.png",
        "scenarios/frames/tum_fr3_office/1341847989.802890.png",
        "scenarios/frames/tum_fr3_office/1341847990.810771.png",
        "scenarios/frames/tum_fr3_office/1341847991.814748.png",
        "scenarios/frames/tum_fr3_office/1341847992.818723.png",
        "scenarios/frames/tum_fr3_office/1341847993.826735.png",
        "scenarios/frames/tum_fr3_office/1341847994.866828.png",
        "scenarios/frames/tum_fr3_office/1341847995.870641.png",
        "scenarios/frames/tum_fr3_office/1341847996.874766.png",
    };
    return f;
}

inline const std::vector<std::string>& fr1_desk_frames() {
    static const std::vector<std::string> f = {"tests/data/tum_fr1_desk/01.png", "tests/data/tum_fr1_desk/02.png",
                                               "tests/data/tum_fr1_desk/03.png"};
    return f;
}

// The validation set: 4 fr3_office frames and the 3 fr1_desk frames.
inline std::vector<std::string> validation_frames() {
    std::vector<std::string> f = tum_office_frames();
    f.insert(f.end(), fr1_desk_frames().begin(), fr1_desk_frames().end());
    return f;
}

inline cv::Mat read_gray_mat(const std::string& path) {
    cv::Mat m = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (m.empty()) throw std::runtime_error(path + ": cannot read test image");
    return m;
}

inline GrayImage to_gray(const cv::Mat& m) {
    CV_Assert(m.type() == CV_8UC1);
    GrayImage g(m.cols, m.rows);
    for (int y = 0; y < m.rows; ++y) std::copy(m.ptr<std::uint8_t>(y), m.ptr<std::uint8_t>(y) + m.cols, g.row(y));
    return g;
}

inline cv::Mat to_mat(const GrayImage& g) {
    cv::Mat m(g.height, g.width, CV_8UC1);
    for (int y = 0; y < g.height; ++y) std::copy(g.row(y), g.row(y) + g.width, m.ptr<std::uint8_t>(y));
    return m;
}

inline GrayImage read_gray(const std::string& path) { return to_gray(read_gray_mat(path)); }

// The model's configuration with dotted overrides, e.g. {"orientation.word_length=20"}.
inline OrbConfig config_with(const std::vector<std::string>& sets = {}) {
    ParamSet p;
    OrbConfig::declare(p);
    for (const auto& s : sets) p.set_assignment(s, "test");
    return OrbConfig::from(p);
}

// Golden-reference OpenCV: one thread, no OpenCL, no optimised (IPP/SIMD dispatch) paths.
inline void deterministic_opencv() {
    cv::setNumThreads(1);
    cv::setUseOptimized(false);
    cv::ocl::setUseOpenCL(false);
}

inline int hamming(const std::uint8_t* a, const std::uint8_t* b, int bytes = 32) {
    int d = 0;
    for (int i = 0; i < bytes; ++i) d += __builtin_popcount(unsigned(a[i] ^ b[i]));
    return d;
}

}  // namespace orbvp::test
