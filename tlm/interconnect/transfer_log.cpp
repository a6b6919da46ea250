#include "tlm/interconnect/transfer_log.hpp"

namespace orbvp {

TransferLog::TransferLog(const BusBeats& beats) : beats_(beats) {
    activity_.declare("transactions");
    activity_.declare("beats");
}

AxiPortStats& TransferLog::port(unsigned initiator) {
    if (stats_.size() <= initiator) stats_.resize(initiator + 1);
    return stats_[initiator];
}

const AxiPortStats& TransferLog::stats(unsigned initiator) const {
    static const AxiPortStats none;
    return initiator < stats_.size() ? stats_[initiator] : none;
}

void TransferLog::count(unsigned initiator, const tlm::tlm_generic_payload& gp) {
    const bool read = gp.is_read();
    const unsigned len = gp.get_data_length(), nbeats = beats_.beats(len);
    AxiPortStats& st = port(initiator);
    ++st.transactions;
    ++(read ? st.reads : st.writes);
    st.bytes += len;
    st.beats += nbeats;
    st.bus_time += beats_.cycles(beats_.request_cycles(read, len) + beats_.response_cycles(read, len));
    activity_.add(std::size_t(0));
    activity_.add(std::size_t(1), nbeats);
}

}  // namespace orbvp
