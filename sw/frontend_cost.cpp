#include "sw/frame_task.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp::sw {

FrontendCost::FrontendCost() { params().set_defaults(*this); }

const ParamTable<FrontendCost>& FrontendCost::params() {
    static const auto table =
        ParamTable<FrontendCost>()
            .real("cpu.cycles_per_feature", &FrontendCost::cycles_per_feature, 150, 0, 1e6, "cycles",
                  "front-end CPU cycles per feature outside the matching: record decode, level-0 projection, "
                  "grid insertion, cross-check (about 40 instructions at 0.3 IPC of cache misses)")
            .real("cpu.cycles_per_distance", &FrontendCost::cycles_per_distance, 12, 0, 1e6, "cycles",
                  "CPU cycles per 256-bit Hamming distance with NEON (4 x VCNT + pairwise adds, loads, compare)");
    return table;
}

}  // namespace orbvp::sw
