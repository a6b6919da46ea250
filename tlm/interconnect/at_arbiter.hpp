#pragma once
// The approximately-timed path of the interconnect (the base protocol's four phases). A request
// waits in its initiator's queue; when the channel's request side is free, round-robin over the
// initiators (after the one granted last) picks the next that has fewer than max_outstanding
// transactions in flight. END_REQ goes back when the request side has carried it (back-pressure:
// the initiator may not send its next BEGIN_REQ before), BEGIN_RESP when the response side has;
// responses ready at the same time are ordered round-robin too. Towards each target one
// BEGIN_REQ is open until its END_REQ; accepted requests wait here meanwhile.

#include "tlm/interconnect/axi_region.hpp"
#include "tlm/interconnect/bus_channels.hpp"
#include "tlm/interconnect/transfer_log.hpp"

#include <systemc>
#include <tlm>
#include <tlm_utils/peq_with_get.h>

#include <cstdint>
#include <deque>
#include <unordered_map>
#include <vector>

namespace orbvp {

class AtArbiter : public sc_core::sc_module {
public:
    // The sockets of the interconnect that owns the arbiter, by port.
    class Sockets {
    public:
        virtual tlm::tlm_bw_transport_if<>& initiator(unsigned port) = 0;
        virtual tlm::tlm_fw_transport_if<>& target(unsigned port) = 0;

    protected:
        ~Sockets() = default;
    };

    AtArbiter(sc_core::sc_module_name name, Sockets& sockets, BusChannels& channels, TransferLog& log,
              unsigned max_outstanding);
    SC_HAS_PROCESS(AtArbiter);

    // Sizes the queues once the sockets are bound.
    void bind_ports(unsigned initiators, unsigned targets);
    unsigned max_outstanding() const { return max_outstanding_; }

    // Forward path: a decoded BEGIN_REQ (annotated with t), and END_RESP.
    void begin_request(unsigned initiator, tlm::tlm_generic_payload& gp, const AxiRegion& region,
                       const sc_core::sc_time& t);
    void end_response(unsigned initiator);
    // Backward path, for a transaction in flight.
    bool in_flight(tlm::tlm_generic_payload& gp) const { return txns_.count(&gp) != 0; }
    void end_request(unsigned target);
    void begin_response(unsigned target, tlm::tlm_generic_payload& gp, const sc_core::sc_time& t);

private:
    struct Txn {
        tlm::tlm_generic_payload* gp;
        unsigned initiator;
        const AxiRegion* region;
        bool read;
        std::uint64_t global;  // the initiator's address, restored before the response
        sc_core::sc_time arrival;
    };
    struct Queues {  // per channel, per initiator
        std::vector<std::deque<Txn*>> requests, responses;
        sc_core::sc_event wake;
    };

    void on_request();          // BEGIN_REQ reached the interconnect
    void on_accepted();         // request side done: END_REQ to the initiator, BEGIN_REQ to the target
    void on_target_response();  // BEGIN_RESP from a target
    void on_delivery();         // response side done: BEGIN_RESP to the initiator
    void arbitrate_read() { arbitrate(true); }
    void arbitrate_write() { arbitrate(false); }
    void arbitrate(bool read);
    void order_responses(bool read);
    void forward_to_target(unsigned port);
    void forward(Txn& x);
    void send_response(Txn& x);
    void wake_all();
    Queues& queues(bool read) { return queues_[read ? 0 : 1]; }

    Sockets& sockets_;
    BusChannels& channels_;
    TransferLog& log_;
    unsigned max_outstanding_;
    Queues queues_[2];  // read, write

    std::unordered_map<tlm::tlm_generic_payload*, Txn> txns_;
    tlm_utils::peq_with_get<Txn> request_peq_, accept_peq_, response_peq_, delivery_peq_;
    std::vector<unsigned> outstanding_;          // per initiator
    std::vector<bool> awaiting_end_resp_;        // per initiator
    std::vector<std::deque<Txn*>> undelivered_;  // per initiator, behind an END_RESP
    std::vector<bool> target_busy_;              // per target: BEGIN_REQ not yet accepted
    std::vector<std::deque<Txn*>> to_target_;    // per target: accepted, not yet forwarded
};

}  // namespace orbvp
