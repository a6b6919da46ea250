#include "tlm/protocol_checker.hpp"

#include <cstdio>

namespace orbvp {
namespace {

const char* command_name(tlm::tlm_command c) {
    switch (c) {
    case tlm::TLM_READ_COMMAND: return "READ";
    case tlm::TLM_WRITE_COMMAND: return "WRITE";
    case tlm::TLM_IGNORE_COMMAND: return "IGNORE";
    }
    return "INVALID";
}

bool valid_command(tlm::tlm_command c) {
    return c == tlm::TLM_READ_COMMAND || c == tlm::TLM_WRITE_COMMAND || c == tlm::TLM_IGNORE_COMMAND;
}

}  // namespace

ProtocolChecker::ProtocolChecker(sc_core::sc_module_name name, bool report_errors)
    : sc_module(name), target_socket("target_socket"), initiator_socket("initiator_socket"), report_(report_errors) {
    target_socket.register_b_transport(this, &ProtocolChecker::b_transport);
    target_socket.register_nb_transport_fw(this, &ProtocolChecker::nb_transport_fw);
    initiator_socket.register_nb_transport_bw(this, &ProtocolChecker::nb_transport_bw);
    target_socket.register_transport_dbg(this, &ProtocolChecker::transport_dbg);
    target_socket.register_get_direct_mem_ptr(this, &ProtocolChecker::get_direct_mem_ptr);
    initiator_socket.register_invalidate_direct_mem_ptr(this, &ProtocolChecker::invalidate_direct_mem_ptr);
}

void ProtocolChecker::clear() {
    count_ = 0;
    checked_ = 0;
    messages_.clear();
    in_flight_.clear();
    awaiting_end_req_ = awaiting_end_resp_ = nullptr;
}

void ProtocolChecker::violation(const char* where, const tlm::tlm_generic_payload* gp, const std::string& rule) {
    ++count_;
    std::string msg = std::string(name()) + ": " + where + ": " + rule;
    if (gp != nullptr) {
        char buf[96];
        std::snprintf(buf, sizeof buf, " [%s address 0x%llx length %u] at ", command_name(gp->get_command()),
                      static_cast<unsigned long long>(gp->get_address()), gp->get_data_length());
        msg += buf + sc_core::sc_time_stamp().to_string();
    }
    if (messages_.size() < max_recorded) messages_.push_back(msg);
    if (report_) SC_REPORT_ERROR("orbvp/protocol_checker", msg.c_str());
}

ProtocolChecker::Frozen ProtocolChecker::freeze(const tlm::tlm_generic_payload& gp) {
    return {gp.get_command(),         gp.get_address(),         gp.get_data_ptr(),          gp.get_data_length(),
            gp.get_streaming_width(), gp.get_byte_enable_ptr(), gp.get_byte_enable_length()};
}

void ProtocolChecker::check_request(const char* where, const tlm::tlm_generic_payload& gp) {
    if (!valid_command(gp.get_command())) violation(where, &gp, "command is not READ, WRITE or IGNORE");
    if (gp.get_response_status() != tlm::TLM_INCOMPLETE_RESPONSE)
        violation(where, &gp, "response status is not TLM_INCOMPLETE_RESPONSE on entry");
    if (gp.get_data_ptr() == nullptr) violation(where, &gp, "data pointer is null");
    const unsigned len = gp.get_data_length();
    if (len == 0) violation(where, &gp, "data length is 0");
    const unsigned sw = gp.get_streaming_width();
    if (sw == 0) violation(where, &gp, "streaming width is 0");
    else if (sw > len) violation(where, &gp, "streaming width exceeds data length");
    else if (len % sw != 0) violation(where, &gp, "streaming width does not divide data length");
    if (const unsigned char* be = gp.get_byte_enable_ptr()) {
        const unsigned be_len = gp.get_byte_enable_length();
        if (be_len == 0) violation(where, &gp, "byte enable pointer set with byte enable length 0");
        else if (be_len > len) violation(where, &gp, "byte enable length exceeds data length");
        for (unsigned i = 0; i < be_len && i < len; ++i)
            if (be[i] != TLM_BYTE_ENABLED && be[i] != TLM_BYTE_DISABLED) {
                violation(where, &gp, "byte enable value is neither 0x00 nor 0xff");
                break;
            }
    }
    if (gp.is_dmi_allowed()) violation(where, &gp, "DMI hint is true on entry");
}

void ProtocolChecker::check_unchanged(const char* where, const Frozen& b, const tlm::tlm_generic_payload& gp) {
    if (gp.get_command() != b.command) violation(where, &gp, "target modified the command");
    if (gp.get_address() != b.address) violation(where, &gp, "target did not restore the address");
    if (gp.get_data_ptr() != b.data) violation(where, &gp, "target modified the data pointer");
    if (gp.get_data_length() != b.length) violation(where, &gp, "target modified the data length");
    if (gp.get_streaming_width() != b.streaming_width) violation(where, &gp, "target modified the streaming width");
    if (gp.get_byte_enable_ptr() != b.byte_enable || gp.get_byte_enable_length() != b.byte_enable_length)
        violation(where, &gp, "target modified the byte enables");
}

void ProtocolChecker::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    ++checked_;
    check_request("b_transport", gp);
    // sc_time is unsigned, so "non-negative" holds by construction; what can go wrong is a
    // target moving the initiator's local time backwards.
    const sc_core::sc_time delay_in = delay;
    const sc_core::sc_time now_in = sc_core::sc_time_stamp();
    const Frozen before = freeze(gp);
    initiator_socket->b_transport(gp, delay);
    check_unchanged("b_transport", before, gp);
    if (gp.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE)
        violation("b_transport", &gp, "response status still TLM_INCOMPLETE_RESPONSE on return");
    // A target may wait() and consume delay; the local time it returns must not be earlier.
    if (sc_core::sc_time_stamp() + delay < now_in + delay_in)
        violation("b_transport", &gp, "target moved the local time backwards");
}

