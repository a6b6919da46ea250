// orbvp_bench [REPS] [FRAME_DIR]: times OrbExtractor::extract on every frame of FRAME_DIR
// (default: the bundled TUM fr3_office VGA frames, run from the repository root) against
// OpenCV's ORB configured alike (2 levels, scale 1.2, FAST score, as many features as the model
// found, one thread), in the same process. Median over REPS repetitions per frame; prints a
// table and the ratio orbvp / OpenCV. Then whole `orbvp run` processes on the same frames
// against OpenCV's ORB as a whole process (orbvp_bench_opencv_process), timed the same way, LT
// and AT alternated with it; then a sweep point's whole process and the Verilated blocks.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <stdlib.h>  // mkdtemp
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
#include <thread>
#include <vector>

#include "bench/opencv_orb.hpp"
#include "modules/feature_extractor/orb_extractor.hpp"
#include "platform/host/child_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;

// The share of the machine's CPU time other processes used over one second (from /proc/stat);
// negative when it cannot be read. Timings taken while builds load the machine slow the two
// sides unequally, so their ratios mean nothing.
double busy_share() {
    const auto sample = [](double& busy, double& total) {
        std::ifstream in("/proc/stat");
        std::string cpu;
        double user, nice, system, idle, iowait, irq, softirq;
        if (!(in >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq) || cpu != "cpu") return false;
        busy = user + nice + system + irq + softirq;
        total = busy + idle + iowait;
        return true;
    };
    double b0, t0, b1, t1;
    if (!sample(b0, t0)) return -1;
    std::this_thread::sleep_for(std::chrono::seconds(1));
    if (!sample(b1, t1) || t1 <= t0) return -1;
    return (b1 - b0) / (t1 - t0);
}

// The most of the machine other processes may use for the ratios to be quoted.
constexpr double kIdleShare = 0.10;

// The median of v (the upper one of an even count).
double median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// Median wall time in milliseconds of `reps` calls of f (after one warm-up call).
double median_ms(int reps, const std::function<void()>& f) {
    f();
    std::vector<double> t;
    for (int i = 0; i < reps; ++i) {
        const auto t0 = Clock::now();
        f();
        t.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    }
    return median(std::move(t));
}

struct Frame {
    std::string name, path;
    cv::Mat mat;
    orbvp::GrayImage gray;
};

