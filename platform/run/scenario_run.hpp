// The standard scenario flow of `orbvp run` with any ARM task (run_scenario, run_command.hpp): a team's own software runs on
// cpu0 and the run still writes the usual OUTDIR (report.json, features/, trace.csv,
// trace.vcd) with energy, resources and every parameter. The task gets the run's bus, its
// parameters and the scenario's standard job, and hands every frame it processed to `record`:
//
//     int sc_main(int argc, char** argv) {
//         orbvp::RunOptions o{"scenarios/default.yaml", "out/mine", {}};
//         return orbvp::run_scenario(o, [](orbvp::TaskContext& t) {
//             sw::OrbDriver orb = t.driver();
//             ...                                   // probe, load_program, per frame:
//             t.record(sw::process_frame(t.io, orb, camera, frontend, job, t.standard.frontend_cost, index));
//         });
//     }
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "platform/soc/soc_config.hpp"
#include "sw/frame_task.hpp"

namespace orbvp {

struct TaskContext {
    sw::BusIo& io;            // cpu0's view of the SoC
    const SocConfig& config;  // every parameter of the run
    sw::FrameTaskConfig
        standard;  // the scenario's job: frame count, camera, geometry, output buffer, threshold, levels
    std::vector<double> level_scale;                     // scale of each pyramid level (1 for level 0)
    std::function<void(const sw::FrameReport&)> record;  // hands a processed frame to the run's outputs
    int skipped_frames = 0;                              // camera frames the task did not process (the task sets it)
    std::string console_log;                             // where cpu.model=iss writes the firmware's console

    sw::OrbDriver driver() const;       // the accelerator at its SoC address
    sw::CameraDriver camera() const;    // the camera at its SoC address
    sw::SlamFrontend frontend() const;  // the front end with the run's slam.* parameters
};

using ArmTask = std::function<void(TaskContext&)>;

// What `orbvp run` runs on cpu0: sw::run_frame_task over the scenario's frames.
void standard_frame_task(TaskContext& task);

// The scenario's standard job for frames of width x height, and the scale of each level.
sw::FrameTaskConfig standard_task_config(const SocConfig& cfg, int frames, int width, int height);
std::vector<double> level_scales(const SocConfig& cfg);
}  // namespace orbvp
