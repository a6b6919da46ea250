// The accelerator's register interface through real TLM transactions from an ARM-side initiator
// over the AXI interconnect: reset values, access errors, START validation and error codes,
// command-list errors, STATUS write-1-to-clear and the interrupt, SOFT_RESET.
#define BOOST_TEST_MODULE test_register_map
#include "tlm/testing/sc_test_main.hpp"

#include "accel_bench.hpp"

using namespace orbvp;
using namespace orbvp::test;
using tlm::TLM_OK_RESPONSE;

namespace {
ORBVP_TEST_BENCH(AccelBench, bench)

// Runs `fn` in a SystemC process; fails if it did not finish within the time limit.
void sim(std::function<void()> fn, const sc_core::sc_time& limit = sc_core::sc_time(200, sc_core::SC_MS)) {
    bool done = false;
    testing::spawn("stim", [&] {
        fn();
        done = true;
    });
    testing::run(limit);
    BOOST_REQUIRE_MESSAGE(done, "stimulus did not finish within the time limit");
}

// Programs a good frame, applies `mutate`, STARTs with IRQ_EN and checks the START is refused
// with `code` and the interrupt.
void expect_start_error(const char* what, std::uint32_t code, const std::function<void(AccelBench&)>& mutate) {
    BOOST_TEST_CONTEXT(what) {
        sim([&] {
            AccelBench& b = bench();
            b.fresh();
            mutate(b);
            BOOST_TEST(!b.orb.irq.level());
            BOOST_TEST(b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START) == TLM_OK_RESPONSE);
            sc_core::wait(sc_core::SC_ZERO_TIME);
            const std::uint32_t st = b.rd(reg::STATUS);
            BOOST_TEST((st & reg::STATUS_ERROR) != 0u);
            BOOST_TEST((st & reg::STATUS_BUSY) == 0u);
            BOOST_TEST((st & reg::STATUS_DONE) == 0u);
            BOOST_TEST(b.rd(reg::ERROR_CODE) == code);
            BOOST_TEST(b.orb.irq.level());
            BOOST_TEST(b.orb.control_unit.busy() == false);
        });
    }
}
}  // namespace

BOOST_AUTO_TEST_CASE(reset_values) {
    sim([] {
        AccelBench& b = bench();
        BOOST_TEST(b.rd(reg::ID) == reg::ID_VALUE);
        BOOST_TEST(b.rd(reg::ID) == 0x4F524231u);
        BOOST_TEST(b.rd(reg::VERSION) == 0x00010000u);
        BOOST_TEST(b.rd(reg::CTRL) == 0u);
        BOOST_TEST(b.rd(reg::STATUS) == 0u);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == 0u);
        BOOST_TEST(b.rd(reg::FRAME_WIDTH) == 640u);
        BOOST_TEST(b.rd(reg::FRAME_HEIGHT) == 480u);
        BOOST_TEST(b.rd(reg::FRAME_STRIDE) == 640u);
        BOOST_TEST(b.rd(reg::OUT_CAPACITY) == 0u);
        BOOST_TEST(b.rd(reg::FAST_THRESHOLD) == 20u);
        BOOST_TEST(b.rd(reg::LEVELS) == 2u);
        BOOST_TEST(b.rd(reg::MAX_PER_LEVEL) == 4096u);
        BOOST_TEST(b.rd(reg::WORD_LENGTH) == 8u);
        BOOST_TEST(b.rd(reg::FEATURES_TOTAL) == 0u);
        BOOST_TEST(b.rd(reg::FEATURES_L0) == 0u);
    });
}

