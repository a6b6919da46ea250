#include "platform/soc/soc_config.hpp"

#include <cmath>
#include <cstdio>

namespace orbvp {
namespace {

bool power_of_two(std::uint64_t v) { return v > 0 && (v & (v - 1)) == 0; }

[[noreturn]] void inconsistent(const ParamSet& p, const std::string& key, const std::string& why) {
    const ParamSet::Spec& s = p.spec(key);
    throw ParamError(s.origin + ": parameter '" + key + "' = '" + s.value + "': " + why);
}

// What the ranges alone cannot catch: parameters that contradict each other.
void check_memory_system(const ParamSet& p, const SocConfig& c) {
    if (!power_of_two(c.ddr.banks)) inconsistent(p, key_of(&DdrTimingParams::banks), "expected a power of two");
    const std::uint64_t burst = 8 * c.ddr.width_bytes;
    const std::string& row = key_of(&DdrTimingParams::row_bytes);
    if (!power_of_two(c.ddr.row_bytes)) inconsistent(p, row, "expected a power of two");
    if (c.ddr.row_bytes < burst)
        inconsistent(p, row, "a row must hold one BL8 burst of ddr.width_bytes (" + std::to_string(burst) + " bytes)");
    const int beat = c.accel.bus_width_bytes, dma = c.accel.dma.burst_bytes;
    const std::string& dma_burst = key_of(&DmaParams::burst_bytes);
    if (dma % beat != 0)
        inconsistent(p, dma_burst, "expected a multiple of bus.width_bytes (" + std::to_string(beat) + ")");
    if (dma / beat > 256)
        inconsistent(p, dma_burst,
                     "an AXI burst has at most 256 beats of bus.width_bytes (" + std::to_string(256 * beat) +
                         " bytes)");
    if (int(c.traffic.burst_bytes) % beat != 0 || c.traffic.burst_bytes / unsigned(beat) > 256)
        inconsistent(p, key_of(&TrafficConfig::burst_bytes),
                     "expected a multiple of bus.width_bytes (" + std::to_string(beat) + ") of at most 256 beats");
    const std::string in_flight =
        "more than bus.max_outstanding (" + std::to_string(c.bus_max_outstanding) + ") in flight";
    if (c.accel.dma.outstanding > c.bus_max_outstanding) inconsistent(p, key_of(&DmaParams::outstanding), in_flight);
    if (int(c.traffic.outstanding) > c.bus_max_outstanding)
        inconsistent(p, key_of(&TrafficConfig::outstanding), in_flight);
    const std::string why = c.ddr.inconsistency();
    if (!why.empty()) throw ParamError("DDR parameters: " + why);
}

// The design alternatives (input.path, schedule.levels, output.path) against the rest.
void check_alternatives(const ParamSet& p, const SocConfig& c) {
    const AccelConfig& a = c.accel;
    const std::string &input = key_of(&DataPaths::input_path), &output = key_of(&DataPaths::output_path),
                      &schedule = key_of(&LevelSchedule::levels);
    if (c.software_orb()) {
        if (a.paths.camera_stream())
            inconsistent(p, input,
                         "camera_stream feeds the accelerator's Input Buffer; with extractor.engine=arm "
                         "the ARM reads the frame from DDR (use input.path=ddr)");
        if (a.paths.output_l2())
            inconsistent(p, output,
                         "l2 is where the accelerator's DMA writes its records; with "
                         "extractor.engine=arm there are none (use output.path=ddr)");
        if (a.schedule.overlapped() || a.schedule.streamed())
            inconsistent(p, schedule,
                         std::string(a.schedule.overlapped() ? "overlapped" : "streamed") +
                             " schedules the accelerator's commands; with "
                             "extractor.engine=arm it runs none (use sequential)");
        if (a.paths.ddr_stream())
            inconsistent(p, input,
                         "ddr_stream feeds the accelerator's Input Buffer; with extractor.engine=arm "
                         "the ARM reads the frame from DDR (use input.path=ddr)");
    }
    // Without RAM1 every level must come through DDR, and a level goes through DDR only when
    // nothing holds it on chip: the two choices come together.
    if (a.schedule.streamed() && !a.paths.ddr_stream())
        inconsistent(p, schedule, "streamed takes every level from DDR, with no RAM1: it needs input.path=ddr_stream");
    if (a.paths.ddr_stream() && !a.schedule.streamed())
        inconsistent(p, input, "ddr_stream has no RAM1 to hold a level for RESIZE: it needs schedule.levels=streamed");
    if (a.schedule.streamed() && c.sw.driver_per_level)
        inconsistent(p, key_of(&sw::SoftwareConfig::driver_per_level),
                     "per_level starts each level with RESIZE k, which streamed runs only beside EXTRACT k-1, "
                     "from its stream (use driver.mode=command_list)");
    if (a.schedule.overlapped() && a.orb.pyramid_levels < 2)
        inconsistent(p, schedule, "overlapped runs RESIZE k+1 beside EXTRACT k: it needs pyramid.levels >= 2");
    const std::uint64_t out_bytes = std::uint64_t(c.output_capacity()) * 48;
    if (a.paths.output_l2() && out_bytes > c.l2.size_bytes())
        inconsistent(p, output,
                     "l2 needs the output buffer (pyramid.levels x features.max_per_level x 48 bytes = " +
                         std::to_string(out_bytes >> 10) + " KB) to fit in l2.size_kb (" +
                         std::to_string(c.l2.size_kb) + " KB)");
    if (a.paths.camera_stream() && c.fault.camera_overrun_frame >= 0)
        inconsistent(p, key_of(&FaultConfig::camera_overrun_frame),
                     "a camera overrun rewrites a DDR frame buffer; with "
                     "input.path=camera_stream the camera writes none");
    if (a.paths.output_l2() && c.l2.line_bytes % 8 != 0)
        inconsistent(p, key_of(&L2Params::line_bytes), "expected a multiple of the ACP's 8-byte beat");
    if (a.paths.camera_stream() && c.camera_fps * (a.frame_max_height + c.camera_vblank_lines) * a.frame_max_width >
                                       a.bus_clock_hz * a.bus_width_bytes)
        inconsistent(p, key_of(&SocConfig::camera_fps),
                     "the camera's pixel rate at this rate exceeds what the bus carries "
                     "(bus.clock_hz x bus.width_bytes): the stream would overrun the "
                     "Input Buffer");
}

}  // namespace

const ParamTable<SocConfig>& SocConfig::params() {
    // The memory system runs on its own clocks: the bus at bus.clock_hz (declared beside the
    // accelerator's bus width, which its DMA meets), the DDR in nanoseconds.
    static const auto table =
        ParamTable<SocConfig>()
            .nest(&SocConfig::accel, AccelConfig::params())
            .integer("ddr.size_mb", &SocConfig::ddr_size_mb, 64, 4, 2048, "MB",
                     "DDR the SoC maps at 0x80000000 (frames, features)")
            .integer("bus.max_outstanding", &SocConfig::bus_max_outstanding, 8, 1, 256, "transactions",
                     "transactions one initiator may have in flight through the interconnect (assumption; AXI "
                     "interconnects are configured with 2-32)")
            .range(8, 32, "assumption: 2-32 as configured, from 8 so that dma.outstanding's range fits")
            .nest(&SocConfig::ddr, DdrTimingParams::params())
            .nest(&SocConfig::traffic, TrafficConfig::params())
            .choice("debug.protocol_check", &SocConfig::debug_protocol_check, {{"off", false}, {"on", true}},
                    "on: a base-protocol checker on every bus link; a violation stops the run naming the rule and "
                    "the link (exit 2)")
            .choice("debug.dmi", &SocConfig::debug_dmi, {{"on", true}, {"off", false}},
                    "loosely timed: the blocks reach their on-chip memories through DMI pointers, with the same "
                    "cycles, "
                    "port conflicts and counters as transactions (faster); off: every access a transaction. "
                    "Approximately timed always uses transactions")
            .real("camera.fps", &SocConfig::camera_fps, 30, 0.1, 1000, "frames/s",
                  "rate at which the camera delivers the scenario's frames (TUM: 30 Hz)")
            .integer("camera.vblank_lines", &SocConfig::camera_vblank_lines, 45, 0, 10000, "lines",
                     "input.path=camera_stream: line periods of vertical blanking per frame, so lines come at "
                     "camera.fps x "
                     "(height + this) a second (assumption: 45, the CEA-861 / VESA 640x480 timing's 525 lines per "
                     "frame)")
            .range(10, 100, "assumption: sensors' blanking differs from VESA's 45 either way")
            .nest(&SocConfig::l2, L2Params::params())
            .choice("timing.style", &SocConfig::timing_style,
                    {{"lt", TimingStyle::LooselyTimed}, {"at", TimingStyle::ApproximatelyTimed}},
                    "lt: loosely timed, temporal decoupling (fast); at: approximately timed bus arbitration")
            .real("timing.quantum_ns", &SocConfig::timing_quantum_ns, 1000, 1, 1e9, "ns",
                  "global quantum of the temporally decoupled initiators")
            .file("power.technology", &SocConfig::power_technology, "",
                  "technology file (device, memory, DSP, DDR, I/O and CPU coefficients, each with its source); empty = "
                  "the bundled scenarios/tech/stratix_v.yaml")
            .choice("power.clock_gating", &SocConfig::power_clock_gating,
                    {{"none", ClockGating::None}, {"idle", ClockGating::Idle}},
                    "none: the accelerator's clock tree runs all the time (no gating in the paper's design); idle: its "
                    "clock is gated while no frame is being processed")
            .real("power.window_us", &SocConfig::power_window_us, 100, 1, 1e6, "us",
                  "time window of power.csv (and power.png) in microseconds of simulated time")
            .choice("extractor.engine", &SocConfig::extractor_engine,
                    {{"accelerator", ExtractorEngine::Accelerator}, {"arm", ExtractorEngine::Arm}},
                    "who extracts ORB: the accelerator, or cpu0 in software (the paper's Table II baselines: the "
                    "reference model's features, the sw_orb.* cost model's time, the core's power; with "
                    "cpu.model=iss the reference model's kernels as ARM machine code, timed by their instructions)")
            .nest(&SocConfig::sw, sw::SoftwareConfig::params())
            .nest(&SocConfig::fault, FaultConfig::params());
    return table;
}

void SocConfig::declare(ParamSet& p) { params().declare(p); }

SocConfig SocConfig::from(const ParamSet& p) {
    SocConfig c;
    params().read(p, c);
    c.accel.complete(p);
    check_memory_system(p, c);
    c.accel.dmi = c.debug_dmi && c.timing_style == TimingStyle::LooselyTimed;
    c.technology_origin = p.spec(key_of(&SocConfig::power_technology)).origin;
    check_alternatives(p, c);
    c.traffic.region_base = c.traffic_buffer();
    const std::uint64_t needed =
        c.accel.paths.ddr_stream()
            ? c.level_store() + c.accel.level_store_bytes() - c.ddr_base
            : c.traffic_buffer() - c.ddr_base + (c.traffic.bytes_per_s > 0 ? c.traffic.region_bytes() : 0);
    if (needed > c.ddr_bytes())
        throw p.invalid(key_of(&SocConfig::ddr_size_mb),
                        "at least " + std::to_string((needed >> 20) + 1) +
                            " MB: two frame buffers, the output buffer, the "
                            "background traffic region" +
                            (c.accel.paths.ddr_stream() ? " and the streamed levels" : ""));
    return c;
}

void SocConfig::check_frame_time(int width, int height) const {
    if (software_orb()) return;
    // A lower bound: level 0 alone streams through the accelerator row by row.
    const double seconds = double(height) * accel.streaming_row_cycles(width) / accel.clock_hz;
    if (seconds <= sw.driver_irq_timeout_s()) return;
    char b[320];
    std::snprintf(b, sizeof b,
                  "driver.irq_timeout_ms = %g: a frame of %dx%d takes at least %.1f ms on the accelerator (its level 0 "
                  "at "
                  "pipeline.pixels_per_clock %g, clock.hz %.0f), so every frame would time out; raise "
                  "driver.irq_timeout_ms (5x the frame, as its default is: %.0f)",
                  sw.driver_irq_timeout_ms, width, height, seconds * 1e3, accel.pipeline_pixels_per_clock,
                  accel.clock_hz, std::ceil(5 * seconds * 1e3));
    throw ParamError(b);
}

}  // namespace orbvp
