// The DMA's bursts: their size and how many it keeps in flight.
#pragma once
#include "tlm/config/param_table.hpp"

namespace orbvp {

struct DmaParams {
    int burst_bytes;
    int outstanding;

    DmaParams() { params().set_defaults(*this); }
    static const ParamTable<DmaParams>& params();
};

}  // namespace orbvp
