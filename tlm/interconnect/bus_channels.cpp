#include "tlm/interconnect/bus_channels.hpp"

#include <algorithm>

namespace orbvp {

void BusChannels::reset(unsigned initiators) {
    const unsigned last = initiators ? initiators - 1 : 0;
    for (Channel& ch : channels_) ch.request.last = ch.response.last = last;
}

sc_core::sc_time BusChannels::Side::carry(unsigned initiator, const sc_core::sc_time& ready,
                                          const sc_core::sc_time& start, const sc_core::sc_time& hold,
                                          sc_core::sc_time& stall) {
    if (last != initiator) stall += start - ready;
    last = initiator;
    free = start + hold;
    return free;
}

sc_core::sc_time BusChannels::carry_request(unsigned initiator, bool read, unsigned len, const sc_core::sc_time& ready,
                                            const sc_core::sc_time& not_before, sc_core::sc_time& stall) {
    Side& side = channel(read).request;
    const sc_core::sc_time start = std::max({ready, not_before, side.free});
    return side.carry(initiator, ready, start, beats_.cycles(beats_.request_cycles(read, len)), stall);
}

sc_core::sc_time BusChannels::carry_response(unsigned initiator, bool read, unsigned len, const sc_core::sc_time& ready,
                                             sc_core::sc_time& stall) {
    Side& side = channel(read).response;
    const sc_core::sc_time start = std::max(ready, side.free);
    return side.carry(initiator, ready, start, beats_.cycles(beats_.response_cycles(read, len)), stall);
}

}  // namespace orbvp
