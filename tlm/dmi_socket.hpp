// An initiator socket with its own DMI grant (DmiCache), for a loosely-timed initiator of plain
// memory accesses: dmi().access(*socket.operator->(), ...) serves an access through the grant
// when the target gave one; the caller sends the transaction through operator-> otherwise. The target's invalidations reach
// the grant through the socket's backward path (it has no other backward traffic: blocking
// transport only).
#pragma once
#include <systemc>
#include <tlm>

#include "tlm/dmi_cache.hpp"

namespace orbvp {

template <sc_core::sc_port_policy POL = sc_core::SC_ONE_OR_MORE_BOUND>
class DmiInitiatorSocket : public tlm::tlm_initiator_socket<32, tlm::tlm_base_protocol_types, 1, POL>,
                           private tlm::tlm_bw_transport_if<> {
public:
    explicit DmiInitiatorSocket(const char* name)
        : tlm::tlm_initiator_socket<32, tlm::tlm_base_protocol_types, 1, POL>(name) {
        this->m_export.bind(*this);
    }

    DmiCache& dmi() { return dmi_; }

private:
    tlm::tlm_sync_enum nb_transport_bw(tlm::tlm_generic_payload&, tlm::tlm_phase&, sc_core::sc_time&) override {
        SC_REPORT_ERROR(this->name(), "a blocking-transport initiator got a backward phase");
        return tlm::TLM_COMPLETED;
    }
    void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) override { dmi_.invalidate(start, end); }

    DmiCache dmi_;
};

}  // namespace orbvp
