// What each block of the accelerator is made of, from its own cost declaration
// (modules/<block>/*_cost.*), for the resource and energy models.
#include "modules/accelerator/orb_accelerator.hpp"
#include "modules/control_unit/control_unit_cost.hpp"
#include "modules/line_buffer/line_buffer_cost.hpp"
#include "tlm/memory_costs.hpp"

namespace orbvp {

std::vector<HardwareCost> OrbAccelerator::costs(const AccelConfig& cfg) const {
    std::vector<HardwareCost> out;
    for (const AcceleratorBlock* b : blocks()) out.push_back(b->cost());
    out.push_back(control_unit_cost(control_unit.bank(), cfg.schedule));
    for (const LineBufferModule* lb : line_buffers())
        out.push_back(line_buffer_cost(lb->basename(), lb->rows(), lb->max_width()));
    for (const OnChipRam* m : memories())
        out.push_back(onchip_ram_cost(m->basename(), m->size(), m == &imem ? 4u : unsigned(cfg.ram_port_bytes)));
    return out;
}

}  // namespace orbvp