BOOST_AUTO_TEST_CASE(access_errors) {
    sim([] {
        AccelBench& b = bench();
        tlm::tlm_response_status st;
        b.cpu.read32(kRegs + 0x014, &st);  // reserved
        BOOST_TEST(st == tlm::TLM_ADDRESS_ERROR_RESPONSE);
        b.cpu.read32(kRegs + 0x200, &st);
        BOOST_TEST(st == tlm::TLM_ADDRESS_ERROR_RESPONSE);
        BOOST_TEST(b.wr(0x050, 1) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
        // Read-only registers keep their value.
        BOOST_TEST(b.wr(reg::ID, 0) == tlm::TLM_COMMAND_ERROR_RESPONSE);
        BOOST_TEST(b.rd(reg::ID) == reg::ID_VALUE);
        BOOST_TEST(b.wr(reg::WORD_LENGTH, 20) == tlm::TLM_COMMAND_ERROR_RESPONSE);
        BOOST_TEST(b.rd(reg::WORD_LENGTH) == 8u);
        BOOST_TEST(b.wr(reg::FEATURES_L0, 5) == tlm::TLM_COMMAND_ERROR_RESPONSE);
        BOOST_TEST(b.rd(reg::FEATURES_L0) == 0u);
        // Alignment and width.
        b.cpu.read32(kRegs + 0x022, &st);
        BOOST_TEST(st == tlm::TLM_BURST_ERROR_RESPONSE);
        std::uint16_t h = 0;
        BOOST_TEST(b.cpu.access(tlm::TLM_READ_COMMAND, kRegs + reg::ID, &h, 2) == tlm::TLM_BURST_ERROR_RESPONSE);
        std::uint64_t d = 0;
        BOOST_TEST(b.cpu.access(tlm::TLM_READ_COMMAND, kRegs + reg::ID, &d, 8) == tlm::TLM_BURST_ERROR_RESPONSE);
        d = 0x1234;
        BOOST_TEST(b.cpu.access(tlm::TLM_WRITE_COMMAND, kRegs + reg::FRAME_ADDR, &d, 8) ==
                   tlm::TLM_BURST_ERROR_RESPONSE);
        BOOST_TEST(b.rd(reg::FRAME_ADDR) == 0u);
        // Byte enables.
        std::uint32_t v = 0x77;
        unsigned char be[4] = {0xFF, 0, 0, 0};
        BOOST_TEST(b.cpu.access(tlm::TLM_WRITE_COMMAND, kRegs + reg::FAST_THRESHOLD, &v, 4, be, 4) ==
                   tlm::TLM_BYTE_ENABLE_ERROR_RESPONSE);
        BOOST_TEST(b.rd(reg::FAST_THRESHOLD) == 20u);
        // Decode miss on the interconnect.
        b.cpu.read32(0x50000000ull, &st);
        BOOST_TEST(st == tlm::TLM_ADDRESS_ERROR_RESPONSE);
        BOOST_TEST(b.cpu.write32(0x50000000ull, 1) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    });
}

BOOST_AUTO_TEST_CASE(bad_geometry) {
    const std::uint32_t E = reg::ERR_BAD_GEOMETRY;
    expect_start_error("width 32", E, [](AccelBench& b) { b.wr(reg::FRAME_WIDTH, 32); });
    expect_start_error("height 63", E, [](AccelBench& b) { b.wr(reg::FRAME_HEIGHT, 63); });
    expect_start_error("width > max", E, [](AccelBench& b) {
        b.wr(reg::FRAME_WIDTH, 641);
        b.wr(reg::FRAME_STRIDE, 700);
    });
    expect_start_error("height > max", E, [](AccelBench& b) { b.wr(reg::FRAME_HEIGHT, 481); });
    expect_start_error("stride < width", E,
                       [](AccelBench& b) { b.wr(reg::FRAME_STRIDE, std::uint32_t(b.frame.width - 1)); });
}

BOOST_AUTO_TEST_CASE(bad_buffers) {
    expect_start_error("frame below DDR", reg::ERR_FRAME_OUTSIDE_DDR,
                       [](AccelBench& b) { b.wr(reg::FRAME_ADDR, std::uint32_t(kDdr - 0x1000)); });
    expect_start_error("frame past DDR end", reg::ERR_FRAME_OUTSIDE_DDR, [](AccelBench& b) {
        b.wr(reg::FRAME_ADDR, std::uint32_t(kDdr + kDdrBytes - std::uint64_t(b.frame.width) * (b.frame.height - 1)));
    });
    expect_start_error("output below DDR", reg::ERR_OUTPUT_OUTSIDE_DDR,
                       [](AccelBench& b) { b.wr(reg::OUT_ADDR, 0x1000); });
    expect_start_error("output past DDR end", reg::ERR_OUTPUT_OUTSIDE_DDR,
                       [](AccelBench& b) { b.wr(reg::OUT_ADDR, std::uint32_t(kDdr + kDdrBytes - 48 * 100)); });
    expect_start_error("OUT_CAPACITY 0", reg::ERR_OUTPUT_OUTSIDE_DDR,
                       [](AccelBench& b) { b.wr(reg::OUT_CAPACITY, 0); });
    expect_start_error("output overlaps frame", reg::ERR_BUFFERS_OVERLAP, [](AccelBench& b) {
        b.wr(reg::OUT_ADDR, std::uint32_t(kFrameAddr + std::uint64_t(b.frame.width) * 50));
    });
    expect_start_error("frame overlaps output end", reg::ERR_BUFFERS_OVERLAP,
                       [](AccelBench& b) { b.wr(reg::FRAME_ADDR, std::uint32_t(kOutAddr + 48 * kOutCapacity - 1)); });
}

BOOST_AUTO_TEST_CASE(bad_parameters) {
    const std::uint32_t E = reg::ERR_BAD_PARAMETER;
    expect_start_error("LEVELS 0", E, [](AccelBench& b) { b.wr(reg::LEVELS, 0); });
    expect_start_error("LEVELS > synthesised", E, [](AccelBench& b) { b.wr(reg::LEVELS, 3); });
    expect_start_error("FAST_THRESHOLD 256", E, [](AccelBench& b) { b.wr(reg::FAST_THRESHOLD, 256); });
    // Unsigned registers: the top bit must not turn a value negative and pass the range check.
    expect_start_error("FAST_THRESHOLD 0x80000000", E, [](AccelBench& b) { b.wr(reg::FAST_THRESHOLD, 0x80000000u); });
    expect_start_error("FAST_THRESHOLD 0xFFFFFFFF", E, [](AccelBench& b) { b.wr(reg::FAST_THRESHOLD, 0xFFFFFFFFu); });
    expect_start_error("LEVELS 0x80000001", E, [](AccelBench& b) { b.wr(reg::LEVELS, 0x80000001u); });
    expect_start_error("MAX_PER_LEVEL 0x80000000", E, [](AccelBench& b) { b.wr(reg::MAX_PER_LEVEL, 0x80000000u); });
    expect_start_error("MAX_PER_LEVEL 0", E, [](AccelBench& b) { b.wr(reg::MAX_PER_LEVEL, 0); });
    expect_start_error("MAX_PER_LEVEL > RAM3", E, [](AccelBench& b) { b.wr(reg::MAX_PER_LEVEL, 4097); });
}

BOOST_AUTO_TEST_CASE(good_frame_done_irq_and_w1c) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        BOOST_TEST(b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START) == TLM_OK_RESPONSE);
        BOOST_TEST(b.rd(reg::CTRL) == reg::CTRL_IRQ_EN);  // START self-clears
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_BUSY) != 0u);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_NONE);
        BOOST_TEST(b.orb.irq.level());
        BOOST_TEST(b.rd(reg::FEATURES_TOTAL) > 0u);
        BOOST_TEST(b.rd(reg::FEATURES_TOTAL) == b.rd(reg::FEATURES_L0) + b.rd(reg::FEATURES_L0 + 4));
        BOOST_TEST(b.rd(reg::FRAME_CYCLES_LO) > 0u);
        // BUSY is read-only: writing it does nothing; W1C of 0 bits keeps DONE and the IRQ.
        b.wr(reg::STATUS, reg::STATUS_BUSY);
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(b.orb.irq.level());
        b.wr(reg::STATUS, reg::STATUS_DONE);
        BOOST_TEST(b.rd(reg::STATUS) == 0u);
        BOOST_TEST(!b.orb.irq.level());
    });
}

