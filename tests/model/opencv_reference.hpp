// What OpenCV's ORB computes, reproduced or called, for the validation tests (test_opencv_*).
#pragma once
#include <cmath>
#include <map>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <tuple>

#include "modules/descriptor/descriptor_kernel.hpp"
#include "tests/model/test_support.hpp"

namespace orbvp::test {

// OpenCV 4.6's ORB blur, reproduced exactly. ORB blurs a sub-matrix of its padded pyramid
// (no BORDER_ISOLATED), so GaussianBlur leaves its bit-exact Q8 path for sepFilter2D, which on
// Debian's 4.6 filters in *float* (kernel = getGaussianKernel(7, 2, CV_32F)): a row pass summed
// tap 0..6 in order, a column pass centre first then the symmetric pairs, cvRound at the end.
// Equal bit for bit to OpenCV with cv::setUseOptimized(false) (the AVX2/FMA dispatch of the
// optimised build differs in ~1 pixel per frame).
inline GrayImage opencv_orb_blur(const GrayImage& src) {
    const cv::Mat k = cv::getGaussianKernel(7, 2, CV_32F);
    float f[7];
    for (int i = 0; i < 7; ++i) f[i] = k.at<float>(i);
    const int w = src.width, h = src.height;
    auto refl = [](int i, int n) {
        if (n == 1) return 0;
        while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
        return i;
    };
    std::vector<float> hb(std::size_t(w) * h);
    for (int y = 0; y < h; ++y) {
        const std::uint8_t* r = src.row(y);
        for (int x = 0; x < w; ++x) {
            float s = f[0] * float(r[refl(x - 3, w)]);
            for (int j = 1; j < 7; ++j) s += f[j] * float(r[refl(x + j - 3, w)]);
            hb[std::size_t(y) * w + x] = s;
        }
    }
    GrayImage out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            float s = f[3] * hb[std::size_t(y) * w + x];
            for (int j = 1; j <= 3; ++j)
                s += f[3 + j] * (hb[std::size_t(refl(y + j, h)) * w + x] + hb[std::size_t(refl(y - j, h)) * w + x]);
            out.at(x, y) = cv::saturate_cast<std::uint8_t>(s);
        }
    return out;
}

// OpenCV's ORB configured like the accelerator: 2 levels, 1.2, FAST score, edge 31, patch 31, t 20.
inline cv::Ptr<cv::ORB> project_orb(int nfeatures, int nlevels = 2) {
    return cv::ORB::create(nfeatures, 1.2f, nlevels, 31, 0, 2, cv::ORB::FAST_SCORE, 31, 20);
}

struct OrbKeypoint {
    int level, x, y;  // in level pixels
    float angle;      // degrees
    int index;        // row of the descriptor matrix
};

// ORB's keypoints keyed by (level, x, y) in level pixels.
using OrbKeypointMap = std::map<std::tuple<int, int, int>, OrbKeypoint>;

inline OrbKeypointMap orb_keypoints(const std::vector<cv::KeyPoint>& kps, int nlevels = 2) {
    OrbKeypointMap m;
    for (int i = 0; i < int(kps.size()); ++i) {
        const auto& k = kps[i];
        const float scale = float(std::pow(1.2, double(k.octave)));
        (void)nlevels;
        const int x = cvRound(k.pt.x / scale), y = cvRound(k.pt.y / scale);
        m[{k.octave, x, y}] = {k.octave, x, y, k.angle, i};
    }
    return m;
}

// A pattern rotated as computeOrbDescriptors rotates it: float cos/sin of the float angle,
// x = cvRound(px*a - py*b), y = cvRound(px*b + py*a).
inline RotatedPattern opencv_rotate(const BriefPattern& p, float angle_deg) {
    const float angle = angle_deg * float(CV_PI / 180.f);
    const float a = float(std::cos(angle)), b = float(std::sin(angle));
    RotatedPattern out;
    for (const auto& q : p) {
        out.push_back({cvRound(float(q.x1) * a - float(q.y1) * b), cvRound(float(q.x1) * b + float(q.y1) * a)});
        out.push_back({cvRound(float(q.x2) * a - float(q.y2) * b), cvRound(float(q.x2) * b + float(q.y2) * a)});
    }
    return out;
}

inline double angle_difference(double a, double b) {
    double d = std::fabs(a - b);
    return d > 180.0 ? 360.0 - d : d;
}

}  // namespace orbvp::test
