// One Verilated moments unit behind MomentsPins. V is the class Verilator generated for one
// folding factor; each instance owns its VerilatedContext, so units never share simulation time.
#pragma once
#include <verilated.h>

#include <array>

#include "modules/common/rtl/verilated_clock.hpp"
#include "modules/feature_detection/rtl/moments_pins.hpp"

namespace orbvp {

template <class V>
class VerilatedMoments final : public MomentsPins {
public:
    VerilatedMoments() : model_(&context_, "moments_unit") {
        model_.clk = 0;
        model_.rst = 0;
        model_.in_valid = 0;
        model_.eval();
    }
    ~VerilatedMoments() override { model_.final(); }

    void load_window(const std::uint8_t* centre, int stride) override {
        // Pixel (u, v) is byte 31 (v + 15) + u + 15 of the port, four bytes a 32-bit word.
        constexpr int kSide = 2 * kPatchRadius + 1;
        std::array<std::uint32_t, (kSide * kSide + 3) / 4> words{};
        for (int v = -kPatchRadius; v <= kPatchRadius; ++v)
            for (int u = -kPatchRadius; u <= kPatchRadius; ++u) {
                const int b = kSide * (v + kPatchRadius) + u + kPatchRadius;
                words[std::size_t(b / 4)] |= std::uint32_t(centre[std::ptrdiff_t(v) * stride + u]) << (8 * (b % 4));
            }
        for (std::size_t i = 0; i < words.size(); ++i) model_.rb1[i] = words[i];
    }
    void set_valid(bool in_valid) override { model_.in_valid = in_valid; }
    void clock() override { clock_period(model_); }
    void set_reset(bool asserted) override { model_.rst = asserted; }
    bool in_ready() const override { return model_.in_ready; }
    bool out_valid() const override { return model_.out_valid; }
    Moments result() const override { return {sign_extend(model_.m10), sign_extend(model_.m01)}; }

private:
    static std::int32_t sign_extend(std::uint32_t v) {
        constexpr int kBits = 21;  // the ports' MW
        v &= (1u << kBits) - 1;
        return (v >> (kBits - 1)) ? std::int32_t(v) - std::int32_t(1u << kBits) : std::int32_t(v);
    }
    VerilatedContext context_;
    V model_;
};

}  // namespace orbvp
