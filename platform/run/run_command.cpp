// `orbvp run SCENARIO [-o OUTDIR] [--set key=value ...]`: the virtual platform on a scenario's
// frames, with the standard ARM task or any other (run_scenario). Writes
// OUTDIR/features/frame_NNNN.csv, OUTDIR/report.json and OUTDIR/trace.csv, all or nothing.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "platform/config/scenario.hpp"
#include "platform/host/gnuplot.hpp"
#include "platform/host/input_error.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/power/power_trace.hpp"
#include "platform/report/feature_csv.hpp"
#include "platform/report/report_frames.hpp"
#include "platform/report/run_report.hpp"
#include "platform/run/run_command.hpp"
#include "platform/soc/fault_injector.hpp"
#include "platform/soc/soc.hpp"
#include "platform/trace/chrome_trace.hpp"
#include "platform/trace/timeline_plot.hpp"
#include "platform/trace/trace_recorder.hpp"
#include "platform/trace/waveform.hpp"
#include "tlm/process_guard.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

// " (2 faults: 1 error, 1 timeout; recovered)" for the summary line, "" without faults.
std::string fault_summary(const nlohmann::json& faults) {
    const int n = faults["frames"].get<int>();
    if (n == 0) return "";
    std::string parts;
    for (const char* kind : {"error", "timeout", "dropped"})
        if (const int k = faults[kind].get<int>()) parts += (parts.empty() ? "" : ", ") + std::to_string(k) + " " + kind;
    return " (" + std::to_string(n) + (n == 1 ? " fault: " : " faults: ") + parts + "; the driver reset and went on)";
}

// A timeout on a frame that was still running is no lost interrupt: the timeout is too short.
void warn_if_timeout_too_short(const std::string& program, const std::vector<RecordedFrame>& reports, const SocConfig& cfg) {
    if (Verbosity::quiet()) return;
    for (const auto& r : reports)
        if (r.status == sw::FrameStatus::Timeout && (r.result.status & reg::STATUS_BUSY)) {
            std::fprintf(stderr, "%s: warning: frame %d timed out while the accelerator was still BUSY: "
                         "driver.irq_timeout_ms (%g) is shorter than the frame takes; raise it\n",
                         program.c_str(), r.index, cfg.driver_irq_timeout_s * 1e3);
            return;
        }
}

}  // namespace

