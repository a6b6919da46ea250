// Power and energy of the platform from the parts the blocks declare (modules/<block>/*_cost.*)
// and the technology file: per block, events x energy per event and its clocked logic
// (clock-tree energy per cycle x clock.hz); the device's static power (shared out to blocks
// by area); the DDR (energy per byte and per row activation, its background power) and the
// I/O; the processor's active and idle power. platform/ only sums what blocks declare.
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "platform/soc/soc.hpp"
#include "tlm/activity_counters.hpp"
#include "tlm/cost_model.hpp"
#include "tlm/technology.hpp"

namespace orbvp {

struct BlockActivity {
    std::string name;  // as in the report (block, memory, axi, ddr)
    ActivityCounters activity;
    std::uint64_t busy_cycles = 0;
};

std::vector<BlockActivity> capture_activity(const Soc& soc);
// later - earlier, block by block (the same blocks in the same order).
std::vector<BlockActivity> activity_diff(const std::vector<BlockActivity>& later,
                                         const std::vector<BlockActivity>& earlier);

// The technology file a value of power.technology names (empty: the bundled one).
std::string technology_path(const std::string& power_technology);
// The technology file a configuration uses.
std::string technology_path(const SocConfig& c);
// Loads it and checks the configuration against the device (clock.hz <= device.max_clock_hz):
// a ParamError before any simulation.
Technology load_technology(const SocConfig& c);

// What a frame's energy consists of, in joules.
struct EnergyBreakdown {
    double events = 0, clocked = 0, device_static = 0, ddr_background = 0, cpu = 0;
    double total() const { return events + clocked + device_static + ddr_background + cpu; }
    double accelerator() const { return events + clocked + device_static + ddr_background; }
    nlohmann::json to_json_mj() const;
};

class PowerModel {
public:
    PowerModel(const SocConfig& cfg, const Soc& soc, const Technology& tech);

    // Events x energy per event of one block's activity (pJ).
    double event_pj(const BlockActivity& b) const;
    double event_pj(const std::vector<BlockActivity>& blocks) const;
    // Clock-tree power of a block (W): its pJ per cycle x clock.hz; 0 for the bus and DDR.
    double clocked_w(const std::string& block) const;
    double clocked_w() const;  // the whole accelerator
    double static_w() const { return accelerator_ ? t_("device.static_w") : 0.0; }
    double static_share_w(const std::string& block) const;
    double ddr_background_w() const { return accelerator_ ? t_("ddr.background_w") : 0.0; }
    double cpu_active_w() const { return cpu_active_w_; }
    double cpu_idle_w() const { return cpu_idle_w_; }
    bool clock_gated_when_idle() const { return gated_; }

    // A frame that kept the accelerator busy `busy_s` and the processor `cpu_s`, over a period
    // of `period_s` (>= busy_s: the frame's latency at full rate, the camera period otherwise).
    EnergyBreakdown frame_energy(const std::vector<BlockActivity>& activity, double busy_s, double cpu_s,
                                 double period_s) const;
    // The same from the activity's event_pj (what a run keeps of each frame).
    EnergyBreakdown frame_energy(double events_pj, double busy_s, double cpu_s, double period_s) const;

    // {"blocks": {name: {aluts, registers, dsps, m20k_blocks, bram_bytes, m20k_bytes, parts, memories}},
    //  "total": {...}, "device": {...}}: the accelerator only (the bus and the DDR are the SoC's).
    nlohmann::json resources_json() const;
    const HardwareCost& cost(const std::string& block) const;

private:
    const Technology& t_;
    CostModel model_;
    std::vector<HardwareCost> costs_;  // the accelerator's blocks and memories, then axi, ddr
    std::size_t accelerator_count_ = 0;
    double clock_hz_;
    bool gated_;
    bool accelerator_;  // false when the ARM extracts ORB itself (extractor.engine = arm)
    double cpu_active_w_ = 0, cpu_idle_w_ = 0;
    // Each block's energy per event (pJ), in its counters' order, worked out on first use: the
    // cost model walks the event's parts and reads the technology by name, and power.csv asks
    // for every block's events after every command.
    struct EventEnergy {
        std::string event;
        double pj;
    };
    mutable std::map<std::string, std::vector<EventEnergy>, std::less<>> event_energy_;
};

}  // namespace orbvp
