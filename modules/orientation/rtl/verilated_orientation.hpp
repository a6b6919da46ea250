// One Verilated orientation unit behind OrientationPins. V is the class Verilator generated for one
// parameter point; each instance owns its VerilatedContext, so units never share simulation time.
#pragma once
#include <verilated.h>

#include <type_traits>
#include <utility>

#include "modules/common/rtl/verilated_clock.hpp"
#include "modules/orientation/rtl/orientation_pins.hpp"

namespace orbvp {

template <class V, class = void>
struct has_in_ready : std::false_type {};
template <class V>
struct has_in_ready<V, std::void_t<decltype(std::declval<V&>().in_ready)>> : std::true_type {};

template <class V>
class VerilatedOrientation final : public OrientationPins {
public:
    explicit VerilatedOrientation(int frac_bits) : frac_bits_(frac_bits), model_(&context_, "orientation_unit") {
        model_.clk = 0;
        model_.rst = 0;
        model_.in_valid = 0;
        model_.eval();
    }
    ~VerilatedOrientation() override { model_.final(); }

    void drive(bool in_valid, std::int32_t m10, std::int32_t m01) override {
        constexpr std::uint32_t kMomentMask = (1u << kOrientationMomentBits) - 1;
        model_.in_valid = in_valid;
        model_.m10 = std::uint32_t(m10) & kMomentMask;
        model_.m01 = std::uint32_t(m01) & kMomentMask;
    }
    void clock() override { clock_period(model_); }
    void set_reset(bool asserted) override { model_.rst = asserted; }
    // The pipelined unit has no in_ready port: it takes a feature every clock.
    bool in_ready() const override {
        if constexpr (has_in_ready<V>::value) return model_.in_ready;
        return true;
    }
    bool out_valid() const override { return model_.out_valid; }
    SinCos result() const override { return {sign_extend(model_.sin_q), sign_extend(model_.cos_q)}; }

private:
    std::int32_t sign_extend(std::uint32_t v) const {
        const int bits = frac_bits_ + 2;  // the ports are signed [F+1:0]
        const std::uint32_t mask = (1u << bits) - 1;
        v &= mask;
        return (v >> (bits - 1)) ? std::int32_t(v) - std::int32_t(1u << bits) : std::int32_t(v);
    }
    int frac_bits_;
    VerilatedContext context_;
    V model_;
};

}  // namespace orbvp
