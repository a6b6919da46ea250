// trace.json: the run as a Chrome / Perfetto trace-event file (open it in ui.perfetto.dev or
// chrome://tracing). Tracks:
//  - cpu0 (ARM task): each frame's phases: wait for the camera, program + accelerator run, read
//    back, track;
//  - orb accelerator: one slice per frame, the Control Unit's commands inside it (with their
//    start/end cycles and what bound them, as report.json's frames[].commands);
//  - one track per block (orb.dma, resize, detection, orientation, gaussian, descriptor): per
//    command the span the block worked in it, and inside it line batches (kLinesPerBatch lines
//    of a level each), descriptor holds and orientation bursts (features worked through back to
//    back), Output Buffer stores (see the size rule below);
//  - one track per line buffer (lb1, lb2, lb3): per EXTRACT its shifts in line batches and the
//    holds among them (the first kDetailedFrames frames; later the EXTRACT's slice alone);
//  - one track per bus initiator (cpu0, camera, orb.dma, traffic): its transactions, those in
//    flight back to back merged into one slice (cpu0's DMI reads bypass the bus);
//  - interrupts (camera frame due, accelerator completion);
//  - counters power_w (the power.csv windows, a sample where the value changes) and
//    output_buffer_fill (records in the Output Buffer at each hold's start and end and at each store).
// Timestamps in microseconds of simulated time.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "modules/control_unit/command_timeline.hpp"
#include "platform/power_trace.hpp"
#include "platform/recorded_frame.hpp"
#include "platform/trace_recorder.hpp"

namespace orbvp {

// The size rule (a 200-frame VGA run is about 10 MB): a line batch covers kLinesPerBatch lines
// of a level; the first kDetailedFrames frames show every descriptor hold and orientation burst
// and the Output Buffer's fill at each of them, later frames kFeatureRunsPerSlice of them per
// slice and the fill at each store only.
constexpr int kLinesPerBatch = 16;
constexpr int kDetailedFrames = 8;
constexpr int kFeatureRunsPerSlice = 32;

struct ChromeTraceInput {
    const std::vector<RecordedFrame>& frames;      // as the task reported them
    const std::vector<FrameTimeline>& timelines;   // the Control Unit's, one per frame run
    const TraceRecorder& recorder;
    const PowerTrace::Windows& power;              // power.csv's windows (their totals)
    double camera_fps = 30;
    int camera_frames = 0;
};

// Writes the file's text to `out`.
void chrome_trace(std::ostream& out, const ChromeTraceInput& in);

}  // namespace orbvp
