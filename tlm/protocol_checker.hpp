#pragma once
// Pass-through monitor for one TLM-2.0 link that checks base-protocol rules on every
// b_transport, transport_dbg, DMI request and DMI invalidation (SystemC from Debian ships no
// base-protocol checker). Insert it between any initiator and target in tests or debug builds.
// Violations are counted and their messages kept; optionally each one is also reported with
// SC_REPORT_ERROR (which throws by default).
//
// Project rules stricter than IEEE 1666: streaming width must not exceed the data length and
// must divide it; byte enables must be 0x00 or 0xff and their length must not exceed the data
// length; the DMI hint must be false on entry.

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <cstdint>
#include <string>
#include <vector>

namespace orbvp {

class ProtocolChecker : public sc_core::sc_module {
public:
    tlm_utils::simple_target_socket<ProtocolChecker> target_socket;        // the initiator binds here
    tlm_utils::simple_initiator_socket<ProtocolChecker> initiator_socket;  // bind to the target

    explicit ProtocolChecker(sc_core::sc_module_name name, bool report_errors = false);

    const std::vector<std::string>& violations() const { return messages_; }  // first max_recorded
    std::uint64_t violation_count() const { return count_; }
    std::uint64_t checked() const { return checked_; }  // calls seen on all interfaces
    void clear();
    void set_report_errors(bool on) { report_ = on; }
    static constexpr std::size_t max_recorded = 1000;

private:
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& dmi);
    void invalidate_direct_mem_ptr(sc_dt::uint64 start, sc_dt::uint64 end);

    // Attributes the target must hand back unchanged.
    struct Frozen {
        tlm::tlm_command command;
        sc_dt::uint64 address;
        unsigned char* data;
        unsigned length;
        unsigned streaming_width;
        unsigned char* byte_enable;
        unsigned byte_enable_length;
    };
    static Frozen freeze(const tlm::tlm_generic_payload& gp);
    void check_request(const char* where, const tlm::tlm_generic_payload& gp);
    void check_unchanged(const char* where, const Frozen& before, const tlm::tlm_generic_payload& gp);
    void violation(const char* where, const tlm::tlm_generic_payload* gp, const std::string& rule);

    bool report_;
    std::uint64_t count_ = 0;
    std::uint64_t checked_ = 0;
    std::vector<std::string> messages_;
};

}  // namespace orbvp
