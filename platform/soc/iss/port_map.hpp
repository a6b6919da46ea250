// The ARM core's private port: what a bare-metal firmware needs from the platform besides the
// SoC's devices (a UART-like console, a time base, an interrupt controller, the run's job and a
// mailbox for its results). It sits in the core's own address space, not on the AXI bus, like
// a core's private peripherals. Declared once here for both sides: the firmware (sw/firmware)
// and the instruction-set simulator (platform/soc/iss) include it. 32-bit accesses.
#pragma once
#include <cstdint>

namespace orbvp::port {

constexpr std::uint32_t BASE = 0x10000000, SIZE = 0x1000;
constexpr std::uint32_t RAM_BASE = 0x00000000;  // the core's local RAM (cpu.ram_bytes): code, data, stacks, heap

constexpr std::uint32_t CONSOLE_TX = 0x000;  // W: one byte to OUTDIR/console.log
constexpr std::uint32_t TIME_PS_LO = 0x008;  // RO: simulated time in ps; reading LO latches HI
constexpr std::uint32_t TIME_PS_HI = 0x00C;
constexpr std::uint32_t TIMER_AT_LO = 0x010;      // RW: IRQ_TIMER goes high when the time reaches TIMER_AT
constexpr std::uint32_t TIMER_AT_HI = 0x014;      // writing HI arms the timer, writing 0 to both disarms it
constexpr std::uint32_t IRQ_STATUS = 0x020;       // RO: lines that are high and enabled
constexpr std::uint32_t IRQ_ENABLE = 0x024;       // RW: one bit per line (reset 0)
constexpr std::uint32_t INSTRUCTIONS_LO = 0x028;  // RO: instructions executed; reading LO latches HI
constexpr std::uint32_t INSTRUCTIONS_HI = 0x02C;
constexpr std::uint32_t REPORT = 0x030;   // W: address of a FirmwareFrame in local RAM: one processed frame
constexpr std::uint32_t EXIT = 0x034;     // W: the firmware ends: skipped frames, or EXIT_FAILURE_CODE
constexpr std::uint32_t JOB = 0x100;      // RO: the run's FirmwareJob, word by word
constexpr std::uint32_t ORB_JOB = 0x400;  // RO: extractor.engine=arm: the run's FirmwareOrbJob, word by word

constexpr std::uint32_t EXIT_FAILURE_CODE = 0xFFFFFFFFu;  // the firmware gave up (its console says why)

// Interrupt lines (IRQ_STATUS / IRQ_ENABLE bits): the SoC's two (sw::InterruptLine) and the timer.
constexpr int IRQ_ORB = 0, IRQ_CAMERA = 1, IRQ_TIMER = 2;
constexpr int kLines = 3;
constexpr int kMaxLevels = 8;
constexpr int kPatternPairs = 256;

// What the run asks of the firmware (the scenario's standard job, run_frame_task's config).
struct FirmwareJob {
    std::uint32_t frames, camera_base, orb_regs, orb_imem;
    std::uint32_t width, height, stride, out_addr, out_capacity;
    std::uint32_t threshold, levels, max_per_level, slam_max_distance, per_level;  // per_level: driver.mode
    double irq_timeout_s, slam_search_radius;
    double level_scale[kMaxLevels];
};

// extractor.engine=arm: the reference model's configuration as its kernels take it (the enums'
// values: ResizeRule, GaussianCoefficients, RotationSense, BitPolarity), the level sizes and
// the BRIEF pattern the host computed (so the ARM's libm never decides a size or a point).
struct FirmwareOrbJob {
    std::uint32_t resize_rule, fast_threshold, border, max_per_level;
    std::uint32_t word_length, frac_bits, gaussian_kernel, rotation, polarity, reserved;
    double pyramid_scale;
    std::int32_t level_width[kMaxLevels], level_height[kMaxLevels];
    std::int8_t pattern[kPatternPairs][4];  // x1, y1, x2, y2
};

// The stages of ORB in software whose instructions the firmware counts, in the order of the
// sw_orb.* parameters: per output pixel (pyramid, level k > 0), per level pixel (FAST with its
// non-maximum suppression, Gaussian) and per feature (moments, orientation, descriptor with the
// pattern's rotation).
enum OrbStage { STAGE_PYRAMID, STAGE_FAST, STAGE_GAUSSIAN, STAGE_MOMENTS, STAGE_ORIENTATION, STAGE_DESCRIPTOR };
constexpr int kOrbStages = 6;

// One frame's instructions per level and stage, read from the core port's INSTRUCTIONS counter
// around each stage.
struct FirmwareOrbStages {
    std::uint64_t instructions[kMaxLevels][kOrbStages];
};

// One processed frame as the firmware hands it back (sw::FrameReport's fields); `features`
// points at `feature_count` sw Feature structs in local RAM (same layout on both sides).
struct FirmwareFrame {
    std::uint32_t index, status, result_status, error_code, timed_out, levels, feature_count, features;
    std::int32_t features_per_level[kMaxLevels], dropped_per_level[kMaxLevels];
    std::uint64_t cycles, tracking_distances;
    std::int32_t tracking_features, tracking_matches;
    double tracking_mean_distance, start_s, end_s, interrupt_s, tracked_s;
    double software_s;                   // extractor.engine=arm: the extraction's time on the core
    std::uint32_t orb_stages, reserved;  // extractor.engine=arm: a FirmwareOrbStages in local RAM, else 0
};

static_assert(sizeof(FirmwareJob) == 136, "FirmwareJob: one layout for ARM EABI and the host");
static_assert(sizeof(FirmwareOrbJob) == 1136, "FirmwareOrbJob: one layout for ARM EABI and the host");
static_assert(sizeof(FirmwareFrame) == 176, "FirmwareFrame: one layout for ARM EABI and the host");

}  // namespace orbvp::port
