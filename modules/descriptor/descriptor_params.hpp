// The descriptor block's parameters: LB3/RB3 (2*half+1 smoothed lines) shift with LB2; the
// Control Unit holds both stages while the descriptor engines work on the features of the row at
// LB3's centre. `engines` descriptor units work in parallel on the features of one held row (or
// one batch); each test reads 2 of RB3's `rb3_read_ports`.
#pragma once
#include <cstdint>

#include "modules/common/block_impl.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

// synchronized: LB3 shifts with LB2 and the buffers hold per feature (section III.B);
// whole_image: the Gaussian smooths the whole level into an on-chip RAM of image_ram_bytes, then
// the descriptors are computed from it (the "straightforward design").
// decoupled: LB3 shifts with LB2 without holding; each feature of the row at LB3's centre goes
// into a queue of queue_depth with its patch (captured from LB3 into a patch buffer slot), and
// the engines work through the queue on their own; the stream waits only when the queue is full.
enum class DescriptorBuffering { Synchronized, WholeImage, Decoupled };

struct DescriptorParams {
    int tests_per_cycle;
    int latency_cycles;
    int engines;
    int rb3_read_ports;  // 0: as many as the engines' tests need
    DescriptorBuffering buffering;
    std::uint64_t image_ram_bytes;  // 0: the largest level (from() puts it in)
    int queue_depth;                // decoupled: features (and patches) the queue holds
    BlockImpl impl;

    DescriptorParams() { params().set_defaults(*this); }
    static const ParamTable<DescriptorParams>& params();
    // Throws ParamError (naming the key and where it was set) when the engines need more RB3
    // read ports than there are, or the whole-image RAM cannot hold the largest level.
    // Puts the largest level in for an image RAM of 0.
    void resolve(const ParamSet& p, int max_width, int max_height);

    bool whole_image() const { return buffering == DescriptorBuffering::WholeImage; }
    bool decoupled() const { return buffering == DescriptorBuffering::Decoupled; }
    bool rtl() const { return impl == BlockImpl::Rtl; }
    int read_ports() const { return rb3_read_ports ? rb3_read_ports : 2 * engines * tests_per_cycle; }
    // Cycles of one descriptor once its patch is in RB3: the hold of the synchronized buffers.
    int cycles_per_feature() const { return (256 + tests_per_cycle - 1) / tests_per_cycle + latency_cycles; }
};

}  // namespace orbvp
