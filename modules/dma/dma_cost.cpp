#include "modules/dma/dma_cost.hpp"

namespace orbvp {

HardwareCost dma_cost(const AccelConfig& cfg) {
    HardwareCost c;
    c.block = "dma";
    const int bus_bits = 8 * cfg.bus_width_bytes;
    LogicPart& addr = c.part("address");  // source and destination address counters + burst length
    addr.adder_bits = 32 + 32 + 16;
    addr.register_bits = 32 + 32 + 16;
    addr.lut_functions = 40;  // burst FSM (AW/W/B, AR/R handshakes), 4K-boundary check
    addr.register_bits += 8;
    LogicPart& data = c.part("datapath");  // one bus word in each direction, steered by a 2:1 mux
    data.register_bits = 2 * bus_bits;
    data.mux_bits = bus_bits;
    data.mux_inputs = 2;
    if (cfg.paths.camera_stream()) {  // line counter and the line-request handshake with the Control Unit
        LogicPart& st = c.part("camera_stream");
        st.adder_bits = 16;
        st.register_bits = 16 + 16;
        st.lut_functions = 10;
    }
    if (cfg.paths.ddr_stream()) {
        // The level stream's read side (level base, line counter) and the write-back's (level
        // base, line counter, burst length), and the Input Buffer's line FIFO: a level-line tag
        // per slot and its compare, the slot counter.
        LogicPart& rd = c.part("level_stream");
        rd.adder_bits = 32 + 16 + 32 + 16;
        rd.register_bits = 32 + 16 + 32 + 16 + 16;
        rd.lut_functions = 30;  // the read/write-back interleave, the slot-free handshake with the Control Unit
        LogicPart& fifo = c.part("stream_tags");
        const int slots = cfg.paths.stream_buffer_lines;
        fifo.register_bits = 32 * slots + 8;
        fifo.adder_bits = 32 * slots;  // one address compare per slot
        fifo.mux_bits = 16;            // the hit slot's RAM address
        fifo.mux_inputs = slots;
        c.events["writeback_bytes"] = {{{"datapath", 1.0 / cfg.bus_width_bytes}}, {}, {}};
    }
    if (cfg.paths.output_l2()) {  // a second AXI write master (AW/W/B) on the ACP, with its own address counter
        LogicPart& acp = c.part("acp_port");
        acp.adder_bits = 32;
        acp.register_bits = 32 + 8 + bus_bits;
        acp.lut_functions = 20;
    }
    c.events["bursts"] = {{{"address", 1}}, {}, {}};
    // One bus word per bus.width_bytes bytes.
    c.events["bytes_in"] = {{{"datapath", 1.0 / cfg.bus_width_bytes}}, {}, {}};
    c.events["bytes_out"] = {{{"datapath", 1.0 / cfg.bus_width_bytes}}, {}, {}};
    return c;
}

}  // namespace orbvp
