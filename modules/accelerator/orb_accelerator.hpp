// The ORB accelerator of the paper's Fig. 3 (left): data access part (DMA/bus interface, Input
// Buffer, Output Buffer) and kernel part (Instruction Memory, Control Unit, Feature Extractor:
// resize, RAM1, LB1/RB1 + feature detection, RAM3, orientation, RAM2, LB2/RB2 + Gaussian,
// LB3/RB3 + descriptor), wired by TLM sockets. The line buffers are modules of their own; the
// descriptor's buffer is LB3 or, with descriptor.buffering = whole_image, a RAM for a level. Towards the SoC it has two bus slave ports (the
// register bank and the Instruction Memory), one bus master port (the DMA) and an interrupt.
#pragma once
#include <memory>
#include <vector>
#include <tlm_utils/simple_target_socket.h>

#include "modules/accelerator/accel_config.hpp"
#include "modules/accelerator/block_registry.hpp"
#include "modules/dma/dma_module.hpp"
#include "modules/dma/stream_buffer.hpp"
#include "modules/control_unit/control_unit.hpp"
#include "modules/descriptor/descriptor_module.hpp"
#include "modules/feature_detection/feature_detection_module.hpp"
#include "modules/feature_detection/feature_selection_module.hpp"
#include "modules/gaussian/gaussian_module.hpp"
#include "modules/line_buffer/line_buffer_module.hpp"
#include "modules/orientation/orientation_module.hpp"
#include "modules/ram1/ram1_ports.hpp"
#include "modules/resize/resize_module.hpp"
#include "tlm/hw_cost.hpp"
#include "tlm/onchip_ram.hpp"

namespace orbvp {

class OrbAccelerator : public sc_core::sc_module {
public:
    OrbAccelerator(sc_core::sc_module_name name, const AccelConfig& cfg, std::uint64_t ddr_base,
                   std::uint64_t ddr_size);

    // Bus side.
    tlm_utils::simple_target_socket<ControlUnit>& regs() { return control_unit.regs; }
    tlm_utils::multi_passthrough_target_socket<OnChipRam>& imem_port() { return imem.ports; }
    tlm_utils::simple_initiator_socket<BusMaster>& dma_master() { return dma.axi.socket; }
    // The DMA's ACP-like port to the ARM's L2 (output.path=l2; the SoC binds it). Without that
    // path it ends here, in a port that refuses every access.
    tlm_utils::simple_initiator_socket<BusMaster>& acp_master() { return dma.acp.socket; }
    IrqLine irq;

    // Every part, by its name in the paper, for statistics and tests.
    OnChipRam imem, input_buffer, output_buffer;
    // RAM1 and its port arbiter, every block's way into it; absent with input.path = ddr_stream,
    // whose levels stream through the Input Buffer (stream_buffer) and go back to DDR through
    // the write-back buffer.
    std::unique_ptr<OnChipRam> ram1;
    std::unique_ptr<Ram1Ports> ram1_ports;
    std::unique_ptr<StreamBuffer> stream_buffer;
    std::unique_ptr<OnChipRam> writeback_buffer;
    OnChipRam ram2, ram3;
    LineBufferModule lb1, lb2;  // LB1/RB1 (31 lines), LB2/RB2 (7)
    // LB3/RB3 (descriptor.buffering = synchronized) or the whole-image RAM (whole_image).
    std::unique_ptr<LineBufferModule> lb3;
    std::unique_ptr<OnChipRam> image_ram;
    std::unique_ptr<OnChipRam> patch_buffer;  // descriptor.buffering = decoupled: the queue's patches
    DmaModule dma;
    ResizeModule resize;
    FeatureDetectionModule feature_detection;
    OrientationModule orientation;
    GaussianModule gaussian;
    DescriptorModule descriptor;
    std::unique_ptr<FeatureSelectionModule> feature_selection;  // features.selection = top_n or grid
    ControlUnit control_unit;

    // What a block's level-line socket (its `ram1`) binds to: RAM1's port arbiter, or with
    // input.path = ddr_stream the stream buffer.
    using LevelLines = tlm::tlm_base_target_socket_b<32, tlm::tlm_fw_transport_if<>, tlm::tlm_bw_transport_if<>>;
    LevelLines& level_memory() { return *levels_; }

    // The paper's blocks, then the registered ones (block_registry.hpp).
    std::vector<const AcceleratorBlock*> blocks() const;

private:
    // What the blocks' level-line sockets bind to: RAM1's port arbiter, or the stream buffer
    // (created here, with the write-back buffer, for input.path = ddr_stream).
    LevelLines& level_lines(const AccelConfig& cfg);
    LevelLines* levels_ = nullptr;
    std::vector<std::unique_ptr<AcceleratorBlock>> registered_;
    tlm_utils::simple_target_socket_optional<OrbAccelerator> no_acp_;
    void refuse(tlm::tlm_generic_payload& gp, sc_core::sc_time&) {
        gp.set_response_status(tlm::TLM_ADDRESS_ERROR_RESPONSE);
    }

public:
    std::vector<AcceleratorBlock*> blocks();
    std::vector<const OnChipRam*> memories() const;
    std::vector<const LineBufferModule*> line_buffers() const;
    // Every block's and memory's structure and event uses (accelerator_costs.cpp), by the
    // names blocks() and memories() report.
    std::vector<HardwareCost> costs(const AccelConfig& cfg) const;
};

}  // namespace orbvp
