#include "examples/custom_block/histogram_module.hpp"

#include <memory>

#include "examples/custom_block/histogram_cost.hpp"
#include "modules/accelerator/block_registry.hpp"
#include "modules/accelerator/orb_accelerator.hpp"
#include "modules/resize/resize_kernel.hpp"

namespace orbvp {
namespace {
// The registration: every OrbAccelerator of a program linking this file holds the block, its
// RAM1 socket on one of RAM1's ports (the accelerator's level memory).
[[maybe_unused]] const bool registered = register_block(
    {"histogram", "HISTOGRAM", HistogramModule::kOpcode, [](OrbAccelerator& orb, const AccelConfig& cfg) {
         auto block = std::make_unique<HistogramModule>("histogram", cfg);
         block->ram1.bind(orb.level_memory());
         return std::unique_ptr<AcceleratorBlock>(std::move(block));
     }});
}  // namespace

HistogramModule::HistogramModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg), ram1("ram1") {
    ev_pixels_ = activity_.declare("pixels");
    ev_lines_read_ = activity_.declare("lines_read");
    stall_ram1_ = declare_stall("ram1_port");
}

HardwareCost HistogramModule::cost() const { return histogram_cost(); }

HistogramModule::Bins HistogramModule::bins(int level) const {
    return std::size_t(level) < bins_.size() ? bins_[std::size_t(level)] : Bins{};
}

void HistogramModule::execute(BlockCommand& c) {
    if (c.op != BlockOp::Run) {
        c.error = true;
        return;
    }
    const LevelSize size = pyramid_sizes(c.width, c.height, c.level + 1, cfg_.orb.pyramid_scale)[std::size_t(c.level)];
    if (bins_.size() <= std::size_t(c.level)) bins_.resize(std::size_t(c.level) + 1);
    Bins& bins = bins_[std::size_t(c.level)];
    bins.fill(0);
    line_.resize(std::size_t(size.width));
    for (int y = 0; y < size.height; ++y) {
        const std::uint64_t mem =
            access(ram1, tlm::TLM_READ_COMMAND, cfg_.ram1_offset(c.level) + std::uint64_t(y) * size.width, line_.data(),
                   unsigned(size.width), c, period_ * double(c.cycles));
        for (const std::uint8_t px : line_) ++bins[px];
        activity_.add(ev_lines_read_);
        activity_.add(ev_pixels_, std::uint64_t(size.width));
        c.cycles += bounded(std::uint64_t(cfg_.streaming_row_cycles(size.width)), mem, stall_ram1_);
    }
    c.bound_by = bound_name("histogram", "ram1_port");
}

}  // namespace orbvp
