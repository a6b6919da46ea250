#pragma once
#include <systemc>

#include <cstdint>

namespace orbvp {

// What one initiator port of the interconnect carried.
struct AxiPortStats {
    std::uint64_t transactions = 0;  // forwarded transactions (decode errors excluded)
    std::uint64_t reads = 0, writes = 0;
    std::uint64_t bytes = 0;
    std::uint64_t beats = 0;  // data beats
    std::uint64_t decode_errors = 0;
    sc_core::sc_time stall_time = sc_core::SC_ZERO_TIME;  // waiting for a channel another initiator held
    sc_core::sc_time bus_time = sc_core::SC_ZERO_TIME;    // holding a channel (address, data, response)
};

}  // namespace orbvp
