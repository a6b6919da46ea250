#include "tlm/at_target.hpp"

namespace orbvp {

AtTarget::AtTarget(sc_core::sc_module_name name, Serve serve, Backward backward)
    : sc_core::sc_module(name),
      serve_(std::move(serve)),
      backward_(std::move(backward)),
      requests_("requests"),
      responses_("responses") {
    SC_METHOD(on_request);
    sensitive << requests_.get_event();
    dont_initialize();
    SC_METHOD(on_response);
    sensitive << responses_.get_event();
    dont_initialize();
}

tlm::tlm_sync_enum AtTarget::forward(int port, tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                     sc_core::sc_time& t) {
    if (ports_.size() <= std::size_t(port)) ports_.resize(std::size_t(port) + 1);
    if (phase == tlm::BEGIN_REQ) {
        port_of_[&gp] = port;
        requests_.notify(gp, t);
        phase = tlm::END_REQ;  // accepted at once: requests queue in the target
        return tlm::TLM_UPDATED;
    }
    if (phase == tlm::END_RESP) {
        port_of_.erase(&gp);
        ports_[std::size_t(port)].awaiting_end_resp = false;
        send_responses(port);
        return tlm::TLM_COMPLETED;
    }
    SC_REPORT_ERROR(name(), (std::string("unexpected phase ") + phase.get_name() + " on the forward path").c_str());
    return tlm::TLM_COMPLETED;
}

void AtTarget::on_request() {
    while (tlm::tlm_generic_payload* gp = requests_.get_next_transaction()) responses_.notify(*gp, serve_(*gp));
}

void AtTarget::on_response() {
    while (tlm::tlm_generic_payload* gp = responses_.get_next_transaction()) {
        const int port = port_of_.at(gp);
        ports_[std::size_t(port)].ready.push_back(gp);
        send_responses(port);
    }
}

void AtTarget::send_responses(int port) {
    Port& p = ports_[std::size_t(port)];
    while (!p.awaiting_end_resp && !p.ready.empty()) {
        tlm::tlm_generic_payload* gp = p.ready.front();
        p.ready.pop_front();
        tlm::tlm_phase phase = tlm::BEGIN_RESP;
        sc_core::sc_time t = sc_core::SC_ZERO_TIME;
        const tlm::tlm_sync_enum r = backward_(port, *gp, phase, t);
        if (r == tlm::TLM_COMPLETED || (r == tlm::TLM_UPDATED && phase == tlm::END_RESP)) port_of_.erase(gp);
        else p.awaiting_end_resp = true;
    }
}

}  // namespace orbvp
