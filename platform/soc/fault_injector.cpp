#include "platform/soc/fault_injector.hpp"

#include "modules/control_unit/register_map.hpp"
#include "platform/soc/soc.hpp"

namespace orbvp {

const ParamTable<FaultConfig>& FaultConfig::params() {
    static const auto table =
        ParamTable<FaultConfig>()
            .integer("fault.dma_error_frame", &FaultConfig::dma_error_frame, -1, -1, 1 << 20, "frame",
                     "frame (0-based) one of whose DMA reads the DDR answers with an error response (an uncorrectable "
                     "ECC error): ERROR_CODE 8; -1 = none")
            .integer("fault.irq_drop_frame", &FaultConfig::irq_drop_frame, -1, -1, 1 << 20, "frame",
                     "frame whose completion interrupt is lost: the driver's wait times out (driver.irq_timeout_ms); "
                     "-1 = none")
            .integer("fault.camera_overrun_frame", &FaultConfig::camera_overrun_frame, -1, -1, 1 << 20, "frame",
                     "frame during whose processing the camera writes its next image into that frame's buffer (a "
                     "missed buffer flip, counted in the camera's OVERRUNS): the frame is dropped; -1 = none");
    return table;
}

void FaultConfig::check(const ParamSet& p, int frames) const {
    const std::string& engine = p.get_text(key_of(&SocConfig::extractor_engine));
    for (const auto member :
         {&FaultConfig::dma_error_frame, &FaultConfig::irq_drop_frame, &FaultConfig::camera_overrun_frame}) {
        const int frame = this->*member;
        if (frame < 0) continue;
        const std::string& key = key_of(member);
        if (frame >= frames)
            throw p.invalid(key, "a frame of the scenario, 0.." + std::to_string(frames - 1) + " (or -1: none)");
        if (engine != "accelerator")
            throw p.invalid(key, "-1 with extractor.engine=" + engine +
                                     " (faults are injected into the accelerator's frames)");
    }
}

FaultInjector::FaultInjector(Soc& soc, const FaultConfig& cfg) : soc_(soc), cfg_(cfg) {
    if (cfg_.any())
        soc_.orb.control_unit.on_busy_change([this](bool busy) {
            if (busy && !soc_.orb.control_unit.continuing()) on_frame_start();  // once a frame
        });
}

void FaultInjector::on_frame_start() {
    const RegisterBank& regs = soc_.orb.control_unit.bank();
    const std::uint64_t frame_addr = regs.read(reg::FRAME_ADDR);
    const int frame = soc_.camera.frame_in_buffer(frame_addr);
    if (frame < 0) return;
    if (frame == cfg_.dma_error_frame) {
        // The frame's middle line: the LOAD_FRAME DMA reads it a few hundred microseconds in.
        const std::uint64_t line = regs.read(reg::FRAME_HEIGHT) / 2;
        soc_.ddr.inject_read_error(frame_addr - soc_.cfg.ddr_base + line * regs.read(reg::FRAME_STRIDE));
        ++injected_.dma_error;
    }
    if (frame == cfg_.irq_drop_frame) {
        soc_.orb.irq.lose_next_raise();
        ++injected_.irq_drop;
    }
    if (frame == cfg_.camera_overrun_frame) {
        soc_.camera.inject_overrun(frame_addr);
        ++injected_.camera_overrun;
    }
}

}  // namespace orbvp
