#define BOOST_TEST_MODULE test_axi_interconnect
#include "tlm/payload.hpp"
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/bus_master.hpp"
#include "tlm/interconnect/axi_interconnect.hpp"

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <ostream>
#include <vector>

using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_NS;
using sc_core::SC_PS;

namespace {

struct Range {
    std::uint64_t first, second;
    bool operator==(const Range& o) const { return first == o.first && second == o.second; }
};
std::ostream& operator<<(std::ostream& os, const Range& r) {
    return os << std::hex << "[0x" << r.first << ", 0x" << r.second << "]" << std::dec;
}

struct Initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Initiator> socket{"socket"};
    std::vector<Range> invalidated;
    explicit Initiator(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_invalidate_direct_mem_ptr(this, &Initiator::invalidate);
    }
    void invalidate(sc_dt::uint64 s, sc_dt::uint64 e) { invalidated.push_back({s, e}); }
};

// Records what reaches it; offers DMI over [0, dmi_end] of its buffer.
struct Recorder : sc_core::sc_module {
    tlm_utils::simple_target_socket<Recorder> socket{"socket"};
    std::vector<unsigned char> mem = std::vector<unsigned char>(0x2000);
    std::uint64_t calls = 0, dbg_calls = 0, last_address = ~0ull;
    sc_dt::uint64 dmi_end = 0x1FFF;
    explicit Recorder(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_b_transport(this, &Recorder::b_transport);
        socket.register_get_direct_mem_ptr(this, &Recorder::dmi);
        socket.register_transport_dbg(this, &Recorder::dbg);
    }
    void b_transport(tlm::tlm_generic_payload& gp, sc_time&) {
        ++calls;
        last_address = gp.get_address();
        gp.set_response_status(tlm::TLM_OK_RESPONSE);
    }
    bool dmi(tlm::tlm_generic_payload&, tlm::tlm_dmi& d) {
        d.set_dmi_ptr(mem.data());
        d.set_start_address(0);
        d.set_end_address(dmi_end);
        d.allow_read_write();
        d.set_read_latency(sc_time(1, SC_NS));
        d.set_write_latency(sc_time(2, SC_NS));
        return true;
    }
    unsigned dbg(tlm::tlm_generic_payload& gp) {
        ++dbg_calls;
        last_address = gp.get_address();
        return gp.get_data_length();
    }
};

struct Bench {
    // Routing: 2 initiators, 8-byte bus at 200 MHz; "ram" and its alias both reach port 0.
    AxiInterconnect ic{"ic", sc_time(5, SC_NS), 8};
    Initiator cpu0{"cpu0"}, cpu1{"cpu1"};
    Recorder ram{"ram"}, regs{"regs"};
    // LT stall accounting: 4-byte bus at 100 MHz.
    AxiInterconnect lt{"lt", sc_time(10, SC_NS), 4, TimingStyle::LooselyTimed};
    Initiator a0{"a0"}, a1{"a1"};
    Recorder lt_sink{"lt_sink"};
    // AT arbitration: 3 base-protocol masters, 4-byte bus at 100 MHz.
    AxiInterconnect at{"at", sc_time(10, SC_NS), 4, TimingStyle::ApproximatelyTimed};
    BusMaster m0{"m0", TimingStyle::ApproximatelyTimed}, m1{"m1", TimingStyle::ApproximatelyTimed},
        m2{"m2", TimingStyle::ApproximatelyTimed};
    Recorder at_sink{"at_sink"};

    Bench() {
        cpu0.socket.bind(ic.targets_in);
        cpu1.socket.bind(ic.targets_in);
        ic.initiators_out.bind(ram.socket);   // port 0
        ic.initiators_out.bind(regs.socket);  // port 1
        ic.add_region("ram", 0x10000000, 0x1000, 0);
        ic.add_region("ram_alias", 0x20000000, 0x800, 0);
        ic.add_region("regs", 0x40000000, 0x100, 1);

        a0.socket.bind(lt.targets_in);
        a1.socket.bind(lt.targets_in);
        lt.initiators_out.bind(lt_sink.socket);
        lt.add_region("sink", 0, 0x100000, 0);

        m0.socket.bind(at.targets_in);
        m1.socket.bind(at.targets_in);
        m2.socket.bind(at.targets_in);
        at.initiators_out.bind(at_sink.socket);
        at.add_region("sink", 0, 0x100000, 0);
    }
};

}  // namespace
ORBVP_TEST_BENCH(Bench, bench)
namespace {

struct Txn {
    tlm::tlm_generic_payload gp;
    unsigned char buf[64] = {};
    sc_time delay = sc_core::SC_ZERO_TIME;
    Txn(tlm::tlm_command cmd, std::uint64_t addr, unsigned len, sc_time d = sc_core::SC_ZERO_TIME) : delay(d) {
        orbvp::prepare_payload(gp, cmd, addr, buf, len);
    }
    tlm::tlm_response_status send(Initiator& i) {
        i.socket->b_transport(gp, delay);
        return gp.get_response_status();
    }
};

}  // namespace