BOOST_AUTO_TEST_CASE(busy_not_clearable) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE((b.rd(reg::STATUS) & reg::STATUS_BUSY) != 0u);
        b.wr(reg::STATUS, 0xF);
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_BUSY) != 0u);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(!b.orb.irq.level());  // IRQ_EN was off
    });
}

// The command list must not change under the running frame: the Instruction Memory refuses bus
// writes while BUSY (and accepts them again afterwards).
BOOST_AUTO_TEST_CASE(imem_write_locked_while_busy) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE((b.rd(reg::STATUS) & reg::STATUS_BUSY) != 0u);
        const std::uint32_t end = encode_command(Opcode::End);
        BOOST_TEST(b.cpu.write32(kImem + 4 * 3, end) == tlm::TLM_COMMAND_ERROR_RESPONSE);
        std::uint32_t w = 0;
        BOOST_TEST(b.cpu.access(tlm::TLM_READ_COMMAND, kImem + 4 * 3, &w, 4) == TLM_OK_RESPONSE);
        BOOST_TEST(w == standard_program(2)[3]);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(b.cpu.write32(kImem + 4 * 3, standard_program(2)[3]) == TLM_OK_RESPONSE);
    });
}

// The command list is 32-bit words: a byte, a half word or an unaligned word is refused with the
// register bank's answer to the same misuse, and the memory keeps its words.
BOOST_AUTO_TEST_CASE(imem_takes_aligned_words_only) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        std::uint8_t byte = 0x30;
        BOOST_TEST(b.cpu.access(tlm::TLM_WRITE_COMMAND, kImem + 4 * 3 + 3, &byte, 1) == tlm::TLM_BURST_ERROR_RESPONSE);
        std::uint16_t half = 0;
        BOOST_TEST(b.cpu.access(tlm::TLM_WRITE_COMMAND, kImem + 4 * 3, &half, 2) == tlm::TLM_BURST_ERROR_RESPONSE);
        std::uint32_t word = encode_command(Opcode::End);
        BOOST_TEST(b.cpu.access(tlm::TLM_WRITE_COMMAND, kImem + 4 * 3 + 2, &word, 4) == tlm::TLM_BURST_ERROR_RESPONSE);
        std::uint32_t w = 0;
        BOOST_TEST(b.cpu.access(tlm::TLM_READ_COMMAND, kImem + 4 * 3, &w, 4) == TLM_OK_RESPONSE);
        BOOST_TEST(w == standard_program(2)[3]);
        std::uint32_t two[2] = {standard_program(2)[2], standard_program(2)[3]};  // whole words: fine
        BOOST_TEST(b.cpu.access(tlm::TLM_WRITE_COMMAND, kImem + 4 * 2, two, 8) == TLM_OK_RESPONSE);
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
    });
}

