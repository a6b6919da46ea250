// The clocked adapter of the Verilated descriptor engine (descriptor_engine.v): it owns the
// engine's clock, loads RB3 around the feature, feeds the pattern `descriptor.tests_per_cycle`
// tests a clock with the feature's sin/cos and collects the bits, so the DescriptorModule can
// use the RTL in place of the C++ kernel behind the same TLM sockets, with the clocks the RTL
// really takes. The clock is the adapter's loop, not an sc_clock, as for the other RTL blocks.
#pragma once
#include <cstdint>
#include <memory>

#include "modules/common/feature.hpp"
#include "modules/common/rtl/rtl_stream.hpp"
#include "modules/descriptor/descriptor_kernel.hpp"
#include "modules/descriptor/rtl/descriptor_pins.hpp"

namespace orbvp {

// What one feature measured on the RTL: its groups as a stream (first group in to the last bits
// out, to the first group's bits, the largest gap between groups' bits).
struct DescriptorRtlTiming {
    RtlStreamTiming stream;
    int groups = 0;  // groups of tests_per_cycle tests presented, one a clock
};

class DescriptorRtl {
public:
    // Throws ParamError naming descriptor.impl when this build has no Verilated engine for the point.
    DescriptorRtl(int tests_per_cycle, int frac_bits, int half, RotationSense sense, BitPolarity polarity);
    // The same check without building anything: what AccelConfig runs before a simulation starts.
    static void require(int tests_per_cycle, int frac_bits, int half);

    // The descriptor of the feature at `centre` (RB3's rows `stride` apart, `half` pixels around).
    Descriptor describe(const std::uint8_t* centre, int stride, const BriefPattern& pattern, const SinCos& sc,
                        DescriptorRtlTiming& timing);

private:
    std::unique_ptr<DescriptorPins> pins_;
    int tests_per_cycle_, half_;
};

}  // namespace orbvp
