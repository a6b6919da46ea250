// The orientation unit's ports as the clocked adapter sees them, one clock at a time. Each
// Verilated parameter point (style, word length N, fraction bits F) is its own C++ class; this interface
// lets the adapter drive whichever one the configuration asks for.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "modules/orientation/orientation_kernel.hpp"
#include "modules/orientation/orientation_params.hpp"

namespace orbvp {

// Width of the unit's m10, m01 ports (the RTL's MW): the paper's 21 bits for +-624750.
constexpr int kOrientationMomentBits = 21;

class OrientationPins {
public:
    virtual ~OrientationPins() = default;
    // Inputs sampled at the next rising edge.
    virtual void drive(bool in_valid, std::int32_t m10, std::int32_t m01) = 0;
    // One full clock period: rising edge, then falling edge.
    virtual void clock() = 0;
    virtual void set_reset(bool asserted) = 0;
    virtual bool in_ready() const = 0;  // the unit takes the driven inputs at the next rising edge
    virtual bool out_valid() const = 0;
    virtual SinCos result() const = 0;  // sign-extended sin_q, cos_q
};

struct OrientationRtlPoint {
    OrientationStyle style;
    int word_length, frac_bits;
};

// The parameter points this build Verilated (empty when it was configured without Verilator).
const std::vector<OrientationRtlPoint>& orientation_rtl_points();
// The Verilated unit of one point; nullptr when this build did not Verilate it.
std::unique_ptr<OrientationPins> make_orientation_pins(const OrientationRtlPoint& point);

}  // namespace orbvp
