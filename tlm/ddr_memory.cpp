#include "tlm/ddr_memory.hpp"

#include <algorithm>
#include <cstring>
#include <new>
#include <stdexcept>
#include <string>

namespace orbvp {

DdrMemory::DdrMemory(sc_core::sc_module_name name, std::uint64_t size_bytes, const DdrTimingParams& timing,
                     unsigned dmi_reference_burst_bytes)
    : sc_module(name),
      socket("socket"),
      mem_(static_cast<std::uint8_t*>(std::calloc(size_bytes, 1))),
      size_(size_bytes),
      timing_(timing),
      dmi_burst_(dmi_reference_burst_bytes),
      at_(
          "at",
          [this](tlm::tlm_generic_payload& gp) {
              return serve(gp, sc_core::sc_time_stamp()) - sc_core::sc_time_stamp();
          },
          [this](int, tlm::tlm_generic_payload& gp, tlm::tlm_phase& ph, sc_core::sc_time& t) {
              return socket->nb_transport_bw(gp, ph, t);
          }) {
    if (size_bytes == 0 || dmi_reference_burst_bytes == 0)
        throw std::invalid_argument(std::string(this->name()) + ": size and dmi_reference_burst_bytes must be > 0");
    if (!mem_) throw std::bad_alloc();
    socket.register_b_transport(this, &DdrMemory::b_transport);
    socket.register_nb_transport_fw(this, &DdrMemory::nb_transport_fw);
    socket.register_get_direct_mem_ptr(this, &DdrMemory::get_direct_mem_ptr);
    socket.register_transport_dbg(this, &DdrMemory::transport_dbg);
    // Declared up front so reports list every event even when it never fired.
    ev_reads_ = activity_.declare("reads");
    ev_writes_ = activity_.declare("writes");
    ev_read_bytes_ = activity_.declare("read_bytes");
    ev_write_bytes_ = activity_.declare("write_bytes");
    ev_transactions_ = activity_.declare("transactions");
}

// A row hit of one reference burst, spread over its bytes.
sc_core::sc_time DdrMemory::dmi_read_latency() const {
    const auto& p = timing_.params();
    return (sc_core::sc_time(p.controller_ns + p.t_cl_ns, sc_core::SC_NS) + timing_.transfer_time(dmi_burst_)) /
           double(dmi_burst_);
}
sc_core::sc_time DdrMemory::dmi_write_latency() const {
    const auto& p = timing_.params();
    return (sc_core::sc_time(p.controller_ns + p.t_cwl_ns, sc_core::SC_NS) + timing_.transfer_time(dmi_burst_)) /
           double(dmi_burst_);
}

sc_core::sc_time DdrMemory::serve(tlm::tlm_generic_payload& gp, const sc_core::sc_time& arrival) {
    const std::uint64_t addr = gp.get_address();
    const unsigned len = gp.get_data_length();
    const unsigned sw = gp.get_streaming_width() ? gp.get_streaming_width() : len;
    const std::uint64_t span = std::min(sw, len);  // a streaming burst revisits the same bytes
    if (addr >= size_ || span > size_ - addr) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return arrival;
    }
    const unsigned char* be = gp.get_byte_enable_ptr();
    const unsigned be_len = gp.get_byte_enable_length();
    if (be != nullptr && be_len == 0) {
        gp.set_response_status(tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        return arrival;
    }
    if (gp.is_read() && read_error_at_ >= addr && read_error_at_ < addr + span) {
        read_error_at_ = kNoFault;
        gp.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
        return arrival;
    }
    sc_core::sc_time done = arrival;
    unsigned char* ptr = gp.get_data_ptr();
    if (gp.is_read() || gp.is_write()) {
        const bool rd = gp.is_read();
        if (be == nullptr && sw >= len) {  // the common case: one contiguous copy
            if (rd) std::memcpy(ptr, &mem_[addr], len);
            else std::memcpy(&mem_[addr], ptr, len);
        } else {
            for (unsigned i = 0; i < len; ++i) {
                if (be != nullptr && be[i % be_len] != TLM_BYTE_ENABLED) continue;
                std::uint8_t& cell = mem_[addr + i % sw];
                if (rd) ptr[i] = cell;
                else cell = ptr[i];
            }
        }
        activity_.add(rd ? ev_reads_ : ev_writes_);
        activity_.add(rd ? ev_read_bytes_ : ev_write_bytes_, len);
        done = timing_.access(addr, len, !rd, arrival);
    }
    activity_.add(ev_transactions_);
    gp.set_dmi_allowed(true);
    gp.set_response_status(tlm::TLM_OK_RESPONSE);
    return done;
}

void DdrMemory::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    delay = serve(gp, now + delay) - now;
}

tlm::tlm_sync_enum DdrMemory::nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                              sc_core::sc_time& t) {
    return at_.forward(0, gp, phase, t);
}

bool DdrMemory::get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    if (gp.get_address() >= size_) {
        // Deny, and tell the initiator the whole hole above the memory has no DMI.
        dmi.set_start_address(size_);
        dmi.set_end_address(~sc_dt::uint64(0));
        dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_NONE);
        return false;
    }
    dmi.set_dmi_ptr(mem_.get());
    dmi.set_start_address(0);
    dmi.set_end_address(size_ - 1);
    dmi.set_granted_access(tlm::tlm_dmi::DMI_ACCESS_READ_WRITE);
    dmi.set_read_latency(dmi_read_latency());
    dmi.set_write_latency(dmi_write_latency());
    return true;
}

unsigned DdrMemory::transport_dbg(tlm::tlm_generic_payload& gp) {
    const std::uint64_t addr = gp.get_address();
    if (addr >= size_) return 0;
    const unsigned n = static_cast<unsigned>(std::min<std::uint64_t>(gp.get_data_length(), size_ - addr));
    if (gp.is_read()) std::memcpy(gp.get_data_ptr(), &mem_[addr], n);
    else if (gp.is_write()) std::memcpy(&mem_[addr], gp.get_data_ptr(), n);
    else return 0;
    return n;
}

}  // namespace orbvp
