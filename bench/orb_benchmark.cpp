// orbvp_bench [REPS] [FRAME_DIR]: times OrbExtractor::extract on every frame of FRAME_DIR
// (default: the bundled TUM fr3_office VGA frames, run from the repository root) against
// OpenCV's ORB configured alike (2 levels, scale 1.2, FAST score, as many features as the model
// found, one thread), in the same process. Median over REPS repetitions per frame; prints a
// table and the ratio orbvp / OpenCV.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <cstdio>
#include <functional>
#include <opencv2/core.hpp>
#include <opencv2/core/ocl.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <vector>

#include "modules/feature_extractor/orb_extractor.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// Median wall time in milliseconds of `reps` calls of f (after one warm-up call).
double median_ms(int reps, const std::function<void()>& f) {
    f();
    std::vector<double> t;
    for (int i = 0; i < reps; ++i) {
        const auto t0 = Clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
    return t[t.size() / 2];
}

struct Frame {
    std::string name;
    cv::Mat mat;
    orbvp::GrayImage gray;
};

std::vector<Frame> load_frames(const std::string& dir) {
    std::set<std::string> paths;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".png") paths.insert(e.path().string());
    std::vector<Frame> frames;
    for (const auto& p : paths) {
        Frame f{std::filesystem::path(p).filename().string(), cv::imread(p, cv::IMREAD_GRAYSCALE), {}};
        if (f.mat.empty()) continue;
        f.gray = orbvp::GrayImage(f.mat.cols, f.mat.rows);
        for (int y = 0; y < f.mat.rows; ++y) std::copy(f.mat.ptr(y), f.mat.ptr(y) + f.mat.cols, f.gray.row(y));
        frames.push_back(std::move(f));
    }
    return frames;
}

orbvp::OrbConfig default_config() {
    orbvp::ParamSet p;
    orbvp::OrbConfig::declare(p);
    return orbvp::OrbConfig::from(p);
}

// One timed contender: a name and, per frame, the median time.
struct Column {
    std::string name;
    std::vector<double> ms;
    double total() const {
        double s = 0;
        for (double v : ms) s += v;
        return s;
    }
};

}  // namespace

