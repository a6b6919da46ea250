// A plain base-protocol transaction (no byte enables, no streaming), made ready to send: the
// one way every initiator of the platform fills a generic payload.
#pragma once
#include <cstdint>
#include <tlm>

namespace orbvp {

inline void prepare_payload(tlm::tlm_generic_payload& gp, tlm::tlm_command command, std::uint64_t address, void* data,
                            unsigned length) {
    gp.set_command(command);
    gp.set_address(address);
    gp.set_data_ptr(static_cast<unsigned char*>(data));
    gp.set_data_length(length);
    gp.set_streaming_width(length);
    gp.set_byte_enable_ptr(nullptr);
    gp.set_dmi_allowed(false);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
}

}  // namespace orbvp
