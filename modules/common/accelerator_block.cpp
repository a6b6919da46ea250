#include "modules/common/accelerator_block.hpp"

namespace orbvp {

AcceleratorBlock::AcceleratorBlock(sc_core::sc_module_name name, const AccelConfig& cfg)
    : sc_core::sc_module(name), cmd("cmd"), cfg_(cfg), period_(sc_core::sc_time(1.0 / cfg.clock_hz, sc_core::SC_SEC)) {
    cmd.register_b_transport(this, &AcceleratorBlock::b_transport);
}

std::uint64_t AcceleratorBlock::cycles_of(const sc_core::sc_time& t) const {
    return std::uint64_t(t / period_ + 0.5);
}

std::uint64_t AcceleratorBlock::access(MemorySocket& s, tlm::tlm_command command, std::uint64_t address, void* data,
                                       unsigned length, BlockCommand& c, const sc_core::sc_time& at) {
    tlm::tlm_generic_payload& gp = payload_;  // reused: a payload's construction allocates
    gp.set_command(command);
    gp.set_address(address);
    gp.set_data_ptr(static_cast<unsigned char*>(data));
    gp.set_data_length(length);
    gp.set_streaming_width(length);
    gp.set_byte_enable_ptr(nullptr);
    gp.set_dmi_allowed(false);
    gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
    sc_core::sc_time d = at;
    s->b_transport(gp, d);
    if (!gp.is_response_ok()) c.error = true;
    return cycles_of(d - at);
}

void AcceleratorBlock::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    BlockCommand* c = gp.get_extension<BlockCommand>();
    if (!c) {
        gp.set_response_status(tlm::TLM_GENERIC_ERROR_RESPONSE);
        return;
    }
    c->cycles = 0;
    execute(*c, delay);
    busy_cycles_ += c->cycles;
    delay += period_ * double(c->cycles);
    gp.set_response_status(c->error ? tlm::TLM_GENERIC_ERROR_RESPONSE : tlm::TLM_OK_RESPONSE);
}

}  // namespace orbvp
