#define BOOST_TEST_MODULE test_line_buffers
#include "tlm/testing/sc_test_main.hpp"

// LB1/RB1, LB2/RB2 and LB3/RB3 as modules of their own, each through its target socket alone:
// a line write shifts a line of a real frame in, the window reads back (by transaction and by
// DMI) the last `rows` lines oldest first, DMI is re-granted after every shift, HOLD refuses
// shifts and counts its cycles, misuse gets the TLM error responses, and the activity counters
// and the cost (M20K blocks from rows x width) follow.
#include <cstring>
#include <memory>

#include "modules/line_buffer/line_buffer_cost.hpp"
#include "modules/line_buffer/line_buffer_module.hpp"
#include "modules/line_buffer/line_buffer_port.hpp"
#include "modules/common/image_io.hpp"
#include "tlm/cost_model.hpp"
#include "tlm/payload.hpp"
#include "tlm/technology.hpp"

using namespace orbvp;
namespace map = line_buffer_map;
using sc_core::SC_NS;
using sc_core::sc_time;

namespace {

const sc_time kPeriod(5, SC_NS);

// A line buffer and a block's port on it (a socket lives in a module).
struct Pair : sc_core::sc_module {
    LineBufferModule lb;
    LineBufferPort port;
    Pair(sc_core::sc_module_name bench_name, const char* name, int rows)
        : sc_core::sc_module(bench_name), lb(name, rows, 640, kPeriod), port("port") {
        port.socket.bind(lb.port);
    }
};

struct Bench {
    // The paper's three: LB1 31 lines (FAST + moments), LB2 7 (Gaussian), LB3 31 (disc pattern).
    Pair lb1{"bench1", "lb1", 31}, lb2{"bench2", "lb2", 7}, lb3{"bench3", "lb3", 31};
    GrayImage frame = load_gray_image("scenarios/frames/tum_fr3_office/1341847980.722988.png");
};
ORBVP_TEST_BENCH(Bench, bench)

tlm::tlm_response_status raw(Pair& p, tlm::tlm_command cmd, std::uint64_t address, void* data, unsigned len) {
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, cmd, address, data, len);
    sc_time d = sc_core::SC_ZERO_TIME;
    p.port.socket->b_transport(gp, d);
    BOOST_TEST(d == sc_core::SC_ZERO_TIME);  // the buffer adds no cycles of its own
    return gp.get_response_status();
}

std::uint32_t reg(Pair& p, std::uint32_t offset) {
    std::uint32_t v = 0;
    BOOST_REQUIRE(p.port.read_register(offset, v));
    return v;
}

