// DMA / bus interface, master side (SystemC): moves the frame from DDR over AXI into the Input
// Buffer and RAM1 (LoadFrame), and the feature records from the Output Buffer to DDR
// (StoreFeatures), in bursts of `dma.burst_bytes`. Its time is what the bus and DDR answer.
#pragma once
#include <vector>

#include "modules/common/accelerator_block.hpp"

namespace orbvp {

class DmaEngine : public AcceleratorBlock {
public:
    MemorySocket axi, input_buffer, ram1, output_buffer;

    DmaEngine(sc_core::sc_module_name name, const AccelConfig& cfg);

private:
    void execute(BlockCommand& c) override;
    // Bursts over AXI; returns cycles.
    std::uint64_t burst_transfer(tlm::tlm_command cmd, std::uint64_t address, std::uint8_t* data, unsigned length,
                                 BlockCommand& c, const sc_core::sc_time& at);
    std::vector<std::uint8_t> buffer_;
    std::size_t ev_bursts_, ev_bytes_in_, ev_bytes_out_;
};

}  // namespace orbvp