tlm::tlm_sync_enum ProtocolChecker::nb_transport_fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                                    sc_core::sc_time& t) {
    ++checked_;
    phase_seen(true, gp, phase, t);
    const tlm::tlm_phase sent = phase;
    const tlm::tlm_sync_enum r = initiator_socket->nb_transport_fw(gp, phase, t);
    returned(true, gp, sent, phase, r, t);
    return r;
}

tlm::tlm_sync_enum ProtocolChecker::nb_transport_bw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase,
                                                    sc_core::sc_time& t) {
    ++checked_;
    phase_seen(false, gp, phase, t);
    const tlm::tlm_phase sent = phase;
    const tlm::tlm_sync_enum r = target_socket->nb_transport_bw(gp, phase, t);
    returned(false, gp, sent, phase, r, t);
    return r;
}

void ProtocolChecker::forget(tlm::tlm_generic_payload* gp) {
    in_flight_.erase(gp);
    if (awaiting_end_req_ == gp) awaiting_end_req_ = nullptr;
    if (awaiting_end_resp_ == gp) awaiting_end_resp_ = nullptr;
}

void ProtocolChecker::phase_seen(bool forward, tlm::tlm_generic_payload& gp, const tlm::tlm_phase& phase,
                                 const sc_core::sc_time& t) {
    const char* where = forward ? "nb_transport_fw" : "nb_transport_bw";
    const sc_core::sc_time when = sc_core::sc_time_stamp() + t;
    const bool request_phase = phase == tlm::BEGIN_REQ || phase == tlm::END_RESP;
    if (phase != tlm::BEGIN_REQ && phase != tlm::END_REQ && phase != tlm::BEGIN_RESP && phase != tlm::END_RESP)
        return violation(where, &gp, std::string("unknown phase ") + phase.get_name());
    if (request_phase != forward)
        violation(where, &gp,
                  std::string(phase.get_name()) + " on the " + (forward ? "forward" : "backward") + " path");
    auto it = in_flight_.find(&gp);
    if (phase == tlm::BEGIN_REQ) {
        if (it != in_flight_.end()) violation(where, &gp, "BEGIN_REQ for a transaction already in flight");
        if (awaiting_end_req_ != nullptr)
            violation(where, &gp, "BEGIN_REQ while another request awaits its END_REQ (request exclusion)");
        check_request(where, gp);
        in_flight_[&gp] = {phase, when, freeze(gp)};
        awaiting_end_req_ = &gp;
        return;
    }
    if (it == in_flight_.end())
        return violation(where, &gp,
                         std::string(phase.get_name()) + " for a transaction not in flight (responses per ID)");
    InFlight& f = it->second;
    if (when < f.at)
        violation(where, &gp, std::string(phase.get_name()) + " earlier in time than " + f.phase.get_name());
    const auto order = [](const tlm::tlm_phase& p) {
        return p == tlm::BEGIN_REQ ? 0 : p == tlm::END_REQ ? 1 : p == tlm::BEGIN_RESP ? 2 : 3;
    };
    if (order(phase) <= order(f.phase) || (phase == tlm::END_RESP && f.phase != tlm::BEGIN_RESP))
        violation(where, &gp,
                  std::string(phase.get_name()) + " after " + f.phase.get_name() + " (phases out of order)");
    if (phase == tlm::BEGIN_RESP) {
        if (awaiting_end_resp_ != nullptr && awaiting_end_resp_ != &gp)
            violation(where, &gp, "BEGIN_RESP while another response awaits its END_RESP (response exclusion)");
        check_unchanged(where, f.attributes, gp);
        awaiting_end_resp_ = &gp;
    }
    if (awaiting_end_req_ == &gp && phase != tlm::END_RESP) awaiting_end_req_ = nullptr;  // BEGIN_RESP implies END_REQ
    f.phase = phase;
    f.at = when;
    if (phase == tlm::END_RESP) forget(&gp);
}

