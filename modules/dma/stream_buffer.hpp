// The Input Buffer as the line FIFO of input.path = ddr_stream (SystemC), in front of its RAM.
// Without RAM1 the blocks still address a level's line y at ram1_offset(k) + y * width (the
// level-line address space the Control Unit and the blocks share); here that address resolves
// to the slot holding the line. The DMA writes whole lines, each into the next slot in turn
// (the oldest line leaves); detection, the Gaussian stage and the resize read them. A read of a
// line not held (overwritten, or not yet arrived) is an error response: the Control Unit's
// flow control must keep every line until its last reader has taken it. No DMI: each access
// needs its slot looked up.
#pragma once
#include <cstdint>
#include <systemc>
#include <tlm>
#include <tlm_utils/multi_passthrough_target_socket.h>
#include <tlm_utils/simple_initiator_socket.h>
#include <vector>

namespace orbvp {

class StreamBuffer : public sc_core::sc_module {
public:
    tlm_utils::multi_passthrough_target_socket<StreamBuffer> users;  // the DMA and the blocks
    tlm_utils::simple_initiator_socket<StreamBuffer> ram;            // to the Input Buffer's RAM

    // lines: slots of `slot_bytes` (frame.max_width) each.
    StreamBuffer(sc_core::sc_module_name name, int lines, unsigned slot_bytes);

    int lines() const { return int(tags_.size()); }
    std::uint64_t misses() const { return misses_; }  // reads of a line not held (error responses)

private:
    void b_transport(int id, tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(int id, tlm::tlm_generic_payload& gp);
    bool get_direct_mem_ptr(int, tlm::tlm_generic_payload&, tlm::tlm_dmi& dmi) {
        dmi.allow_none();
        return false;
    }
    // The RAM address of [a, a + len) if one slot holds it, else -1.
    std::int64_t resolve(std::uint64_t a, std::uint64_t len) const;

    struct Tag {
        std::uint64_t address = 0, bytes = 0;  // the line held: level-line address and length (0: empty)
    };
    std::vector<Tag> tags_;
    unsigned slot_bytes_;
    std::size_t next_ = 0;  // the slot the next line goes to
    std::uint64_t misses_ = 0;
};

}  // namespace orbvp