// Shifts lines first..first+n-1 of the frame (width w) in; checks after each shift that the
// window (transaction and DMI) is the last `rows` lines.
void shift_and_check(Pair& p, int w, int first, int n) {
    const GrayImage& f = bench().frame;
    const int rows = p.lb.rows();
    const std::uint64_t shifts0 = p.lb.activity().get("shifts"), bytes0 = p.lb.activity().get("bytes");
    for (int y = first; y < first + n; ++y) {
        BOOST_REQUIRE(p.port.shift_in(y, f.row(y), w));
        BOOST_TEST(reg(p, map::LAST_LINE) == std::uint32_t(y));
        const int valid = std::min(rows, y - first + 1);
        BOOST_TEST(reg(p, map::VALID_LINES) == std::uint32_t(valid));
        const std::uint8_t* win = p.port.window();
        BOOST_REQUIRE(win);
        int bad = 0;
        for (int i = rows - valid; i < rows; ++i)  // window line i holds frame line y - (rows-1-i)
            if (std::memcmp(win + std::size_t(i) * w, f.row(y - (rows - 1 - i)), std::size_t(w))) ++bad;
        BOOST_TEST(bad == 0);
    }
    BOOST_TEST(p.lb.activity().get("shifts") - shifts0 == std::uint64_t(n));
    BOOST_TEST(p.lb.activity().get("bytes") - bytes0 == std::uint64_t(n) * std::uint64_t(w));
    // The same window by transaction: the oldest line and the newest line's last bytes.
    std::vector<std::uint8_t> line(w);
    BOOST_TEST(raw(p, tlm::TLM_READ_COMMAND, map::kWindow, line.data(), unsigned(w)) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(std::memcmp(line.data(), f.row(first + n - rows), std::size_t(w)) == 0);
    BOOST_TEST(raw(p, tlm::TLM_READ_COMMAND, map::kWindow + std::uint64_t(rows - 1) * w + 8, line.data(),
                   unsigned(w - 8)) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(std::memcmp(line.data(), f.row(first + n - 1) + 8, std::size_t(w - 8)) == 0);
}

void full_cycle(Pair& p) {
    BOOST_TEST(reg(p, map::ROWS) == std::uint32_t(p.lb.rows()));
    BOOST_TEST(reg(p, map::MAX_WIDTH) == 640u);
    BOOST_REQUIRE(p.port.begin(640));  // level 0 of a VGA frame
    BOOST_TEST(reg(p, map::LAST_LINE) == map::kNoLine);
    shift_and_check(p, 640, 0, p.lb.rows() + 5);
    BOOST_REQUIRE(p.port.begin(533));  // level 1 (scale 1.2): the window restarts at its width
    BOOST_TEST(reg(p, map::VALID_LINES) == 0u);
    shift_and_check(p, 533, 100, p.lb.rows() + 2);
}

void dmi_follows_shifts(Pair& p) {
    BOOST_REQUIRE(p.port.begin(640));
    const GrayImage& f = bench().frame;
    for (int y = 0; y < p.lb.rows(); ++y) BOOST_REQUIRE(p.port.shift_in(y, f.row(y), 640));
    const std::uint64_t grants = p.lb.activity().get("window_reads");
    const std::uint8_t* a = p.port.window();
    BOOST_TEST(p.port.window() == a);  // cached: no new grant until the buffer moves
    BOOST_TEST(p.lb.activity().get("window_reads") == grants + 1);
    BOOST_REQUIRE(p.port.shift_in(p.lb.rows(), f.row(p.lb.rows()), 640));
    const std::uint8_t* b = p.port.window();  // invalidated by the shift, granted again
    BOOST_TEST(p.lb.activity().get("window_reads") == grants + 2);
    BOOST_TEST(std::memcmp(b, f.row(1), 640) == 0);
    BOOST_TEST(a != b);
    // Writes are never direct: DMI is read-only, and only over the window.
    tlm::tlm_generic_payload gp;
    tlm::tlm_dmi dmi;
    prepare_payload(gp, tlm::TLM_WRITE_COMMAND, map::kWindow, nullptr, 0);
    BOOST_TEST(!p.port.socket->get_direct_mem_ptr(gp, dmi));
    prepare_payload(gp, tlm::TLM_READ_COMMAND, map::kShift, nullptr, 0);
    BOOST_TEST(!p.port.socket->get_direct_mem_ptr(gp, dmi));
}

void hold_and_misuse(Pair& p) {
    const GrayImage& f = bench().frame;
    BOOST_REQUIRE(p.port.begin(320));
    BOOST_REQUIRE(p.port.shift_in(0, f.row(0), 320));
    const std::uint64_t holds = p.lb.activity().get("holds"), cycles = p.lb.activity().get("hold_cycles");
    BOOST_REQUIRE(p.port.hold(true, sc_time(100, SC_NS)));
    BOOST_TEST(p.lb.held());
    BOOST_TEST(raw(p, tlm::TLM_WRITE_COMMAND, map::kShift + 1, const_cast<std::uint8_t*>(f.row(1)), 320) ==
               tlm::TLM_COMMAND_ERROR_RESPONSE);  // a held buffer does not shift
    BOOST_TEST(reg(p, map::LAST_LINE) == 0u);
    BOOST_REQUIRE(p.port.hold(false, sc_time(300, SC_NS)));  // 200 ns at 5 ns: 40 cycles
    BOOST_TEST(p.lb.activity().get("holds") == holds + 1);
    BOOST_TEST(p.lb.activity().get("hold_cycles") == cycles + 40);
    BOOST_TEST(p.port.shift_in(1, f.row(1), 320));
    std::uint8_t buf[640] = {};
    BOOST_TEST(raw(p, tlm::TLM_WRITE_COMMAND, map::kShift + 2, buf, 319) ==
               tlm::TLM_BURST_ERROR_RESPONSE);  // not a line
    BOOST_TEST(raw(p, tlm::TLM_WRITE_COMMAND, map::kWindow, buf, 8) ==
               tlm::TLM_COMMAND_ERROR_RESPONSE);  // window is RO
    BOOST_TEST(raw(p, tlm::TLM_READ_COMMAND, map::kShift, buf, 320) == tlm::TLM_COMMAND_ERROR_RESPONSE);
    BOOST_TEST(raw(p, tlm::TLM_READ_COMMAND, map::kWindow + std::uint64_t(p.lb.rows()) * 320 - 4, buf, 8) ==
               tlm::TLM_ADDRESS_ERROR_RESPONSE);  // past the window
    std::uint32_t w = 641;                        // wider than the buffer
    BOOST_TEST(raw(p, tlm::TLM_WRITE_COMMAND, map::WIDTH, &w, 4) == tlm::TLM_COMMAND_ERROR_RESPONSE);
    w = 0;
    BOOST_TEST(raw(p, tlm::TLM_WRITE_COMMAND, map::WIDTH, &w, 4) == tlm::TLM_COMMAND_ERROR_RESPONSE);
    BOOST_TEST(raw(p, tlm::TLM_WRITE_COMMAND, map::ROWS, &w, 4) == tlm::TLM_COMMAND_ERROR_RESPONSE);  // read-only
    BOOST_TEST(raw(p, tlm::TLM_READ_COMMAND, 0x40, &w, 4) == tlm::TLM_ADDRESS_ERROR_RESPONSE);        // reserved
    BOOST_TEST(reg(p, map::WIDTH) == 320u);
}

// Resources from rows x max width through the technology's M20K modes; energy per byte shifted.
void cost(Pair& p, int expected_m20k) {
    const Technology tech = Technology::load("scenarios/tech/stratix_v.yaml");
    const CostModel m(tech);
    const HardwareCost c = line_buffer_cost(p.lb.basename(), p.lb.rows(), p.lb.max_width());
    BOOST_TEST(c.block == std::string(p.lb.basename()));
    BOOST_REQUIRE(c.find_memory("lines"));
    BOOST_TEST(c.find_memory("lines")->width_bits == 8 * p.lb.rows());
    BOOST_TEST(c.find_memory("lines")->depth == 640u);
    const Resources r = m.resources(c);
    BOOST_TEST(r.m20k_blocks == expected_m20k);
    BOOST_TEST(r.bram_bytes == double(p.lb.rows()) * 640);
    BOOST_TEST(r.registers >= double(p.lb.rows()) * p.lb.rows() * 8);  // RB: rows x rows bytes
    // A line of an upper level costs its own width: energy is per byte.
    BOOST_TEST(m.event_pj(c, "bytes") > 0);
    for (const auto& e : p.lb.activity().entries()) BOOST_CHECK_NO_THROW(m.event_pj(c, e.event));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(lb1)
BOOST_AUTO_TEST_CASE(shift_window_dmi_counters) { full_cycle(bench().lb1); }
BOOST_AUTO_TEST_CASE(dmi_regranted_after_shift) { dmi_follows_shifts(bench().lb1); }
BOOST_AUTO_TEST_CASE(hold_and_error_responses) { hold_and_misuse(bench().lb1); }
BOOST_AUTO_TEST_CASE(resources_and_energy) { cost(bench().lb1, 13); }  // 248 bits x 640: 13 blocks of 1024x20
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(lb2)
BOOST_AUTO_TEST_CASE(shift_window_dmi_counters) { full_cycle(bench().lb2); }
BOOST_AUTO_TEST_CASE(dmi_regranted_after_shift) { dmi_follows_shifts(bench().lb2); }
BOOST_AUTO_TEST_CASE(hold_and_error_responses) { hold_and_misuse(bench().lb2); }
BOOST_AUTO_TEST_CASE(resources_and_energy) { cost(bench().lb2, 3); }  // 56 bits x 640: 3 blocks of 1024x20
BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(lb3)
BOOST_AUTO_TEST_CASE(shift_window_dmi_counters) { full_cycle(bench().lb3); }
BOOST_AUTO_TEST_CASE(dmi_regranted_after_shift) { dmi_follows_shifts(bench().lb3); }
BOOST_AUTO_TEST_CASE(hold_and_error_responses) { hold_and_misuse(bench().lb3); }
BOOST_AUTO_TEST_CASE(resources_and_energy) { cost(bench().lb3, 13); }
BOOST_AUTO_TEST_SUITE_END()
