#include "tlm/onchip_ram.hpp"

#include <cstring>
#include <limits>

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
      at_(
          "at",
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
    ports.register_get_direct_mem_ptr(this, &OnChipRam::get_direct_mem_ptr);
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
    } else if (gp.is_read()) {
        std::memcpy(gp.get_data_ptr(), &mem_[a], len);
    }
    account(gp.get_command(), len, delay);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
}

void OnChipRam::account(tlm::tlm_command command, std::uint64_t length, sc_core::sc_time& delay) {
    if (command == tlm::TLM_WRITE_COMMAND) {
        activity_.add(ev_writes_);
        activity_.add(ev_write_bytes_, length);
    } else if (command == tlm::TLM_READ_COMMAND) {
        activity_.add(ev_reads_);
        activity_.add(ev_read_bytes_, length);
    }
    delay += period_ * double(access_cycles(length, command == tlm::TLM_WRITE_COMMAND));
}

bool OnChipRam::get_direct_mem_ptr(int, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    DmiTaps* taps = gp.get_extension<DmiTaps>();
    if (!taps || gp.get_address() >= mem_.size()) {
        // Refused: to an initiator that would not call the tap (its accesses would go uncounted)
        // anywhere, and above the memory to everyone.
        dmi.allow_none();
        dmi.set_start_address(taps ? mem_.size() : 0);
        dmi.set_end_address(std::numeric_limits<sc_dt::uint64>::max());
        return false;
    }
    dmi.set_dmi_ptr(mem_.data());
    dmi.set_start_address(0);
    dmi.set_end_address(mem_.size() - 1);
    // Writes that b_transport checks (a lock, whole words) stay transactions.
    if (write_locked_ || write_granule_ > 1) dmi.allow_read();
    else dmi.allow_read_write();
    dmi.set_read_latency(period_ * double(read_cycles_));  // per access; the tap adds the words
    dmi.set_write_latency(period_ * double(write_cycles_));
    taps->taps.push_back(this);
    return true;
}

void OnChipRam::invalidate_grants() {
    for (unsigned i = 0; i < ports.size(); ++i) ports[i]->invalidate_direct_mem_ptr(0, mem_.size() - 1);
}

void OnChipRam::set_write_lock(bool locked) {
    if (locked == write_locked_) return;
    write_locked_ = locked;
    invalidate_grants();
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
