#pragma once
// AXI interconnect: address decoding from a region map, address translation to target-local
// offsets (DMI ranges translated back), and a bus-occupancy model with round-robin arbitration.
//
// Timing: a transaction occupies the bus for 1 address-phase cycle + ceil(len / bus_bytes)
// data beats. The target's own latency does not hold the bus (AXI allows outstanding
// transactions), so it is simply added after the bus time.
//  - LooselyTimed: no wait(). The bus keeps a "free at" time; a transaction arriving at
//    sc_time_stamp()+delay while the bus is busy gets the stall added to its delay. Requests
//    are served in call order.
//  - ApproximatelyTimed: b_transport wait()s for the annotated delay, then for the grant; when
//    the bus is released the arbiter picks the next waiting initiator round-robin after the last
//    one granted. Must be called from an SC_THREAD.

#include "tlm/activity_counters.hpp"
#include "tlm/timing_style.hpp"

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace orbvp {

struct AxiPortStats {
    std::uint64_t transactions = 0;   // forwarded transactions (decode errors excluded)
    std::uint64_t bytes = 0;
    std::uint64_t beats = 0;          // data beats
    std::uint64_t decode_errors = 0;
    sc_core::sc_time stall_time = sc_core::SC_ZERO_TIME;  // waiting for the bus
    sc_core::sc_time bus_time = sc_core::SC_ZERO_TIME;    // owning the bus (address + data)
};

struct AxiRegion {
    std::string name;
    std::uint64_t base;
    std::uint64_t size;
    unsigned port;  // index on initiators_out
    std::uint64_t last() const { return base + size - 1; }
};

class AxiInterconnect : public sc_core::sc_module {
public:
    tlm_utils::multi_passthrough_target_socket<AxiInterconnect> targets_in;         // initiators bind here
    tlm_utils::multi_passthrough_initiator_socket<AxiInterconnect> initiators_out;  // targets bind here

    AxiInterconnect(sc_core::sc_module_name name, sc_core::sc_time clock_period, unsigned bus_bytes,
                    TimingStyle style = TimingStyle::LooselyTimed);

    // Maps [base, base+size) to target port `target_port`; throws std::invalid_argument on
    // overlap with an existing region (naming both) or an empty / wrapping range.
    void add_region(const std::string& name, std::uint64_t base, std::uint64_t size, unsigned target_port);
    const std::vector<AxiRegion>& regions() const { return regions_; }
    const AxiRegion* decode(std::uint64_t address) const;  // nullptr on a miss

    unsigned beats(unsigned len) const { return (len + bus_bytes_ - 1) / bus_bytes_; }
    sc_core::sc_time occupancy(unsigned len) const { return period_ * double(1 + beats(len)); }

    // Per initiator port (index on targets_in). A port that never transferred reads as zeros.
    const AxiPortStats& stats(unsigned initiator_port) const;
    std::size_t initiator_count() const { return stats_.size(); }
    const ActivityCounters& activity() const { return activity_; }  // "beats", "transactions"

    TimingStyle timing_style() const { return style_; }
    void set_timing_style(TimingStyle s) { style_ = s; }  // before simulation starts
    unsigned bus_bytes() const { return bus_bytes_; }
    sc_core::sc_time clock_period() const { return period_; }

    // AT only: order in which initiator ports were granted the bus (for tests and traces).
    const std::vector<unsigned>& grant_log() const { return grant_log_; }

private:
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    void invalidate_direct_mem_ptr(int port, sc_dt::uint64 start, sc_dt::uint64 end);
    void end_of_elaboration() override;

    AxiPortStats& port_stats(unsigned id);
    const AxiRegion* decode_range(const tlm::tlm_generic_payload& gp) const;
    void acquire(unsigned id);  // AT arbitration
    void release();

    sc_core::sc_time period_;
    unsigned bus_bytes_;
    TimingStyle style_;
    std::vector<AxiRegion> regions_;
    std::vector<AxiPortStats> stats_;
    ActivityCounters activity_;

    sc_core::sc_time bus_free_at_ = sc_core::SC_ZERO_TIME;  // LT
    bool busy_ = false;                                      // AT
    unsigned last_granted_ = 0;
    std::vector<bool> waiting_;
    std::vector<bool> granted_;
    std::vector<std::unique_ptr<sc_core::sc_event>> grant_events_;
    std::vector<unsigned> grant_log_;
};

}  // namespace orbvp
