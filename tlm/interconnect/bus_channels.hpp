#pragma once
// The bus's two channels: a read channel (address AR, then data R) and a write channel (address
// AW with its data W, then the write response B), each with a request side and a response side.
// A side serves one transaction at a time: the request side from the request's arrival (then the
// request goes on to the target), the response side from the target's answer (store and forward,
// as a register slice does). Targets hold no channel while they work, so a master with several
// transactions in flight overlaps bus and memory time, and a stream reaches the lower of the
// bus's and the target's bandwidth. Both timing styles move the same sides: loosely timed in call
// order, approximately timed in the order the arbiter grants.

#include "tlm/interconnect/bus_beats.hpp"

#include <systemc>

namespace orbvp {

class BusChannels {
public:
    explicit BusChannels(const BusBeats& beats) : beats_(beats) {}

    // The last holders start at the last initiator, so that port 0 is served first.
    void reset(unsigned initiators);

    // The channel's request side carries the request of `initiator`, ready at `ready`, from
    // max(ready, not_before) once the side is free; returns when it has carried it. Waiting
    // behind another initiator is added to `stall` (waiting behind itself is no stall).
    sc_core::sc_time carry_request(unsigned initiator, bool read, unsigned len, const sc_core::sc_time& ready,
                                   const sc_core::sc_time& not_before, sc_core::sc_time& stall);
    // The same for the response side and a response the target gave at `ready`.
    sc_core::sc_time carry_response(unsigned initiator, bool read, unsigned len, const sc_core::sc_time& ready,
                                    sc_core::sc_time& stall);

    sc_core::sc_time request_free(bool read) const { return channel(read).request.free; }
    unsigned last_request(bool read) const { return channel(read).request.last; }
    unsigned last_response(bool read) const { return channel(read).response.last; }

private:
    struct Side {
        sc_core::sc_time free = sc_core::SC_ZERO_TIME;
        unsigned last = 0;  // the last holder
        sc_core::sc_time carry(unsigned initiator, const sc_core::sc_time& ready, const sc_core::sc_time& start,
                               const sc_core::sc_time& hold, sc_core::sc_time& stall);
    };
    struct Channel {
        Side request, response;
    };
    Channel& channel(bool read) { return channels_[read ? 0 : 1]; }
    const Channel& channel(bool read) const { return channels_[read ? 0 : 1]; }

    const BusBeats& beats_;
    Channel channels_[2];  // read, write
};

}  // namespace orbvp