BOOST_AUTO_TEST_CASE(routes_to_the_right_target_with_local_address) {
    Bench& b = bench();
    Txn w(tlm::TLM_WRITE_COMMAND, 0x10000010, 4);
    BOOST_TEST(w.send(b.cpu0) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(b.ram.calls == 1u);
    BOOST_TEST(b.ram.last_address == 0x10u);
    BOOST_TEST(b.regs.calls == 0u);
    BOOST_TEST(w.gp.get_address() == 0x10000010u);  // restored on return

    Txn r(tlm::TLM_READ_COMMAND, 0x400000FC, 4);
    BOOST_TEST(r.send(b.cpu1) == tlm::TLM_OK_RESPONSE);
    BOOST_TEST(b.regs.calls == 1u);
    BOOST_TEST(b.regs.last_address == 0xFCu);

    Txn alias(tlm::TLM_READ_COMMAND, 0x20000100, 4);
    alias.send(b.cpu1);
    BOOST_TEST(b.ram.calls == 2u);
    BOOST_TEST(b.ram.last_address == 0x100u);
    BOOST_TEST(b.ic.stats(0).transactions == 1u);
    BOOST_TEST(b.ic.stats(1).transactions == 2u);
}

BOOST_AUTO_TEST_CASE(decode_miss_forwards_nothing) {
    Bench& b = bench();
    const auto ram_calls = b.ram.calls, regs_calls = b.regs.calls;
    Txn hole(tlm::TLM_READ_COMMAND, 0x30000000, 4);
    BOOST_TEST(hole.send(b.cpu0) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    BOOST_TEST(hole.delay == sc_time(5, SC_NS));         // one address cycle
    Txn straddle(tlm::TLM_READ_COMMAND, 0x400000FC, 8);  // runs past the end of "regs"
    BOOST_TEST(straddle.send(b.cpu0) == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    BOOST_TEST(b.ram.calls == ram_calls);
    BOOST_TEST(b.regs.calls == regs_calls);
    BOOST_TEST(b.ic.stats(0).decode_errors == 2u);
    BOOST_TEST(b.ic.stats(0).transactions == 1u);  // decode errors are not transfers
}

BOOST_AUTO_TEST_CASE(overlapping_region_is_rejected) {
    Bench& b = bench();
    try {
        b.ic.add_region("intruder", 0x10000FFC, 0x10, 1);
        BOOST_FAIL("overlap accepted");
    } catch (const std::invalid_argument& e) {
        BOOST_TEST(std::string(e.what()) ==
                   "ic: region 'intruder' [0x10000ffc, 0x1000100b] overlaps region 'ram' [0x10000000, 0x10000fff]");
    }
    BOOST_CHECK_THROW(b.ic.add_region("empty", 0x50000000, 0, 1), std::invalid_argument);
    BOOST_CHECK_THROW(b.ic.add_region("wrap", ~0ull - 4, 16, 1), std::invalid_argument);
    BOOST_TEST(b.ic.regions().size() == 3u);
    BOOST_TEST(b.ic.decode(0x10000FFF)->name == "ram");
    BOOST_TEST(b.ic.decode(0x10001000) == nullptr);
}

BOOST_AUTO_TEST_CASE(dmi_range_translated_and_clipped) {
    Bench& b = bench();
    tlm::tlm_generic_payload gp;
    gp.set_command(tlm::TLM_READ_COMMAND);
    gp.set_address(0x10000020);
    tlm::tlm_dmi dmi;
    BOOST_TEST_REQUIRE(b.cpu0.socket->get_direct_mem_ptr(gp, dmi));
    BOOST_TEST(gp.get_address() == 0x10000020u);
    BOOST_TEST(dmi.get_start_address() == 0x10000000u);
    BOOST_TEST(dmi.get_end_address() == 0x10000FFFu);  // the target offered 0x1FFF: clipped to the window
    BOOST_TEST(dmi.get_dmi_ptr() == b.ram.mem.data());
    BOOST_TEST(dmi.get_read_latency() == sc_time(1625, SC_PS));  // 1 ns + 5 ns / 8 bytes
    BOOST_TEST(dmi.get_write_latency() == sc_time(2625, SC_PS));

    tlm::tlm_dmi alias;
    gp.set_address(0x20000010);
    BOOST_TEST_REQUIRE(b.cpu1.socket->get_direct_mem_ptr(gp, alias));
    BOOST_TEST(alias.get_start_address() == 0x20000000u);
    BOOST_TEST(alias.get_end_address() == 0x200007FFu);

    tlm::tlm_dmi miss;
    gp.set_address(0x30000000);
    BOOST_TEST(!b.cpu0.socket->get_direct_mem_ptr(gp, miss));
    BOOST_TEST(miss.get_start_address() == 0x20000800u);
    BOOST_TEST(miss.get_end_address() == 0x3FFFFFFFu);
}

BOOST_AUTO_TEST_CASE(invalidation_reaches_every_initiator_in_global_addresses) {
    Bench& b = bench();
    b.cpu0.invalidated.clear();
    b.cpu1.invalidated.clear();
    b.ram.socket->invalidate_direct_mem_ptr(0x10, 0x1F);
    const std::vector<Range> want = {{0x10000010, 0x1000001F}, {0x20000010, 0x2000001F}};
    BOOST_TEST(b.cpu0.invalidated == want, boost::test_tools::per_element());
    BOOST_TEST(b.cpu1.invalidated == want, boost::test_tools::per_element());
    // Whole-target invalidation is clipped to each window.
    b.cpu0.invalidated.clear();
    b.ram.socket->invalidate_direct_mem_ptr(0, ~0ull);
    const std::vector<Range> all = {{0x10000000, 0x10000FFF}, {0x20000000, 0x200007FF}};
    BOOST_TEST(b.cpu0.invalidated == all, boost::test_tools::per_element());
    // Beyond the alias window: only the full window hears it.
    b.cpu0.invalidated.clear();
    b.ram.socket->invalidate_direct_mem_ptr(0x900, 0x9FF);
    BOOST_TEST_REQUIRE(b.cpu0.invalidated.size() == 1u);
    BOOST_TEST(b.cpu0.invalidated[0].first == 0x10000900u);
}

BOOST_AUTO_TEST_CASE(debug_transport_is_routed) {
    Bench& b = bench();
    Txn d(tlm::TLM_READ_COMMAND, 0x40000004, 4);
    BOOST_TEST(b.cpu0.socket->transport_dbg(d.gp) == 4u);
    BOOST_TEST(b.regs.last_address == 4u);
    BOOST_TEST(b.regs.dbg_calls == 1u);
    BOOST_TEST(d.gp.get_address() == 0x40000004u);
    Txn miss(tlm::TLM_READ_COMMAND, 0x30000000, 4);
    BOOST_TEST(b.cpu0.socket->transport_dbg(miss.gp) == 0u);
    Txn tail(tlm::TLM_READ_COMMAND, 0x400000F8, 32);
    BOOST_TEST(b.cpu0.socket->transport_dbg(tail.gp) == 8u);  // clipped to the region
    BOOST_TEST(tail.gp.get_data_length() == 32u);
}

BOOST_AUTO_TEST_CASE(beats_per_length) {
    Bench& b = bench();
    BOOST_TEST(b.lt.beats(1) == 1u);
    BOOST_TEST(b.lt.beats(4) == 1u);
    BOOST_TEST(b.lt.beats(5) == 2u);
    // An initiator chaining its local time never stalls behind itself. A write holds the
    // request side for its beats and the response side one cycle (the write response).
    sc_time local = sc_core::SC_ZERO_TIME;
    for (unsigned len : {1u, 4u, 5u}) {
        Txn t(tlm::TLM_WRITE_COMMAND, 0x100, len, local);
        BOOST_TEST(t.send(b.a0) == tlm::TLM_OK_RESPONSE);
        local = t.delay;
    }
    BOOST_TEST(local == sc_time(70, SC_NS));  // (1+1) + (1+1) + (2+1) cycles of 10 ns
    const AxiPortStats& s = b.lt.stats(0);
    BOOST_TEST(s.transactions == 3u);
    BOOST_TEST(s.writes == 3u);
    BOOST_TEST(s.bytes == 10u);
    BOOST_TEST(s.beats == 4u);
    BOOST_TEST(s.bus_time == sc_time(70, SC_NS));
    BOOST_TEST(s.stall_time == sc_core::SC_ZERO_TIME);
    BOOST_TEST(b.lt.activity().get("beats") == 4u);
    // A read holds the request side one cycle (the address) and the response side its beats.
    Txn r(tlm::TLM_READ_COMMAND, 0x100, 16, local);
    r.send(b.a0);
    BOOST_TEST(r.delay == local + sc_time(50, SC_NS));  // 1 + 4 cycles
}

BOOST_AUTO_TEST_CASE(lt_contention_per_channel_without_waiting) {
    Bench& b = bench();
    const sc_time base(1, sc_core::SC_US);  // well past the previous test's bus activity
    const sc_time now = sc_core::sc_time_stamp();
    Txn big(tlm::TLM_WRITE_COMMAND, 0, 16, base);  // 4 beats: write request side busy [base, base+40)
    big.send(b.a0);
    BOOST_TEST(big.delay == base + sc_time(50, SC_NS));
    Txn read(tlm::TLM_READ_COMMAND, 0x40, 4, base + sc_time(10, SC_NS));
    read.send(b.a1);  // the read channel is free: no stall
    BOOST_TEST(read.delay == base + sc_time(30, SC_NS));
    BOOST_TEST(b.lt.stats(1).stall_time == sc_core::SC_ZERO_TIME);
    Txn small(tlm::TLM_WRITE_COMMAND, 0x40, 4, base + sc_time(10, SC_NS));
    small.send(b.a1);  // waits for the write request side until base+40
    BOOST_TEST(small.delay == base + sc_time(60, SC_NS));
    BOOST_TEST(b.lt.stats(1).stall_time == sc_time(30, SC_NS));
    Txn later(tlm::TLM_READ_COMMAND, 0x40, 4, base + sc_time(200, SC_NS));
    later.send(b.a1);
    BOOST_TEST(later.delay == base + sc_time(220, SC_NS));
    BOOST_TEST(b.lt.stats(1).stall_time == sc_time(30, SC_NS));
    BOOST_TEST(sc_core::sc_time_stamp() == now);  // loosely timed: no wait happened
}

BOOST_AUTO_TEST_CASE(at_round_robin_grants_in_turn) {
    Bench& b = bench();
    const sc_time t0 = sc_core::sc_time_stamp();
    std::vector<std::vector<sc_time>> accepted(3), done(3);
    BusMaster* ms[3] = {&b.m0, &b.m1, &b.m2};
    // Each master sends three 1-beat writes back to back (each BEGIN_REQ after the previous
    // END_REQ, responses collected at the end). m0 asks at 0, m2 at 1 ns (an annotated BEGIN_REQ),
    // m1 at 2 ns: first come, first served would grant m2 before m1; round-robin after m0 grants m1.
    const sc_time ask[3] = {sc_core::SC_ZERO_TIME, sc_time(2, SC_NS), sc_time(1, SC_NS)};
    for (int k = 0; k < 3; ++k)
        orbvp::testing::spawn("m", [&, k] {
            Txn t[3] = {{tlm::TLM_WRITE_COMMAND, 0x10u * k, 4},
                        {tlm::TLM_WRITE_COMMAND, 0x10u * k, 4},
                        {tlm::TLM_WRITE_COMMAND, 0x10u * k, 4}};
            for (int n = 0; n < 3; ++n) {
                ms[k]->begin(t[n].gp, t0 + ask[k]);  // returns at END_REQ
                accepted[k].push_back(sc_core::sc_time_stamp() - t0);
            }
            for (int n = 0; n < 3; ++n) {
                done[k].push_back(ms[k]->end(t[n].gp) - t0);
                BOOST_TEST(t[n].gp.get_response_status() == tlm::TLM_OK_RESPONSE);
            }
        });
    orbvp::testing::run();
    const std::vector<unsigned> want = {0, 1, 2, 0, 1, 2, 0, 1, 2};
    BOOST_TEST(b.at.grant_log() == want, boost::test_tools::per_element());
    // Each grant holds the write request side one 10 ns beat; END_REQ when it has passed.
    const std::vector<sc_time> a0 = {sc_time(10, SC_NS), sc_time(40, SC_NS), sc_time(70, SC_NS)};
    const std::vector<sc_time> a1 = {sc_time(20, SC_NS), sc_time(50, SC_NS), sc_time(80, SC_NS)};
    const std::vector<sc_time> a2 = {sc_time(30, SC_NS), sc_time(60, SC_NS), sc_time(90, SC_NS)};
    BOOST_TEST(accepted[0] == a0, boost::test_tools::per_element());
    BOOST_TEST(accepted[1] == a1, boost::test_tools::per_element());
    BOOST_TEST(accepted[2] == a2, boost::test_tools::per_element());
    // The sink answers at once; the write response takes one more cycle.
    const std::vector<sc_time> d0 = {sc_time(20, SC_NS), sc_time(50, SC_NS), sc_time(80, SC_NS)};
    BOOST_TEST(done[0] == d0, boost::test_tools::per_element());
    // m1 asked at 2 ns, granted at 10 (8 ns); m2 at 1 ns, granted at 20 (19 ns); later requests
    // wait 20 ns each behind the two others.
    BOOST_TEST(b.at.stats(1).stall_time == sc_time(48, SC_NS));
    BOOST_TEST(b.at.stats(2).stall_time == sc_time(59, SC_NS));
    BOOST_TEST(b.at.stats(0).stall_time == sc_time(40, SC_NS));
    BOOST_TEST(b.at_sink.calls == 9u);
}
