#include "modules/feature_detection/feature_selection_cost.hpp"

#include <cmath>

#include "modules/feature_detection/feature_selection_kernel.hpp"

namespace orbvp {
namespace {
int bits_for(double n) { return std::max(1, int(std::ceil(std::log2(n + 1)))); }
}  // namespace

HardwareCost feature_selection_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "feature_selection";
    const SelectionConfig& s = cfg.orb.selection;
    const int index_bits = bits_for(cfg.orb.features_max_per_level);  // a RAM3 slot or a count of them
    const int score_bits = bits_for(kScoreBins - 1);
    LogicPart& pass = c.part("compaction");  // read and write address counters, their compare, the FSM
    pass.adder_bits = 3.0 * index_bits;
    pass.register_bits = 2.0 * index_bits + 4;
    pass.lut_functions = 8;
    if (s.selection == FeatureSelection::TopN) {
        c.memories.push_back({"score_histogram", index_bits, std::uint64_t(kScoreBins)});
        LogicPart& h = c.part("histogram");
        // The bin's incrementer; the scan's running count, its compare with N, the threshold
        // score and the tie count; the pass-2 score compare.
        h.adder_bits = index_bits + index_bits + index_bits + index_bits + score_bits;
        h.register_bits = 3.0 * index_bits + score_bits;
        c.events["entries_read"] = {{{"compaction", 1}}, {}, {}};
        c.events["resolve_steps"] = {{{"histogram", 1}}, {{"score_histogram", 1}}, {}};
        c.events["entries_moved"] = {{{"compaction", 1}}, {}, {}};
        c.events["entries_read"].memories.push_back({"score_histogram", 0.5});  // pass 1 counts, pass 2 reads none
    } else if (s.selection == FeatureSelection::Grid) {
        const std::uint64_t cells = std::uint64_t((cfg.frame_max_width + s.grid_cell_px - 1) / s.grid_cell_px) *
                                    std::uint64_t((cfg.frame_max_height + s.grid_cell_px - 1) / s.grid_cell_px);
        const int slot_bits = index_bits + score_bits;
        c.memories.push_back({"cell_lists", s.grid_per_cell * slot_bits, cells});
        c.memories.push_back({"keep_flags", 1, std::uint64_t(cfg.orb.features_max_per_level)});
        LogicPart& g = c.part("cell_lists");
        // The cell's list is read whole: the weakest of per_cell slots (per_cell - 1 compares of
        // score and index), the newcomer's compare, the slot multiplexer on write back.
        g.adder_bits = double(s.grid_per_cell - 1) * slot_bits + score_bits;
        g.mux_bits = s.grid_per_cell > 1 ? double(slot_bits) : 0;
        g.mux_inputs = std::max(2, s.grid_per_cell);
        g.register_bits = double(s.grid_per_cell) * slot_bits;
        // The cell index: column x / cell and row y / cell (a shift for a power-of-two cell, else
        // a multiply by the 17-bit reciprocal), then row * cells per row + column.
        LogicPart& idx = c.part("cell_index");
        const int cell_bits = bits_for(double(cells));
        const int coord_bits =
            bits_for(cfg.frame_max_width > cfg.frame_max_height ? cfg.frame_max_width : cfg.frame_max_height);
        if (s.grid_cell_px & (s.grid_cell_px - 1)) idx.multipliers = {{coord_bits, 17}, {coord_bits, 17}};
        idx.multipliers.push_back({cell_bits, cell_bits});
        idx.adder_bits = cell_bits;
        idx.register_bits = 2.0 * cell_bits;
        c.events["entries_read"] = {{{"compaction", 1}, {"cell_index", 0.5}, {"cell_lists", 0.5}},
                                    {{"cell_lists", 1}, {"keep_flags", 0.5}},
                                    {}};
        c.events["resolve_steps"] = {{{"compaction", 1}}, {{"keep_flags", 1}}, {}};
        c.events["entries_moved"] = {{{"compaction", 1}}, {}, {}};
    }
    return c;
}

}  // namespace orbvp
