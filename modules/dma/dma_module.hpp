// DMA / bus interface, master side (SystemC): moves the frame from DDR over AXI into the Input
// Buffer and RAM1 (LoadFrame), and the feature records from the Output Buffer to DDR
// (StoreFeatures), in bursts of `dma.burst_bytes` with up to `dma.outstanding` bursts in
// flight, so bus and DDR latencies overlap. Its time is what the bus and DDR answer, or its
// on-chip writes (Input Buffer, then RAM1) where they take longer; it speaks
// b_transport (loosely timed) or the base protocol's phases (approximately timed) through its
// BusMaster. A LoadFrame with count > 0 takes lines [row, row + count) only (input.path =
// camera_stream: the Control Unit asks for each line as extraction needs it, and the camera's
// stream answers when the line has arrived). With output.path=l2 the records leave through the
// ACP-like port (`acp`) into the ARM's L2 cache instead of the bus. With input.path =
// ddr_stream there is no RAM1: a LoadFrame's lines (of any level) go into the Input Buffer's
// line FIFO only (socket ram1, bound to the stream buffer), and a WriteBack takes a resized
// line from the write-back buffer to DDR, where it is the next level's stream.
#pragma once
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "tlm/bus_master.hpp"

namespace orbvp {

class DmaModule : public AcceleratorBlock {
public:
    BusMaster axi;  // its socket binds to the interconnect
    BusMaster acp;  // binds to the L2 cache's accelerator coherency port
    MemorySocket input_buffer, ram1, output_buffer;
    OptionalMemorySocket writeback;  // input.path=ddr_stream: the write-back buffer

    DmaModule(sc_core::sc_module_name name, const AccelConfig& cfg);
    HardwareCost cost() const override;

private:
    void execute(BlockCommand& c) override;
    // Reads (or writes) `lines` lines of `line_bytes` at DDR `address` (lines `stride` apart)
    // into (from) `data` in bursts. A burst goes out once a slot is free and its data is ready:
    // ready(offset, n) says when bytes [offset, offset+n) of `data` are (writes; `issue` for
    // reads). When line y has fully arrived, on_line(y, time) is called. Returns the time the
    // last burst completed; sets c.error on a bus error.
    template <class Ready, class OnLine>
    sc_core::sc_time stream(BusMaster& port, tlm::tlm_command cmd, std::uint64_t address, std::uint64_t stride,
                            unsigned line_bytes, unsigned lines, std::uint8_t* data, BlockCommand& c, Ready ready,
                            OnLine on_line);

    // Writes `bytes` from on-chip memory `from` (at `from_base`) to `address` over `port`;
    // returns when the last burst completed.
    template <class Socket>
    sc_core::sc_time write_out(BusMaster& port, Socket& from, std::uint64_t from_base, std::uint64_t address,
                               unsigned bytes, std::vector<std::uint8_t>& buffer, BlockCommand& c);
    struct Slot {
        tlm::tlm_generic_payload gp;
        bool busy = false;
        unsigned line = 0;
    };
    std::vector<Slot> slots_;  // one payload per burst in flight
    std::uint64_t beat_cycles(unsigned length) const;
    // A LoadFrame's on-chip side: lines go to the Input Buffer, then to RAM1, one after the
    // other; `span` is the chain's length, made of the waits for a line's bursts, the Input
    // Buffer's writes and RAM1's writes (conflicts included).
    struct OnChip {
        std::uint64_t span = 0, data_wait = 0, input_buffer = 0, ram1 = 0;
    };
    // Accounts a transfer's time to its causes: an AXI transfer of `length` bytes (bus + the
    // far end: DDR, camera or L2, stall cause `far`) beside the on-chip writes `chip`; sets
    // c.bound_by to what set the command's end and returns its cycles.
    std::uint64_t external(std::uint64_t bus_and_far, unsigned length, const OnChip& chip, std::size_t far,
                           BlockCommand& c);
    // A frame's lines, a level's records and a written-back line, apart: one buffer for all was
    // regrown and zero-filled to the frame's size at every LOAD_FRAME.
    std::vector<std::uint8_t> frame_, records_, line_;
    std::size_t ev_writeback_bytes_ = 0;  // ddr_stream only
    std::size_t stall_ram1_ = 0;
    std::size_t ev_bursts_, ev_bytes_in_, ev_bytes_out_, stall_ddr_, stall_input_buffer_, stall_camera_, stall_l2_;
    const char* far_name_ = "ddr";  // the far end of the current command
};

}  // namespace orbvp