int main(int argc, char** argv) {
    const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
    const std::string dir = argc > 2 ? argv[2] : "scenarios/frames/tum_fr3_office";
    cv::setNumThreads(1);
    cv::ocl::setUseOpenCL(false);
    const auto frames = load_frames(dir);
    if (frames.empty()) {
        std::fprintf(stderr, "orbvp_bench: %s: no .png frames (run from the repository root)\n", dir.c_str());
        return 2;
    }
    const orbvp::OrbExtractor extractor(default_config());

    // The contenders, one timed section each; every section fills one column.
    std::vector<int> features(frames.size(), 0);
    Column model{"orbvp model", {}}, opencv{"OpenCV ORB", {}};
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Frame& f = frames[i];
        model.ms.push_back(median_ms(reps, [&] { features[i] = extractor.extract(f.gray).total_features(); }));
        const auto orb = cv::ORB::create(features[i], 1.2f, 2, 31, 0, 2, cv::ORB::FAST_SCORE, 31, 20);
        std::vector<cv::KeyPoint> kps;
        cv::Mat desc;
        opencv.ms.push_back(median_ms(reps, [&] {
            kps.clear();
            orb->detectAndCompute(f.mat, cv::noArray(), kps, desc);
        }));
    }
    const std::vector<const Column*> columns = {&model, &opencv};

    // The same frames as a stream, each once per pass, as a camera delivers them (the per-frame
    // medians above repeat one frame, so its data stays in cache): median pass / frames.
    std::vector<cv::Ptr<cv::ORB>> orbs;
    for (int f : features) orbs.push_back(cv::ORB::create(f, 1.2f, 2, 31, 0, 2, cv::ORB::FAST_SCORE, 31, 20));
    const double model_stream = median_ms(reps, [&] {
        for (const Frame& f : frames) extractor.extract(f.gray);
    }) / double(frames.size());
    const double opencv_stream = median_ms(reps, [&] {
        std::vector<cv::KeyPoint> kps;
        cv::Mat desc;
        for (std::size_t i = 0; i < frames.size(); ++i) orbs[i]->detectAndCompute(frames[i].mat, cv::noArray(), kps, desc);
    }) / double(frames.size());

    std::printf("%-28s %8s", "frame", "features");
    for (const Column* c : columns) std::printf(" %14s", (c->name + " ms").c_str());
    std::printf(" %8s\n", "ratio");
    for (std::size_t i = 0; i < frames.size(); ++i) {
        std::printf("%-28s %8d", frames[i].name.c_str(), features[i]);
        for (const Column* c : columns) std::printf(" %14.2f", c->ms[i]);
        std::printf(" %8.2f\n", model.ms[i] / opencv.ms[i]);
    }
    const double n = double(frames.size());
    std::printf("%-28s %8s", "mean per frame", "");
    for (const Column* c : columns) std::printf(" %14.2f", c->total() / n);
    std::printf(" %8.2f\n", model.total() / opencv.total());
    std::printf("%zu frames, median of %d repetitions each, one thread; ratio = orbvp model / OpenCV ORB\n",
                frames.size(), reps);
    std::printf("as a stream (each frame once per pass): orbvp model %.2f ms/frame, OpenCV ORB %.2f ms/frame, ratio %.2f\n",
                model_stream, opencv_stream, model_stream / opencv_stream);

    // The whole SystemC platform (orbvp run, loosely timed) on the same frames, in its own
    // process (SystemC elaborates once per process): its report gives the simulation time.
    const std::string tmp = (std::filesystem::temp_directory_path() / "orbvp_bench").string();
    std::filesystem::remove_all(tmp);
    std::filesystem::create_directories(tmp);
    std::ofstream(tmp + "/bench.yaml") << "frames:\n  folder: " << std::filesystem::absolute(dir).string() << "\n";
    // Best of `runs` whole runs (the first pays for cold caches): simulated, simulated without
    // decoding the PNG files (host I/O, which OpenCV's timing above leaves out too) and
    // whole-process (start-up, scenario, decoding, elaboration, simulation, outputs) ms per
    // frame; false when orbvp refuses.
    struct PlatformMs {
        double sim = 0, sim_without_decode = 0, wall = 0;
    };
    auto platform_ms = [&](const std::string& extra, int runs, PlatformMs& best) {
        const std::string cmd =
            std::string(ORBVP_BIN) + " run " + tmp + "/bench.yaml -o " + tmp + "/out" + extra + " > /dev/null 2>&1";
        for (int r = 0; r < runs; ++r) {
            const auto t0 = Clock::now();
            if (std::system(cmd.c_str()) != 0) return false;
            const double wall = std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / double(frames.size());
            const auto report = nlohmann::json::parse(std::ifstream(tmp + "/out/report.json"));
            const double ms = report["summary"]["simulation_ms_per_frame"].get<double>();
            // Frames are decoded ahead on another thread: the simulation lost only what it waited.
            const double decode = report["summary"]["frame_decode_wait_ms_per_frame"].get<double>();
            best.sim = r == 0 ? ms : std::min(best.sim, ms);
            best.sim_without_decode = r == 0 ? ms - decode : std::min(best.sim_without_decode, ms - decode);
            best.wall = r == 0 ? wall : std::min(best.wall, wall);
        }
        return true;
    };
    PlatformMs best;
    if (!platform_ms("", 5, best)) {
        std::fprintf(stderr, "orbvp_bench: orbvp run on %s failed\n", dir.c_str());
        return 1;
    }
    std::printf("orbvp run (SystemC platform, LT, %zu frames, a stream): %.2f ms simulated per frame; "
                "ratio to OpenCV ORB's stream %.2f\n", frames.size(), best.sim, best.sim / opencv_stream);
    std::printf("orbvp run, simulation without decoding the frame files: %.2f ms per frame; ratio to OpenCV ORB's "
                "stream %.2f (target <= 2)\n", best.sim_without_decode, best.sim_without_decode / opencv_stream);
    std::printf("orbvp run, whole process: %.2f ms wall per frame; ratio to OpenCV ORB's stream %.2f (target <= 2, goal <= 1)\n",
                best.wall, best.wall / opencv_stream);
    // The same platform with each Verilated block clocked cycle by cycle in place of its model.
    for (const char* key : {"orientation.impl", "fast.impl", "descriptor.impl"}) {
        PlatformMs rtl;
        if (platform_ms(std::string(" --set ") + key + "=rtl", 3, rtl))
            std::printf("orbvp run with %s=rtl (its Verilated RTL): %.2f ms per frame, %.2fx the C++ model's platform\n",
                        key, rtl.sim, rtl.sim / best.sim);
        else
            std::printf("orbvp run with %s=rtl: refused (this build has no Verilator)\n", key);
    }
    std::filesystem::remove_all(tmp);
    return 0;
}
