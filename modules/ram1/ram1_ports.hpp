// RAM1's ports as a contended resource (SystemC). The DMA's writes of level 0, the resize's
// reads and writes and the LB1 and LB2 fills all reach RAM1 through here. Each access occupies
// one of `ram1.ports` ports for RAM1's access time (latency + one cycle per port word); an
// access that finds every port taken at its time waits for the first gap long enough, and the
// wait is counted. Blocks run on timelines ahead of SystemC time (temporal decoupling), so
// accesses need not arrive in time order: each port keeps a calendar of its busy intervals,
// not just a "free at" time. An access keeps the slot it was given (first come, first served).
// A DMI grant through here carries its tap (tlm/dmi_taps.hpp), so an access served through the
// pointer is booked on a port exactly as a transaction is.
#pragma once
#include <cstdint>
#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <vector>

#include "modules/ram1/port_calendar.hpp"
#include "tlm/dmi_taps.hpp"
#include "tlm/onchip_ram.hpp"

namespace orbvp {

class Ram1Ports : public sc_core::sc_module, private DirectAccessTap {
public:
    tlm_utils::multi_passthrough_target_socket<Ram1Ports> users;  // blocks bind here
    tlm_utils::simple_initiator_socket<Ram1Ports> ram;            // to RAM1

    Ram1Ports(sc_core::sc_module_name name, const OnChipRam& ram1, int ports, sc_core::sc_time clock_period);

    int ports() const { return int(busy_.size()); }
    std::uint64_t conflicts() const { return conflicts_; }              // accesses that waited
    std::uint64_t conflict_cycles() const { return conflict_cycles_; }  // cycles they waited

private:
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);
    void direct_access(bool write, unsigned length, sc_core::sc_time& delay) override {
        arbitrate(write, length, delay);
    }
    // Books the access on the port free first at its time; a wait is a conflict, added to `delay`.
    void arbitrate(bool write, unsigned length, sc_core::sc_time& delay);

    const OnChipRam& ram1_;
    sc_core::sc_time period_;
    std::vector<PortCalendar> busy_;  // per port
    std::uint64_t conflicts_ = 0, conflict_cycles_ = 0;
};

}  // namespace orbvp
