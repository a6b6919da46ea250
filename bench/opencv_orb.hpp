// OpenCV's ORB configured as the platform's default scenario extracts: `features` features
// (as many as the model found), 2 levels, scale 1.2, edge threshold and patch 31, FAST score,
// FAST threshold 20. One definition for the in-process bench and the whole-process contender,
// so the two always time the same extractor.
#pragma once
#include <opencv2/features2d.hpp>

inline cv::Ptr<cv::ORB> bench_orb(int features) {
    return cv::ORB::create(features, 1.2f, 2, 31, 0, 2, cv::ORB::FAST_SCORE, 31, 20);
}