// A command list that extracts level 0 twice writes its records twice: FEATURES_L0 counts both,
// so FEATURES_TOTAL stays the sum of the per-level counters.
BOOST_AUTO_TEST_CASE(extract_twice_keeps_the_counters_consistent) {
    sim([] {
        AccelBench& b = bench();
        b.fresh(1);
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        const std::uint32_t once = b.rd(reg::FEATURES_L0);
        BOOST_REQUIRE(once > 0u);
        b.fresh(1);
        b.load_program({encode_command(Opcode::LoadFrame), encode_command(Opcode::Extract, 0),
                        encode_command(Opcode::Extract, 0), encode_command(Opcode::Signal),
                        encode_command(Opcode::End)});
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(b.rd(reg::FEATURES_L0) == 2 * once);
        BOOST_TEST(b.rd(reg::FEATURES_TOTAL) == b.rd(reg::FEATURES_L0));
        BOOST_TEST(b.rd(reg::DROPPED_TOTAL) == b.rd(reg::DROPPED_L0));
    });
}

// CTRL.CONTINUE: a frame run a level at a time (a program and a START per level) writes the same
// records and counters as the command list that runs both levels; CONTINUE needs a frame that
// ended well (none after a SOFT_RESET) and is refused while BUSY.
BOOST_AUTO_TEST_CASE(continue_runs_the_frame_a_level_at_a_time) {
    sim([] {
        AccelBench& b = bench();
        auto records = [&b] {
            const std::uint32_t n = b.rd(reg::FEATURES_TOTAL);
            const std::uint8_t* p = b.ddr.data() + (kOutAddr - kDdr);
            return std::vector<std::uint8_t>(p, p + std::size_t(n) * kFeatureRecordBytes);
        };
        b.fresh(2);
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        const std::vector<std::uint8_t> whole = records();
        const std::uint32_t l0 = b.rd(reg::FEATURES_L0), l1 = b.rd(reg::FEATURES_L0 + 4);
        const std::uint32_t whole_cycles = b.rd(reg::FRAME_CYCLES_LO);
        BOOST_REQUIRE(l0 > 0u && l1 > 0u);

        b.fresh(2);
        std::memset(b.ddr.data() + (kOutAddr - kDdr), 0, whole.size());
        b.load_program(level_program(0));
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(b.rd(reg::FEATURES_L0) == l0);
        b.wr(reg::STATUS, reg::STATUS_DONE);
        sc_core::wait(20, sc_core::SC_US);  // the software's time between the levels
        b.load_program(level_program(1));
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START | reg::CTRL_CONTINUE);
        BOOST_TEST(b.rd(reg::CTRL) == reg::CTRL_IRQ_EN);  // CONTINUE self-clears
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START | reg::CTRL_CONTINUE);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_START_WHILE_BUSY);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_DONE) != 0u);
        BOOST_TEST(b.rd(reg::FEATURES_L0) == l0);
        BOOST_TEST(b.rd(reg::FEATURES_L0 + 4) == l1);
        BOOST_TEST(b.rd(reg::FEATURES_TOTAL) == l0 + l1);
        BOOST_TEST(records() == whole);
        // The frame's cycles run from its first START: both levels and the 20 us between them.
        BOOST_TEST(b.rd(reg::FRAME_CYCLES_LO) > whole_cycles + 20e-6 * b.cfg.clock_hz * 0.99);
        const FrameTimeline& t = b.orb.control_unit.timelines().back();
        const auto driver = std::find_if(t.commands.begin(), t.commands.end(),
                                         [](const CommandRecord& c) { return c.command == "DRIVER"; });
        BOOST_REQUIRE(driver != t.commands.end());
        BOOST_TEST(driver->level == 1);
        BOOST_TEST(driver->bound_by == "software");
        BOOST_TEST(driver->end_cycle - driver->start_cycle >= std::uint64_t(20e-6 * b.cfg.clock_hz * 0.99));

        b.wr(reg::CTRL, reg::CTRL_SOFT_RESET);
        b.wr(reg::STATUS, 0xF);
        b.load_program(level_program(1));
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START | reg::CTRL_CONTINUE);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_BAD_COMMAND);
        BOOST_TEST((b.rd(reg::STATUS) & (reg::STATUS_ERROR | reg::STATUS_BUSY)) == reg::STATUS_ERROR);
    });
}

