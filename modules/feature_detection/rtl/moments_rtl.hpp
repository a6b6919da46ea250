// The clocked adapter of the Verilated moments unit: it owns the unit's clock, loads RB1 with a
// corner's window, clocks until the result and counts the clocks, so the FeatureDetectionModule
// can use the RTL in place of disc_moments() with the cycles the RTL really takes. As for the
// other units, the clock is the adapter's loop, not an sc_clock.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "modules/common/rtl/rtl_stream.hpp"
#include "modules/feature_detection/rtl/moments_pins.hpp"

namespace orbvp {

class MomentsRtl {
public:
    // Throws ParamError naming moments.impl when this build has no Verilated unit of the factor.
    explicit MomentsRtl(int cycles_per_feature);
    // The same check without building anything: what AccelConfig runs before a simulation starts.
    static void require(int cycles_per_feature);

    // One window alone; `latency_cycles` = clocks until its result is valid.
    Moments compute(const std::uint8_t* centre, int stride, std::uint64_t& latency_cycles);
    // Windows back to back (rows `stride` apart), each held in RB1 until the unit takes the next.
    std::vector<Moments> stream(const std::vector<const std::uint8_t*>& centres, int stride, RtlStreamTiming& timing);

private:
    void tick() { pins_->clock(); }
    // The windows through clock_stream(), each result to read(k).
    template <class Read>
    RtlStreamTiming run(const std::uint8_t* const* centres, std::size_t n, int stride, std::uint64_t max_cycles,
                        const char* stalled, Read&& read);
    std::unique_ptr<MomentsPins> pins_;
};

}  // namespace orbvp
