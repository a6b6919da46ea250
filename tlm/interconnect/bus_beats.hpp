#pragma once
#include <systemc>

#include <algorithm>

namespace orbvp {

// The bus's clock and width: how many cycles a transaction holds each side of its channel.
//   read:  request 1 cycle (the address), response ceil(len / bytes) beats;
//   write: request ceil(len / bytes) beats (address and data), response 1 cycle.
class BusBeats {
public:
    BusBeats(sc_core::sc_time period, unsigned bytes) : period_(period), bytes_(bytes) {}

    unsigned beats(unsigned len) const { return std::max(1u, (len + bytes_ - 1) / bytes_); }
    unsigned request_cycles(bool read, unsigned len) const { return read ? 1 : beats(len); }
    unsigned response_cycles(bool read, unsigned len) const { return read ? beats(len) : 1; }
    sc_core::sc_time cycles(unsigned n) const { return period_ * double(n); }

    sc_core::sc_time period() const { return period_; }
    unsigned bytes() const { return bytes_; }

private:
    sc_core::sc_time period_;
    unsigned bytes_;
};

}  // namespace orbvp
