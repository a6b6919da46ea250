#include "modules/gaussian/gaussian_module.hpp"

#include "modules/gaussian/gaussian_cost.hpp"

namespace orbvp {

HardwareCost GaussianModule::cost() const { return gaussian_cost(cfg_); }

GaussianModule::GaussianModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg),
      ram1("ram1"),
      lb2("lb2"),
      lb3("lb3"),
      image_ram("image_ram"),
      filter_(cfg.orb.gaussian_kernel) {
    ev_pixels_ = activity_.declare("pixels");
    stall_ram1_ = declare_stall(cfg.level_memory());
    // The Control Unit's holds of the synchronized stages (see LevelExtraction).
    for (const char* cause : {"descriptor_hold", "detection", "output_buffer"}) declare_stall(cause);
    if (cfg.descriptor.decoupled()) declare_stall("descriptor_queue");  // the decoupled descriptor's queue is full
    // ddr_stream: a line still on its way (the DDR, the bus or the Input Buffer's write port
    // late; the last is the level-memory cause), or not yet fetched: the Input Buffer was full.
    if (cfg.paths.ddr_stream())
        for (const char* cause : {"ddr", "bus", "stream_buffer"}) declare_stall(cause);
}

void GaussianModule::execute(BlockCommand& c) {
    if (c.op == BlockOp::BeginLevel) {
        level_ = c.level;
        width_ = c.width;
        height_ = c.height;
        loaded_ = 0;
        if (!lb2.begin(width_) || (lb3.bound() && !lb3.begin(width_))) c.error = true;
        hsum_.assign(8 * std::size_t(width_), 0);
        line_.resize(width_);
        smoothed_.resize(width_);
    } else if (c.op == BlockOp::ShiftRow) {
        shift_row(c);
    } else {
        c.error = true;
    }
}

void GaussianModule::shift_row(BlockCommand& c) {
    const int y = c.row;
    std::uint64_t mem = 0;
    // Lines up to y+3 (the bottom border reflects lines already held) enter LB2; RB2 sees the
    // newest as the window's last line.
    while (loaded_ < height_ && loaded_ <= y + kGaussianRadius) {
        mem += access(ram1, tlm::TLM_READ_COMMAND, cfg_.ram1_offset(level_) + std::uint64_t(loaded_) * width_,
                      line_.data(), unsigned(width_), c, period_ * double(mem));
        const std::uint8_t* window = nullptr;
        if (!lb2.shift_in(loaded_, line_.data(), width_, local_from(period_ * double(mem))) ||
            !(window = lb2.window())) {
            c.error = true;
            return;
        }
        filter_.horizontal(window + std::size_t(kGaussianTaps - 1) * width_, width_,
                           &hsum_[std::size_t(loaded_ % 8) * width_]);
        ++loaded_;
    }
    const std::uint16_t* taps[kGaussianTaps];
    for (int j = 0; j < kGaussianTaps; ++j)
        taps[j] = &hsum_[std::size_t(GaussianFilter::source_line(y, j, height_) % 8) * width_];
    filter_.vertical(taps, width_, smoothed_.data());
    activity_.add(ev_pixels_, std::uint64_t(width_));
    const std::uint64_t compute = cfg_.streaming_row_cycles(width_);
    // The smoothed line streams out as it is produced (into LB3, or the whole-image RAM whose
    // port takes a line in fewer cycles than the filter makes it): no cycles beyond the filter's.
    const sc_core::sc_time at = period_ * double(compute);
    if (lb3.bound()) {
        if (!lb3.shift_in(y, smoothed_.data(), width_, local_from(at))) c.error = true;
    } else {
        access(image_ram, tlm::TLM_WRITE_COMMAND, std::uint64_t(y) * width_, smoothed_.data(), unsigned(width_), c, at);
    }
    c.cycles = bounded(compute, mem, stall_ram1_);
    c.bound_by = c.cycles > compute ? cfg_.level_memory() : "gaussian";
}

}  // namespace orbvp
