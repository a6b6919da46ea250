// `orbvp regmap --c-header`: the register map for firmware written in C, from the same
// declarations as `orbvp regmap` (the Control Unit's register bank, register_map.hpp's bits,
// the command list's opcodes, the camera's and the core port's registers and the SoC's
// windows). The firmware build writes it as orbvp_regs.h (sw/CMakeLists.txt).
#include <cstddef>
#include <cstdio>

#include "modules/control_unit/command_list.hpp"
#include "modules/control_unit/register_map.hpp"
#include "platform/cli/commands.hpp"
#include "platform/soc/iss/port_map.hpp"
#include "platform/soc/soc_config.hpp"
#include "sw/camera_driver.hpp"
#include "tlm/register_bank.hpp"
#include "sw/frame_task.hpp"

namespace orbvp {

namespace {

struct Constant {
    const char* name;
    unsigned long long value;
};

void print(const char* group, const char* prefix, std::initializer_list<Constant> constants) {
    std::printf("\n/* %s */\n", group);
    for (const Constant& c : constants) std::printf("#define %s%s 0x%llXu\n", prefix, c.name, c.value);
}

void print_header(const SocConfig& cfg, const RegisterBank& bank) {
    std::printf(
        "/* The orbvp platform's registers for C firmware, written by `orbvp regmap --c-header`\n"
        "   from the platform's own declarations: do not edit. */\n#ifndef ORBVP_REGS_H\n#define ORBVP_REGS_H\n");
    print("SoC windows", "ORBVP_",
          {{"ORB_REGS_BASE", SocConfig::kOrbRegsBase},
           {"ORB_IMEM_BASE", SocConfig::kOrbImemBase},
           {"CAMERA_REGS_BASE", SocConfig::kCameraRegsBase},
           {"DDR_BASE", cfg.ddr_base},
           {"PORT_BASE", port::BASE}});
    std::printf("\n/* ORB accelerator registers: offsets from ORBVP_ORB_REGS_BASE (docs/registers.md) */\n");
    for (const Register* r : bank.registers())
        std::printf("#define ORBVP_ORB_%s 0x%03Xu /* %s */\n", r->name().c_str(), r->offset(),
                    r->description().c_str());
    print("ORB register bits and values", "ORBVP_ORB_",
          {{"CTRL_START", reg::CTRL_START},
           {"CTRL_SOFT_RESET", reg::CTRL_SOFT_RESET},
           {"CTRL_IRQ_EN", reg::CTRL_IRQ_EN},
           {"CTRL_CONTINUE", reg::CTRL_CONTINUE},
           {"STATUS_BUSY", reg::STATUS_BUSY},
           {"STATUS_DONE", reg::STATUS_DONE},
           {"STATUS_ERROR", reg::STATUS_ERROR},
           {"STATUS_OVERFLOW", reg::STATUS_OVERFLOW},
           {"ID_VALUE", reg::ID_VALUE}});
    print("Command list words: opcode << 28 | level << 24", "ORBVP_CMD_",
          {{"END", encode_command(Opcode::End)},
           {"LOAD_FRAME", encode_command(Opcode::LoadFrame)},
           {"RESIZE", encode_command(Opcode::Resize)},
           {"EXTRACT", encode_command(Opcode::Extract)},
           {"SIGNAL", encode_command(Opcode::Signal)}});
    std::printf("#define ORBVP_CMD_LEVEL(k) ((unsigned)(k) << 24)\n");
    print("Camera registers: offsets from ORBVP_CAMERA_REGS_BASE", "ORBVP_CAMERA_",
          {{"SEQUENCE", sw::camera_reg::SEQUENCE},
           {"BUFFER_ADDR", sw::camera_reg::BUFFER_ADDR},
           {"IRQ_ACK", sw::camera_reg::IRQ_ACK},
           {"OVERRUNS", sw::camera_reg::OVERRUNS}});
    print("The core port: offsets from ORBVP_PORT_BASE (docs/iss.md)", "ORBVP_PORT_",
          {{"CONSOLE_TX", port::CONSOLE_TX},
           {"TIME_PS_LO", port::TIME_PS_LO},
           {"TIME_PS_HI", port::TIME_PS_HI},
           {"TIMER_AT_LO", port::TIMER_AT_LO},
           {"TIMER_AT_HI", port::TIMER_AT_HI},
           {"IRQ_STATUS", port::IRQ_STATUS},
           {"IRQ_ENABLE", port::IRQ_ENABLE},
           {"INSTRUCTIONS_LO", port::INSTRUCTIONS_LO},
           {"INSTRUCTIONS_HI", port::INSTRUCTIONS_HI},
           {"REPORT", port::REPORT},
           {"EXIT", port::EXIT},
           {"IRQ_ORB", 1u << port::IRQ_ORB},
           {"IRQ_CAMERA", 1u << port::IRQ_CAMERA},
           {"IRQ_TIMER", 1u << port::IRQ_TIMER}});
    using Job = port::FirmwareJob;
    print("The run's job: 32-bit words at ORBVP_PORT_BASE + these offsets", "ORBVP_JOB_",
          {{"FRAMES", port::JOB + offsetof(Job, frames)},
           {"WIDTH", port::JOB + offsetof(Job, width)},
           {"HEIGHT", port::JOB + offsetof(Job, height)},
           {"STRIDE", port::JOB + offsetof(Job, stride)},
           {"OUT_ADDR", port::JOB + offsetof(Job, out_addr)},
           {"OUT_CAPACITY", port::JOB + offsetof(Job, out_capacity)},
           {"THRESHOLD", port::JOB + offsetof(Job, threshold)},
           {"LEVELS", port::JOB + offsetof(Job, levels)},
           {"MAX_PER_LEVEL", port::JOB + offsetof(Job, max_per_level)}});
    using Frame = port::FirmwareFrame;
    print(
        "A processed frame for REPORT: ORBVP_FRAME_BYTES with these fields at these byte offsets (u32; "
        "i32[8] a level; u64 cycles; double seconds)",
        "ORBVP_FRAME_",
        {{"BYTES", sizeof(Frame)},
         {"INDEX", offsetof(Frame, index)},
         {"STATUS", offsetof(Frame, status)},
         {"RESULT_STATUS", offsetof(Frame, result_status)},
         {"ERROR_CODE", offsetof(Frame, error_code)},
         {"TIMED_OUT", offsetof(Frame, timed_out)},
         {"LEVELS", offsetof(Frame, levels)},
         {"FEATURE_COUNT", offsetof(Frame, feature_count)},
         {"FEATURES_PER_LEVEL", offsetof(Frame, features_per_level)},
         {"DROPPED_PER_LEVEL", offsetof(Frame, dropped_per_level)},
         {"CYCLES", offsetof(Frame, cycles)},
         {"START_S", offsetof(Frame, start_s)},
         {"END_S", offsetof(Frame, end_s)},
         {"INTERRUPT_S", offsetof(Frame, interrupt_s)},
         {"TRACKED_S", offsetof(Frame, tracked_s)},
         {"OK", unsigned(sw::FrameStatus::Ok)},
         {"ERROR", unsigned(sw::FrameStatus::Error)},
         {"TIMEOUT", unsigned(sw::FrameStatus::Timeout)},
         {"DROPPED", unsigned(sw::FrameStatus::Dropped)}});
    std::printf("\n#endif\n");
}

}  // namespace

int print_c_header() {
    with_register_bank(print_header);
    return 0;
}

}  // namespace orbvp
