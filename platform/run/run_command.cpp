// `orbvp run SCENARIO [-o OUTDIR] [--set key=value ...]`: the virtual platform on a scenario's
// frames, with the standard ARM task or any other (run_scenario). Writes
// OUTDIR/features/frame_NNNN.csv, OUTDIR/report.json and OUTDIR/trace.csv, all or nothing.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>

#include "modules/feature_extractor/orb_extractor.hpp"
#include "platform/config/scenario.hpp"
#include "platform/host/input_error.hpp"
#include "platform/host/progress_bar.hpp"
#include "platform/host/verbosity.hpp"
#include "platform/output/atomic_output.hpp"
#include "platform/report/run_report.hpp"
#include "platform/run/firmware_task.hpp"
#include "platform/run/run_command.hpp"
#include "platform/run/run_outputs.hpp"
#include "platform/run/uncertainty_sibling.hpp"
#include "platform/soc/fault_injector.hpp"
#include "platform/soc/soc.hpp"
#include "tlm/process_guard.hpp"
#include "tlm/sanitizer_main_stack.hpp"

namespace orbvp {
namespace fs = std::filesystem;

namespace {

// " (2 faults: 1 error, 1 timeout; recovered)" for the summary line, "" without faults.
std::string fault_summary(const nlohmann::json& faults) {
    const int n = faults["frames"].get<int>();
    if (n == 0) return "";
    std::string parts;
    for (const char* kind : {"error", "timeout", "dropped"})
        if (const int k = faults[kind].get<int>())
            parts += (parts.empty() ? "" : ", ") + std::to_string(k) + " " + kind;
    return " (" + std::to_string(n) + (n == 1 ? " fault: " : " faults: ") + parts + "; the driver reset and went on)";
}

// A timeout on a frame that was still running is no lost interrupt: the timeout is too short.
void warn_if_timeout_too_short(const std::string& program, const std::vector<RecordedFrame>& reports,
                               const SocConfig& cfg) {
    if (Verbosity::quiet()) return;
    for (const auto& r : reports)
        if (r.status == sw::FrameStatus::Timeout && (r.result.status & reg::STATUS_BUSY)) {
            std::fprintf(stderr,
                         "%s: warning: frame %d timed out while the accelerator was still BUSY: "
                         "driver.irq_timeout_ms (%g) is shorter than the frame takes; raise it\n",
                         program.c_str(), r.index, cfg.sw.driver_irq_timeout_ms);
            return;
        }
}

}  // namespace

int run_scenario(const RunOptions& o, const ArmTask& task, const std::string& program) {
    std::string outdir;
    try {
        Scenario sc = load_scenario(o.scenario, o.sets, &SocConfig::declare, o.params);
        const SocConfig cfg = SocConfig::from(sc.params);
        const OutputSet wanted = o.outputs.empty() ? OutputSet{} : OutputSet::parse(o.outputs, "--outputs");
        const Technology tech = load_technology(cfg);  // bad file or a clock above the device's: before simulating
        cfg.fault.check(sc.params, int(sc.frames.size()));
        check_firmware_run(sc.params, cfg);
        AtomicOutput out(o.outdir.empty() ? "out/" + sc.name : o.outdir, "orbvp run",
                         "report.json");  // checked before any work
        outdir = out.target();
        Verbosity::say(1, "%s: %zu frames, parameters checked, technology %s, output %s\n", sc.path.c_str(),
                       sc.frames.size(), tech.file().c_str(), outdir.c_str());
        FrameSequence frames(sc.frames, sc.resize_width, sc.resize_height,
                             o.frame_cache);  // headers checked now, pixels decoded when the camera needs them
        const int width = frames.width(), height = frames.height();
        if (width < kMinImageSide || height < kMinImageSide || width > cfg.accel.frame_max_width ||
            height > cfg.accel.frame_max_height)
            throw InputError(sc.frames.front() + ": " + std::to_string(width) + "x" + std::to_string(height) +
                             (sc.resize_width ? " (frames.resize)" : "") +
                             " does not fit the platform (frame.max_width x frame.max_height = " +
                             std::to_string(cfg.accel.frame_max_width) + "x" +
                             std::to_string(cfg.accel.frame_max_height) + ", at least 64x64)");
        try {
            check_frame_size(width, height, cfg.accel.orb);
            check_firmware_frame(cfg, width, height);
        } catch (const std::invalid_argument& e) {
            throw InputError(sc.frames.front() + ": " + e.what());
        }
        cfg.check_frame_time(width, height);
        const std::vector<double> scale = level_scales(cfg);
        auto soc = std::make_unique<Soc>("soc", cfg, frames);
        const FaultInjector faults(*soc, cfg.fault);
        const PowerModel power(cfg, *soc, tech);
        RunOutputs outputs(out.staging(), *soc, cfg, tech, power, sc.frames, scale, wanted);
        soc->orb.control_unit.on_command(
            [&](const sc_core::sc_time& a, const sc_core::sc_time& b) { outputs.on_command(a, b); });
        int skipped = 0;
        // On a terminal, a run longer than two seconds (ORBVP_PROGRESS_AFTER_S) shows how far it is.
        const char* after = std::getenv("ORBVP_PROGRESS_AFTER_S");
        ProgressBar progress(frames.size(), after && *after ? std::strtod(after, nullptr) : 2.0);
        soc->cpu0.set_task([&](sw::BusIo& io) {
            TaskContext context{io,
                                cfg,
                                standard_task_config(cfg, frames.size(), width, height),
                                scale,
                                [&](const sw::FrameReport& r) {
                                    outputs.on_frame(r);
                                    progress.draw(std::size_t(r.index) + 1, " frames");
                                },
                                0,
                                cfg.sw.cpu_iss ? out.staging() + "/console.log" : ""};
            task(context);
            skipped = context.skipped_frames;
        });
        const auto t0 = std::chrono::steady_clock::now();
        try {
            const SanitizerMainStack main_stack_after;
            sc_core::sc_start();
        } catch (const std::exception&) {
            if (soc->protocol_violations() == 0) throw;
            throw InputError("protocol violation (debug.protocol_check=on): " + soc->first_violation());
        }
        progress.finish();
        const double wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - outputs.write_seconds();
        outputs.end_of_simulation(sc_core::sc_time_stamp().to_seconds());
        if (ProcessGuard::failed()) throw InputError("the simulation stopped: " + ProcessGuard::message());
        if (!soc->cpu0.finished()) throw std::runtime_error("the ARM task did not finish (simulation starved)");
        const std::vector<RecordedFrame>& reports = outputs.reports();
        const RunFacts facts{sc,
                             cfg,
                             *soc,
                             reports,
                             tech,
                             skipped,
                             wall_s,
                             soc->camera.decode_seconds(),
                             soc->camera.decode_wait_seconds(),
                             outputs.write_seconds(),
                             faults.injected()};
        const nlohmann::json report = outputs.finish(facts);
        const nlohmann::json& summary = report["summary"];
        out.commit();
        warn_if_timeout_too_short(program, reports, cfg);
        char sustained[160];
        std::snprintf(
            sustained, sizeof sustained, "%.1f FPS sustained at the camera%s", summary["sustained_fps"].get<double>(),
            skipped ? (" (" + std::to_string(skipped) + " of " + std::to_string(reports.size() + std::size_t(skipped)) +
                       " frames dropped: the accelerator was still busy)")
                          .c_str()
                    : "");
        Verbosity::say(
            0,
            "%s: %zu frames%s, %.1f features/frame, latency %.3f ms, %.1f FPS (1/latency), %s, %.2f "
            "mJ/frame, %.2f W; "
            "simulated in %.2f s (%.2f ms/frame) -> %s%s\n",
            sc.path.c_str(), reports.size(), fault_summary(summary["faults"]).c_str(),
            summary["features_per_frame"].get<double>(), summary["latency_ms"].get<double>(),
            summary["throughput_fps"].get<double>(), sustained, summary["energy_per_frame_mj"].get<double>(),
            summary["avg_power_w"].get<double>(), wall_s, 1000.0 * wall_s / double(reports.size()), outdir.c_str(),
            Verbosity::level() >= 0 ? uncertainty_sibling_note(outdir, o.scenario, o.sets, o.params).c_str() : "");
        return 0;
    } catch (...) {
        return command_failed(program);
    }
}

int run_platform(const RunOptions& o) { return run_scenario(o, standard_frame_task); }

}  // namespace orbvp
