// Faults the driver must survive (fault.*): on a chosen frame of the scenario, the DDR answers
// one of the accelerator's DMA bursts with an error (an uncorrectable ECC error: AXI SLVERR),
// the completion interrupt is lost, or the camera overruns the buffer being read. Each is armed
// when the Control Unit starts the chosen frame (the frame whose pixels are in the buffer at
// FRAME_ADDR), so it hits exactly that frame whatever the schedule; a frame the task never
// processes (the camera overwrote it first) gets no fault, and the report counts what fired.
#pragma once
#include <cstdint>

#include "tlm/config/param_table.hpp"

namespace orbvp {

class Soc;

struct FaultConfig {
    int dma_error_frame, irq_drop_frame, camera_overrun_frame;  // -1: none
    FaultConfig() { params().set_defaults(*this); }
    static const ParamTable<FaultConfig>& params();
    bool any() const { return dma_error_frame >= 0 || irq_drop_frame >= 0 || camera_overrun_frame >= 0; }

    // Before simulating: every fault frame is one of the scenario's `frames`, and faults need
    // the accelerator (extractor.engine=accelerator). Throws ParamError naming the key.
    void check(const ParamSet& p, int frames) const;
};

// What fired during a run.
struct FaultCounts {
    int dma_error = 0, irq_drop = 0, camera_overrun = 0;
    int total() const { return dma_error + irq_drop + camera_overrun; }
};

class FaultInjector {
public:
    FaultInjector(Soc& soc, const FaultConfig& cfg);
    const FaultCounts& injected() const { return injected_; }

private:
    void on_frame_start();
    Soc& soc_;
    FaultConfig cfg_;
    FaultCounts injected_;
};

}  // namespace orbvp
