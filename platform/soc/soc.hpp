// The SoC of the paper's Fig. 3 (right): an ARM core running the software task model, the
// camera, DDR and the ORB accelerator on one AXI interconnect, with a background bus master.
//   initiators: cpu0 (port 0), camera (port 1), accelerator DMA (port 2), traffic (port 3)
//   0x40000000 ORB registers | 0x40001000 ORB Instruction Memory | 0x41000000 camera registers
//   0x42000000 camera stream (input.path=camera_stream) | 0x80000000 DDR: frame buffer 0, frame
//   buffer 1, feature records, background region
// The ARM's L2 cache sits beside the bus: the DMA's ACP port and the core's look-ups reach it
// directly; with output.path=l2 the records go there instead of over the bus to DDR.
// With cfg.debug_protocol_check a ProtocolChecker sits on every link between a master and the bus and
// between the bus and a target; a violation stops the simulation (SC_REPORT_ERROR).
#pragma once
#include <memory>
#include <vector>

#include "modules/accelerator/orb_accelerator.hpp"
#include "platform/soc/arm_core.hpp"
#include "platform/soc/frame_source.hpp"
#include "platform/soc/soc_config.hpp"
#include "platform/soc/traffic_generator.hpp"
#include "tlm/ddr_memory.hpp"
#include "tlm/interconnect/axi_interconnect.hpp"
#include "tlm/l2_cache.hpp"
#include "tlm/protocol_checker.hpp"

namespace orbvp {

class Soc : public sc_core::sc_module {
public:
    Soc(sc_core::sc_module_name name, const SocConfig& cfg, FrameSequence frames);

    const SocConfig& cfg;
    AxiInterconnect bus;
    DdrMemory ddr;
    L2Cache l2;
    OrbAccelerator orb;
    FrameSource camera;
    ArmCore cpu0;
    TrafficGenerator traffic;

    // Initiator names by interconnect port, for reports.
    static const std::vector<std::string>& initiator_names();
    const std::vector<std::unique_ptr<ProtocolChecker>>& checkers() const { return checkers_; }
    std::uint64_t protocol_violations() const;
    std::string first_violation() const;

private:
    template <class From, class To>
    void link(From& from, To& to, const std::string& name);
    std::vector<std::unique_ptr<ProtocolChecker>> checkers_;
};

}  // namespace orbvp
