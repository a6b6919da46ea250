#include "platform/run/run_outputs.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/report/feature_csv.hpp"
#include "platform/trace/timeline_plot.hpp"

namespace orbvp {

RunOutputs::RunOutputs(const std::string& staging, Soc& soc, const SocConfig& cfg, const Technology& tech,
                       const PowerModel& power, const std::vector<std::string>& frame_files,
                       std::vector<double> level_scale, const OutputSet& wanted)
    : staging_(staging),
      soc_(soc),
      cfg_(cfg),
      tech_(tech),
      frame_files_(frame_files),
      scale_(std::move(level_scale)),
      wanted_(wanted),
      power_(soc, power, cfg.power_window_us * 1e-6, staging + "/power.windows"),  // removed once summed
      report_frames_(staging + "/report.frames"),
      last_(capture_activity(soc)) {
    if (wanted.traces || wanted.plots) recorder_.emplace(soc);
    if (wanted.plots) plots_.emplace();
    if (wanted.traces) {
        chrome_.emplace(staging + "/trace.json", *recorder_, cfg.camera_fps, int(frame_files.size()));
        vcd_.emplace(staging + "/trace.vcd", *recorder_);
    }
    if (wanted.features) std::filesystem::create_directories(staging + "/features");
}

void RunOutputs::on_command(const sc_core::sc_time& a, const sc_core::sc_time& b) {
    power_.capture(a.to_seconds(), b.to_seconds());
    if (recorder_) recorder_->command(a.value(), b.value());
}

template <class Write>
void RunOutputs::write_now(const Write& write) {
    if (!write_error_.empty()) return;
    const auto w0 = std::chrono::steady_clock::now();
    try {
        write();
    } catch (const std::exception& e) {
        write_error_ = e.what();
        sc_core::sc_stop();
    }
    write_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
}

const PowerModel& RunOutputs::report_power() {
    if (!report_power_) report_power_.emplace(cfg_, soc_, tech_);
    return *report_power_;
}

void RunOutputs::send_timeline() {
    timeline_sent_ = true;
    if (!plots_) return;
    if (auto gp = timeline_gnuplot_script(reports_, soc_.orb.control_unit.timelines(), *recorder_, 0, "timeline.png"))
        plots_->send(*gp + "reset session\n");
    else Verbosity::say(1, "no timeline.png: no frame ran on the accelerator\n");
}

void RunOutputs::on_frame(const sw::FrameReport& r) {
    if (wanted_.features && r.status == sw::FrameStatus::Ok)  // no features otherwise: report.json says what happened
        write_now([&] {
            char name[64];
            std::snprintf(name, sizeof name, "/features/frame_%04d.csv", r.index);
            write_text_file(staging_ + name, feature_csv(r.result.features, scale_));
        });
    power_.capture_until(sc_core::sc_time_stamp().to_seconds());
    std::vector<BlockActivity> now = capture_activity(soc_);
    reports_.emplace_back(r, report_power().event_pj(activity_diff(now, last_)));
    last_ = std::move(now);
    if (reports_.size() == 2) send_timeline();  // before frame 0's records are taken
    if (reports_.size() >= 2)
        write_now([&] {
            if (recorder_) {  // taken even for timeline.png alone, which has drawn frame 0 already
                const TraceBatch batch = recorder_->take(reported_tick_);
                if (chrome_) chrome_->add(batch, reports_, soc_.orb.control_unit.timelines());
                if (vcd_) vcd_->add(batch);
            }
            power_.settle(reports_, double(reported_tick_) * sc_core::sc_get_time_resolution().to_seconds());
            for (std::size_t i = report_frames_.size(); i + 1 < reports_.size(); ++i)
                report_frames_.add(reports_[i], i, soc_.orb.control_unit.timelines(), cfg_, report_power(),
                                   frame_files_);
        });
    reported_tick_ = sc_core::sc_time_stamp().value();
}

void RunOutputs::end_of_simulation(double end_s) {
    power_.capture_until(end_s);
    if (!write_error_.empty()) throw std::runtime_error(write_error_);
}

nlohmann::json RunOutputs::finish(const RunFacts& facts) {
    // gnuplot draws power.png on another core while the rest is written.
    if (!timeline_sent_) send_timeline();
    const double end_s = sc_core::sc_time_stamp().to_seconds();
    const PowerTrace::Written power_windows =
        power_.finish(reports_, end_s, wanted_.traces ? staging_ + "/power.csv" : "",
                      plots_ ? plots_->file("power.bin") : "", [&](double start_ms, double total_w, bool edge) {
                          if (chrome_) chrome_->power(start_ms, total_w, edge);
                      });
    if (plots_) plots_->send(power_.gnuplot_script(power_windows.plot_points, "power.bin", "power.png"));
    if ((recorder_ && recorder_->late()) || power_.late())
        throw std::runtime_error(
            "trace.json, trace.vcd, power.csv: a record arrived after its time was written (they are "
            "written up to the frame reported before the last: the ARM task reported frames out of "
            "step with its work)");
    if (chrome_) {
        const TraceBatch rest = recorder_->take_all();
        vcd_->finish(rest, sc_core::sc_time_stamp().value());
        chrome_->finish(rest, reports_, soc_.orb.control_unit.timelines());
    }
    for (std::size_t i = report_frames_.size(); i < reports_.size(); ++i)
        report_frames_.add(reports_[i], i, soc_.orb.control_unit.timelines(), cfg_, report_power(), frame_files_);
    nlohmann::json report = run_report(facts);
    report["summary"]["peak_power_w"] = power_windows.peak_w;
    report_frames_.write_report(staging_ + "/report.json", report);
    write_text_file(staging_ + "/trace.csv", frame_trace_csv(facts));
    if (plots_) {
        plots_->finish();  // throws gnuplot's failure
        plots_->take("timeline.png", staging_ + "/timeline.png");
        plots_->take("power.png", staging_ + "/power.png");
    }
    return report;
}

}  // namespace orbvp
