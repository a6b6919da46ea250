// orbvp_bench_opencv_process LIST OUTDIR: OpenCV's ORB as a whole process, the like-for-like
// contender of a whole `orbvp run` in orbvp_bench. LIST has a line per frame, "FEATURES PATH";
// each frame is read with cv::imread (gray), ORB runs configured as orbvp_bench configures it
// (FEATURES features, 2 levels, scale 1.2, FAST score, one thread) and the keypoints with their
// descriptors go to OUTDIR/features/frame_NNNN.csv, as orbvp run writes its features. Prints the
// time spent reading + decoding, extracting and writing, in ms per frame, for the decoding share.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "bench/opencv_orb.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// level, x, y (level-0 pixels, OpenCV's keypoints), response, angle, descriptor as hex: the
// columns of orbvp's feature CSV that OpenCV's keypoints have.
std::string features_csv(const std::vector<cv::KeyPoint>& kps, const cv::Mat& desc) {
    static const char* digits = "0123456789abcdef";
    std::string out = "level,x0,y0,response,angle_deg,descriptor\n";
    char line[128];
    for (int i = 0; i < int(kps.size()); ++i) {
        const cv::KeyPoint& k = kps[std::size_t(i)];
        std::snprintf(line, sizeof line, "%d,%.2f,%.2f,%g,%.3f,", k.octave, k.pt.x, k.pt.y, k.response, k.angle);
        out += line;
        for (int b = 0; b < desc.cols; ++b) {
            const unsigned char v = desc.at<unsigned char>(i, b);
            out += digits[v >> 4];
            out += digits[v & 15];
        }
        out += '\n';
    }
    return out;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: orbvp_bench_opencv_process LIST OUTDIR\n");
        return 2;
    }
    cv::setNumThreads(1);
    cv::ocl::setUseOpenCL(false);
    std::ifstream list(argv[1]);
    std::vector<std::pair<int, std::string>> frames;
    for (std::string line; std::getline(list, line);) {
        const std::size_t sp = line.find(' ');
        if (sp != std::string::npos) frames.push_back({std::stoi(line.substr(0, sp)), line.substr(sp + 1)});
    }
    if (frames.empty()) {
        std::fprintf(stderr, "orbvp_bench_opencv_process: %s: no frames\n", argv[1]);
        return 2;
    }
    const std::string out = std::string(argv[2]) + "/features";
    std::filesystem::create_directories(out);
    double decode_ms = 0, orb_ms = 0, write_ms = 0;
    std::vector<cv::KeyPoint> kps;
    cv::Mat desc;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        auto t0 = Clock::now();
        const cv::Mat img = cv::imread(frames[i].second, cv::IMREAD_GRAYSCALE);
        decode_ms += ms_since(t0);
        if (img.empty()) {
            std::fprintf(stderr, "orbvp_bench_opencv_process: %s: not readable\n", frames[i].second.c_str());
            return 2;
        }
        t0 = Clock::now();
        const auto orb = bench_orb(frames[i].first);
        orb->detectAndCompute(img, cv::noArray(), kps, desc);
        orb_ms += ms_since(t0);
        t0 = Clock::now();
        char name[64];
        std::snprintf(name, sizeof name, "/frame_%04zu.csv", i);
        std::ofstream(out + name, std::ios::binary) << features_csv(kps, desc);
        write_ms += ms_since(t0);
    }
    const double n = double(frames.size());
    std::printf("frames %zu decode_ms_per_frame %.3f orb_ms_per_frame %.3f write_ms_per_frame %.3f\n", frames.size(),
                decode_ms / n, orb_ms / n, write_ms / n);
    return 0;
}
