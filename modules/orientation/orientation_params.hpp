// The orientation unit's parameters: its RTL style (a pipeline taking a feature every cycle, or
// one shared square-root and divider step retiring 1 or 4 bits a clock), the latency a feature
// takes and the interval at which the unit takes the next.
#pragma once
#include "modules/common/block_impl.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp {

// modules/orientation/rtl: orientation_unit.v (Pipelined), orientation_iterative.v at R = 1
// (Iterative) and R = 4 (Folded) square-root and quotient bits a clock.
enum class OrientationStyle { Pipelined, Iterative, Folded };

// Square-root and quotient bits the style's shared step retires a clock (0: a stage per bit, pipelined).
int orientation_bits_per_clock(OrientationStyle style);
// Clocks of `per_clock` bits each that `bits` take: ceil(bits / per_clock).
int orientation_clocks_for(int bits, int per_clock);
// Clocks from a feature's moments to its sin/cos in the style's RTL, at word length N and F
// fraction bits: pipelined N + 2F + 8; iterative and folded 6 + ceil(K/R) + 2 ceil(Q/R) with
// K = N + F + 1 root bits and Q = F + 1 quotient bits.
int orientation_rtl_latency(OrientationStyle style, int word_length, int frac_bits);
// Clocks between two features the unit takes: 1 pipelined; the iterative units take the next
// feature in the clock that outputs the last, latency - 1.
int orientation_rtl_interval(OrientationStyle style, int word_length, int frac_bits);
const char* orientation_style_name(OrientationStyle style);

struct OrientationParams {
    int latency_cycles;           // 0: the style's RTL latency (resolve() puts it in)
    int initiation_interval = 1;  // not a parameter: the style's, from resolve()
    OrientationStyle rtl_style;
    BlockImpl impl;

    OrientationParams() { params().set_defaults(*this); }
    static const ParamTable<OrientationParams>& params();
    // Puts the RTL's latency in for a latency of 0, and the style's initiation interval.
    void resolve(int word_length, int frac_bits);
    bool rtl() const { return impl == BlockImpl::Rtl; }
};

}  // namespace orbvp
