#include "tlm/interconnect/axi_interconnect.hpp"

#include <algorithm>
#include <stdexcept>

namespace orbvp {

AxiInterconnect::AxiInterconnect(sc_core::sc_module_name name, sc_core::sc_time clock_period, unsigned bus_bytes,
                                 TimingStyle style, unsigned max_outstanding)
    : sc_module(name),
      targets_in("targets_in"),
      initiators_out("initiators_out"),
      beats_(clock_period, bus_bytes),
      style_(style),
      decoder_(this->name()),
      log_(beats_),
      channels_(beats_),
      arbiter_("arbiter", *this, channels_, log_, max_outstanding) {
    if (bus_bytes == 0) throw std::invalid_argument(std::string(this->name()) + ": bus width must be > 0 bytes");
    if (max_outstanding == 0) throw std::invalid_argument(std::string(this->name()) + ": max_outstanding must be > 0");
    if (clock_period == sc_core::SC_ZERO_TIME)
        throw std::invalid_argument(std::string(this->name()) + ": the bus clock period must be > 0");
    targets_in.register_b_transport(this, &AxiInterconnect::b_transport);
    targets_in.register_nb_transport_fw(this, &AxiInterconnect::nb_transport_fw);
    targets_in.register_get_direct_mem_ptr(this, &AxiInterconnect::get_direct_mem_ptr);
    targets_in.register_transport_dbg(this, &AxiInterconnect::transport_dbg);
    initiators_out.register_nb_transport_bw(this, &AxiInterconnect::nb_transport_bw);
    initiators_out.register_invalidate_direct_mem_ptr(this, &AxiInterconnect::invalidate_direct_mem_ptr);
}

void AxiInterconnect::end_of_elaboration() {
    for (const AxiRegion& r : decoder_.regions())
        if (r.port >= initiators_out.size())
            SC_REPORT_ERROR("orbvp/axi_interconnect",
                            (std::string(name()) + ": region '" + r.name + "' maps to target port " +
                             std::to_string(r.port) + " but only " + std::to_string(initiators_out.size()) +
                             " targets are bound")
                                .c_str());
    const unsigned n = targets_in.size();
    if (n > 0) log_.port(n - 1);
    channels_.reset(n);
    arbiter_.bind_ports(n, initiators_out.size());
}

// ---- loosely timed ----------------------------------------------------------------------------

void AxiInterconnect::b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const unsigned ini = static_cast<unsigned>(id);
    AxiPortStats& st = log_.port(ini);
    const AxiRegion* r = decoder_.decode(gp);
    if (r == nullptr) {
        // Decode error (AXI DECERR): answered by the interconnect after one address cycle.
        ++st.decode_errors;
        delay += beats_.period();
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    const bool read = gp.is_read();
    const unsigned len = gp.get_data_length();
    const sc_core::sc_time now = sc_core::sc_time_stamp(), arrival = now + delay;
    const sc_core::sc_time carried =
        channels_.carry_request(ini, read, len, arrival, sc_core::SC_ZERO_TIME, st.stall_time);
    log_.count(ini, gp);

    const sc_dt::uint64 global = gp.get_address();
    gp.set_address(global - r->base);
    sc_core::sc_time d = carried - now;
    initiators_out[r->port]->b_transport(gp, d);
    gp.set_address(global);
    const sc_core::sc_time end =
        channels_.carry_response(ini, read, len, sc_core::sc_time_stamp() + d, log_.port(ini).stall_time);
    delay = end - sc_core::sc_time_stamp();
    log_.finish(ini, read, len, arrival, end);
}

// ---- approximately timed ----------------------------------------------------------------------

tlm::tlm_sync_enum AxiInterconnect::nb_transport_fw(int id, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                                    sc_core::sc_time& t) {
    const unsigned ini = static_cast<unsigned>(id);
    if (phase == tlm::BEGIN_REQ) {
        const AxiRegion* r = decoder_.decode(gp);
        if (r == nullptr) {  // DECERR: completed by the interconnect after one address cycle
            ++log_.port(ini).decode_errors;
            gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
            t += beats_.period();
            return tlm::TLM_COMPLETED;
        }
        arbiter_.begin_request(ini, gp, *r, t);
        return tlm::TLM_ACCEPTED;
    }
    if (phase == tlm::END_RESP) {
        arbiter_.end_response(ini);
        return tlm::TLM_COMPLETED;
    }
    SC_REPORT_ERROR(name(), ("initiator " + std::to_string(id) + " sent " + phase.get_name() +
                             " on the forward path (expected BEGIN_REQ or END_RESP)")
                                .c_str());
    return tlm::TLM_COMPLETED;
}

tlm::tlm_sync_enum AxiInterconnect::nb_transport_bw(int port, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                                    sc_core::sc_time& t) {
    if (!arbiter_.in_flight(gp)) {
        SC_REPORT_ERROR(name(), ("target " + std::to_string(port) + " answered a transaction not in flight").c_str());
        return tlm::TLM_COMPLETED;
    }
    if (phase == tlm::END_REQ) {
        arbiter_.end_request(unsigned(port));
        return tlm::TLM_ACCEPTED;
    }
    if (phase == tlm::BEGIN_RESP) {
        arbiter_.begin_response(unsigned(port), gp, t);
        return tlm::TLM_COMPLETED;  // the interconnect takes every response at once
    }
    SC_REPORT_ERROR(name(), ("target " + std::to_string(port) + " sent " + phase.get_name() +
                             " on the backward path (expected END_REQ or BEGIN_RESP)")
                                .c_str());
    return tlm::TLM_COMPLETED;
}

// ---- DMI and debug ----------------------------------------------------------------------------

bool AxiInterconnect::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    const sc_dt::uint64 global = gp.get_address();
    const AxiRegion* r = decoder_.decode(global);
    if (r == nullptr) {
        // Deny over the whole hole around the address, so the initiator does not ask again.
        const auto [lo, hi] = decoder_.hole(global);
        dmi.set_start_address(lo);
        dmi.set_end_address(hi);
        dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
        return false;
    }
    gp.set_address(global - r->base);
    const bool ok = initiators_out[r->port]->get_direct_mem_ptr(gp, dmi);
    gp.set_address(global);
    // Target-local range -> global, clipped to the region (the target may be larger than the
    // window mapped here). Only the end can exceed: local addresses start at 0.
    const sc_dt::uint64 end = std::min<sc_dt::uint64>(dmi.get_end_address(), r->size - 1);
    dmi.set_start_address(dmi.get_start_address() + r->base);
    dmi.set_end_address(end + r->base);
    if (ok) {
        // DMI bypasses the bus but the data still crosses it: add its per-byte cost.
        const sc_core::sc_time per_byte = beats_.period() / double(beats_.bytes());
        dmi.set_read_latency(dmi.get_read_latency() + per_byte);
        dmi.set_write_latency(dmi.get_write_latency() + per_byte);
    }
    return ok;
}

unsigned AxiInterconnect::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const sc_dt::uint64 global = gp.get_address();
    const AxiRegion* r = decoder_.decode(global);
    if (r == nullptr) return 0;
    const unsigned len = gp.get_data_length();
    const unsigned clipped = static_cast<unsigned>(std::min<sc_dt::uint64>(len, r->last() - global + 1));
    gp.set_address(global - r->base);
    gp.set_data_length(clipped);  // a debugger reading across regions gets the first part
    const unsigned n = initiators_out[r->port]->transport_dbg(gp);
    gp.set_data_length(len);
    gp.set_address(global);
    return n;
}

void AxiInterconnect::invalidate_direct_mem_ptr(int port, sc_dt::uint64 start, sc_dt::uint64 end) {
    for (const auto& [gs, ge] : decoder_.windows(static_cast<unsigned>(port), start, end))
        for (unsigned i = 0; i < targets_in.size(); ++i) targets_in[i]->invalidate_direct_mem_ptr(gs, ge);
}

}  // namespace orbvp
