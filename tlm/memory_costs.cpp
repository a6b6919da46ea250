#include "tlm/memory_costs.hpp"

namespace orbvp {

HardwareCost onchip_ram_cost(const std::string& name, std::uint64_t bytes, unsigned port_bytes) {
    HardwareCost c;
    c.block = name;
    c.memories.push_back({"array", int(8 * port_bytes), (bytes + port_bytes - 1) / port_bytes});
    // A transaction of len bytes is ceil(len / port) port-wide accesses: costed per byte.
    c.events["reads"] = {{}, {}, {}};
    c.events["writes"] = {{}, {}, {}};
    c.events["read_bytes"] = {{}, {{"array", 1.0 / port_bytes}}, {}};
    c.events["write_bytes"] = {{}, {{"array", 1.0 / port_bytes}}, {}};
    return c;
}

HardwareCost ddr_cost() {
    HardwareCost c;
    c.block = "ddr";
    c.events["reads"] = {{}, {}, {}};  // counted as transactions
    c.events["writes"] = {{}, {}, {}};
    c.events["transactions"] = {{}, {}, {{"ddr.pj_per_transaction", 1}}};
    c.events["read_bytes"] = {{}, {}, {{"ddr.pj_per_byte", 1}, {"io.pj_per_byte", 1}}};
    c.events["write_bytes"] = {{}, {}, {{"ddr.pj_per_byte", 1}, {"io.pj_per_byte", 1}}};
    return c;
}

HardwareCost l2_cost(unsigned line_bytes) {
    HardwareCost c;
    c.block = "l2";
    c.events["acp_writes"] = {{}, {}, {}};  // counted as transactions; their bytes are costed
    c.events["acp_bytes"] = {{}, {}, {{"l2.pj_per_byte", 1}}};
    c.events["cpu_hits"] = {{}, {}, {{"l2.pj_per_byte", double(line_bytes)}}};  // a hit reads a whole line
    c.events["cpu_misses"] = {{}, {}, {}};                                      // the miss is a DDR read, costed there
    return c;
}

HardwareCost axi_cost(unsigned bus_bytes, unsigned initiators) {
    HardwareCost c;
    c.block = "axi";
    LogicPart& data = c.part("data_path");  // read and write data steered between the initiators
    data.mux_bits = 2.0 * 8 * bus_bytes;
    data.mux_inputs = int(initiators);
    data.register_bits = 2.0 * 8 * bus_bytes;
    LogicPart& addr = c.part("address_path");  // address mux, decoder, round-robin arbiter
    addr.mux_bits = 32;
    addr.mux_inputs = int(initiators);
    addr.adder_bits = 4 * 32;  // range compares of the four targets
    addr.register_bits = 32 + 8;
    addr.lut_functions = 16;
    c.events["beats"] = {{{"data_path", 1}}, {}, {}};
    c.events["transactions"] = {{{"address_path", 1}}, {}, {}};
    return c;
}

}  // namespace orbvp