int run_scenario(const RunOptions& o, const ArmTask& task, const std::string& program) {
    std::vector<RecordedFrame> reports;  // without their features, written as they arrive
    std::string outdir;
    try {
        Scenario sc = load_scenario(o.scenario, o.sets, &SocConfig::declare, o.params);
        const SocConfig cfg = SocConfig::from(sc.params);
        const Technology tech = load_technology(cfg);  // bad file or a clock above the device's: before simulating
        cfg.fault.check(sc.params, int(sc.frames.size()));
        AtomicOutput out(o.outdir.empty() ? "out/" + sc.name : o.outdir, "orbvp run", "report.json");  // checked before any work
        outdir = out.target();
        Verbosity::say(1, "%s: %zu frames, parameters checked, technology %s, output %s\n", sc.path.c_str(),
                       sc.frames.size(), tech.file().c_str(), outdir.c_str());
        FrameSequence frames(sc.frames, sc.resize_width, sc.resize_height);  // headers checked now, pixels decoded when the camera needs them
        const int width = frames.width(), height = frames.height();
        if (width < kMinImageSide || height < kMinImageSide || width > cfg.accel.max_width || height > cfg.accel.max_height)
            throw InputError(sc.frames.front() + ": " + std::to_string(width) + "x" + std::to_string(height) +
                             (sc.resize_width ? " (frames.resize)" : "") +
                             " does not fit the platform (frame.max_width x frame.max_height = " +
                             std::to_string(cfg.accel.max_width) + "x" + std::to_string(cfg.accel.max_height) +
                             ", at least 64x64)");
        try {
            check_frame_size(width, height, cfg.accel.orb);
        } catch (const std::invalid_argument& e) {
            throw InputError(sc.frames.front() + ": " + e.what());
        }
        cfg.check_frame_time(width, height);
        const std::vector<double> scale = level_scales(cfg);
        auto soc = std::make_unique<Soc>("soc", cfg, frames);
        const FaultInjector faults(*soc, cfg.fault);
        const PowerModel power(cfg, *soc, tech);
        PowerTrace trace(*soc, power, cfg.power_window_us * 1e-6, out.staging() + "/power.windows");  // removed once summed
        TraceRecorder timeline(*soc);  // trace.json, trace.vcd
        soc->orb.cu.on_command([&](const sc_core::sc_time& a, const sc_core::sc_time& b) {
            trace.capture(a.to_seconds(), b.to_seconds());
            timeline.command(a.value(), b.value());
        });
        fs::create_directories(out.staging() + "/features");
        GnuplotSession plots;  // starts while the SoC elaborates; draws the PNGs
        // timeline.png shows frame 0: gnuplot draws it while the simulation goes on, once frame 1
        // is recorded (all of frame 0, its bus transactions included, is in the recorder by
        // then), or after the run when it has one frame.
        bool timeline_sent = false;
        // trace.json and trace.vcd are written as the run goes: at each frame reported, what the
        // recorder holds from before the frame reported last (a whole frame back: nothing still
        // in flight started before it) is taken out and written.
        ChromeTrace chrome(out.staging() + "/trace.json", timeline, cfg.camera_fps, int(frames.size()));
        Waveform vcd(out.staging() + "/trace.vcd", timeline);
        std::uint64_t reported_tick = 0;  // when the last frame was reported
        ReportFrames report_frames(out.staging() + "/report.frames");  // report.json's frames[], a frame behind
        auto send_timeline = [&] {
            timeline_sent = true;
            if (auto gp = timeline_gnuplot_script(reports, soc->orb.cu.timelines(), timeline, 0, "timeline.png"))
                plots.send(*gp + "reset session\n");
            else
                Verbosity::say(1, "no timeline.png: no frame ran on the accelerator\n");
        };
        int skipped = 0;
        std::vector<BlockActivity> last = capture_activity(*soc);
        // Outputs written while the simulation runs: a failure to write stops it and is reported
        // after it (an exception inside the ARM's process would read as the task's own failure).
        // Their wall time is kept apart: writing files is not simulating (report.json's
        // simulation_ms_per_frame leaves it out and says it as output_write_ms_per_frame).
        std::string output_error;
        double output_write_s = 0;
        auto write_now = [&](const std::function<void()>& write) {
            if (!output_error.empty()) return;
            const auto w0 = std::chrono::steady_clock::now();
            try {
                write();
            } catch (const std::exception& e) {
                output_error = e.what();
                sc_core::sc_stop();
            }
            output_write_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
        };
        char name[64];
        std::optional<PowerModel> report_power;
        soc->cpu0.set_task([&](sw::BusIo& io) {
            TaskContext context{io, cfg, standard_task_config(cfg, frames.size(), width, height),
                                scale,
                                [&](const sw::FrameReport& r) {
                                    if (r.status == sw::FrameStatus::Ok)  // no features otherwise: report.json says what happened
                                        write_now([&] {
                                            std::snprintf(name, sizeof name, "/features/frame_%04d.csv", r.index);
                                            write_text_file(out.staging() + name, feature_csv(r.result.features, scale));
                                        });
                                    trace.capture_until(sc_core::sc_time_stamp().to_seconds());
                                    std::vector<BlockActivity> now = capture_activity(*soc);
                                    // report.json's model: the bus counts its initiators at the end of
                                    // elaboration, so `power` (made before it) costs its events otherwise.
                                    if (!report_power) report_power.emplace(cfg, *soc, tech);
                                    reports.emplace_back(r, report_power->event_pj(activity_diff(now, last)));
                                    last = std::move(now);
                                    if (reports.size() == 2) send_timeline();  // before frame 0's records are taken
                                    if (reports.size() >= 2)
                                        write_now([&] {
                                            const TraceBatch batch = timeline.take(reported_tick);
                                            chrome.add(batch, reports, soc->orb.cu.timelines());
                                            vcd.add(batch);
                                            trace.settle(reports, double(reported_tick) * timeline.tick_s());
                                            for (std::size_t i = report_frames.size(); i + 1 < reports.size(); ++i)
                                                report_frames.add(reports[i], i, soc->orb.cu.timelines(), cfg, *report_power, sc.frames);
                                        });
                                    reported_tick = sc_core::sc_time_stamp().value();
                                }};
            task(context);
            skipped = context.skipped_frames;
        });
        const auto t0 = std::chrono::steady_clock::now();
        try {
            sc_core::sc_start();
        } catch (const std::exception&) {
            if (soc->protocol_violations() == 0) throw;
            throw InputError("protocol violation (debug.protocol_check=on): " + soc->first_violation());
        }
        const double wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - output_write_s;
        const double end_s = sc_core::sc_time_stamp().to_seconds();
        trace.capture_until(end_s);
        if (!output_error.empty()) throw std::runtime_error(output_error);
        if (ProcessGuard::failed()) throw InputError("the simulation stopped: " + ProcessGuard::message());
        if (!soc->cpu0.finished()) throw std::runtime_error("the ARM task did not finish (simulation starved)");

        // gnuplot draws power.png on another core while the rest is written.
        if (!timeline_sent) send_timeline();
        const PowerTrace::Written power_windows =
            trace.finish(reports, end_s, out.staging() + "/power.csv", plots.file("power.bin"),
                         [&](double start_ms, double total_w, bool edge) { chrome.power(start_ms, total_w, edge); });
        plots.send(trace.gnuplot_script(power_windows.plot_points, "power.bin", "power.png"));
        const TraceBatch rest = timeline.take_all();
        if (timeline.late() || trace.late())
            throw std::runtime_error("trace.json, trace.vcd, power.csv: a record arrived after its time was written (they are "
                                     "written up to the frame reported before the last: the ARM task reported frames out of "
                                     "step with its work)");
        vcd.finish(rest, sc_core::sc_time_stamp().value());
        chrome.finish(rest, reports, soc->orb.cu.timelines());
        if (!report_power) report_power.emplace(cfg, *soc, tech);  // no frame reported
        for (std::size_t i = report_frames.size(); i < reports.size(); ++i)
            report_frames.add(reports[i], i, soc->orb.cu.timelines(), cfg, *report_power, sc.frames);
        RunFacts facts{sc, cfg, *soc, reports, tech, skipped, wall_s, soc->camera.decode_seconds(),
                       soc->camera.decode_wait_seconds(), output_write_s, faults.injected()};
        nlohmann::json report = run_report(facts);
        report["summary"]["peak_power_w"] = power_windows.peak_w;
        report_frames.write_report(out.staging() + "/report.json", report);
        write_text_file(out.staging() + "/trace.csv", frame_trace_csv(facts));
        plots.finish();  // throws gnuplot's failure
        plots.take("timeline.png", out.staging() + "/timeline.png");
        plots.take("power.png", out.staging() + "/power.png");
        const nlohmann::json& summary = report["summary"];
        out.commit();
        warn_if_timeout_too_short(program, reports, cfg);
        char sustained[160];
        std::snprintf(sustained, sizeof sustained, "%.1f FPS sustained at the camera%s", summary["sustained_fps"].get<double>(),
                      skipped ? (" (" + std::to_string(skipped) + " of " + std::to_string(reports.size() + std::size_t(skipped)) +
                                 " frames dropped: the accelerator was still busy)").c_str() : "");
        Verbosity::say(0, "%s: %zu frames%s, %.1f features/frame, latency %.3f ms, %.1f FPS (1/latency), %s, %.2f mJ/frame, %.2f W; "
                    "simulated in %.2f s (%.2f ms/frame) -> %s\n",
                    sc.path.c_str(), reports.size(), fault_summary(summary["faults"]).c_str(),
                    summary["features_per_frame"].get<double>(),
                    summary["latency_ms"].get<double>(), summary["throughput_fps"].get<double>(), sustained,
                    summary["energy_per_frame_mj"].get<double>(), summary["avg_power_w"].get<double>(), wall_s,
                    1000.0 * wall_s / double(reports.size()), outdir.c_str());
        return 0;
    } catch (const ParamError& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return kExitBadInput;
    } catch (const InputError& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return kExitBadInput;
    } catch (const std::exception& e) {
        std::cerr << program << ": " << e.what() << "\n";
        return 1;
    }
}

int run_platform(const RunOptions& o) { return run_scenario(o, standard_frame_task); }

}  // namespace orbvp
