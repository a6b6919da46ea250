#include "platform/soc/iss/core_port.hpp"

#include <cstring>

namespace orbvp {

CorePort::CorePort(const port::FirmwareJob& job, Clocks clocks) : job_(job), clocks_(std::move(clocks)) {}

void CorePort::set_orb_job(const port::FirmwareOrbJob& job) {
    orb_job_ = job;
    has_orb_job_ = true;
}

namespace {
// A word of the job struct `job` that the port shows at `base`, if `offset` lies in it.
template <class Job>
bool job_word(const Job& job, std::uint32_t base, std::uint32_t offset, std::uint32_t& value) {
    if (offset < base || offset + 4 > base + sizeof job) return false;
    std::memcpy(&value, reinterpret_cast<const std::uint8_t*>(&job) + (offset - base), 4);
    return true;
}
}  // namespace

bool CorePort::read(std::uint32_t offset, std::uint32_t& value) {
    if (job_word(job_, port::JOB, offset, value) || (has_orb_job_ && job_word(orb_job_, port::ORB_JOB, offset, value)))
        return true;
    switch (offset) {
    case port::TIME_PS_LO: {
        const std::uint64_t t = clocks_.now_ps();
        time_hi_ = std::uint32_t(t >> 32);
        value = std::uint32_t(t);
        return true;
    }
    case port::TIME_PS_HI: value = time_hi_; return true;
    case port::INSTRUCTIONS_LO: {
        const std::uint64_t n = clocks_.instructions();
        instructions_hi_ = std::uint32_t(n >> 32);
        value = std::uint32_t(n);
        return true;
    }
    case port::INSTRUCTIONS_HI: value = instructions_hi_; return true;
    case port::TIMER_AT_LO: value = std::uint32_t(timer_at_); return true;
    case port::TIMER_AT_HI: value = std::uint32_t(timer_at_ >> 32); return true;
    case port::IRQ_ENABLE: value = enable_; return true;
    default: return false;  // IRQ_STATUS is the ISS's: it knows the SoC lines
    }
}

bool CorePort::write(std::uint32_t offset, std::uint32_t value, const std::function<void(std::uint32_t)>& on_report) {
    switch (offset) {
    case port::CONSOLE_TX: console_ += char(value & 0xFF); return true;
    case port::TIMER_AT_LO:
        timer_at_ = (timer_at_ & ~0xFFFFFFFFull) | value;
        timer_armed_ = timer_at_ != 0;
        return true;
    case port::TIMER_AT_HI:
        timer_at_ = (timer_at_ & 0xFFFFFFFFull) | std::uint64_t(value) << 32;
        timer_armed_ = timer_at_ != 0;
        return true;
    case port::IRQ_ENABLE: enable_ = value & ((1u << port::kLines) - 1); return true;
    case port::REPORT: on_report(value); return true;
    case port::EXIT:
        exited_ = true;
        exit_code_ = value;
        return true;
    default: return false;
    }
}

std::uint32_t CorePort::pending(std::uint32_t soc_levels) const {
    std::uint32_t high = soc_levels;
    if (timer_armed_ && clocks_.now_ps() >= timer_at_) high |= 1u << port::IRQ_TIMER;
    return high & enable_;
}

std::string CorePort::console_tail(int n) const {
    std::size_t start = console_.size();
    if (start > 0 && console_[start - 1] == '\n') --start;
    for (int lines = 0; start > 0; --start)
        if (console_[start - 1] == '\n' && ++lines == n) break;
    return console_.substr(start);
}

}  // namespace orbvp
