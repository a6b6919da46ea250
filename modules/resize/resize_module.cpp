#include "modules/resize/resize_module.hpp"

#include <algorithm>

#include "modules/resize/resize_cost.hpp"
#include "modules/resize/resize_kernel.hpp"

namespace orbvp {

HardwareCost ResizeModule::cost() const { return resize_cost(cfg_); }

ResizeModule::ResizeModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg), ram1("ram1"), writeback("writeback") {
    ev_pixels_ = activity_.declare("pixels_out");
    ev_lines_read_ = activity_.declare("lines_read");
    stall_ram1_ = declare_stall(cfg.level_memory());
    if (cfg.paths.ddr_stream()) declare_stall("writeback_buffer");  // the DMA has not yet written a slot's line
}

void ResizeModule::execute(BlockCommand& c) {
    if (c.op != BlockOp::ResizeLevel || c.level < 1) {
        c.error = true;
        return;
    }
    const int k = c.level;
    const auto sizes = pyramid_sizes(c.width, c.height, k + 1, cfg_.orb.pyramid_scale);
    const LevelSize src = sizes[k - 1], dst = sizes[k];
    const BilinearResizer r(src.width, src.height, dst.width, dst.height, cfg_.orb.pyramid_rule,
                            cfg_.orb.pyramid_scale);
    const std::uint64_t src_base = cfg_.ram1_offset(k - 1), dst_base = cfg_.ram1_offset(k);
    const int first = c.count > 0 ? c.row : 0;
    const int end = c.count > 0 ? std::min(dst.height, c.row + c.count) : dst.height;
    if (first == 0)
        for (HeldLine& h : held_) h.line = -1, h.px.resize(src.width);
    std::vector<std::uint8_t> out(dst.width);
    for (int dy = first; dy < end; ++dy) {
        const ResizeTap& t = r.row_tap(dy);
        std::uint64_t mem = 0;
        // A line already held is not read again; a new one replaces the line no longer needed.
        auto get = [&](int line, int keep) -> const std::uint8_t* {
            for (auto& h : held_)
                if (h.line == line) return h.px.data();
            HeldLine& slot = held_[0].line == keep ? held_[1] : held_[0];
            mem += access(ram1, tlm::TLM_READ_COMMAND, src_base + std::uint64_t(line) * src.width, slot.px.data(),
                          unsigned(src.width), c, period_ * double(c.cycles + mem));
            activity_.add(ev_lines_read_);
            slot.line = line;
            return slot.px.data();
        };
        const std::uint8_t* r0 = get(t.index0, t.index1);
        const std::uint8_t* r1 = get(t.index1, t.index0);
        r.output_row(dy, r0, r1, out.data());
        const sc_core::sc_time out_at = period_ * double(c.cycles + mem);
        if (cfg_.paths.ddr_stream())
            mem += access(writeback, tlm::TLM_WRITE_COMMAND, cfg_.paths.writeback_address(dy, cfg_.frame_max_width),
                          out.data(), unsigned(dst.width), c, out_at);
        else
            mem += access(ram1, tlm::TLM_WRITE_COMMAND, dst_base + std::uint64_t(dy) * dst.width, out.data(),
                          unsigned(dst.width), c, out_at);
        activity_.add(ev_pixels_, std::uint64_t(dst.width));
        c.cycles += bounded(std::uint64_t(cfg_.streaming_row_cycles(dst.width)), mem, stall_ram1_);
    }
    c.bound_by = bound_name("resize", cfg_.level_memory());
    c.width = dst.width;
    c.height = dst.height;
}

}  // namespace orbvp