std::vector<Frame> load_frames(const std::string& dir) {
    std::set<std::string> paths;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".png") paths.insert(e.path().string());
    std::vector<Frame> frames;
    for (const auto& p : paths) {
        Frame f{std::filesystem::path(p).filename().string(), p, cv::imread(p, cv::IMREAD_GRAYSCALE), {}};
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

// One whole process, started without a shell: wall and CPU ms per frame over `frames` frames
// (its CPU time includes the children it waited for: orbvp's gnuplot); false when it failed.
struct WholeProcess {
    double wall = 0, cpu = 0;
};
bool whole_process(const std::vector<std::string>& argv, const std::string& log, double frames, WholeProcess& w) {
    const auto t0 = Clock::now();
    const orbvp::ChildExit e = orbvp::run_child(argv, log, log);
    w = {std::chrono::duration<double, std::milli>(Clock::now() - t0).count() / frames, e.cpu_s * 1e3 / frames};
    return e.error.empty() && e.code == 0;
}

// One `orbvp run` of tmp/bench.yaml: the whole process, and from its report the simulation and
// the simulation without what it waited for the frame files (host I/O, which OpenCV's in-process
// timing leaves out too), the decoding's host time and that wait, in ms per frame.
struct PlatformRun {
    WholeProcess whole;
    double sim = 0, sim_without_decode = 0, decode = 0, wait = 0;
};
bool orbvp_run(const std::string& tmp, const std::vector<std::string>& extra, double frames, PlatformRun& r,
               const std::string& scenario = "") {
    std::vector<std::string> argv = {ORBVP_BIN, "run",        scenario.empty() ? tmp + "/bench.yaml" : scenario,
                                     "-o",      tmp + "/out", "-q"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    if (!whole_process(argv, tmp + "/run.log", frames, r.whole)) return false;
    const auto summary = nlohmann::json::parse(std::ifstream(tmp + "/out/report.json"))["summary"];
    r.sim = summary["simulation_ms_per_frame"].get<double>();
    r.decode = summary["frame_decode_ms_per_frame"].get<double>();
    r.wait = summary["frame_decode_wait_ms_per_frame"].get<double>();
    r.sim_without_decode = r.sim - r.wait;  // decoded ahead on another thread: only the wait was lost
    return true;
}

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
    const double busy = busy_share();
    const bool idle = busy >= 0 && busy <= kIdleShare;
    if (!idle)
        std::printf(
            "orbvp_bench: NOT IDLE: other processes used %.0f%% of the CPUs in the second before the "
            "run (at most %.0f%% for ratios to quote): a loaded machine slows the two sides unequally\n",
            busy * 100, kIdleShare * 100);
    const orbvp::OrbExtractor extractor(default_config());

    // The contenders, one timed section each; every section fills one column.
    std::vector<int> features(frames.size(), 0);
    Column model{"orbvp model", {}}, opencv{"OpenCV ORB", {}};
    for (std::size_t i = 0; i < frames.size(); ++i) {
        const Frame& f = frames[i];
        model.ms.push_back(median_ms(reps, [&] { features[i] = extractor.extract(f.gray).total_features(); }));
        const auto orb = bench_orb(features[i]);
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
    for (int f : features) orbs.push_back(bench_orb(f));
    const double model_stream = median_ms(reps,
                                          [&] {
                                              for (const Frame& f : frames) extractor.extract(f.gray);
                                          }) /
                                double(frames.size());
    const double opencv_stream = median_ms(reps,
                                           [&] {
                                               std::vector<cv::KeyPoint> kps;
                                               cv::Mat desc;
                                               for (std::size_t i = 0; i < frames.size(); ++i)
                                                   orbs[i]->detectAndCompute(frames[i].mat, cv::noArray(), kps, desc);
                                           }) /
                                 double(frames.size());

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
    std::printf(
        "as a stream (each frame once per pass): orbvp model %.2f ms/frame, OpenCV ORB %.2f ms/frame, ratio %.2f\n",
        model_stream, opencv_stream, model_stream / opencv_stream);

    // The whole SystemC platform (orbvp run, loosely timed) on the same frames, in its own
    // process (SystemC elaborates once per process), and OpenCV's ORB as a whole process on the
    // same files (orbvp_bench_opencv_process), both started without a shell. A scratch folder
    // of its own (mkdtemp), so nothing of the user's is ever removed.
    std::string tmp = (std::filesystem::temp_directory_path() / "orbvp_bench.XXXXXX").string();
    if (!::mkdtemp(tmp.data())) {
        std::perror("orbvp_bench: mkdtemp");
        return 1;
    }
    std::ofstream(tmp + "/bench.yaml") << "frames:\n  folder: " << std::filesystem::absolute(dir).string() << "\n";
    {  // each file with the feature count OpenCV's ORB was given above
        std::ofstream list(tmp + "/frames.txt");
        for (std::size_t i = 0; i < frames.size(); ++i)
            list << features[i] << " " << std::filesystem::absolute(frames[i].path).string() << "\n";
    }
    std::vector<PlatformRun> runs, at_runs, alone_runs, at_alone_runs;
    std::vector<WholeProcess> cv_runs;
    // The simulation alone: report.json only (no trace recorded, no gnuplot drawing beside it),
    // frames from a cache the first repetition fills.
    const std::vector<std::string> alone{"--outputs", "report", "--frame-cache", tmp + "/frame-cache"};
    std::vector<std::string> at_alone = alone;
    at_alone.insert(at_alone.end(), {"--set", "timing.style=at"});
    double cv_decode = 0;  // ms per frame OpenCV's process spent in cv::imread
    // Five of each, alternated so all meet the same machine; the first pays for cold caches.
    for (int r = 0; r < 5; ++r) {
        PlatformRun run, at;
        if (!orbvp_run(tmp, {}, n, run) || !orbvp_run(tmp, {"--set", "timing.style=at"}, n, at)) {
            std::fprintf(stderr, "orbvp_bench: orbvp run on %s failed (see %s/run.log)\n", dir.c_str(), tmp.c_str());
            return 1;
        }
        PlatformRun run_alone, at_run_alone;
        if (!orbvp_run(tmp, alone, n, run_alone) || !orbvp_run(tmp, at_alone, n, at_run_alone)) {
            std::fprintf(stderr, "orbvp_bench: orbvp run --outputs report on %s failed (see %s/run.log)\n", dir.c_str(),
                         tmp.c_str());
            return 1;
        }
        runs.push_back(run);
        at_runs.push_back(at);
        alone_runs.push_back(run_alone);
        at_alone_runs.push_back(at_run_alone);
        WholeProcess cv;
        if (!whole_process({OPENCV_PROCESS_BIN, tmp + "/frames.txt", tmp + "/cv_out"}, tmp + "/cv.log", n, cv)) {
            std::fprintf(stderr, "orbvp_bench: %s failed (see %s/cv.log)\n", OPENCV_PROCESS_BIN, tmp.c_str());
            return 1;
        }
        cv_runs.push_back(cv);
        std::ifstream log(tmp + "/cv.log");
        for (std::string word; log >> word;)
            if (word == "decode_ms_per_frame") log >> cv_decode;
    }
    auto med = [](auto field, const auto& v) {
        std::vector<double> x;
        for (const auto& r : v) x.push_back(field(r));
        return median(std::move(x));
    };
    // The simulation's figures, best and median of the five runs: the decoding thread and the
    // gnuplot session share the machine's cores with it, so single runs scatter.
    PlatformRun best = runs.front();
    for (const PlatformRun& r : runs) {
        best.sim = std::min(best.sim, r.sim);
        best.sim_without_decode = std::min(best.sim_without_decode, r.sim_without_decode);
        best.whole.wall = std::min(best.whole.wall, r.whole.wall);
    }
    const double sim_med = med([](const PlatformRun& r) { return r.sim; }, runs);
    const double sim_nd_med = med([](const PlatformRun& r) { return r.sim_without_decode; }, runs);
    std::printf(
        "orbvp run (SystemC platform, LT, %zu frames, a stream): %.2f ms simulated per frame, best of 5 "
        "(median %.2f); ratio to OpenCV ORB's stream %.2f (median %.2f)\n",
        frames.size(), best.sim, sim_med, best.sim / opencv_stream, sim_med / opencv_stream);
    std::printf(
        "orbvp run, simulation without decoding the frame files: %.2f ms per frame, best of 5 (median %.2f); "
        "ratio to OpenCV ORB's stream %.2f (median %.2f; target <= 1.5)\n",
        best.sim_without_decode, sim_nd_med, best.sim_without_decode / opencv_stream, sim_nd_med / opencv_stream);
    std::printf("orbvp run, whole process: %.2f ms wall per frame, best of 5; ratio to OpenCV ORB's stream %.2f\n",
                best.whole.wall, best.whole.wall / opencv_stream);
    // Best and median of the simulation without decoding over a set of runs, against OpenCV's stream.
    auto simulation_row = [&](const char* what, const std::vector<PlatformRun>& v, double target) {
        double b = v.front().sim_without_decode;
        for (const PlatformRun& r : v) b = std::min(b, r.sim_without_decode);
        const double m = med([](const PlatformRun& r) { return r.sim_without_decode; }, v);
        std::printf(
            "%s: %.2f ms per frame, best of 5 (median %.2f); ratio to OpenCV ORB's stream %.2f (median %.2f; "
            "target <= %g)\n",
            what, b, m, b / opencv_stream, m / opencv_stream, target);
    };
    simulation_row("orbvp run, approximately timed (timing.style=at), simulation without decoding", at_runs, 3);
    simulation_row("orbvp run --outputs report, frames cached (the simulation alone: no trace, no gnuplot beside it)",
                   alone_runs, 1.5);
    simulation_row("the same, approximately timed", at_alone_runs, 3);
    // Like for like: both whole processes, medians of the five runs.
    const double wall = med([](const PlatformRun& r) { return r.whole.wall; }, runs);
    const double cpu = med([](const PlatformRun& r) { return r.whole.cpu; }, runs);
    const double decode = med([](const PlatformRun& r) { return r.decode; }, runs);
    const double wait = med([](const PlatformRun& r) { return r.wait; }, runs);
    const double cv_wall = med([](const WholeProcess& r) { return r.wall; }, cv_runs);
    const double cv_cpu = med([](const WholeProcess& r) { return r.cpu; }, cv_runs);
    std::printf(
        "OpenCV ORB as a whole process (start-up, cv::imread, ORB, features CSV; one thread): %.2f ms wall, "
        "%.2f ms CPU per frame; decoding (cv::imread) %.2f ms per frame, %.0f %% of its wall time\n",
        cv_wall, cv_cpu, cv_decode, 100.0 * cv_decode / cv_wall);
    std::printf(
        "orbvp run as a whole process: %.2f ms wall, %.2f ms CPU per frame (with gnuplot); decoding %.2f ms per "
        "frame on its own thread (%.0f %% of the wall time), of which the simulation waited %.2f ms\n",
        wall, cpu, decode, 100.0 * decode / wall, wait);
    std::printf(
        "whole process vs OpenCV's whole process: ratio %.2f wall, %.2f CPU (median of 5; target <= 2, goal <= 1)\n",
        wall / cv_wall, cpu / cv_cpu);
    std::printf("whole process vs OpenCV ORB in-process (its stream above): ratio %.2f wall (median of 5)\n",
                wall / opencv_stream);
    // A sweep point as orbvp sweep runs it: the default scenario, report.json and trace.csv only,
    // the frames read from the frame cache the first run filled. Median of five after that one.
    std::vector<double> point_wall, point_sim;
    for (int r = 0; r < 6; ++r) {
        PlatformRun p;
        if (!orbvp_run(tmp, {"--outputs", "report", "--frame-cache", tmp + "/frame-cache"}, 1, p,
                       "scenarios/default.yaml")) {
            std::fprintf(stderr, "orbvp_bench: orbvp run scenarios/default.yaml failed (see %s/run.log)\n",
                         tmp.c_str());
            return 1;
        }
        if (r == 0) continue;
        point_wall.push_back(p.whole.wall);
        point_sim.push_back(p.sim);
    }
    std::printf(
        "a sweep point (orbvp run scenarios/default.yaml --outputs report, frames cached): %.1f ms wall, of "
        "which %.2f ms simulated per frame (median of 5; target <= 50 ms)\n",
        median(point_wall), median(point_sim));
    // The same platform with each Verilated block clocked cycle by cycle in place of its model.
    for (const char* key : {"orientation.impl", "fast.impl", "descriptor.impl"}) {
        PlatformRun rtl, fastest;
        bool ok = true;
        for (int r = 0; r < 3 && ok; ++r) {
            ok = orbvp_run(tmp, {"--set", std::string(key) + "=rtl"}, n, rtl);
            fastest.sim = r == 0 ? rtl.sim : std::min(fastest.sim, rtl.sim);
        }
        if (ok)
            std::printf(
                "orbvp run with %s=rtl (its Verilated RTL): %.2f ms per frame, %.2fx the C++ model's platform\n", key,
                fastest.sim, fastest.sim / best.sim);
        else std::printf("orbvp run with %s=rtl: refused (this build has no Verilator)\n", key);
    }
    // The firmwares on the ISS (cpu.model=iss): the instructions per second of host time spent
    // executing them, device callbacks excluded, as the run prints it. Best of 3. The driver's
    // firmware waits for the accelerator most of a frame; ORB in software (extractor.engine=arm,
    // the first two frames of fang2017_krait) is the core computing without a pause.
    auto iss_mips = [&](const std::string& scenario, const std::vector<std::string>& sets) {
        std::vector<std::string> argv = {ORBVP_BIN, "run", scenario, "-o", tmp + "/iss", "--set", "cpu.model=iss"};
        argv.insert(argv.end(), sets.begin(), sets.end());
        double best_mips = 0;
        for (int r = 0; r < 3; ++r) {
            WholeProcess iss;
            if (!whole_process(argv, tmp + "/iss.log", n, iss)) break;
            std::ifstream log(tmp + "/iss.log");
            for (std::string line; std::getline(log, line);)
                if (const auto at = line.find("the ISS ran them at "); at != std::string::npos)
                    best_mips = std::max(best_mips, std::atof(line.c_str() + at + 20));
        }
        return best_mips;
    };
    const double mips = iss_mips(tmp + "/bench.yaml", {});
    const double orb_mips = iss_mips("scenarios/fang2017_krait.yaml", {"--set", "frames.count=2"});
    if (mips > 0)
        std::printf(
            "orbvp run with cpu.model=iss (the bundled firmware on the Cortex-A9 ISS): %.1f M instructions/s "
            "of host time, best of 3 (target >= 50); ORB in software on it (extractor.engine=arm): %.1f M\n",
            mips, orb_mips);
    else std::printf("orbvp run with cpu.model=iss: refused (this build has no ARM firmware)\n");
    std::filesystem::remove_all(tmp);  // the folder mkdtemp made for this run
    if (!idle) std::printf("orbvp_bench: NOT IDLE (see the first line): do not quote these ratios\n");
    return 0;
}