void ProtocolChecker::returned(bool forward, tlm::tlm_generic_payload& gp, const tlm::tlm_phase& sent,
                               const tlm::tlm_phase& phase, tlm::tlm_sync_enum r, const sc_core::sc_time& t) {
    const char* where = forward ? "nb_transport_fw" : "nb_transport_bw";
    if (r == tlm::TLM_ACCEPTED) {
        if (phase != sent) violation(where, &gp, "TLM_ACCEPTED returned with a changed phase");
    } else if (r == tlm::TLM_UPDATED) {
        if (phase == sent) violation(where, &gp, "TLM_UPDATED returned without a new phase");
        else phase_seen(!forward, gp, phase, t);
    } else if (r == tlm::TLM_COMPLETED) {
        auto it = in_flight_.find(&gp);
        if (it != in_flight_.end()) {
            if (it->second.phase != tlm::BEGIN_RESP) check_unchanged(where, it->second.attributes, gp);
            if (gp.get_response_status() == tlm::TLM_INCOMPLETE_RESPONSE)
                violation(where, &gp, "TLM_COMPLETED with the response status still TLM_INCOMPLETE_RESPONSE");
        }
        forget(&gp);
    } else {
        violation(where, &gp, "return value is not TLM_ACCEPTED, TLM_UPDATED or TLM_COMPLETED");
    }
}

unsigned ProtocolChecker::transport_dbg(tlm::tlm_generic_payload& gp) {
    ++checked_;
    if (!valid_command(gp.get_command())) violation("transport_dbg", &gp, "command is not READ, WRITE or IGNORE");
    if (gp.get_data_length() > 0 && gp.get_data_ptr() == nullptr)
        violation("transport_dbg", &gp, "data pointer is null");
    const Frozen before = freeze(gp);
    const unsigned n = initiator_socket->transport_dbg(gp);
    if (n > before.length) violation("transport_dbg", &gp, "target returned more bytes than the data length");
    if (gp.get_command() != before.command || gp.get_address() != before.address || gp.get_data_ptr() != before.data ||
        gp.get_data_length() != before.length)
        violation("transport_dbg", &gp, "target modified command, address, data pointer or length");
    return n;
}

bool ProtocolChecker::get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi) {
    ++checked_;
    if (!valid_command(gp.get_command())) violation("get_direct_mem_ptr", &gp, "command is not READ, WRITE or IGNORE");
    const tlm::tlm_command cmd = gp.get_command();
    const sc_dt::uint64 addr = gp.get_address();
    const bool ok = initiator_socket->get_direct_mem_ptr(gp, dmi);
    if (gp.get_command() != cmd || gp.get_address() != addr)
        violation("get_direct_mem_ptr", &gp, "target did not restore command or address");
    if (dmi.get_start_address() > dmi.get_end_address())
        violation("get_direct_mem_ptr", &gp, "DMI range start is above its end");
    if (addr < dmi.get_start_address() || addr > dmi.get_end_address())
        violation("get_direct_mem_ptr", &gp, "DMI range does not contain the requested address");
    if (!ok) return false;
    if (dmi.get_dmi_ptr() == nullptr) violation("get_direct_mem_ptr", &gp, "DMI granted with a null pointer");
    if (dmi.get_granted_access() == tlm::tlm_dmi::DMI_ACCESS_NONE)
        violation("get_direct_mem_ptr", &gp, "DMI granted with access NONE");
    if (cmd == tlm::TLM_READ_COMMAND && !dmi.is_read_allowed())
        violation("get_direct_mem_ptr", &gp, "DMI granted for a read without read access");
    if (cmd == tlm::TLM_WRITE_COMMAND && !dmi.is_write_allowed())
        violation("get_direct_mem_ptr", &gp, "DMI granted for a write without write access");
    return ok;
}

void ProtocolChecker::invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end) {
    ++checked_;
    if (start > end) violation("invalidate_direct_mem_ptr", nullptr, "invalidated range start is above its end");
    target_socket->invalidate_direct_mem_ptr(start, end);
}

}  // namespace orbvp
