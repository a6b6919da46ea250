#include "modules/orientation/orientation_params.hpp"

namespace orbvp {
int orientation_bits_per_clock(OrientationStyle style) {
    switch (style) {
    case OrientationStyle::Iterative: return 1;
    case OrientationStyle::Folded: return 4;
    default: return 0;
    }
}

int orientation_clocks_for(int bits, int per_clock) { return (bits + per_clock - 1) / per_clock; }

int orientation_rtl_latency(OrientationStyle style, int word_length, int frac_bits) {
    const int r = orientation_bits_per_clock(style);
    if (r == 0) return word_length + 2 * frac_bits + 8;
    return 6 + orientation_clocks_for(word_length + frac_bits + 1, r) + 2 * orientation_clocks_for(frac_bits + 1, r);
}

int orientation_rtl_interval(OrientationStyle style, int word_length, int frac_bits) {
    return orientation_bits_per_clock(style) == 0 ? 1 : orientation_rtl_latency(style, word_length, frac_bits) - 1;
}

const char* orientation_style_name(OrientationStyle style) {
    switch (style) {
    case OrientationStyle::Iterative: return "iterative";
    case OrientationStyle::Folded: return "folded";
    default: return "pipelined";
    }
}

const ParamTable<OrientationParams>& OrientationParams::params() {
    static const auto table =
        ParamTable<OrientationParams>()
            .integer("orientation.latency_cycles", &OrientationParams::latency_cycles, 0, 0, 1024, "cycles",
                     "latency of the orientation unit for one feature; 0 = its RTL's for orientation.rtl_style: "
                     "pipelined N + 2F + 8 (a stage per root bit N+F+1 and per quotient bit F+1, plus truncation "
                     "(2), multipliers, sum, dividends and output: 44 at N = 8, F = 14); iterative and folded "
                     "6 + ceil((N+F+1)/R) + 2 ceil((F+1)/R) (59 and 20 at N = 8, F = 14)")
            .choice("orientation.rtl_style", &OrientationParams::rtl_style,
                    {{orientation_style_name(OrientationStyle::Pipelined), OrientationStyle::Pipelined},
                     {orientation_style_name(OrientationStyle::Iterative), OrientationStyle::Iterative},
                     {orientation_style_name(OrientationStyle::Folded), OrientationStyle::Folded}},
                    "the orientation unit's structure, area for throughput (modules/orientation/rtl): pipelined = "
                    "a stage per root and quotient bit, a feature every clock; iterative = one square-root and one "
                    "divider step shared by sin and cos, R = 1 bit a clock, a feature every latency - 1 clocks; "
                    "folded = the same with R = 4 steps chained in a clock")
            .choice("orientation.impl", &OrientationParams::impl,
                    {{"model", BlockImpl::Model}, {"rtl", BlockImpl::Rtl}},
                    "orientation unit: model = the C++ kernel; rtl = its Verilog (modules/orientation/rtl) Verilated "
                    "and clocked cycle by cycle, bit-identical and slower");
    return table;
}

void OrientationParams::resolve(int word_length, int frac_bits) {
    if (latency_cycles == 0) latency_cycles = orientation_rtl_latency(rtl_style, word_length, frac_bits);
    initiation_interval = orientation_rtl_interval(rtl_style, word_length, frac_bits);
}

}  // namespace orbvp
