// The orientation unit's parameters: a pipeline (sqrt + 2 dividers) that takes a new feature
// every cycle and answers `latency_cycles` later.
#pragma once
#include "modules/common/block_impl.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

struct OrientationParams {
    int latency_cycles;  // 0: the RTL's depth N + 2F + 8 (from() puts it in)
    BlockImpl impl;

    OrientationParams() { params().set_defaults(*this); }
    static const ParamTable<OrientationParams>& params();
    // Puts the RTL's depth in for a latency of 0.
    void resolve(int word_length, int frac_bits);
    bool rtl() const { return impl == BlockImpl::Rtl; }
};

}  // namespace orbvp
