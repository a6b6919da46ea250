#include "modules/dma/stream_buffer.hpp"

namespace orbvp {

StreamBuffer::StreamBuffer(sc_core::sc_module_name name, int lines, unsigned slot_bytes)
    : sc_core::sc_module(name),
      users("users"),
      ram("ram"),
      tags_(std::size_t(lines > 0 ? lines : 1)),
      slot_bytes_(slot_bytes) {
    users.register_b_transport(this, &StreamBuffer::b_transport);
    users.register_transport_dbg(this, &StreamBuffer::transport_dbg);
    users.register_get_direct_mem_ptr(this, &StreamBuffer::get_direct_mem_ptr);
}

std::int64_t StreamBuffer::resolve(std::uint64_t a, std::uint64_t len) const {
    // A handful of slots: a linear search is what the tag compare in hardware is.
    for (std::size_t s = 0; s < tags_.size(); ++s) {
        const Tag& t = tags_[s];
        if (t.bytes && a >= t.address && a + len <= t.address + t.bytes)
            return std::int64_t(s * slot_bytes_ + (a - t.address));
    }
    return -1;
}

void StreamBuffer::b_transport(int, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) {
    const std::uint64_t a = gp.get_address(), len = gp.get_data_length();
    if (gp.is_write()) {
        // A line enters the next slot; the line held there leaves.
        if (len == 0 || len > slot_bytes_) {
            gp.set_response_status(tlm::TLM_BURST_ERROR_RESPONSE);
            return;
        }
        const std::size_t s = next_;
        next_ = (next_ + 1) % tags_.size();
        tags_[s] = {a, len};
        gp.set_address(s * slot_bytes_);
        ram->b_transport(gp, delay);
        gp.set_address(a);
        return;
    }
    const std::int64_t at = resolve(a, len);
    if (at < 0) {
        ++misses_;
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
        return;
    }
    gp.set_address(std::uint64_t(at));
    ram->b_transport(gp, delay);
    gp.set_address(a);
}

unsigned StreamBuffer::transport_dbg(int, tlm::tlm_generic_payload& gp) {
    const std::uint64_t a = gp.get_address();
    const std::int64_t at = resolve(a, gp.get_data_length());
    if (at < 0 || gp.is_write()) return 0;
    gp.set_address(std::uint64_t(at));
    const unsigned n = ram->transport_dbg(gp);
    gp.set_address(a);
    return n;
}

}  // namespace orbvp
