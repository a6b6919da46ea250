// The behaviour of the core's private port (port_map.hpp): the console's bytes, the time and
// instruction counters, the timer, the interrupt enable, the run's job and the firmware's
// reports and exit. The ISS routes the firmware's accesses to BASE..BASE+SIZE here.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "platform/soc/iss/port_map.hpp"

namespace orbvp {

class CorePort {
public:
    struct Clocks {
        std::function<std::uint64_t()> now_ps;        // simulated time, the core's local time included
        std::function<std::uint64_t()> instructions;  // executed so far
    };
    CorePort(const port::FirmwareJob& job, Clocks clocks);
    // extractor.engine=arm: the ORB_JOB window's contents (without it the window is undecoded).
    void set_orb_job(const port::FirmwareOrbJob& job);

    // Returns false for an offset the port does not decode (the ISS answers a bus error).
    bool read(std::uint32_t offset, std::uint32_t& value);
    // `on_report` gets the local-RAM address a REPORT write gives.
    bool write(std::uint32_t offset, std::uint32_t value, const std::function<void(std::uint32_t)>& on_report);

    // Lines (port::IRQ_* bits) that are high and enabled, given the SoC lines' levels.
    std::uint32_t pending(std::uint32_t soc_levels) const;
    std::uint32_t enabled() const { return enable_; }
    bool timer_armed() const { return timer_armed_; }
    std::uint64_t timer_at_ps() const { return timer_at_; }

    bool exited() const { return exited_; }
    std::uint32_t exit_code() const { return exit_code_; }
    const std::string& console() const { return console_; }
    // The console's last `n` lines, for an error message.
    std::string console_tail(int n) const;

private:
    port::FirmwareJob job_;
    port::FirmwareOrbJob orb_job_{};
    bool has_orb_job_ = false;
    Clocks clocks_;
    std::uint32_t enable_ = 0, time_hi_ = 0, instructions_hi_ = 0;
    std::uint64_t timer_at_ = 0;
    bool timer_armed_ = false, exited_ = false;
    std::uint32_t exit_code_ = 0;
    std::string console_;
};

}  // namespace orbvp
