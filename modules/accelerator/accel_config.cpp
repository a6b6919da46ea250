#include "modules/accelerator/accel_config.hpp"

#include "modules/control_unit/register_map.hpp"

#include <cmath>

#include "modules/descriptor/rtl/descriptor_rtl.hpp"
#include "modules/feature_detection/rtl/fast_rtl.hpp"
#include "modules/orientation/rtl/orientation_rtl.hpp"

namespace orbvp {

void AccelConfig::declare(ParamSet& p) {
    OrbConfig::declare(p);
    p.declare_real("clock.hz", 203e6, 1e6, 1e9, "accelerator clock (paper: 203 MHz on Stratix V)");
    p.declare_int("frame.max_width", 640, 64, 8192, "widest frame the line buffers and RAM1 are sized for (paper: VGA)");
    p.declare_int("frame.max_height", 480, 64, 8192, "tallest frame RAM1 is sized for (paper: VGA)");
    p.declare_int("bus.width_bytes", 8, 4, 64, "AXI data width in bytes (paper silent; 64-bit is the Zynq/Stratix HPS norm)");
    p.declare_real("bus.clock_hz", 200e6, 1e6, 2e9,
                   "AXI interconnect clock, independent of clock.hz (assumption: 200 MHz, a common FPGA-to-HPS / "
                   "Zynq HP port fabric clock)");
    p.declare_int("dma.burst_bytes", 128, 8, 4096, "bytes per DMA burst: 16 beats of 64 bits, a common AXI burst");
    p.declare_int("dma.outstanding", 4, 1, 64,
                  "DMA bursts in flight (assumption; 1 serialises every burst's bus and DDR latency); at most "
                  "bus.max_outstanding");
    p.declare_real("pipeline.pixels_per_clock", 1, 0.01, 16,
                   "pixels per cycle the streaming blocks (resize, FAST, Gaussian) consume: one, as a line-buffer design "
                   "does; below 1 for a multi-cycle pipeline");
    p.declare_int("pipeline.row_overhead_cycles", 4, 0, 1000, "cycles per line to fill and drain a streaming pipeline");
    FeatureDetectionTiming::declare(p);
    OrientationTiming::declare(p);
    DescriptorTiming::declare(p);
    p.declare_choice("orientation.impl", "model", {"model", "rtl"},
                     "orientation unit: model = the C++ kernel; rtl = its Verilog (modules/orientation/rtl) Verilated "
                     "and clocked cycle by cycle, bit-identical and slower");
    p.declare_choice("fast.impl", "model", {"model", "rtl"},
                     "FAST segment test, score and NMS: model = the C++ kernel; rtl = its Verilog "
                     "(modules/feature_detection/rtl) Verilated and clocked a pixel a cycle, bit-identical and slower");
    p.declare_choice("descriptor.impl", "model", {"model", "rtl"},
                     "descriptor engine: model = the C++ kernel; rtl = its Verilog (modules/descriptor/rtl) Verilated "
                     "and clocked descriptor.tests_per_cycle tests a cycle, bit-identical and slower");
    p.declare_int("output.buffer_records", 64, 1, 65536, "feature records the Output Buffer holds before the DMA drains it");
    p.declare_int("ram.port_bytes", 8, 1, 64, "bytes per cycle of one on-chip RAM port");
    p.declare_int("ram1.ports", 2, 1, 4,
                  "ports of RAM1 shared by the DMA's writes, the resize's reads and writes and the LB1 and LB2 "
                  "fills (an M20K is true dual-port); an access that finds every port taken waits");
    DataPaths::declare(p);
    LevelSchedule::declare(p);
}

AccelConfig AccelConfig::from(const ParamSet& p) {
    AccelConfig c;
    c.orb = OrbConfig::from(p);
    if (c.orb.levels > reg::kMaxLevelRegisters)  // FEATURES_Lk / DROPPED_Lk exist for 8 levels
        throw p.invalid("pyramid.levels", "at most " + std::to_string(reg::kMaxLevelRegisters) +
                                              " on the platform (the accelerator's per-level registers)");
    c.clock_hz = p.get_real("clock.hz");
    c.max_width = int(p.get_int("frame.max_width"));
    c.max_height = int(p.get_int("frame.max_height"));
    c.bus_bytes = int(p.get_int("bus.width_bytes"));
    c.bus_clock_hz = p.get_real("bus.clock_hz");
    c.dma_burst_bytes = int(p.get_int("dma.burst_bytes"));
    c.dma_outstanding = int(p.get_int("dma.outstanding"));
    c.pixels_per_clock = p.get_real("pipeline.pixels_per_clock");
    c.row_overhead_cycles = int(p.get_int("pipeline.row_overhead_cycles"));
    c.detection = FeatureDetectionTiming::from(p);
    c.orientation = OrientationTiming::from(p);
    c.descriptor = DescriptorTiming::from(p);
    c.orientation_rtl = p.get_text("orientation.impl") == "rtl";
    if (c.orientation_rtl) OrientationRtl::require(c.orb.orientation.word_length, c.orb.orientation.frac_bits);
    c.fast_rtl = p.get_text("fast.impl") == "rtl";
    if (c.fast_rtl) FastRtl::require();
    c.descriptor_rtl = p.get_text("descriptor.impl") == "rtl";
    c.output_buffer_records = int(p.get_int("output.buffer_records"));
    c.ram_port_bytes = int(p.get_int("ram.port_bytes"));
    c.ram1_ports = int(p.get_int("ram1.ports"));
    c.paths = DataPaths::from(p);
    c.schedule = LevelSchedule::from(p);
    // A loaded pattern that reaches beyond the 15-pixel disc needs a taller LB3/RB3.
    c.lb3_half = std::max(15, int(std::ceil(pattern_radius(c.orb.pattern))));
    if (c.descriptor_rtl)
        DescriptorRtl::require(c.descriptor.tests_per_cycle, c.orb.orientation.frac_bits, c.lb3_half);
    for (int k = 0; k <= c.orb.levels; ++k) c.ram1_offsets.push_back(c.ram1_offset(k));
    return c;
}

std::uint64_t AccelConfig::ram1_offset(int level) const {
    if (std::size_t(level) < ram1_offsets.size()) return ram1_offsets[std::size_t(level)];
    const auto sizes = pyramid_sizes(max_width, max_height, orb.levels, orb.scale);
    std::uint64_t off = 0;
    for (int k = 0; k < level; ++k) off += std::uint64_t(sizes[k].width) * sizes[k].height;
    return off;
}

}  // namespace orbvp