// Error code 8: the DDR answers the DMA's read of the frame with an error (an uncorrectable ECC
// error): the frame stops with STATUS.ERROR, ERROR_CODE 8 and the interrupt; a SOFT_RESET and a
// new START work again.
BOOST_AUTO_TEST_CASE(bus_error_during_dma) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        b.ddr.inject_read_error(kFrameAddr - kDdr + std::uint64_t(b.frame.width) * 10);
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_ERROR) != 0u);
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_DONE) == 0u);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_BUS);
        BOOST_TEST(b.orb.irq.level());
        b.fresh();
        BOOST_TEST(!b.orb.irq.level());
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_NONE);
    });
}

BOOST_AUTO_TEST_CASE(start_while_busy) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
        sc_core::wait(5, sc_core::SC_US);
        BOOST_REQUIRE((b.rd(reg::STATUS) & reg::STATUS_BUSY) != 0u);
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_START_WHILE_BUSY);
        BOOST_TEST((b.rd(reg::STATUS) & (reg::STATUS_ERROR | reg::STATUS_BUSY)) ==
                   (reg::STATUS_ERROR | reg::STATUS_BUSY));
        BOOST_TEST(b.orb.irq.level());
        BOOST_REQUIRE(b.wait_idle());
        const std::uint32_t st = b.rd(reg::STATUS);
        BOOST_TEST((st & reg::STATUS_DONE) != 0u);  // the running frame completed
        BOOST_TEST(b.rd(reg::FEATURES_TOTAL) > 0u);
    });
}

