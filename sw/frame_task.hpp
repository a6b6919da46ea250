// The ARM task that drives the accelerator at the camera's rate: on each camera interrupt it
// reads which buffer the camera filled, runs the accelerator on it through the driver, and
// hands the features to the SLAM front end.
#pragma once
#include <cstdint>
#include <functional>

#include "sw/orb_driver.hpp"
#include "sw/slam_frontend.hpp"

namespace orbvp::sw {

// The camera's registers (frame source), as its driver sees them.
namespace camera_reg {
constexpr std::uint32_t SEQUENCE = 0x0;     // RO: frames delivered so far
constexpr std::uint32_t BUFFER_ADDR = 0x4;  // RO: DDR address of the newest frame
constexpr std::uint32_t IRQ_ACK = 0x8;      // W1C: bit0 frame-ready interrupt
}  // namespace camera_reg

// CPU cycles the front end costs (parameters cpu.*): per feature handled and per descriptor
// distance computed.
struct FrontendCost {
    double cycles_per_feature = 0, cycles_per_distance = 0;
};

struct FrameTaskConfig {
    int frames = 0;                  // frames to process, then the task ends
    std::uint64_t camera_base = 0;   // camera register base
    OrbFrameJob job;                 // geometry, output buffer, parameters (frame_addr set per frame)
    FrontendCost frontend_cost;
};

struct FrameReport {
    int index = 0;                   // camera sequence number of the frame processed
    double start_s = 0;              // START written (simulated seconds)
    double end_s = 0;                // features read back from DDR; result.interrupt_s lies between
    double latency_s() const { return result.interrupt_s - start_s; }  // START to interrupt
    OrbFrameResult result;
    TrackingResult tracking;
    double tracked_s = 0;            // the front end finished with the frame
};

// Runs the task; `on_frame` gets every processed frame. Returns frames the camera delivered
// that the task had to skip because the accelerator was still busy with an earlier one.
int run_frame_task(BusIo& io, OrbDriver& driver, SlamFrontend& frontend, const FrameTaskConfig& cfg,
                   const std::function<void(const FrameReport&)>& on_frame);

}  // namespace orbvp::sw
