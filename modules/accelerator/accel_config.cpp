#include "modules/accelerator/accel_config.hpp"

#include "modules/control_unit/register_map.hpp"

#include <cmath>

#include "modules/descriptor/rtl/descriptor_rtl.hpp"
#include "modules/feature_detection/rtl/fast_rtl.hpp"
#include "modules/feature_detection/rtl/moments_rtl.hpp"
#include "modules/orientation/rtl/orientation_rtl.hpp"

namespace orbvp {

const ParamTable<AccelConfig>& AccelConfig::params() {
    static const auto table =
        ParamTable<AccelConfig>()
            .nest(&AccelConfig::orb, OrbConfig::params())
            .real("clock.hz", &AccelConfig::clock_hz, 203e6, 1e6, 1e9, "Hz",
                  "accelerator clock (paper: 203 MHz on Stratix V)")
            .integer("frame.max_width", &AccelConfig::frame_max_width, 640, 64, 8192, "px",
                     "widest frame the line buffers and RAM1 are sized for (paper: VGA)")
            .integer("frame.max_height", &AccelConfig::frame_max_height, 480, 64, 8192, "px",
                     "tallest frame RAM1 is sized for (paper: VGA)")
            .integer("bus.width_bytes", &AccelConfig::bus_width_bytes, 8, 4, 64, "bytes",
                     "AXI data width in bytes (paper silent; 64-bit is the Zynq/Stratix HPS norm)")
            .range(8, 8,
                   "not sampled: a width is a design choice (dma.burst_bytes is a multiple of it), not a tolerance")
            .real("bus.clock_hz", &AccelConfig::bus_clock_hz, 200e6, 1e6, 2e9, "Hz",
                  "AXI interconnect clock, independent of clock.hz (assumption: 200 MHz, a common FPGA-to-HPS / "
                  "Zynq HP port fabric clock)")
            .range(100e6, 250e6, "assumption: the FPGA fabric clocks HPS / HP port bridges are run at")
            .nest(&AccelConfig::dma, DmaParams::params())
            .real("pipeline.pixels_per_clock", &AccelConfig::pipeline_pixels_per_clock, 1, 0.01, 16, "px/cycle",
                  "pixels per cycle the streaming blocks (resize, FAST, Gaussian) consume: one, as a line-buffer "
                  "design "
                  "does; below 1 for a multi-cycle pipeline")
            .integer("pipeline.row_overhead_cycles", &AccelConfig::pipeline_row_overhead_cycles, 4, 0, 1000, "cycles",
                     "cycles per line to fill and drain a streaming pipeline")
            .range(2, 16, "assumption: the fill and drain of a 2- to 16-stage line pipeline")
            .nest(&AccelConfig::feature_detection, FeatureDetectionParams::params())
            .nest(&AccelConfig::orientation, OrientationParams::params())
            .nest(&AccelConfig::descriptor, DescriptorParams::params())
            .integer("output.buffer_records", &AccelConfig::output_buffer_records, 64, 1, 65536, "records",
                     "feature records the Output Buffer holds before the DMA drains it")
            .integer("ram.port_bytes", &AccelConfig::ram_port_bytes, 8, 1, 64, "bytes/cycle",
                     "bytes per cycle of one on-chip RAM port")
            .integer("ram1.ports", &AccelConfig::ram1_ports, 2, 1, 4, "",
                     "ports of RAM1 shared by the DMA's writes, the resize's reads and writes and the LB1 and LB2 "
                     "fills (an M20K is true dual-port); an access that finds every port taken waits")
            .nest(&AccelConfig::paths, DataPaths::params())
            .nest(&AccelConfig::schedule, LevelSchedule::params());
    return table;
}

void AccelConfig::declare(ParamSet& p) { params().declare(p); }

AccelConfig AccelConfig::from(const ParamSet& p) {
    AccelConfig c;
    params().read(p, c);
    c.complete(p);
    return c;
}

void AccelConfig::complete(const ParamSet& p) {
    orb.complete();
    if (orb.pyramid_levels > reg::kMaxLevelRegisters)  // FEATURES_Lk / DROPPED_Lk exist for 8 levels
        throw p.invalid(key_of(&OrbConfig::pyramid_levels), "at most " + std::to_string(reg::kMaxLevelRegisters) +
                                                                " on the platform (the accelerator's per-level "
                                                                "registers)");
    orientation.resolve(orb.orientation.word_length, orb.orientation.frac_bits);
    feature_detection.resolve(p);
    descriptor.resolve(p, frame_max_width, frame_max_height);
    // top_n and grid know their features only when detection has finished the level, after the
    // synchronized descriptor described its rows.
    if (!orb.selection.raster() && !descriptor.whole_image())
        throw p.invalid(key_of(&SelectionConfig::selection),
                        "raster with descriptor.buffering = synchronized (top_n and grid select after the level's "
                        "detection: set descriptor.buffering = whole_image)");
    if (orientation.rtl())
        OrientationRtl::require({orientation.rtl_style, orb.orientation.word_length, orb.orientation.frac_bits});
    if (feature_detection.fast_rtl()) FastRtl::require();
    if (feature_detection.moments_rtl()) MomentsRtl::require(feature_detection.moments_cycles_per_feature);
    // A loaded pattern that reaches beyond the 15-pixel disc needs a taller LB3/RB3.
    lb3_half = std::max(15, int(std::ceil(pattern_radius(orb.pattern))));
    if (descriptor.rtl() && orb.descriptor_rotation == RotationSense::RsBrief)
        throw p.invalid(key_of(&DescriptorParams::impl),
                        "model with descriptor.rotation = rs_brief (the Verilog engine is steered BRIEF's)");
    if (descriptor.rtl()) DescriptorRtl::require(descriptor.tests_per_cycle, orb.orientation.frac_bits, lb3_half);
    ram1_offsets.clear();  // ram1_offset() computes them while it is empty
    for (int k = 0; k <= orb.pyramid_levels; ++k) ram1_offsets.push_back(ram1_offset(k));
}

std::uint64_t AccelConfig::ram1_offset(int level) const {
    if (std::size_t(level) < ram1_offsets.size()) return ram1_offsets[std::size_t(level)];
    const auto sizes = pyramid_sizes(frame_max_width, frame_max_height, orb.pyramid_levels, orb.pyramid_scale);
    std::uint64_t off = 0;
    for (int k = 0; k < level; ++k) off += std::uint64_t(sizes[k].width) * sizes[k].height;
    return off;
}

}  // namespace orbvp
