#include "platform/soc/fault_injector.hpp"

#include "modules/control_unit/register_map.hpp"
#include "platform/soc/soc.hpp"

namespace orbvp {

void FaultConfig::declare(ParamSet& p) {
    p.declare_int("fault.dma_error_frame", -1, -1, 1 << 20,
                  "frame (0-based) one of whose DMA reads the DDR answers with an error response (an uncorrectable "
                  "ECC error): ERROR_CODE 8; -1 = none");
    p.declare_int("fault.irq_drop_frame", -1, -1, 1 << 20,
                  "frame whose completion interrupt is lost: the driver's wait times out (driver.irq_timeout_ms); "
                  "-1 = none");
    p.declare_int("fault.camera_overrun_frame", -1, -1, 1 << 20,
                  "frame during whose processing the camera writes its next image into that frame's buffer (a "
                  "missed buffer flip, counted in the camera's OVERRUNS): the frame is dropped; -1 = none");
}

FaultConfig FaultConfig::from(const ParamSet& p) {
    FaultConfig c;
    c.dma_error_frame = int(p.get_int("fault.dma_error_frame"));
    c.irq_drop_frame = int(p.get_int("fault.irq_drop_frame"));
    c.camera_overrun_frame = int(p.get_int("fault.camera_overrun_frame"));
    return c;
}

void FaultConfig::check(const ParamSet& p, int frames) const {
    for (const auto& [key, frame] : {std::pair{"fault.dma_error_frame", dma_error_frame},
                                     std::pair{"fault.irq_drop_frame", irq_drop_frame},
                                     std::pair{"fault.camera_overrun_frame", camera_overrun_frame}}) {
        if (frame < 0) continue;
        if (frame >= frames)
            throw p.invalid(key, "a frame of the scenario, 0.." + std::to_string(frames - 1) + " (or -1: none)");
        if (p.get_text("extractor.engine") != "accelerator")
            throw p.invalid(key, "-1 with extractor.engine=" + p.get_text("extractor.engine") +
                                     " (faults are injected into the accelerator's frames)");
    }
}

FaultInjector::FaultInjector(Soc& soc, const FaultConfig& cfg) : soc_(soc), cfg_(cfg) {
    if (cfg_.any()) soc_.orb.control_unit.on_busy_change([this](bool busy) {
        if (busy) on_frame_start();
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
