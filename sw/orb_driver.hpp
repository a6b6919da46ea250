// Register-level driver (HAL) of the ORB accelerator, as it would run on the ARM: program the
// command list, set up a frame, start, sleep until the interrupt, read the records back (or
// level by level: program a level, start, sleep until its interrupt, then the next).
#pragma once
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "modules/common/feature.hpp"
#include "sw/hal/bus_io.hpp"

namespace orbvp::sw {

struct OrbFrameJob {
    std::uint64_t frame_addr = 0;
    int width = 640, height = 480, stride = 640;
    std::uint64_t out_addr = 0;
    int out_capacity = 0;  // records
    int threshold = 20, levels = 2, max_per_level = 4096;
    double irq_timeout_s = BusIo::kForever;  // how long the driver waits for the completion interrupt
    // driver.mode: command_list (one program runs every level) or per_level (the driver programs
    // one level, starts it, waits for its interrupt, then programs the next).
    bool per_level = false;
};

struct OrbFrameResult {
    std::uint32_t status = 0, error_code = 0;  // STATUS and ERROR_CODE as read after the wait
    bool timed_out = false;                    // no completion interrupt within OrbFrameJob::irq_timeout_s
    bool ok() const;                           // interrupt taken, DONE without ERROR
    bool overflow() const;
    std::vector<int> features_per_level, dropped_per_level;
    std::uint64_t cycles = 0;  // the accelerator's own cycle counter
    double interrupt_s = 0;    // when the completion interrupt was taken (BusIo::now_seconds)
    std::vector<Feature> features;
};

class DriverError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class OrbDriver {
public:
    OrbDriver(BusIo& io, std::uint64_t regs_base, std::uint64_t imem_base);

    // Checks the ID register; throws DriverError when no accelerator answers.
    void probe();
    // Writes the standard command list for `levels` levels into the Instruction Memory.
    void load_program(int levels);
    void load_program(const std::vector<std::uint32_t>& words);
    // Programs the frame registers and starts; returns at once.
    void start(const OrbFrameJob& job);
    // Sleeps until the interrupt (at most job.irq_timeout_s), reads status and counters, the
    // records from DDR if the frame is good, and clears the interrupt.
    OrbFrameResult wait_and_collect(const OrbFrameJob& job);
    // start + wait_and_collect; with job.per_level, for each level its program, START (CONTINUE
    // after level 0) and its interrupt, then the last level's wait_and_collect. A level that
    // fails or times out ends the frame there, as if it were the last.
    OrbFrameResult process(const OrbFrameJob& job);
    // After a failed frame (error, timeout): SOFT_RESET, then waits until BUSY clears (a running
    // frame stops at its next line); throws DriverError if it never does. The next start()
    // programs every register again.
    void recover();

    std::uint32_t read_reg(std::uint32_t offset);
    void write_reg(std::uint32_t offset, std::uint32_t value);

private:
    // Reads status, counters and (if good) the records after the frame's wait; acknowledges.
    OrbFrameResult collect(const OrbFrameJob& job, bool timed_out);
    BusIo& io_;
    std::uint64_t regs_, imem_;
};

const char* error_code_name(std::uint32_t code);

}  // namespace orbvp::sw
