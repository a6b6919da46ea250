// custom_task SCENARIO -o OUTDIR [--target-features N] [--set key=value ...]
//
// A team's own ARM task on the orbvp platform: it keeps the number of features per frame near a
// target (what a SLAM front end wants: enough to track, not more than it can match in time) by
// changing the FAST threshold of each frame from the previous frame's feature count. The rest is
// orbvp's standard scenario flow: the same camera, SoC and OUTDIR (report.json, features/,
// trace.csv, trace.vcd) as `orbvp run`. Prints one line per frame: the threshold it used and the
// features the accelerator found.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <systemc>

#include "platform/run/run_command.hpp"

namespace {

// Next frame's threshold: FAST's corner count falls roughly exponentially with the threshold,
// so scale it by the square root of found/target, at most a third up or a quarter down per frame
// so one odd frame cannot swing it far; FAST accepts 0..255.
int next_threshold(int threshold, std::size_t found, int target) {
    const double ratio = std::clamp(std::sqrt(double(found) / double(target)), 0.75, 4.0 / 3.0);
    return std::clamp(int(std::lround(double(std::max(threshold, 1)) * ratio)), 0, 255);
}

void adaptive_threshold_task(orbvp::TaskContext& t, int target) {
    orbvp::sw::OrbDriver orb = t.driver();
    orbvp::sw::CameraDriver camera = t.camera();
    orbvp::sw::SlamFrontend frontend = t.frontend();
    orb.probe();
    orb.load_program(t.standard.job.levels);
    orbvp::sw::OrbFrameJob job = t.standard.job;  // geometry and output buffer of the scenario
    for (int processed = 0; processed < t.standard.frames;) {
        const orbvp::sw::CameraFrame frame = camera.next();
        job.frame_addr = frame.buffer_addr;
        const orbvp::sw::FrameReport report =
            orbvp::sw::process_frame(t.io, orb, camera, frontend, job, t.standard.frontend_cost, frame.index);
        t.record(report);
        std::printf("frame %d: fast.threshold %d, %zu features, %s\n", frame.index, job.threshold,
                    report.result.features.size(), orbvp::sw::status_name(report.status));
        // A failed frame (marked in report.json) says nothing about the scene: keep the threshold.
        if (report.status == orbvp::sw::FrameStatus::Ok)
            job.threshold = next_threshold(job.threshold, report.result.features.size(), target);
        processed = frame.index + 1;
    }
    t.skipped_frames = camera.skipped();
}

}  // namespace

// SystemC's library provides main() and calls sc_main.
int sc_main(int argc, char** argv) {
    CLI::App app{"custom_task - the orbvp scenario flow with a FAST threshold adapted per frame"};
    orbvp::RunOptions options;
    int target = 1000;  // ORB-SLAM2's feature budget for a VGA frame
    app.add_option("SCENARIO", options.scenario, "scenario file (YAML)")->required();
    app.add_option("-o,--output", options.outdir, "output folder (default out/<scenario name>)");
    app.add_option("--set", options.sets, "override a parameter: key=value (repeatable)");
    app.add_option("--target-features", target, "features per frame the threshold aims at")
        ->check(CLI::Range(1, 1 << 20));
    CLI11_PARSE(app, argc, argv);
    // run_scenario reports a bad scenario, key or value itself (the file, the key, what was
    // expected) before simulating and returns 2; a failure of the run 1; nothing escapes it.
    return orbvp::run_scenario(
        options, [target](orbvp::TaskContext& t) { adaptive_threshold_task(t, target); }, "custom_task");
}
