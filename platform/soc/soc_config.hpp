// The SoC around the accelerator: DDR, bus, camera, timing style. Declared next to the
// accelerator's keys so one parameter set holds everything a run used.
#pragma once
#include <string>

#include "modules/accelerator/accel_config.hpp"
#include "platform/soc/fault_injector.hpp"
#include "platform/soc/traffic_generator.hpp"
#include "sw/software_orb.hpp"
#include "tlm/ddr_timing.hpp"
#include "tlm/l2_cache.hpp"
#include "tlm/timing_style.hpp"

namespace orbvp {

struct SocConfig {
    AccelConfig accel;
    std::uint64_t ddr_base = 0x80000000ull;
    std::uint64_t ddr_bytes = 64ull << 20;
    DdrTimingParams ddr;
    int bus_max_outstanding = 8;
    TrafficConfig traffic;        // the background bus master
    bool protocol_check = false;  // a ProtocolChecker on every bus link
    double camera_fps = 30;
    int camera_vblank_lines = 45;  // input.path=camera_stream: blanking line periods per frame
    L2Params l2;                   // the ARM's L2 (output.path=l2)
    TimingStyle timing = TimingStyle::LooselyTimed;
    double quantum_ns = 1000;
    std::string technology;  // technology file (energy and resource costs)
    std::string technology_origin;  // where power.technology was set (file:line, --set ...), for errors
    bool clock_gating_idle = false;
    std::string cpu_core = "krait";
    double power_window_us = 100;
    bool software_orb = false;            // extractor.engine = arm: ORB in software on cpu0
    sw::SoftwareOrbCost software_orb_cost;
    double slam_search_radius = 24;
    int slam_max_distance = 64;
    bool cpu_dmi = true;
    double cpu_clock_hz = 2.26e9;
    double cpu_cycles_per_feature = 150, cpu_cycles_per_distance = 12;
    FaultConfig fault;
    double driver_irq_timeout_s = 0.05;  // driver.irq_timeout_ms

    // Address map.
    static constexpr std::uint64_t kOrbRegsBase = 0x40000000ull, kOrbRegsSize = 0x1000;
    static constexpr std::uint64_t kOrbImemBase = 0x40001000ull, kOrbImemSize = 0x400;
    static constexpr std::uint64_t kCameraRegsBase = 0x41000000ull, kCameraRegsSize = 0x100;
    static constexpr std::uint64_t kCameraStreamBase = 0x42000000ull;  // two windows of frame_buffer_bytes()
    std::uint64_t frame_buffer(int i) const { return ddr_base + std::uint64_t(i) * frame_buffer_bytes(); }
    std::uint64_t frame_buffer_bytes() const { return std::uint64_t(accel.max_width) * accel.max_height; }
    std::uint64_t output_buffer() const { return frame_buffer(2); }
    sc_core::sc_time bus_period() const { return sc_core::sc_time(1.0 / accel.bus_clock_hz, sc_core::SC_SEC); }
    int output_capacity() const { return accel.orb.levels * accel.orb.max_per_level; }
    // The background master's own DDR region, after the output (4 KiB aligned).
    std::uint64_t traffic_buffer() const {
        return (output_buffer() + std::uint64_t(output_capacity()) * 48 + 4095) / 4096 * 4096;
    }

    static void declare(ParamSet& p);
    static SocConfig from(const ParamSet& p);
    // Throws ParamError, before a simulation, when a width x height frame cannot finish within
    // driver.irq_timeout_ms: every frame would time out, and one stopped by SOFT_RESET amid a
    // command of hundreds of milliseconds outlasts the driver's wait for it.
    void check_frame_time(int width, int height) const;
};

}  // namespace orbvp
