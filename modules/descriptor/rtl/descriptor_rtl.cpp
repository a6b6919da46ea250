#include "modules/descriptor/rtl/descriptor_rtl.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "tlm/config/param_set.hpp"

namespace orbvp {
namespace {

// An engine still busy this long after its last group is broken, not slow: stop, don't hang.
constexpr int kMaxDrain = 1024;

std::string built_points_text() {
    std::string s;
    for (const auto& p : descriptor_rtl_points())
        s += (s.empty() ? "" : ", ") + std::to_string(p.tests_per_cycle) + "/" + std::to_string(p.frac_bits);
    return s;
}

}  // namespace

void DescriptorRtl::require(int tests_per_cycle, int frac_bits, int half) {
    if (descriptor_rtl_points().empty())
        throw ParamError(
            "descriptor.impl = rtl: this build has no Verilated RTL; install Debian's package "
            "'verilator' and configure with -DORBVP_RTL=ON, or use descriptor.impl = model");
    for (const auto& p : descriptor_rtl_points()) {
        if (p.tests_per_cycle != tests_per_cycle || p.frac_bits != frac_bits) continue;
        if (half > p.half)
            throw ParamError("descriptor.impl = rtl: the pattern reaches " + std::to_string(half) +
                             " pixels, beyond the Verilated engine's RB3 (half size " + std::to_string(p.half) + ")");
        return;
    }
    throw ParamError("descriptor.impl = rtl: no Verilated engine for descriptor.tests_per_cycle = " +
                     std::to_string(tests_per_cycle) + ", orientation.frac_bits = " + std::to_string(frac_bits) +
                     " (this build has tests_per_cycle/frac_bits " + built_points_text() +
                     "; add the point to -DORBVP_RTL_DESCRIPTOR_TESTS_PER_CYCLE)");
}

DescriptorRtl::DescriptorRtl(int tests_per_cycle, int frac_bits, int half, RotationSense sense, BitPolarity polarity)
    : tests_per_cycle_(tests_per_cycle), half_(half) {
    require(tests_per_cycle, frac_bits, half);
    pins_ = make_descriptor_pins(tests_per_cycle, frac_bits);
    pins_->configure(sense == RotationSense::PaperLiteral, polarity == BitPolarity::Paper);
    pins_->drive(false, {0, 0}, nullptr, 0);
    pins_->set_reset(true);
    pins_->clock();
    pins_->set_reset(false);
}

Descriptor DescriptorRtl::describe(const std::uint8_t* centre, int stride, const BriefPattern& pattern,
                                   const SinCos& sc, DescriptorRtlTiming& timing) {
    const int tests = int(std::min<std::size_t>(pattern.size(), kDescriptorBits));
    const int t = tests_per_cycle_, groups = (tests + t - 1) / t;
    pins_->load_window(centre, stride, half_);
    Descriptor d{};
    const RtlStreamTiming stream = clock_stream(
        *pins_, std::size_t(groups), std::size_t(groups), std::uint64_t(groups + kMaxDrain),
        "descriptor RTL: no result after a feature",
        [&](std::size_t g) {
            // A group a clock: the engine never refuses one.
            if (g < std::size_t(groups)) pins_->drive(true, sc, &pattern[g * t], std::min(t, tests - int(g) * t));
            else pins_->drive(false, sc, nullptr, 0);
            return true;
        },
        [&](std::size_t out) {
            const std::uint32_t bits = pins_->bits();
            for (int k = 0; k < t && int(out) * t + k < tests; ++k) {
                const int i = int(out) * t + k;
                d[std::size_t(i >> 3)] |= std::uint8_t(((bits >> k) & 1u) << (i & 7));
            }
        });
    timing = {stream, groups};
    return d;
}

}  // namespace orbvp
