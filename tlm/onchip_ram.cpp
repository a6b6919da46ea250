#include "tlm/onchip_ram.hpp"

#include <cstring>

namespace orbvp {

OnChipRam::OnChipRam(sc_core::sc_module_name name, std::uint64_t size_bytes, unsigned port_bytes,
                     sc_core::sc_time clock_period, unsigned read_latency_cycles, unsigned write_latency_cycles)
    : sc_core::sc_module(name),
      ports("ports"),
      mem_(size_bytes, 0),
      port_bytes_(port_bytes ? port_bytes : 1),
      period_(clock_period),
      read_cycles_(read_latency_cycles),
      write_cycles_(write_latency_cycles),
      at_("at",
          [this](tlm::tlm_generic_payload& gp) {
              sc_core::sc_time d = sc_core::SC_ZERO_TIME;
              b_transport(0, gp, d);
              return d;
          },
          [this](int port, tlm::tlm_generic_payload& gp, tlm::tlm_phase& ph, sc_core::sc_time& t) {
              return ports[port]->nb_transport_bw(gp, ph, t);
          }) {
    ports.register_b_transport(this, &OnChipRam::b_transport);
    ports.register_nb_transport_fw(this, &OnChipRam::nb_transport_fw);
    ports.register_transport_dbg(this, &OnChipRam::transport_dbg);
    ev_reads_ = activity_.declare("reads");
    ev_writes_ = activity_.declare("writes");
    ev_read_bytes_ = activity_.declare("read_bytes");
    ev_write_bytes_ = activity_.declare("write_bytes");
}

void OnChipRam::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const std::uint64_t a = gp.get_address(), len = gp.get_data_length();
    if (gp.get_byte_enable_ptr()) {
        gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return;
    }
    if (len == 0 || a >= mem_.size() || len > mem_.size() - a) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    if (gp.is_write()) {
        if (write_locked_) {
            gp.set_response_status(tlm::TLM_COMMAND_ERROR_RESPONSE);
            return;
        }
        if (a % write_granule_ || len % write_granule_) {
            gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
            return;
        }
        std::memcpy(&mem_[a], gp.get_data_ptr(), len);
        activity_.add(ev_writes_);
        activity_.add(ev_write_bytes_, len);
    } else if (gp.is_read()) {
        std::memcpy(gp.get_data_ptr(), &mem_[a], len);
        activity_.add(ev_reads_);
        activity_.add(ev_read_bytes_, len);
    }
    delay += period_ * double(access_cycles(len, gp.is_write()));
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

unsigned OnChipRam::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const std::uint64_t a = gp.get_address();
    if (a >= mem_.size()) return 0;
    const unsigned n = unsigned(std::min<std::uint64_t>(gp.get_data_length(), mem_.size() - a));
    if (gp.is_write()) std::memcpy(&mem_[a], gp.get_data_ptr(), n);
    else std::memcpy(gp.get_data_ptr(), &mem_[a], n);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return n;
}

}  // namespace orbvp
