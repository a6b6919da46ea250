#include "modules/control_unit/control_unit_cost.hpp"

namespace orbvp {

HardwareCost control_unit_cost(const RegisterBank& bank, const LevelSchedule& schedule) {
    HardwareCost c;
    c.block = "control_unit";
    const auto regs = bank.registers();
    LogicPart& rb = c.part("register_bank");
    for (const Register* r : regs)  // constant registers (ID, VERSION) are wires, the rest flip-flops
        if (r->access() != Access::ReadOnly || r->reset_value() == 0) rb.register_bits += 32;
    rb.mux_bits = 32;
    rb.mux_inputs = int(regs.size());
    rb.lut_functions = double(regs.size());  // one address-match LUT per register
    LogicPart& seq = c.part("sequencer");    // command fetch/decode, level and row counters, the
    seq.lut_functions = 80;                  // synchronized-buffer hold logic, START checks
    seq.adder_bits = 3 * 16 + 2 * 32;        // row/column counters; address-range compares
    seq.register_bits = 3 * 16 + 32 + 16;
    if (schedule.resize_beside_extract()) {  // resize row counter, its source-line compare with the lines in RAM1, and
        LogicPart& ov = c.part("resize_sequencer");  // the compare that holds EXTRACT k+1 behind it
        ov.lut_functions = 20;
        ov.adder_bits = 2 * 16;
        ov.register_bits = 2 * 16;
    }
    LogicPart& cyc = c.part("cycle_counter");
    cyc.adder_bits = 64;
    cyc.register_bits = 64;
    return c;  // no activity events: its energy is its clocked logic
}

}  // namespace orbvp
