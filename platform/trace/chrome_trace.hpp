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
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "modules/control_unit/command_timeline.hpp"
#include "platform/trace/recorded_frame.hpp"
#include "platform/trace/trace_recorder.hpp"

namespace orbvp {

// The size rule (a 200-frame VGA run is about 10 MB): a line batch covers kLinesPerBatch lines
// of a level; the first kDetailedFrames frames show every descriptor hold and orientation burst
// and the Output Buffer's fill at each of them, later frames kFeatureRunsPerSlice of them per
// slice and the fill at each store only.
constexpr int kLinesPerBatch = 16;
constexpr int kDetailedFrames = 8;
constexpr int kFeatureRunsPerSlice = 32;

// Written while the run goes on: each add() writes what a TraceRecorder::take made final, so a
// long run holds no more than a frame or two of trace. The file's order is the one a whole
// run's trace had (tracks one after the other, the Output Buffer's fill in time order): the
// frames' track goes straight into the file, every other track into a temporary file beside it
// (its path + ".<n>"), and finish() appends them.
class ChromeTrace {
public:
    ChromeTrace(const std::string& path, const TraceRecorder& rec, double camera_fps, int camera_frames);
    ~ChromeTrace();  // removes the temporary files
    ChromeTrace(const ChromeTrace&) = delete;
    ChromeTrace& operator=(const ChromeTrace&) = delete;

    // The frames reported so far but the last (its command spans may still be coming), and the
    // blocks', line buffers' and bus records of `batch`.
    void add(const TraceBatch& batch, const std::vector<RecordedFrame>& frames,
             const std::vector<FrameTimeline>& timelines);
    // power.csv's windows in order, for the power counter (a sample where the total changes by
    // more than power.csv's 6 digits show, and the first and last windows).
    void power(double start_ms, double total_w, bool first_or_last);
    // At the end, with TraceRecorder::take_all(): everything left, and the file put together;
    // throws std::runtime_error when a file cannot be written.
    void finish(const TraceBatch& last, const std::vector<RecordedFrame>& frames,
                const std::vector<FrameTimeline>& timelines);

private:
    struct Section;
    struct Track;
    void frames_until(std::size_t end, bool all, const std::vector<RecordedFrame>& frames,
                      const std::vector<FrameTimeline>& timelines);
    void tracks(const TraceBatch& batch);
    void fill_until(double t_us);
    Section& section(std::size_t i);
    Section& bus_section(std::size_t p);

    std::string path_;
    const TraceRecorder& rec_;
    std::unique_ptr<Section> main_;
    std::vector<std::unique_ptr<Section>>
        sections_;               // blocks, line buffers, the fill counter, the power counter, bus initiators
    std::vector<Track> tracks_;  // blocks, then line buffers
    struct CommandName {
        std::string name;
        std::size_t frame;  // position in the run
    };
    std::deque<CommandName> names_;  // of the command spans names_base_...: those a track still needs
    std::size_t names_base_ = 0;
    std::size_t frame_ = 0, span_ = 0;  // the next frame and command span of the frames' track
    double idle_from_ = 0;
    struct Fill {
        double t_us;
        std::size_t block;
        int records;
    };
    std::vector<Fill> fill_;  // the Output Buffer's fill not yet written (it is written in time order)
    double power_shown_ = 0;  // the power counter's last sample
};

}  // namespace orbvp
