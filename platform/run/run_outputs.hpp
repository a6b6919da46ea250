// What `orbvp run` writes into its staging folder, as the run goes and at its end: a feature CSV
// per frame, trace.json and trace.vcd (streamed a frame behind: nothing still in flight started
// before the frame reported last), power.csv, report.json's frames[] and, drawn by gnuplot on
// another core, timeline.png and power.png; at the end report.json and trace.csv. The parts an
// OutputSet leaves out are not recorded at all (no recorder on the blocks, no gnuplot).
#pragma once
#include <optional>
#include <string>
#include <systemc>
#include <vector>

#include "platform/host/gnuplot.hpp"
#include "platform/power/power_trace.hpp"
#include "platform/report/report_frames.hpp"
#include "platform/report/run_report.hpp"
#include "platform/run/output_set.hpp"
#include "platform/trace/chrome_trace.hpp"
#include "platform/trace/recorded_frame.hpp"
#include "platform/trace/trace_recorder.hpp"
#include "platform/trace/waveform.hpp"

namespace orbvp {

class RunOutputs {
public:
    // Made before the simulation (gnuplot starts while the SoC elaborates). `frame_files` are
    // the scenario's frames, `level_scale` each level's scale, for the feature CSVs.
    RunOutputs(const std::string& staging, Soc& soc, const SocConfig& cfg, const Technology& tech,
               const PowerModel& power, const std::vector<std::string>& frame_files, std::vector<double> level_scale,
               const OutputSet& wanted = {});
    RunOutputs(const RunOutputs&) = delete;
    RunOutputs& operator=(const RunOutputs&) = delete;

    // A Control Unit command from a to b.
    void on_command(const sc_core::sc_time& a, const sc_core::sc_time& b);
    // A frame the ARM task reported, in its process: a write that fails stops the simulation,
    // and end_of_simulation() reports it (an exception here would read as the task's own).
    void on_frame(const sw::FrameReport& r);
    // The simulation ended at `end_s`: throws the error of a write during it.
    void end_of_simulation(double end_s);
    // The rest, then report.json and trace.csv from `facts` (whose frames are reports()): the report.
    nlohmann::json finish(const RunFacts& facts);

    const std::vector<RecordedFrame>& reports() const { return reports_; }  // without their features
    // Wall time of the writes during the simulation: writing files is not simulating
    // (report.json's simulation_ms_per_frame leaves it out, output_write_ms_per_frame says it).
    double write_seconds() const { return write_s_; }

private:
    template <class Write>
    void write_now(const Write& write);
    void send_timeline();  // timeline.png: frame 0, once all of it is in the recorder
    const PowerModel& report_power();

    std::string staging_;
    Soc& soc_;
    const SocConfig& cfg_;
    const Technology& tech_;
    const std::vector<std::string>& frame_files_;
    std::vector<double> scale_;
    OutputSet wanted_;
    PowerTrace power_;                       // always: report.json's peak_power_w is its largest window
    std::optional<TraceRecorder> recorder_;  // traces or plots
    std::optional<GnuplotSession> plots_;
    std::optional<ChromeTrace> chrome_;  // traces
    std::optional<Waveform> vcd_;
    ReportFrames report_frames_;
    std::vector<RecordedFrame> reports_;
    std::vector<BlockActivity> last_;  // the blocks' activity when the last frame was reported
    // report.json's power model: the bus counts its initiators at the end of elaboration, so a
    // model made before it (the power trace's) costs its events otherwise.
    std::optional<PowerModel> report_power_;
    std::uint64_t reported_tick_ = 0;  // when the last frame was reported
    bool timeline_sent_ = false;
    std::string write_error_;
    double write_s_ = 0;
};

}  // namespace orbvp
