#include "sw/orb_driver.hpp"

#include "modules/common/feature_record.hpp"
#include "modules/control_unit/command_list.hpp"
#include "modules/control_unit/register_map.hpp"

namespace orbvp::sw {

bool OrbFrameResult::ok() const { return !timed_out && (status & reg::STATUS_DONE) && !(status & reg::STATUS_ERROR); }
bool OrbFrameResult::overflow() const { return status & reg::STATUS_OVERFLOW; }

const char* error_code_name(std::uint32_t code) {
    switch (code) {
    case reg::ERR_NONE: return "none";
    case reg::ERR_START_WHILE_BUSY: return "start while busy";
    case reg::ERR_BAD_GEOMETRY: return "bad frame geometry";
    case reg::ERR_FRAME_OUTSIDE_DDR: return "frame outside DDR";
    case reg::ERR_OUTPUT_OUTSIDE_DDR: return "output outside DDR";
    case reg::ERR_BUFFERS_OVERLAP: return "frame and output overlap";
    case reg::ERR_BAD_PARAMETER: return "bad parameter";
    case reg::ERR_BAD_COMMAND: return "bad command";
    case reg::ERR_BUS: return "bus error";
    default: return "unknown";
    }
}

OrbDriver::OrbDriver(BusIo& io, std::uint64_t regs_base, std::uint64_t imem_base)
    : io_(io), regs_(regs_base), imem_(imem_base) {}

std::uint32_t OrbDriver::read_reg(std::uint32_t offset) { return io_.read32(regs_ + offset); }
void OrbDriver::write_reg(std::uint32_t offset, std::uint32_t value) { io_.write32(regs_ + offset, value); }

void OrbDriver::probe() {
    const std::uint32_t id = read_reg(reg::ID);
    if (id != reg::ID_VALUE)
        throw DriverError("no ORB accelerator at the register base (ID reads " + std::to_string(id) + ")");
}

void OrbDriver::load_program(int levels) { load_program(standard_program(levels)); }

void OrbDriver::load_program(const std::vector<std::uint32_t>& words) {
    for (std::size_t i = 0; i < words.size(); ++i) io_.write32(imem_ + 4 * i, words[i]);
}

void OrbDriver::start(const OrbFrameJob& j) {
    write_reg(reg::FRAME_ADDR, std::uint32_t(j.frame_addr));
    write_reg(reg::FRAME_WIDTH, std::uint32_t(j.width));
    write_reg(reg::FRAME_HEIGHT, std::uint32_t(j.height));
    write_reg(reg::FRAME_STRIDE, std::uint32_t(j.stride));
    write_reg(reg::OUT_ADDR, std::uint32_t(j.out_addr));
    write_reg(reg::OUT_CAPACITY, std::uint32_t(j.out_capacity));
    write_reg(reg::FAST_THRESHOLD, std::uint32_t(j.threshold));
    write_reg(reg::LEVELS, std::uint32_t(j.levels));
    write_reg(reg::MAX_PER_LEVEL, std::uint32_t(j.max_per_level));
    write_reg(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
}

OrbFrameResult OrbDriver::wait_and_collect(const OrbFrameJob& j) {
    return collect(j, !io_.wait_for_interrupt(IRQ_ORB, j.irq_timeout_s));
}

OrbFrameResult OrbDriver::collect(const OrbFrameJob& j, bool timed_out) {
    OrbFrameResult r;
    r.timed_out = timed_out;
    r.interrupt_s = io_.now_seconds();
    r.status = read_reg(reg::STATUS);
    r.error_code = read_reg(reg::ERROR_CODE);
    if (r.timed_out && (r.status & reg::STATUS_BUSY)) {  // the frame still runs: its counters are not written yet
        r.features_per_level.assign(std::size_t(j.levels), 0);
        r.dropped_per_level.assign(std::size_t(j.levels), 0);
        return r;
    }
    r.cycles = read_reg(reg::FRAME_CYCLES_LO) | std::uint64_t(read_reg(reg::FRAME_CYCLES_HI)) << 32;
    int total = 0;
    for (int k = 0; k < j.levels; ++k) {
        r.features_per_level.push_back(int(read_reg(reg::FEATURES_L0 + 4 * k)));
        r.dropped_per_level.push_back(int(read_reg(reg::DROPPED_L0 + 4 * k)));
        total += r.features_per_level.back();
    }
    if (r.ok() && total > 0) {
        std::vector<std::uint8_t> bytes(std::size_t(total) * kFeatureRecordBytes);
        io_.read_block(j.out_addr, bytes.data(), bytes.size());
        r.features.reserve(std::size_t(total));
        for (int i = 0; i < total; ++i)
            r.features.push_back(decode_record(&bytes[std::size_t(i) * kFeatureRecordBytes]));
    }
    write_reg(reg::STATUS, reg::STATUS_DONE | reg::STATUS_ERROR | reg::STATUS_OVERFLOW);  // acknowledge
    return r;
}

OrbFrameResult OrbDriver::process(const OrbFrameJob& j) {
    if (!j.per_level) {
        start(j);
        return wait_and_collect(j);
    }
    for (int k = 0;; ++k) {
        load_program(level_program(k));
        if (k == 0) start(j);
        else write_reg(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START | reg::CTRL_CONTINUE);
        if (k + 1 >= j.levels) return wait_and_collect(j);
        const bool irq = io_.wait_for_interrupt(IRQ_ORB, j.irq_timeout_s);
        const std::uint32_t status = read_reg(reg::STATUS);
        if (!irq || (status & reg::STATUS_ERROR) || !(status & reg::STATUS_DONE)) return collect(j, !irq);
        write_reg(reg::STATUS, reg::STATUS_DONE);  // acknowledge the level: the interrupt drops
    }
}

void OrbDriver::recover() {
    write_reg(reg::CTRL, reg::CTRL_SOFT_RESET);
    // A frame stops within a line of the largest level (a few thousand cycles); each poll is a
    // bus round trip, so this bound is far beyond any legal stop and only catches a dead device.
    constexpr int kPolls = 1000000;
    for (int i = 0; read_reg(reg::STATUS) & reg::STATUS_BUSY; ++i)
        if (i == kPolls) throw DriverError("the accelerator is still BUSY after SOFT_RESET");
}

}  // namespace orbvp::sw
