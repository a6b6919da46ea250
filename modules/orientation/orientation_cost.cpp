#include "modules/orientation/orientation_cost.hpp"

#include <vector>

#include "modules/common/rtl/synth_fit.hpp"

namespace orbvp {

const SynthFit& orientation_synth_fit() {
    // The unit's RTL (modules/orientation/rtl) as Yosys synthesized it, N = 4..21 at F = 14 and
    // a grid over F (synth_results.csv). The form is quadratic in N and F because the unit is a
    // pipeline of stages x widths: the square root has N + F + 1 stages of up to 2(N + F) bits,
    // the dividers F + 1 stages of N + F + 2 bits.
    static const std::vector<SynthResult> rows = {
#include "modules/orientation/rtl/synth_results.inc"
    };
    static const SynthFit fit(rows, [](const std::array<int, 3>& p) {
        const double n = p[0], f = p[1];
        return std::vector<double>{1, n, f, n * n, n * f, f * f};
    });
    return fit;
}

HardwareCost orientation_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "orientation";
    const int n = cfg.orb.orientation.word_length, f = cfg.orb.orientation.frac_bits;
    const SynthResult unit = orientation_synth_fit().at({n, f, 0});
    // The normalising shifters, the square root, the two dividers, the rounding and the delay
    // lines beside them: ALM logic and flip-flops, as Yosys counts them.
    LogicPart& logic = c.part("unit");
    logic.lut_functions = unit.aluts;
    logic.register_bits = unit.registers;
    logic.source = "Yosys: modules/orientation/rtl/synth_results.csv, least-squares quadratic in N and F";
    // The two (N+1)-bit squaring multipliers, the unit's DSP blocks (Yosys: one MISTRAL_MUL each).
    c.part("squares").multipliers = {{n + 1, n + 1}, {n + 1, n + 1}};
    // Pipelined: a feature passes every stage once; its square root and divisions are part of it.
    c.events["features"] = {{{"unit", 1}}, {}, {}};
    c.events["multiplies"] = {{{"squares", 0.5}}, {}, {}};  // two per feature
    c.events["divides"] = {{}, {}, {}};
    c.events["square_roots"] = {{}, {}, {}};
    return c;
}

}  // namespace orbvp
