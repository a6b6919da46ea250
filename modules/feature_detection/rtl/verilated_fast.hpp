// The Verilated FAST unit behind FastPins. V is the class Verilator generated; each instance
// owns its VerilatedContext, so units never share simulation time.
#pragma once
#include <verilated.h>

#include "modules/common/rtl/verilated_clock.hpp"
#include "modules/feature_detection/rtl/fast_pins.hpp"

namespace orbvp {

template <class V>
class VerilatedFast final : public FastPins {
public:
    VerilatedFast() : model_(&context_, "fast_unit") {
        model_.clk = 0;
        model_.rst = 0;
        model_.in_valid = 0;
        model_.eval();
    }
    ~VerilatedFast() override { model_.final(); }

    void configure(int width, int threshold, int border) override {
        model_.width = std::uint32_t(width);
        model_.threshold = std::uint32_t(threshold);
        model_.border = std::uint32_t(border);
    }
    void drive(const FastInputs& in) override {
        model_.in_valid = in.in_valid;
        model_.line_start = in.line_start;
        model_.score_en = in.score_en;
        model_.nms_en = in.nms_en;
        model_.column = in.column;
    }
    void clock() override { clock_period(model_); }
    void set_reset(bool asserted) override { model_.rst = asserted; }
    FastOutputs outputs() const override {
        return {bool(model_.out_valid),
                bool(model_.idle),
                int(model_.out_x),
                int(model_.out_score),
                std::uint32_t(model_.full_tests),
                std::uint32_t(model_.corners)};
    }

private:
    VerilatedContext context_;
    V model_;
};

}  // namespace orbvp
