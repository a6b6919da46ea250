// Time <-> clock cycles, in the kernel's integer time units (exact, no floating division).
#pragma once
#include <cstdint>
#include <systemc>

namespace orbvp {

// Whole cycles of `period` in `t`, rounded to nearest.
inline std::uint64_t to_cycles(const sc_core::sc_time& t, const sc_core::sc_time& period) {
    const sc_dt::uint64 p = period.value();
    return (t.value() + p / 2) / p;
}

}  // namespace orbvp
