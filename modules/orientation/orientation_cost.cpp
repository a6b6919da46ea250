#include "modules/orientation/orientation_cost.hpp"

#include <string>
#include <vector>

#include "modules/common/rtl/synth_fit.hpp"

namespace orbvp {

namespace {

// The form is quadratic in N and F because the pipelined unit is stages x widths: the square
// root has N + F + 1 stages of up to 2(N + F) bits, the dividers F + 1 stages of N + F + 2 bits.
// The iterative unit is widths alone (one step of each, its registers), which the same basis
// holds with small second-order terms.
std::vector<double> stages_by_widths(const std::array<int, 3>& p) {
    const double n = p[0], f = p[1];
    return {1, n, f, n * n, n * f, f * f};
}

// The folded unit's registers and steps are as wide as the root and quotient padded to whole
// clocks of 4 bits, which step with N and F rather than follow them smoothly.
std::vector<double> padded_widths(const std::array<int, 3>& p) {
    const int r = orientation_bits_per_clock(OrientationStyle::Folded);
    const double n = p[0], f = p[1];
    return {1, n, f, double(r * orientation_clocks_for(p[0] + p[1] + 1, r)),
            double(r * orientation_clocks_for(p[1] + 1, r))};
}

}  // namespace

const SynthFit& orientation_synth_fit(OrientationStyle style) {
    // The style's RTL (modules/orientation/rtl) as Yosys synthesized it, N = 4..21 at F = 14 and a
    // grid over F (synth_results*.csv).
    static const std::vector<SynthResult> pipelined = {
#include "modules/orientation/rtl/synth_results.inc"
    };
    static const std::vector<SynthResult> iterative = {
#include "modules/orientation/rtl/synth_results_iterative.inc"
    };
    static const std::vector<SynthResult> folded = {
#include "modules/orientation/rtl/synth_results_folded.inc"
    };
    static const SynthFit fits[] = {
        {pipelined, stages_by_widths}, {iterative, stages_by_widths}, {folded, padded_widths}};
    return fits[int(style)];
}

HardwareCost orientation_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "orientation";
    const int n = cfg.orb.orientation.word_length, f = cfg.orb.orientation.frac_bits;
    const OrientationStyle style = cfg.orientation.rtl_style;
    const SynthResult unit = orientation_synth_fit(style).at({n, f, 0});
    // The normalising shifters, the square root, the two dividers, the rounding and the delay
    // lines beside them: ALM logic and flip-flops, as Yosys counts them.
    LogicPart& logic = c.part("unit");
    logic.lut_functions = unit.aluts;
    logic.register_bits = unit.registers;
    static const char* const tables[] = {"synth_results.csv", "synth_results_iterative.csv",
                                         "synth_results_folded.csv"};
    logic.source =
        std::string("Yosys: modules/orientation/rtl/") + tables[int(style)] + ", least-squares quadratic in N and F";
    // The two (N+1)-bit squaring multipliers, the unit's DSP blocks (Yosys: one MISTRAL_MUL each).
    c.part("squares").multipliers = {{n + 1, n + 1}, {n + 1, n + 1}};
    // A feature passes every stage once (pipelined), or keeps the shared steps switching every
    // clock until the unit takes the next (iterative); its square root and divisions are part of it.
    const double clocks = style == OrientationStyle::Pipelined ? 1 : cfg.orientation.initiation_interval;
    c.events["features"] = {{{"unit", clocks}}, {}, {}};
    c.events["multiplies"] = {{{"squares", 0.5}}, {}, {}};  // two per feature
    c.events["divides"] = {{}, {}, {}};
    c.events["square_roots"] = {{}, {}, {}};
    return c;
}

}  // namespace orbvp
