// The clocked adapter of the Verilated orientation unit: it owns the unit's clock, drives its
// ports one clock period at a time and counts the periods, so the OrientationModule can use the
// RTL in place of the C++ kernel behind the same TLM sockets, with the cycles the RTL really takes.
// The clock is the adapter's own loop rather than an sc_clock: two kernel events per cycle would
// cost more than the RTL itself and break the loosely-timed platform's temporal decoupling; the
// module annotates the counted cycles instead.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "modules/common/rtl/rtl_stream.hpp"
#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/orientation/rtl/orientation_pins.hpp"

namespace orbvp {

class OrientationRtl {
public:
    // Throws ParamError naming orientation.impl when this build has no Verilated unit for the point.
    explicit OrientationRtl(const OrientationRtlPoint& point);
    // The same check without building anything: what AccelConfig runs before a simulation starts.
    static void require(const OrientationRtlPoint& point);

    // One feature alone through the pipeline; `latency_cycles` = clocks until its result is valid.
    SinCos compute(std::int32_t m10, std::int32_t m01, std::uint64_t& latency_cycles);
    // Features presented back to back: each driven until the unit takes it (in_ready).
    std::vector<SinCos> stream(const std::vector<Moments>& in, RtlStreamTiming& timing);
    std::uint64_t clocks() const { return clocks_; }  // every clock period driven so far

private:
    void tick();
    void check_range(std::int32_t m) const;
    // The features through clock_stream(), each result to read(k).
    template <class Read>
    RtlStreamTiming run(const Moments* in, std::size_t n, std::uint64_t max_cycles, const char* stalled, Read&& read);
    std::unique_ptr<OrientationPins> pins_;
    std::uint64_t clocks_ = 0;
};

}  // namespace orbvp
