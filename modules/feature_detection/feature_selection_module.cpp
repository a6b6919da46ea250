#include "modules/feature_detection/feature_selection_module.hpp"

#include "modules/common/corner_entry.hpp"
#include "modules/feature_detection/feature_selection_cost.hpp"
#include "modules/feature_detection/feature_selection_kernel.hpp"

namespace orbvp {

HardwareCost FeatureSelectionModule::cost() const { return feature_selection_cost(cfg_); }

FeatureSelectionModule::FeatureSelectionModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg), ram3("ram3"), ram2("ram2") {
    ev_reads_ = activity_.declare("entries_read");
    ev_steps_ = activity_.declare("resolve_steps");
    ev_moves_ = activity_.declare("entries_moved");
    stall_ram3_ = declare_stall("ram3_port");
}

void FeatureSelectionModule::execute(BlockCommand& c) {
    if (c.op == BlockOp::BeginLevel) {
        width_ = c.width;
        return;
    }
    if (c.op != BlockOp::SelectFeatures) {
        c.error = true;
        return;
    }
    FeatureSelector sel(cfg_.orb.selection, width_);
    std::uint8_t entry[kCornerEntryBytes];
    std::int32_t sincos[2];
    std::uint64_t mem = 0, work = 0;
    auto at = [&] { return period_ * double(mem > work ? mem : work); };
    auto read = [&](int i) {
        mem += access(ram3, tlm::TLM_READ_COMMAND, std::uint64_t(i) * AccelConfig::kRam3EntryBytes, entry, sizeof entry,
                      c, at());
        const CornerEntry e = decode_corner(entry);
        return SelectionCandidate{e.x, e.y, e.score};
    };
    for (int i = 0; i < c.count && !c.error; ++i) {  // pass 1: one entry a cycle
        sel.observe(read(i));
        ++work;
    }
    const int steps = sel.resolve();
    work += std::uint64_t(steps);
    int kept = 0;
    for (int i = 0; i < c.count && !c.error; ++i) {  // pass 2: the kept entries move down
        ++work;
        if (!sel.kept(i, read(i))) continue;
        if (kept != i) {
            mem += access(ram3, tlm::TLM_WRITE_COMMAND, std::uint64_t(kept) * AccelConfig::kRam3EntryBytes, entry,
                          sizeof entry, c, at());
            mem += access(ram2, tlm::TLM_READ_COMMAND, std::uint64_t(i) * AccelConfig::kRam2EntryBytes, sincos,
                          sizeof sincos, c, at());
            mem += access(ram2, tlm::TLM_WRITE_COMMAND, std::uint64_t(kept) * AccelConfig::kRam2EntryBytes, sincos,
                          sizeof sincos, c, at());
            activity_.add(ev_moves_);
        }
        ++kept;
    }
    activity_.add(ev_reads_, 2 * std::uint64_t(c.count));
    activity_.add(ev_steps_, std::uint64_t(steps));
    c.produced = kept;
    c.dropped = c.count - kept;
    c.cycles = bounded(work, mem, stall_ram3_);
    c.bound_by = c.cycles > work ? "ram3_port" : "feature_selection";
}

}  // namespace orbvp
