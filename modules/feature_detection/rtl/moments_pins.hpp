// The moments unit's ports (moments_unit.v) as the clocked adapter sees them, one clock at a
// time. Each Verilated folding factor is its own C++ class; this interface lets the adapter drive
// whichever one moments.cycles_per_feature asks for.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "modules/feature_detection/moments_kernel.hpp"

namespace orbvp {

class MomentsPins {
public:
    virtual ~MomentsPins() = default;
    // RB1 from the 31x31 window around `centre` (rows `stride` apart); it holds until loaded again.
    virtual void load_window(const std::uint8_t* centre, int stride) = 0;
    virtual void set_valid(bool in_valid) = 0;  // sampled at the next rising edge
    virtual void clock() = 0;                   // one full period: rising, then falling edge
    virtual void set_reset(bool asserted) = 0;
    virtual bool in_ready() const = 0;  // the unit takes RB1 at the next rising edge
    virtual bool out_valid() const = 0;
    virtual Moments result() const = 0;  // sign-extended m10, m01
};

// The folding factors (moments.cycles_per_feature) this build Verilated; empty without Verilator.
const std::vector<int>& moments_rtl_points();
// The Verilated unit of one folding factor; nullptr when this build did not Verilate it.
std::unique_ptr<MomentsPins> make_moments_pins(int cycles_per_feature);

}  // namespace orbvp
