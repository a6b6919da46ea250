#include "tlm/interconnect/at_arbiter.hpp"

namespace orbvp {

AtArbiter::AtArbiter(sc_core::sc_module_name name, Sockets& sockets, BusChannels& channels, TransferLog& log,
                     unsigned max_outstanding)
    : sc_module(name),
      sockets_(sockets),
      channels_(channels),
      log_(log),
      max_outstanding_(max_outstanding),
      request_peq_("request_peq"),
      accept_peq_("accept_peq"),
      response_peq_("response_peq"),
      delivery_peq_("delivery_peq") {
    SC_METHOD(on_request);
    sensitive << request_peq_.get_event();
    dont_initialize();
    SC_METHOD(on_accepted);
    sensitive << accept_peq_.get_event();
    dont_initialize();
    SC_METHOD(on_target_response);
    sensitive << response_peq_.get_event();
    dont_initialize();
    SC_METHOD(on_delivery);
    sensitive << delivery_peq_.get_event();
    dont_initialize();
    SC_METHOD(arbitrate_read);
    sensitive << queues(true).wake;
    dont_initialize();
    SC_METHOD(arbitrate_write);
    sensitive << queues(false).wake;
    dont_initialize();
}

void AtArbiter::bind_ports(unsigned initiators, unsigned targets) {
    for (Queues& q : queues_) {
        q.requests.resize(initiators);
        q.responses.resize(initiators);
    }
    outstanding_.assign(initiators, 0);
    awaiting_end_resp_.assign(initiators, false);
    undelivered_.resize(initiators);
    target_busy_.assign(targets, false);
    to_target_.resize(targets);
}

void AtArbiter::begin_request(unsigned initiator, tlm::tlm_generic_payload& gp, const AxiRegion& region,
                              const sc_core::sc_time& t) {
    Txn& x = txns_[&gp];
    x = Txn{&gp, initiator, &region, gp.is_read(), gp.get_address(), sc_core::SC_ZERO_TIME};
    request_peq_.notify(x, t);
}

void AtArbiter::end_response(unsigned initiator) {
    awaiting_end_resp_[initiator] = false;
    while (!awaiting_end_resp_[initiator] && !undelivered_[initiator].empty()) {
        Txn* x = undelivered_[initiator].front();
        undelivered_[initiator].pop_front();
        send_response(*x);
    }
}

void AtArbiter::on_request() {
    while (Txn* x = request_peq_.get_next_transaction()) {
        x->arrival = sc_core::sc_time_stamp();
        queues(x->read).requests[x->initiator].push_back(x);
        arbitrate(x->read);
    }
}

void AtArbiter::arbitrate(bool read) {
    Queues& q = queues(read);
    const sc_core::sc_time now = sc_core::sc_time_stamp(), free = channels_.request_free(read);
    if (free > now) {
        q.wake.notify(free - now);
        return;
    }
    const unsigned n = unsigned(q.requests.size());
    for (unsigned k = 1; k <= n; ++k) {
        const unsigned cand = (channels_.last_request(read) + k) % n;
        if (q.requests[cand].empty() || outstanding_[cand] >= max_outstanding_) continue;
        Txn* x = q.requests[cand].front();
        q.requests[cand].pop_front();
        const sc_core::sc_time done =
            channels_.carry_request(cand, read, x->gp->get_data_length(), x->arrival, now, log_.port(cand).stall_time);
        log_.grant(cand);
        ++outstanding_[cand];
        log_.count(cand, *x->gp);
        accept_peq_.notify(*x, done - now);
        q.wake.notify(done - now);
        return;
    }
}

void AtArbiter::on_accepted() {
    while (Txn* x = accept_peq_.get_next_transaction()) {
        tlm::tlm_phase phase = tlm::END_REQ;
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        sockets_.initiator(x->initiator).nb_transport_bw(*x->gp, phase, t);
        to_target_[x->region->port].push_back(x);
        forward_to_target(x->region->port);
    }
}

void AtArbiter::forward_to_target(unsigned port) {
    while (!target_busy_[port] && !to_target_[port].empty()) {
        Txn* x = to_target_[port].front();
        to_target_[port].pop_front();
        forward(*x);
    }
}

void AtArbiter::forward(Txn& x) {
    tlm::tlm_generic_payload& gp = *x.gp;
    const unsigned port = x.region->port;
    gp.set_address(x.global - x.region->base);
    tlm::tlm_phase phase = tlm::BEGIN_REQ;
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    target_busy_[port] = true;
    const tlm::tlm_sync_enum r = sockets_.target(port).nb_transport_fw(gp, phase, t);
    if (r == tlm::TLM_ACCEPTED) return;  // END_REQ comes on the backward path
    target_busy_[port] = false;
    if (r == tlm::TLM_COMPLETED) {
        response_peq_.notify(x, t);
    } else if (phase == tlm::BEGIN_RESP) {
        tlm::tlm_phase end = tlm::END_RESP;
        sc_core::sc_time zero = sc_core::SC_ZERO_TIME;
        sockets_.target(port).nb_transport_fw(gp, end, zero);
        response_peq_.notify(x, t);
    }
}

void AtArbiter::end_request(unsigned target) {
    target_busy_[target] = false;
    forward_to_target(target);
}

void AtArbiter::begin_response(unsigned target, tlm::tlm_generic_payload& gp, const sc_core::sc_time& t) {
    response_peq_.notify(txns_.at(&gp), t);
    if (target_busy_[target]) end_request(target);  // BEGIN_RESP implies END_REQ
}

void AtArbiter::on_target_response() {
    bool touched[2] = {false, false};  // read, write
    while (Txn* x = response_peq_.get_next_transaction()) {
        x->gp->set_address(x->global);
        queues(x->read).responses[x->initiator].push_back(x);
        touched[x->read ? 0 : 1] = true;
    }
    if (touched[0]) order_responses(true);
    if (touched[1]) order_responses(false);
}

// Responses ready at the same time take the response side round-robin.
void AtArbiter::order_responses(bool read) {
    Queues& q = queues(read);
    const sc_core::sc_time now = sc_core::sc_time_stamp();
    const unsigned n = unsigned(q.responses.size());
    for (bool any = true; any;) {
        any = false;
        for (unsigned k = 1; k <= n; ++k) {
            const unsigned cand = (channels_.last_response(read) + k) % n;
            if (q.responses[cand].empty()) continue;
            Txn* x = q.responses[cand].front();
            q.responses[cand].pop_front();
            const sc_core::sc_time end =
                channels_.carry_response(cand, read, x->gp->get_data_length(), now, log_.port(cand).stall_time);
            delivery_peq_.notify(*x, end - now);
            any = true;
            break;
        }
    }
}

void AtArbiter::on_delivery() {
    while (Txn* x = delivery_peq_.get_next_transaction()) {
        if (awaiting_end_resp_[x->initiator]) undelivered_[x->initiator].push_back(x);
        else send_response(*x);
    }
}

void AtArbiter::send_response(Txn& x) {
    const unsigned ini = x.initiator;
    tlm::tlm_generic_payload& gp = *x.gp;
    --outstanding_[ini];
    log_.finish(ini, x.read, gp.get_data_length(), x.arrival, sc_core::sc_time_stamp());
    txns_.erase(&gp);  // x is gone from here on
    tlm::tlm_phase phase = tlm::BEGIN_RESP;
    sc_core::sc_time t = sc_core::SC_ZERO_TIME;
    const tlm::tlm_sync_enum r = sockets_.initiator(ini).nb_transport_bw(gp, phase, t);
    if (r == tlm::TLM_ACCEPTED) awaiting_end_resp_[ini] = true;
    wake_all();
}

void AtArbiter::wake_all() {
    for (Queues& q : queues_) q.wake.notify(sc_core::SC_ZERO_TIME);
}

}  // namespace orbvp
