// An on-chip block RAM (RAM1-3, Input/Output Buffer, Instruction Memory): a TLM target with a
// port width, read/write latency in clock cycles, and activity counters for the energy model.
// Any number of ports may bind (dual-port BRAM: the bus on one side, a block on the other).
// Loosely-timed users call b_transport or, with DMI, copy through the pointer and call its tap
// (dmi_taps.hpp: the same counters and latency); approximately-timed ones (the bus) the base
// protocol's nb_transport_fw, with the same latency.
#pragma once
#include <cstdint>
#include <string>
#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <vector>

#include "tlm/activity_counters.hpp"
#include "tlm/at_target.hpp"
#include "tlm/dmi_taps.hpp"

namespace orbvp {

class OnChipRam : public sc_core::sc_module, private DirectAccessTap {
public:
    tlm_utils::multi_passthrough_target_socket<OnChipRam> ports;

    OnChipRam(sc_core::sc_module_name name, std::uint64_t size_bytes, unsigned port_bytes,
              sc_core::sc_time clock_period, unsigned read_latency_cycles = 1, unsigned write_latency_cycles = 1);

    std::uint64_t size() const { return mem_.size(); }
    std::uint8_t* data() { return mem_.data(); }
    const ActivityCounters& activity() const { return activity_; }
    // Cycles one access of len bytes occupies the port: latency + one cycle per port word.
    // Inline: RAM1's port arbiter asks it on every access.
    unsigned access_cycles(std::uint64_t len, bool write) const {
        return (write ? write_cycles_ : read_cycles_) + unsigned((len + port_bytes_ - 1) / port_bytes_);
    }
    // Blocks cannot write while the owner forbids it (e.g. the Instruction Memory while busy);
    // a change withdraws the DMI grants, which then allow writes only when unlocked.
    void set_write_lock(bool locked);
    // Writes must be whole aligned words of `bytes` (e.g. the Instruction Memory's 32-bit
    // words): others answer TLM_BURST_ERROR_RESPONSE, as the register bank does. 1 = any.
    void set_write_granule(unsigned bytes) { write_granule_ = bytes ? bytes : 1; }  // before simulation

private:
    void b_transport(int port, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    tlm::tlm_sync_enum nb_transport_fw(int port, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                       sc_core::sc_time& t) {
        return at_.forward(port, gp, phase, t);
    }
    unsigned transport_dbg(int port, tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(int port, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    void direct_access(bool write, unsigned length, sc_core::sc_time& delay) override {
        account(write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND, length, delay);
    }
    // What an access costs besides its data: the activity counters and its cycles.
    void account(tlm::tlm_command command, std::uint64_t length, sc_core::sc_time& delay);
    void invalidate_grants();

    std::vector<std::uint8_t> mem_;
    unsigned port_bytes_;
    sc_core::sc_time period_;
    unsigned read_cycles_, write_cycles_;
    bool write_locked_ = false;
    unsigned write_granule_ = 1;
    AtTarget at_;
    ActivityCounters activity_;
    std::size_t ev_read_bytes_, ev_write_bytes_, ev_reads_, ev_writes_;
};

}  // namespace orbvp
