// The ARM task that drives the accelerator at the camera's rate: on each camera interrupt it
// reads which buffer the camera filled, runs the accelerator on it through the driver, and
// hands the features to the SLAM front end. process_frame() is one frame of it, for tasks that
// plan their frames their own way.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <vector>

#include "sw/camera_driver.hpp"
#include "sw/orb_driver.hpp"
#include "sw/slam_frontend.hpp"

namespace orbvp {
template <class T>
class ParamTable;
}

namespace orbvp::sw {

// The front end's CPU time (cpu.cycles_per_feature, cpu.cycles_per_distance): per feature
// handled and per descriptor distance computed. Defined in frontend_cost.cpp, apart from the
// frame task, so the firmware build (sw/firmware) compiles the task without the parameter code.
struct FrontendCost {
    double cycles_per_feature, cycles_per_distance;

    FrontendCost();
    static const ParamTable<FrontendCost>& params();
};

struct FrameTaskConfig {
    int frames = 0;                 // frames to process, then the task ends
    std::uint64_t camera_base = 0;  // camera register base
    OrbFrameJob job;                // geometry, output buffer, parameters (frame_addr set per frame)
    FrontendCost frontend_cost;
};

// What became of a frame the task took from the camera: ok (its features are good), error
// (STATUS.ERROR: ERROR_CODE says why), timeout (no completion interrupt within the job's
// irq_timeout_s) or dropped (the camera overran its buffer while it was being processed). Every
// frame that is not ok has no features and was followed by a SOFT_RESET.
enum class FrameStatus { Ok, Error, Timeout, Dropped };
const char* status_name(FrameStatus s);

// cpu.model=iss with extractor.engine=arm: one pyramid level of ORB in software as the firmware
// measured it on the ISS: the level's pixels and the instructions of each stage, in the order of
// the sw_orb.* parameters (pyramid, FAST, Gaussian, moments, orientation, descriptor).
struct MeasuredLevel {
    std::uint64_t pixels = 0;
    std::array<std::uint64_t, 6> instructions{};
};

struct FrameReport {
    int index = 0;  // camera sequence number of the frame processed
    FrameStatus status = FrameStatus::Ok;
    double start_s = 0;  // START written (simulated seconds)
    double end_s = 0;    // features read back from DDR; result.interrupt_s lies between
    double latency_s() const { return result.interrupt_s - start_s; }  // START to interrupt
    OrbFrameResult result;
    TrackingResult tracking;
    double tracked_s = 0;                        // the front end finished with the frame
    double software_s = 0;                       // the ARM computing the features itself (ORB in software)
    std::uint64_t cpu_instructions = 0;          // cpu.model=iss: instructions the core executed since the frame before
    std::vector<MeasuredLevel> measured_levels;  // cpu.model=iss with extractor.engine=arm
    // The ARM's own work on the frame: reading the records back and tracking them (and the
    // extraction when it runs ORB in software).
    double cpu_active_s() const { return tracked_s - result.interrupt_s + software_s; }
};

// One frame: the accelerator on `job` (START to read-back), the camera's overrun check, then
// the front end's tracking and its modelled CPU time. A frame that failed (error, timeout,
// overrun) is marked, not tracked, and the accelerator is reset for the next one. `index` is
// the frame's place in the camera's sequence.
FrameReport process_frame(BusIo& io, OrbDriver& driver, CameraDriver& camera, SlamFrontend& frontend,
                          const OrbFrameJob& job, const FrontendCost& cost, int index);

// Runs the task; `on_frame` gets every processed frame. Returns frames the camera delivered
// that the task had to skip because the accelerator was still busy with an earlier one.
int run_frame_task(BusIo& io, OrbDriver& driver, SlamFrontend& frontend, const FrameTaskConfig& cfg,
                   const std::function<void(const FrameReport&)>& on_frame);

}  // namespace orbvp::sw