BOOST_AUTO_TEST_CASE(bad_command_lists) {
    struct Case {
        const char* what;
        std::vector<std::uint32_t> program;
    };
    std::vector<Case> cases = {
        {"unknown opcode", {encode_command(Opcode::LoadFrame), 0x90000000u, encode_command(Opcode::End)}},
        {"RESIZE of level 0",
         {encode_command(Opcode::LoadFrame), encode_command(Opcode::Resize, 0), encode_command(Opcode::End)}},
        {"EXTRACT of a level not built",
         {encode_command(Opcode::LoadFrame), encode_command(Opcode::Extract, 1), encode_command(Opcode::End)}},
        {"EXTRACT before LOAD_FRAME", {encode_command(Opcode::Extract, 0), encode_command(Opcode::End)}},
        {"RESIZE beyond LEVELS",
         {encode_command(Opcode::LoadFrame), encode_command(Opcode::Resize, 1), encode_command(Opcode::Resize, 2),
          encode_command(Opcode::End)}},
    };
    std::vector<std::uint32_t> no_end(kInstructionMemoryWords, encode_command(Opcode::Signal));
    cases.push_back({"no END in 256 words", no_end});
    for (const auto& c : cases) {
        BOOST_TEST_CONTEXT(c.what) {
            sim([&] {
                AccelBench& b = bench();
                b.fresh();
                // Pad with SIGNAL so a stray END in stale memory cannot hide a missing one.
                std::vector<std::uint32_t> words = c.program;
                words.resize(kInstructionMemoryWords, encode_command(Opcode::Signal));
                if (c.program.size() < kInstructionMemoryWords) words[c.program.size()] = encode_command(Opcode::End);
                b.load_program(words);
                b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
                BOOST_REQUIRE(b.wait_idle());
                BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_ERROR) != 0u);
                BOOST_TEST(b.rd(reg::ERROR_CODE) == reg::ERR_BAD_COMMAND);
                BOOST_TEST(b.orb.irq.level());
                b.wr(reg::STATUS, reg::STATUS_ERROR | reg::STATUS_DONE);
                BOOST_TEST(!b.orb.irq.level());
            });
        }
    }
}

BOOST_AUTO_TEST_CASE(soft_reset_while_busy) {
    sim([] {
        AccelBench& b = bench();
        b.fresh();
        b.wr(reg::FAST_THRESHOLD, 30);
        b.wr(reg::CTRL, reg::CTRL_IRQ_EN | reg::CTRL_START);
        sc_core::wait(5, sc_core::SC_US);
        BOOST_REQUIRE((b.rd(reg::STATUS) & reg::STATUS_BUSY) != 0u);
        const std::uint64_t frames_before = b.orb.control_unit.frames_done();
        b.wr(reg::CTRL, reg::CTRL_SOFT_RESET);
        BOOST_TEST(!b.orb.irq.level());
        BOOST_REQUIRE(b.wait_idle());
        sc_core::wait(100, sc_core::SC_US);
        BOOST_TEST(b.orb.control_unit.frames_done() == frames_before + 1);
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_DONE) == 0u);
        BOOST_TEST((b.rd(reg::STATUS) & reg::STATUS_ERROR) == 0u);
        BOOST_TEST(!b.orb.irq.level());
        BOOST_TEST(b.rd(reg::CTRL) == 0u);
        BOOST_TEST(b.rd(reg::FAST_THRESHOLD) == 20u);
        BOOST_TEST(b.rd(reg::FRAME_WIDTH) == 640u);
        BOOST_TEST(b.rd(reg::OUT_CAPACITY) == 0u);
        BOOST_TEST(b.rd(reg::ERROR_CODE) == 0u);
        BOOST_TEST(b.rd(reg::ID) == reg::ID_VALUE);
        // The accelerator works again after the reset.
        b.fresh();
        b.wr(reg::CTRL, reg::CTRL_START);
        BOOST_REQUIRE(b.wait_idle());
        BOOST_TEST(b.rd(reg::STATUS) == reg::STATUS_DONE);
    });
}
