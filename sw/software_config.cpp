#include "sw/software_config.hpp"

namespace orbvp::sw {

const ParamTable<SoftwareConfig>& SoftwareConfig::params() {
    static const auto table =
        ParamTable<SoftwareConfig>()
            .real("slam.search_radius", &SoftwareConfig::slam_search_radius, 24, 1, 10000, "px",
                  "front-end tracking window in level-0 pixels around a feature's previous position (ORB-SLAM's "
                  "motion-model search uses 15 px at level 0 for monocular; 24 leaves slack without a motion model)")
            .integer("slam.max_distance", &SoftwareConfig::slam_max_distance, 64, 0, 256, "bits",
                     "largest Hamming distance of a tracked match (a quarter of the 256 bits, the usual ORB-SLAM bound "
                     "is "
                     "50-100)")
            .choice("cpu.dmi", &SoftwareConfig::cpu_dmi, {{"on", true}, {"off", false}},
                    "the ARM reads feature records through a DMI pointer to DDR (fast; those reads are then not "
                    "in the DDR's activity counters) or through bus transactions")
            .real("cpu.clock_hz", &SoftwareConfig::cpu_clock_hz, 2.26e9, 1e6, 1e10, "Hz",
                  "ARM core clock (paper's baseline: Krait at 2.26 GHz)")
            .nest(&SoftwareConfig::frontend, FrontendCost::params())
            .nest(&SoftwareConfig::sw_orb, SoftwareOrbCost::params())
            .real("driver.irq_timeout_ms", &SoftwareConfig::driver_irq_timeout_ms, 50, 0.01, 1e6, "ms",
                  "how long the driver waits for the completion interrupt before it reads STATUS and resets: 5x the "
                  "slowest bundled frame (fang2017, 10.5 ms) so a good frame never times out, under 2 camera periods "
                  "at 30 FPS so a lost interrupt costs one frame (assumption)")
            .range(30, 66, "assumption: 3x the slowest frame to 2 camera periods at 30 FPS")
            .choice("driver.mode", &SoftwareConfig::driver_per_level, {{"command_list", false}, {"per_level", true}},
                    "command_list: the driver writes one command list that runs every level without the core; "
                    "per_level: for each level it writes the level's commands, starts (CTRL.CONTINUE after level "
                    "0) and waits for the level's interrupt, as simple designs are driven from the ARM: each "
                    "level then pays the software's bus accesses and its interrupt wait")
            .choice("cpu.core", &SoftwareConfig::cpu_core, {{"krait", "krait"}, {"core_i5", "core_i5"}},
                    "processor whose active/idle power (technology file cpu.*) the ARM-side software runs on")
            .choice("cpu.model", &SoftwareConfig::cpu_iss, {{"task", false}, {"iss", true}},
                    "task: cpu0 runs sw/ as host C++ with declared CPU cycles; iss: cpu0 runs the firmware "
                    "(cpu.firmware) as ARM machine code on a Cortex-A9 instruction-set simulator, timed by the "
                    "instructions it executes (docs/iss.md)")
            .file("cpu.firmware", &SoftwareConfig::cpu_firmware, "",
                  "ELF the instruction-set simulator loads with cpu.model=iss; empty = the bundled build of sw/ "
                  "(sw/firmware: the driver's firmware, or with extractor.engine=arm the reference ORB's kernels)")
            .real("cpu.cpi", &SoftwareConfig::cpu_cpi, 1.5, 0.5, 10, "cycles/instruction",
                  "cycles per instruction of the firmware on the ISS, caches hit (bus accesses add their own "
                  "latency); assumption: a dual-issue out-of-order Cortex-A9 runs integer code at 1-2 CPI")
            .range(1, 2, "assumption: Cortex-A9 CPI on cache-resident integer code")
            .real("cpu.runaway_instructions", &SoftwareConfig::cpu_runaway_instructions, 1e9, 1e3, 1e12, "instructions",
                  "the ISS stops the run when the firmware executes this many instructions without touching a "
                  "device, its port or a WFI that sleeps (a runaway loop); the bundled firmware's longest stretch, one "
                  "frame's tracking, is under 2e7");
    return table;
}

}  // namespace orbvp::sw
