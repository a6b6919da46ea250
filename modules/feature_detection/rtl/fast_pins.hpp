// The FAST unit's ports (fast_unit.v) as the clocked adapter sees them, one clock at a time; the
// interface keeps Verilator's generated class out of the code that includes the adapter.
#pragma once
#include <cstdint>
#include <memory>

namespace orbvp {

// The unit's column index width (its XW) and the widest line its score line buffer holds (MAXW).
constexpr int kFastRtlMaxWidth = 8192;

struct FastInputs {
    bool in_valid = false, line_start = false, score_en = false, nms_en = false;
    std::uint64_t column = 0;  // pixel x of lines y-3 (bits 7:0) .. y+3 (bits 55:48)
};

struct FastOutputs {
    bool out_valid, idle;
    int out_x, out_score;
    std::uint32_t full_tests, corners;
};

class FastPins {
public:
    virtual ~FastPins() = default;
    virtual void configure(int width, int threshold, int border) = 0;  // the level's static ports
    virtual void drive(const FastInputs& in) = 0;                      // sampled at the next rising edge
    virtual void clock() = 0;                                          // one full period: rising, then falling edge
    virtual void set_reset(bool asserted) = 0;
    virtual FastOutputs outputs() const = 0;
};

// The Verilated unit; nullptr when this build has no Verilator (ORBVP_RTL off).
std::unique_ptr<FastPins> make_fast_pins();

}  // namespace orbvp
