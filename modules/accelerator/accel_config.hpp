// The accelerator's micro-architecture: clock, bus, memories and the streaming pipeline the
// blocks share, every figure a named parameter; each block's own cost description lives in its
// folder (modules/<block>/<block>_params.*). Timing is computed from these, never given.
#pragma once
#include <cmath>
#include <vector>

#include "modules/dma/data_paths.hpp"
#include "modules/dma/dma_params.hpp"
#include "modules/common/corner_entry.hpp"
#include "modules/control_unit/level_schedule.hpp"
#include "modules/descriptor/descriptor_params.hpp"
#include "modules/feature_detection/feature_detection_params.hpp"
#include "modules/feature_extractor/orb_config.hpp"
#include "modules/orientation/orientation_params.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

// The fields follow their keys (bus.width_bytes: bus_width_bytes); their defaults, ranges and
// reasons are the lines of params() and of the tables it nests.
struct AccelConfig {
    OrbConfig orb;  // the data path (synthesis-time choices)
    double clock_hz;
    int frame_max_width, frame_max_height;  // largest frame the RAMs are sized for
    int bus_width_bytes;                    // AXI data width
    double bus_clock_hz;                    // the AXI interconnect's own clock, which the DMA meets
    DmaParams dma;
    double pipeline_pixels_per_clock;  // resize, FAST and Gaussian stream this many pixels a cycle
    int pipeline_row_overhead_cycles;  // pipeline fill/drain per line of a streaming block
    FeatureDetectionParams feature_detection;
    OrientationParams orientation;
    DescriptorParams descriptor;
    int output_buffer_records;
    int ram_port_bytes;
    int ram1_ports;  // RAM1 ports the DMA, resize, LB1 and LB2 fills share
    DataPaths paths;
    LevelSchedule schedule;
    // The blocks' on-chip memory accesses through DMI (debug.dmi = on, loosely timed only; the
    // platform's SocConfig decides): the same cycles and counters as their transactions.
    bool dmi = false;
    int lb3_half = 15;  // LB3 holds 2*lb3_half+1 smoothed lines: the rotated pattern's reach (31 lines)

    AccelConfig() { params().set_defaults(*this); }
    static const ParamTable<AccelConfig>& params();
    static void declare(ParamSet& p);  // also declares the OrbConfig keys
    static AccelConfig from(const ParamSet& p);
    // What from() does after reading the keys (also when SocConfig read them): the model's
    // pattern, the checks against the hardware, the values derived from others.
    void complete(const ParamSet& p);

    double clock_period_s() const { return 1.0 / clock_hz; }
    // Internal memory layout. RAM1: every level, level k at ram1_offset(k). RAM3: one record per
    // corner (x, y, score, m10, m01). RAM2: sin, cos per corner. The Output Buffer: feature records.
    std::uint64_t ram1_offset(int level) const;
    std::vector<std::uint64_t> ram1_offsets;  // ram1_offset(0..levels), filled by from()
    std::uint64_t ram1_bytes() const { return ram1_offset(orb.pyramid_levels); }
    // input.path = ddr_stream: level k >= 1 in DDR's level store, laid out as RAM1's levels from 1 on.
    std::uint64_t level_store_offset(int level) const { return ram1_offset(level) - ram1_offset(1); }
    std::uint64_t level_store_bytes() const { return ram1_bytes() - ram1_offset(1); }
    static constexpr int kRam3EntryBytes = kCornerEntryBytes;
    static constexpr int kRam2EntryBytes = 8;
    // What the blocks' level-line memory is called as a stall cause and a bound: RAM1's ports, or
    // with input.path = ddr_stream the stream's Input Buffer.
    const char* level_memory() const { return paths.ddr_stream() ? "input_buffer" : "ram1_port"; }
    int streaming_row_cycles(int width) const {
        return int(std::ceil(width / pipeline_pixels_per_clock)) + pipeline_row_overhead_cycles;
    }
};

}  // namespace orbvp
