#include "platform/soc/soc_config.hpp"

#include <cmath>
#include <cstdio>

namespace orbvp {
namespace {

bool power_of_two(long long v) { return v > 0 && (v & (v - 1)) == 0; }

[[noreturn]] void inconsistent(const ParamSet& p, const std::string& key, const std::string& why) {
    const ParamSet::Spec& s = p.spec(key);
    throw ParamError(s.origin + ": parameter '" + key + "' = '" + s.value + "': " + why);
}

// What the ranges alone cannot catch: parameters that contradict each other.
void check_memory_system(const ParamSet& p, const SocConfig& c) {
    if (!power_of_two(p.get_int("ddr.banks"))) inconsistent(p, "ddr.banks", "expected a power of two");
    const long long row = p.get_int("ddr.row_bytes");
    const long long burst = 8 * p.get_int("ddr.width_bytes");
    if (!power_of_two(row)) inconsistent(p, "ddr.row_bytes", "expected a power of two");
    if (row < burst)
        inconsistent(p, "ddr.row_bytes", "a row must hold one BL8 burst of ddr.width_bytes (" + std::to_string(burst) + " bytes)");
    const int beat = c.accel.bus_bytes, dma = c.accel.dma_burst_bytes;
    if (dma % beat != 0)
        inconsistent(p, "dma.burst_bytes", "expected a multiple of bus.width_bytes (" + std::to_string(beat) + ")");
    if (dma / beat > 256)
        inconsistent(p, "dma.burst_bytes", "an AXI burst has at most 256 beats of bus.width_bytes (" +
                                               std::to_string(256 * beat) + " bytes)");
    if (int(c.traffic.burst_bytes) % beat != 0 || c.traffic.burst_bytes / unsigned(beat) > 256)
        inconsistent(p, "traffic.burst_bytes",
                     "expected a multiple of bus.width_bytes (" + std::to_string(beat) + ") of at most 256 beats");
    if (c.accel.dma_outstanding > c.bus_max_outstanding)
        inconsistent(p, "dma.outstanding",
                     "more than bus.max_outstanding (" + std::to_string(c.bus_max_outstanding) + ") in flight");
    if (int(c.traffic.outstanding) > c.bus_max_outstanding)
        inconsistent(p, "traffic.outstanding",
                     "more than bus.max_outstanding (" + std::to_string(c.bus_max_outstanding) + ") in flight");
    const std::string why = c.ddr.inconsistency();
    if (!why.empty()) throw ParamError("DDR parameters: " + why);
}

// The design alternatives (input.path, schedule.levels, output.path) against the rest.
void check_alternatives(const ParamSet& p, const SocConfig& c) {
    const AccelConfig& a = c.accel;
    if (c.software_orb) {
        if (a.paths.camera_stream)
            inconsistent(p, "input.path", "camera_stream feeds the accelerator's Input Buffer; with extractor.engine=arm "
                                          "the ARM reads the frame from DDR (use input.path=ddr)");
        if (a.paths.output_l2)
            inconsistent(p, "output.path", "l2 is where the accelerator's DMA writes its records; with "
                                           "extractor.engine=arm there are none (use output.path=ddr)");
        if (a.schedule.overlapped)
            inconsistent(p, "schedule.levels", "overlapped schedules the accelerator's commands; with "
                                               "extractor.engine=arm it runs none (use sequential)");
    }
    if (a.schedule.overlapped && a.orb.levels < 2)
        inconsistent(p, "schedule.levels", "overlapped runs RESIZE k+1 beside EXTRACT k: it needs pyramid.levels >= 2");
    const std::uint64_t out_bytes = std::uint64_t(c.output_capacity()) * 48;
    if (a.paths.output_l2 && out_bytes > c.l2.size_bytes)
        inconsistent(p, "output.path", "l2 needs the output buffer (pyramid.levels x features.max_per_level x 48 bytes = " +
                                           std::to_string(out_bytes >> 10) + " KB) to fit in l2.size_kb (" +
                                           std::to_string(c.l2.size_bytes >> 10) + " KB)");
    if (a.paths.camera_stream && c.fault.camera_overrun_frame >= 0)
        inconsistent(p, "fault.camera_overrun_frame", "a camera overrun rewrites a DDR frame buffer; with "
                                                      "input.path=camera_stream the camera writes none");
    if (a.paths.output_l2 && c.l2.line_bytes % 8 != 0)
        inconsistent(p, "l2.line_bytes", "expected a multiple of the ACP's 8-byte beat");
    if (a.paths.camera_stream && c.camera_fps * (a.max_height + c.camera_vblank_lines) * a.max_width > a.bus_clock_hz * a.bus_bytes)
        inconsistent(p, "camera.fps", "the camera's pixel rate at this rate exceeds what the bus carries (bus.clock_hz x "
                                      "bus.width_bytes): the stream would overrun the Input Buffer");
}

}  // namespace

void SocConfig::declare(ParamSet& p) {
    AccelConfig::declare(p);
    p.declare_int("ddr.size_mb", 64, 4, 2048, "DDR the SoC maps at 0x80000000 (frames, features)");
    // The memory system runs on its own clocks: the bus at bus.clock_hz (declared beside the
    // accelerator's bus width, which its DMA meets), the DDR in nanoseconds.
    // DDR3-1600 11-11-11 (Micron MT41K256M16, speed grade -125: tCK 1.25 ns, CL = tRCD = tRP =
    // 11 tCK = 13.75 ns, CWL 8 tCK = 10 ns, 8 banks, 2 KB page per x16 chip).
    p.declare_int("bus.max_outstanding", 8, 1, 256,
                  "transactions one initiator may have in flight through the interconnect (assumption; AXI "
                  "interconnects are configured with 2-32)");
    p.declare_real("ddr.data_rate_mts", 1600, 100, 10000, "DDR transfers per second per pin, in millions (DDR3-1600)");
    p.declare_int("ddr.width_bytes", 4, 1, 64, "DDR data bus width: 32 bits, two x16 chips (the Zynq-7000 / Cyclone V HPS width)");
    p.declare_real("ddr.t_rcd_ns", 13.75, 0, 1000, "activate to read/write, tRCD (DDR3-1600 11-11-11: 11 x 1.25 ns)");
    p.declare_real("ddr.t_rp_ns", 13.75, 0, 1000, "precharge, tRP: closing an open row before another (11 x 1.25 ns)");
    p.declare_real("ddr.t_cl_ns", 13.75, 0, 1000, "read CAS latency CL (11 x 1.25 ns)");
    p.declare_real("ddr.t_cwl_ns", 10, 0, 1000, "write CAS latency CWL (8 x 1.25 ns at DDR3-1600)");
    p.declare_int("ddr.banks", 8, 1, 64, "DDR banks, each with one open row (DDR3: 8)");
    p.declare_int("ddr.row_bytes", 4096, 64, 1 << 20,
                  "bytes of one row across the rank (2 KB page per x16 chip x 2 chips); a power of two");
    p.declare_real("ddr.controller_ns", 20, 0, 1000,
                   "memory controller + PHY latency added to every access (assumption: a few controller clocks)");
    p.declare_real("traffic.bytes_per_s", 0, 0, 1e11,
                   "load a background bus master offers (the ARM's other tasks, a GPU, a second camera); 0 = none");
    p.declare_int("traffic.burst_bytes", 64, 4, 4096, "bytes per background burst (64: a cache line)");
    p.declare_real("traffic.write_fraction", 0.5, 0, 1, "share of the background bursts that are writes");
    p.declare_int("traffic.outstanding", 4, 1, 64, "background bursts in flight; at most bus.max_outstanding");
    p.declare_int("traffic.region_kb", 1024, 4, 1 << 20, "DDR the background master walks, after the feature records");
    p.declare_choice("debug.protocol_check", "off", {"off", "on"},
                     "on: a base-protocol checker on every bus link; a violation stops the run naming the rule and "
                     "the link (exit 2)");
    p.declare_choice("debug.dmi", "on", {"on", "off"},
                     "loosely timed: the blocks reach their on-chip memories through DMI pointers, with the same cycles, "
                     "port conflicts and counters as transactions (faster); off: every access a transaction. "
                     "Approximately timed always uses transactions");
    p.declare_real("camera.fps", 30, 0.1, 1000, "rate at which the camera delivers the scenario's frames (TUM: 30 Hz)");
    p.declare_int("camera.vblank_lines", 45, 0, 10000,
                  "input.path=camera_stream: line periods of vertical blanking per frame, so lines come at camera.fps x "
                  "(height + this) a second (assumption: 45, the CEA-861 / VESA 640x480 timing's 525 lines per frame)");
    L2Params::declare(p);
    p.declare_choice("timing.style", "lt", {"lt", "at"},
                     "lt: loosely timed, temporal decoupling (fast); at: approximately timed bus arbitration");
    p.declare_real("timing.quantum_ns", 1000, 1, 1e9, "global quantum of the temporally decoupled initiators");
    p.declare_real("slam.search_radius", 24, 1, 10000,
                   "front-end tracking window in level-0 pixels around a feature's previous position (ORB-SLAM's "
                   "motion-model search uses 15 px at level 0 for monocular; 24 leaves slack without a motion model)");
    p.declare_int("slam.max_distance", 64, 0, 256,
                  "largest Hamming distance of a tracked match (a quarter of the 256 bits, the usual ORB-SLAM bound is 50-100)");
    p.declare_choice("cpu.dmi", "on", {"on", "off"},
                     "the ARM reads feature records through a DMI pointer to DDR (fast; those reads are then not "
                     "in the DDR's activity counters) or through bus transactions");
    p.declare_real("cpu.clock_hz", 2.26e9, 1e6, 1e10, "ARM core clock (paper's baseline: Krait at 2.26 GHz)");
    p.declare_real("cpu.cycles_per_feature", 150, 0, 1e6,
                   "front-end CPU cycles per feature outside the matching: record decode, level-0 projection, "
                   "grid insertion, cross-check (about 40 instructions at 0.3 IPC of cache misses)");
    p.declare_real("cpu.cycles_per_distance", 12, 0, 1e6,
                   "CPU cycles per 256-bit Hamming distance with NEON (4 x VCNT + pairwise adds, loads, compare)");
    p.declare_text("power.technology", "", "technology file (device, memory, DSP, DDR, I/O and CPU coefficients, each with "
                                           "its source); empty = the bundled scenarios/tech/stratix_v.yaml");
    p.declare_choice("power.clock_gating", "none", {"none", "idle"},
                     "none: the accelerator's clock tree runs all the time (no gating in the paper's design); idle: its "
                     "clock is gated while no frame is being processed");
    p.declare_choice("extractor.engine", "accelerator", {"accelerator", "arm"},
                     "who extracts ORB: the accelerator, or cpu0 in software (the paper's Table II baselines: the "
                     "reference model's features, the sw_orb.* cost model's time, the core's power)");
    p.declare_real("cpu.ipc", 1.0, 0.01, 16,
                   "instructions per cycle cpu0 sustains on ORB in software (calibrated per core to Table II: "
                   "scenarios/calibration/fang2017_krait.yaml, fang2017_i5.yaml)");
    p.declare_real("sw_orb.pyramid_instructions_per_pixel", 3, 0, 1e4,
                   "bilinear resize per output pixel, SIMD as OpenCV's resize: 2 taps x 2 passes of vector "
                   "multiply-adds, 8-16 pixels a vector (~3 instructions a pixel with loads, stores, packing)");
    p.declare_real("sw_orb.fast_instructions_per_pixel", 4, 0, 1e4,
                   "FAST-9 per pixel with OpenCV's SIMD quick reject: 16 pixels a vector compare against the 4 "
                   "compass points, ~40 instructions per 16 pixels, plus the full test on the few candidates");
    p.declare_real("sw_orb.gaussian_instructions_per_pixel", 4, 0, 1e4,
                   "separable 7x7 Gaussian per pixel: 14 multiply-adds, 8 lanes a vector, with loads and packing");
    p.declare_real("sw_orb.moments_instructions_per_feature", 2200, 0, 1e7,
                   "m10, m01 over the 721-pixel disc, as OpenCV's ICAngle: load, add, multiply-add per pixel (3)");
    p.declare_real("sw_orb.orientation_instructions_per_feature", 100, 0, 1e7,
                   "atan2 and sin/cos of one angle (fastAtan2 + sincos, ~100 instructions)");
    p.declare_real("sw_orb.descriptor_instructions_per_feature", 5600, 0, 1e7,
                   "steered BRIEF: 512 pattern points rotated (~8 instructions each) and 256 tests (load, load, "
                   "compare, shift/or: ~6 each)");
    p.declare_real("power.window_us", 100, 1, 1e6, "time window of power.csv (and power.png) in microseconds of simulated time");
    FaultConfig::declare(p);
    p.declare_real("driver.irq_timeout_ms", 50, 0.01, 1e6,
                   "how long the driver waits for the completion interrupt before it reads STATUS and resets: 5x the "
                   "slowest bundled frame (fang2017, 10.5 ms) so a good frame never times out, under 2 camera periods "
                   "at 30 FPS so a lost interrupt costs one frame (assumption)");
    p.declare_choice("cpu.core", "krait", {"krait", "core_i5"},
                     "processor whose active/idle power (technology file cpu.*) the ARM-side software runs on");
}

SocConfig SocConfig::from(const ParamSet& p) {
    SocConfig c;
    c.accel = AccelConfig::from(p);
    c.ddr_bytes = std::uint64_t(p.get_int("ddr.size_mb")) << 20;
    c.bus_max_outstanding = int(p.get_int("bus.max_outstanding"));
    c.ddr.data_rate_mts = p.get_real("ddr.data_rate_mts");
    c.ddr.width_bytes = unsigned(p.get_int("ddr.width_bytes"));
    c.ddr.t_rcd_ns = p.get_real("ddr.t_rcd_ns");
    c.ddr.t_rp_ns = p.get_real("ddr.t_rp_ns");
    c.ddr.t_cl_ns = p.get_real("ddr.t_cl_ns");
    c.ddr.t_cwl_ns = p.get_real("ddr.t_cwl_ns");
    c.ddr.banks = unsigned(p.get_int("ddr.banks"));
    c.ddr.row_bytes = std::uint64_t(p.get_int("ddr.row_bytes"));
    c.ddr.controller_ns = p.get_real("ddr.controller_ns");
    c.traffic.bytes_per_s = p.get_real("traffic.bytes_per_s");
    c.traffic.burst_bytes = unsigned(p.get_int("traffic.burst_bytes"));
    c.traffic.write_fraction = p.get_real("traffic.write_fraction");
    c.traffic.outstanding = unsigned(p.get_int("traffic.outstanding"));
    c.traffic.region_bytes = std::uint64_t(p.get_int("traffic.region_kb")) << 10;
    c.protocol_check = p.get_text("debug.protocol_check") == "on";
    check_memory_system(p, c);
    c.camera_fps = p.get_real("camera.fps");
    c.camera_vblank_lines = int(p.get_int("camera.vblank_lines"));
    c.l2 = L2Params::from(p);
    c.timing = p.get_text("timing.style") == "at" ? TimingStyle::ApproximatelyTimed : TimingStyle::LooselyTimed;
    c.accel.dmi = p.get_text("debug.dmi") == "on" && c.timing == TimingStyle::LooselyTimed;
    c.quantum_ns = p.get_real("timing.quantum_ns");
    c.technology = p.get_text("power.technology");
    c.technology_origin = p.spec("power.technology").origin;
    c.clock_gating_idle = p.get_text("power.clock_gating") == "idle";
    c.cpu_core = p.get_text("cpu.core");
    c.power_window_us = p.get_real("power.window_us");
    c.software_orb = p.get_text("extractor.engine") == "arm";
    c.software_orb_cost = {p.get_real("sw_orb.pyramid_instructions_per_pixel"), p.get_real("sw_orb.fast_instructions_per_pixel"),
                           p.get_real("sw_orb.gaussian_instructions_per_pixel"), p.get_real("sw_orb.moments_instructions_per_feature"),
                           p.get_real("sw_orb.orientation_instructions_per_feature"),
                           p.get_real("sw_orb.descriptor_instructions_per_feature"), p.get_real("cpu.ipc")};
    c.slam_search_radius = p.get_real("slam.search_radius");
    c.slam_max_distance = int(p.get_int("slam.max_distance"));
    c.cpu_dmi = p.get_text("cpu.dmi") == "on";
    c.cpu_clock_hz = p.get_real("cpu.clock_hz");
    c.cpu_cycles_per_feature = p.get_real("cpu.cycles_per_feature");
    c.cpu_cycles_per_distance = p.get_real("cpu.cycles_per_distance");
    c.fault = FaultConfig::from(p);
    c.driver_irq_timeout_s = p.get_real("driver.irq_timeout_ms") * 1e-3;
    check_alternatives(p, c);
    c.traffic.region_base = c.traffic_buffer();
    const std::uint64_t needed = c.traffic_buffer() - c.ddr_base + (c.traffic.bytes_per_s > 0 ? c.traffic.region_bytes : 0);
    if (needed > c.ddr_bytes)
        throw p.invalid("ddr.size_mb", "at least " + std::to_string((needed >> 20) + 1) +
                                           " MB: two frame buffers, the output buffer and the background traffic region");
    return c;
}

void SocConfig::check_frame_time(int width, int height) const {
    if (software_orb) return;
    // A lower bound: level 0 alone streams through the accelerator row by row.
    const double seconds = double(height) * accel.streaming_row_cycles(width) / accel.clock_hz;
    if (seconds <= driver_irq_timeout_s) return;
    char b[320];
    std::snprintf(b, sizeof b,
                  "driver.irq_timeout_ms = %g: a frame of %dx%d takes at least %.1f ms on the accelerator (its level 0 at "
                  "pipeline.pixels_per_clock %g, clock.hz %.0f), so every frame would time out; raise "
                  "driver.irq_timeout_ms (5x the frame, as its default is: %.0f)",
                  driver_irq_timeout_s * 1e3, width, height, seconds * 1e3, accel.pixels_per_clock, accel.clock_hz,
                  std::ceil(5 * seconds * 1e3));
    throw ParamError(b);
}

}  // namespace orbvp
