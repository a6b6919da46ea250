#include "modules/orientation/orientation_params.hpp"

namespace orbvp {

const ParamTable<OrientationParams>& OrientationParams::params() {
    static const auto table =
        ParamTable<OrientationParams>()
            .integer("orientation.latency_cycles", &OrientationParams::latency_cycles, 0, 0, 1024, "cycles",
                     "latency of the orientation pipeline for one feature (one feature per cycle); 0 = its RTL's "
                     "depth, "
                     "N + 2F + 8: a stage per root bit (N+F+1) and per quotient bit (F+1), plus truncation (2), "
                     "multipliers, sum, dividends and output (44 at N = 8, F = 14)")
            .choice("orientation.impl", &OrientationParams::impl,
                    {{"model", BlockImpl::Model}, {"rtl", BlockImpl::Rtl}},
                    "orientation unit: model = the C++ kernel; rtl = its Verilog (modules/orientation/rtl) Verilated "
                    "and clocked cycle by cycle, bit-identical and slower");
    return table;
}

void OrientationParams::resolve(int word_length, int frac_bits) {
    if (latency_cycles == 0) latency_cycles = word_length + 2 * frac_bits + 8;
}

}  // namespace orbvp
