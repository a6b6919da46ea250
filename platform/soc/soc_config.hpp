// The SoC around the accelerator: DDR, bus, camera, timing style. Declared next to the
// accelerator's keys so one parameter set holds everything a run used.
#pragma once
#include <string>

#include "modules/accelerator/accel_config.hpp"
#include "platform/soc/fault_injector.hpp"
#include "platform/soc/traffic_generator.hpp"
#include "sw/software_config.hpp"
#include "tlm/ddr_timing.hpp"
#include "tlm/l2_cache.hpp"
#include "tlm/timing_style.hpp"

namespace orbvp {

enum class ExtractorEngine { Accelerator, Arm };
enum class ClockGating { None, Idle };

// The fields follow their keys (camera.fps: camera_fps); their defaults, ranges and reasons are
// the lines of params() and of the tables it nests.
struct SocConfig {
    AccelConfig accel;
    std::uint64_t ddr_base = 0x80000000ull;
    unsigned ddr_size_mb;
    DdrTimingParams ddr;
    int bus_max_outstanding;
    TrafficConfig traffic;      // the background bus master
    bool debug_protocol_check;  // a ProtocolChecker on every bus link
    bool debug_dmi;             // the blocks' memories through DMI (loosely timed only: accel.dmi)
    double camera_fps;
    int camera_vblank_lines;  // input.path=camera_stream: blanking line periods per frame
    L2Params l2;              // the ARM's L2 (output.path=l2)
    TimingStyle timing_style;
    double timing_quantum_ns;
    std::string power_technology;   // technology file (energy and resource costs); empty: the bundled one
    std::string technology_origin;  // where power.technology was set (file:line, --set ...), for errors
    ClockGating power_clock_gating;
    double power_window_us;
    ExtractorEngine extractor_engine;
    sw::SoftwareConfig sw;  // the ARM-side software: core, driver, front end, software ORB
    FaultConfig fault;

    SocConfig() { params().set_defaults(*this); }
    static const ParamTable<SocConfig>& params();
    static void declare(ParamSet& p);
    static SocConfig from(const ParamSet& p);
    bool software_orb() const { return extractor_engine == ExtractorEngine::Arm; }  // ORB in software on cpu0
    bool clock_gating_idle() const { return power_clock_gating == ClockGating::Idle; }
    std::uint64_t ddr_bytes() const { return std::uint64_t(ddr_size_mb) << 20; }

    // Address map.
    static constexpr std::uint64_t kOrbRegsBase = 0x40000000ull, kOrbRegsSize = 0x1000;
    static constexpr std::uint64_t kOrbImemBase = 0x40001000ull, kOrbImemSize = 0x400;
    static constexpr std::uint64_t kCameraRegsBase = 0x41000000ull, kCameraRegsSize = 0x100;
    static constexpr std::uint64_t kCameraStreamBase = 0x42000000ull;  // two windows of frame_buffer_bytes()
    std::uint64_t frame_buffer(int i) const { return ddr_base + std::uint64_t(i) * frame_buffer_bytes(); }
    std::uint64_t frame_buffer_bytes() const { return std::uint64_t(accel.frame_max_width) * accel.frame_max_height; }
    std::uint64_t output_buffer() const { return frame_buffer(2); }
    sc_core::sc_time bus_period() const { return sc_core::sc_time(1.0 / accel.bus_clock_hz, sc_core::SC_SEC); }
    int output_capacity() const { return accel.orb.pyramid_levels * accel.orb.features_max_per_level; }
    // The background master's own DDR region, after the output (4 KiB aligned).
    std::uint64_t traffic_buffer() const {
        return (output_buffer() + std::uint64_t(output_capacity()) * 48 + 4095) / 4096 * 4096;
    }

    // input.path=ddr_stream: levels 1.. of the frame being streamed, after the background
    // region (4 KiB aligned), laid out as AccelConfig::level_store_offset says.
    std::uint64_t level_store() const { return (traffic_buffer() + traffic.region_bytes() + 4095) / 4096 * 4096; }

    // Throws ParamError, before a simulation, when a width x height frame cannot finish within
    // driver.irq_timeout_ms: every frame would time out, and one stopped by SOFT_RESET amid a
    // command of hundreds of milliseconds outlasts the driver's wait for it.
    void check_frame_time(int width, int height) const;
};

}  // namespace orbvp
