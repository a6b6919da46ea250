// Resources and energy of a block from its declared structure (tlm/hw_cost.hpp) and the
// technology file's coefficients: ALUTs from adder bits, multiplexer trees and LUT functions;
// registers from register bits; DSP blocks from multiplier widths; M20K blocks from each
// logical RAM's best width/depth mode; energy per event from what the event switches; clocked
// energy per cycle from the registers, M20K and DSP blocks the clock tree reaches.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "tlm/hw_cost.hpp"
#include "tlm/technology.hpp"

namespace orbvp {

struct Resources {
    double aluts = 0, registers = 0, dsps = 0, m20k_blocks = 0;
    double bram_bytes = 0;  // data the logical RAMs hold
    double m20k_bytes = 0;  // capacity of the M20K blocks they occupy
    Resources& operator+=(const Resources& o);
    nlohmann::json to_json() const;
};

struct M20kMapping {
    int width_mode = 0;  // the chosen mode: width_mode bits x depth_mode words
    int depth_mode = 0;
    int blocks = 0;      // blocks of the logical RAM
    int per_access = 0;  // blocks one full-width access enables
};

class CostModel {
public:
    explicit CostModel(const Technology& t) : t_(t) {}
    const Technology& technology() const { return t_; }

    Resources resources(const LogicPart& p) const;
    Resources resources(const MemoryPart& m) const;
    Resources resources(const HardwareCost& c) const;
    M20kMapping m20k(const MemoryPart& m) const;
    // Energy of one occurrence of `event` in block `c`; throws for an event c does not declare.
    double event_pj(const HardwareCost& c, const std::string& event) const;
    // Clock-tree energy of one cycle of the block's clock.
    double clocked_pj_per_cycle(const HardwareCost& c) const;
    // The block's share of the device's static power: its area (ALUTs, M20K and DSP blocks in
    // ALUT equivalents) over the device's.
    double static_share_w(const Resources& r) const;

private:
    const Technology& t_;
};

}  // namespace orbvp
