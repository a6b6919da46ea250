#pragma once
// AXI interconnect: routes initiators to targets through an address map (AddressDecoder),
// translating addresses to target-local offsets (DMI ranges translated back), over a channel
// model with its own clock (bus.clock_hz, BusChannels).
//  - Loosely timed (b_transport): the channels keep "free at" times and serve requests in call
//    order; no wait().
//  - Approximately timed (nb_transport_fw/bw): the AtArbiter queues, grants and forwards.
// Without contention both styles give the same times. DMI and debug transport are decoded and
// forwarded here; they take no channel time.

#include "tlm/interconnect/address_decoder.hpp"
#include "tlm/interconnect/at_arbiter.hpp"
#include "tlm/interconnect/axi_port_stats.hpp"
#include "tlm/interconnect/axi_region.hpp"
#include "tlm/interconnect/bus_beats.hpp"
#include "tlm/interconnect/bus_channels.hpp"
#include "tlm/interconnect/transfer_log.hpp"
#include "tlm/timing_style.hpp"

#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_initiator_socket.h>
#include <tlm_utils/multi_passthrough_target_socket.h>

#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

class AxiInterconnect : public sc_core::sc_module, private AtArbiter::Sockets {
public:
    tlm_utils::multi_passthrough_target_socket<AxiInterconnect> targets_in;         // initiators bind here
    tlm_utils::multi_passthrough_initiator_socket<AxiInterconnect> initiators_out;  // targets bind here

    AxiInterconnect(sc_core::sc_module_name name, sc_core::sc_time clock_period, unsigned bus_bytes,
                    TimingStyle style = TimingStyle::LooselyTimed, unsigned max_outstanding = 8);

    // Maps [base, base+size) to target port `target_port` (see AddressDecoder::add).
    void add_region(const std::string& name, std::uint64_t base, std::uint64_t size, unsigned target_port) {
        decoder_.add(name, base, size, target_port);
    }
    const std::vector<AxiRegion>& regions() const { return decoder_.regions(); }
    const AxiRegion* decode(std::uint64_t address) const { return decoder_.decode(address); }

    unsigned beats(unsigned len) const { return beats_.beats(len); }

    // Per initiator port (index on targets_in). A port that never transferred reads as zeros.
    const AxiPortStats& stats(unsigned initiator_port) const { return log_.stats(initiator_port); }
    std::size_t initiator_count() const { return log_.initiator_count(); }
    const ActivityCounters& activity() const { return log_.activity(); }  // "beats", "transactions"

    TimingStyle timing_style() const { return style_; }
    unsigned max_outstanding() const { return arbiter_.max_outstanding(); }
    unsigned bus_bytes() const { return beats_.bytes(); }
    sc_core::sc_time clock_period() const { return beats_.period(); }

    // Called for every forwarded transaction when its response is back (trace recorders).
    using TransactionObserver = TransferLog::Observer;
    void on_transaction(TransactionObserver f) { log_.on_finish(std::move(f)); }

    // AT only: initiator ports in the order their requests were granted (for tests and traces).
    const std::vector<unsigned>& grant_log() const { return log_.grants(); }

private:
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    tlm::tlm_sync_enum nb_transport_fw(int id, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                       sc_core::sc_time& t);
    tlm::tlm_sync_enum nb_transport_bw(int port, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                       sc_core::sc_time& t);
    bool get_direct_mem_ptr(int id, tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    void invalidate_direct_mem_ptr(int port, sc_dt::uint64 start, sc_dt::uint64 end);
    void end_of_elaboration() override;

    tlm::tlm_bw_transport_if<>& initiator(unsigned port) override { return *targets_in[int(port)]; }
    tlm::tlm_fw_transport_if<>& target(unsigned port) override { return *initiators_out[int(port)]; }

    BusBeats beats_;
    TimingStyle style_;
    AddressDecoder decoder_;
    TransferLog log_;
    BusChannels channels_;
    AtArbiter arbiter_;
};

}  // namespace orbvp
