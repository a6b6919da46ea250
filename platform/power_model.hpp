// Energy of the platform from what its blocks did: for each block, events x energy per event
// (technology file) + busy cycles x its logic (ALUTs, registers from the resource model) x the
// energy per clocked cycle; plus static power x time. `capture_activity` reads every block's
// counters, so a frame's energy is the difference of two captures.
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/soc.hpp"
#include "tlm/activity_counters.hpp"
#include "tlm/energy_model.hpp"

namespace orbvp {

struct BlockActivity {
    std::string name;        // as in the report (block, memory, axi, ddr)
    std::string cost_block;  // its entry in the technology file
    ActivityCounters activity;
    std::uint64_t busy_cycles = 0;  // clocked logic; 0 for memories and the bus (costed per event)
};

std::vector<BlockActivity> capture_activity(const Soc& soc);
// later - earlier, block by block (the same blocks in the same order).
std::vector<BlockActivity> activity_diff(const std::vector<BlockActivity>& later,
                                         const std::vector<BlockActivity>& earlier);

class PowerModel {
public:
    // resources: resource_estimate()'s JSON, for the clocked logic of each block.
    PowerModel(const std::string& technology_file, nlohmann::json resources);
    double event_pj(const BlockActivity& b) const;
    double clocked_pj(const BlockActivity& b) const;
    double dynamic_pj(const std::vector<BlockActivity>& blocks) const;
    double static_w() const { return static_w_; }

private:
    EnergyModel events_;
    nlohmann::json resources_;
    double alut_pj_ = 0, register_pj_ = 0, static_w_ = 0;
};

}  // namespace orbvp
