#include "modules/dma/dma_params.hpp"

namespace orbvp {

const ParamTable<DmaParams>& DmaParams::params() {
    static const auto table = ParamTable<DmaParams>()
                                  .integer("dma.burst_bytes", &DmaParams::burst_bytes, 128, 8, 4096, "bytes",
                                           "bytes per DMA burst: 16 beats of 64 bits, a common AXI burst")
                                  .integer("dma.outstanding", &DmaParams::outstanding, 4, 1, 64, "bursts",
                                           "DMA bursts in flight (assumption; 1 serialises every burst's bus and DDR "
                                           "latency); at "
                                           "most bus.max_outstanding")
                                  .range(2, 8, "assumption: at most bus.max_outstanding's low end, 8");
    return table;
}

}  // namespace orbvp
