// What the ARM-side software is and costs: the core it runs on, the driver's patience, the SLAM
// front end's tracking window and CPU time, and the software ORB baseline's cost model. The
// fields follow their keys (cpu.clock_hz: cpu_clock_hz).
#pragma once
#include <string>

#include "sw/frame_task.hpp"
#include "sw/software_orb.hpp"
#include "tlm/config/param_table.hpp"

namespace orbvp::sw {

struct SoftwareConfig {
    double slam_search_radius;
    int slam_max_distance;
    bool cpu_dmi;
    double cpu_clock_hz;
    FrontendCost frontend;
    SoftwareOrbCost sw_orb;
    double driver_irq_timeout_ms;
    bool driver_per_level;  // driver.mode = per_level
    std::string cpu_core;   // the technology file's cpu.<core>.* coefficients
    bool cpu_iss;           // cpu.model: iss (the firmware on the instruction-set simulator) or task
    std::string cpu_firmware;
    double cpu_cpi;
    double cpu_runaway_instructions;

    SoftwareConfig() { params().set_defaults(*this); }
    static const ParamTable<SoftwareConfig>& params();
    double driver_irq_timeout_s() const { return driver_irq_timeout_ms * 1e-3; }
};

}  // namespace orbvp::sw
