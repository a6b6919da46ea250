// The accelerator's micro-architecture: clock, bus, memories and the streaming pipeline the
// blocks share, every figure a named parameter; each block's own cost description lives in its
// folder (modules/<block>/<block>_timing.*). Timing is computed from these, never given.
#pragma once
#include <cmath>
#include <vector>

#include "modules/bus_interface/data_paths.hpp"
#include "modules/common/corner_entry.hpp"
#include "modules/control_unit/level_schedule.hpp"
#include "modules/descriptor/descriptor_timing.hpp"
#include "modules/feature_detection/feature_detection_timing.hpp"
#include "modules/feature_extractor/orb_config.hpp"
#include "modules/orientation/orientation_timing.hpp"
#include "tlm/config/param_set.hpp"

namespace orbvp {

struct AccelConfig {
    OrbConfig orb;                    // the data path (synthesis-time choices)
    double clock_hz = 203e6;
    int max_width = 640, max_height = 480;  // largest frame the RAMs are sized for
    int bus_bytes = 8;                // AXI data width
    double bus_clock_hz = 200e6;      // the AXI interconnect's own clock, which the DMA meets
    int dma_burst_bytes = 128;        // one AXI burst of the DMA
    int dma_outstanding = 4;          // DMA bursts in flight
    double pixels_per_clock = 1;      // resize, FAST and Gaussian stream this many pixels a cycle
    int row_overhead_cycles = 4;      // pipeline fill/drain per line of a streaming block
    bool orientation_rtl = false;  // orientation.impl = rtl: the Verilated unit computes
    bool fast_rtl = false;         // fast.impl = rtl: the Verilated FAST unit detects
    bool descriptor_rtl = false;   // descriptor.impl = rtl: the Verilated engine describes
    FeatureDetectionTiming detection;
    OrientationTiming orientation;
    DescriptorTiming descriptor;
    int output_record_bytes = 48;
    int output_buffer_records = 64;
    int ram_port_bytes = 8;
    int ram1_ports = 2;  // RAM1 ports the DMA, resize, LB1 and LB2 fills share
    DataPaths paths;        // input.path, output.path
    LevelSchedule schedule;  // schedule.levels
    // The blocks' on-chip memory accesses through DMI (debug.dmi = on, loosely timed only; the
    // platform's SocConfig decides): the same cycles and counters as their transactions.
    bool dmi = false;
    int lb3_half = 15;  // LB3 holds 2*lb3_half+1 smoothed lines: the rotated pattern's reach (31 lines)

    static void declare(ParamSet& p);  // also declares the OrbConfig keys
    static AccelConfig from(const ParamSet& p);

    double clock_period_s() const { return 1.0 / clock_hz; }
    // Internal memory layout. RAM1: every level, level k at ram1_offset(k). RAM3: one record per
    // corner (x, y, score, m10, m01). RAM2: sin, cos per corner. The Output Buffer: feature records.
    std::uint64_t ram1_offset(int level) const;
    std::vector<std::uint64_t> ram1_offsets;  // ram1_offset(0..levels), filled by from()
    std::uint64_t ram1_bytes() const { return ram1_offset(orb.levels); }
    static constexpr int kRam3EntryBytes = kCornerEntryBytes;
    static constexpr int kRam2EntryBytes = 8;
    int streaming_row_cycles(int width) const {
        return int(std::ceil(width / pixels_per_clock)) + row_overhead_cycles;
    }
};

}  // namespace orbvp
