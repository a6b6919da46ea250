#define BOOST_TEST_MODULE test_dmi
#include "tlm/testing/sc_test_main.hpp"

// The blocks' DMI to their on-chip memories (tlm/dmi_cache.hpp, dmi_taps.hpp) against the
// transaction path it replaces, on twin benches fed the same accesses: RAM1 behind its port
// arbiter and a plain RAM give the same delays, activity counters, port conflicts and conflict
// cycles either way; DMI is refused to an initiator that would not call the taps, a locked
// RAM's grant allows no writes (they go as transactions and get the error), and a lock change
// invalidates the grants so the next access asks again.
#include <cstring>
#include <vector>

#include "modules/ram1/ram1_ports.hpp"
#include "tlm/dmi_socket.hpp"
#include "tlm/onchip_ram.hpp"
#include "tlm/payload.hpp"

using namespace orbvp;
using sc_core::SC_NS;
using sc_core::sc_time;

namespace {

const sc_time kPeriod(5, SC_NS);

// Two initiators on RAM1's arbiter (two ports) and one on a plain RAM, like the DMA, resize,
// detection (RAM1) and orientation (RAM2).
struct Twin : sc_core::sc_module {
    OnChipRam ram1, ram2;
    Ram1Ports ports;
    DmiInitiatorSocket<> a, b, c;
    Twin(sc_core::sc_module_name n)
        : sc_core::sc_module(n),
          ram1("ram1", 4096, 8, kPeriod),
          ram2("ram2", 1024, 8, kPeriod),
          ports("ports", ram1, 2, kPeriod),
          a("a"),
          b("b"),
          c("c") {
        ports.ram.bind(ram1.ports);
        a.bind(ports.users);
        b.bind(ports.users);
        c.bind(ram2.ports);
    }
};

struct Bench {
    Twin dmi{"dmi"}, txn{"txn"};
};
ORBVP_TEST_BENCH(Bench, bench)

// One access through `s` at `at` past now: by DMI if `use_dmi` and granted, else a transaction.
struct Result {
    sc_time delay;  // what the path added to `at`
    bool ok, direct;
};
template <class Socket>
Result access(Socket& s, bool use_dmi, tlm::tlm_command cmd, std::uint64_t address, void* data, unsigned length,
              const sc_time& at) {
    sc_time d = at;
    if (use_dmi && s.dmi().access(*s.operator->(), cmd, address, data, length, d)) return {d - at, true, true};
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, cmd, address, data, length);
    s->b_transport(gp, d);
    return {d - at, gp.is_response_ok(), false};
}

void same_counters(const OnChipRam& x, const OnChipRam& y) {
    for (const char* e : {"reads", "writes", "read_bytes", "write_bytes"})
        BOOST_TEST(x.activity().get(e) == y.activity().get(e), e);
}

}  // namespace

BOOST_AUTO_TEST_CASE(dmi_and_transactions_give_the_same_cycles_conflicts_and_counters) {
    Bench& b = bench();
    // Overlapping accesses out of time order (temporally decoupled timelines) on both RAM1
    // ports, lines of various lengths, and a plain RAM beside them.
    std::vector<std::uint8_t> line(640), back_dmi(640), back_txn(640);
    for (std::size_t i = 0; i < line.size(); ++i) line[i] = std::uint8_t(i * 7 + 3);
    int direct = 0, conflicts_seen = 0;
    for (int k = 0; k < 60; ++k) {
        const sc_time at = kPeriod * double((k * 37) % 200);
        const unsigned len = 64 + unsigned(k % 5) * 100;
        const std::uint64_t addr = std::uint64_t(k % 6) * 640;
        const bool write = k % 3 != 2;
        const auto cmd = write ? tlm::TLM_WRITE_COMMAND : tlm::TLM_READ_COMMAND;
        void* d_dmi = write ? static_cast<void*>(line.data()) : back_dmi.data();
        void* d_txn = write ? static_cast<void*>(line.data()) : back_txn.data();
        const Result x = access(k % 2 ? b.dmi.a : b.dmi.b, true, cmd, addr, d_dmi, len, at);
        const Result y = access(k % 2 ? b.txn.a : b.txn.b, false, cmd, addr, d_txn, len, at);
        BOOST_TEST(x.delay == y.delay, "access " << k);
        BOOST_TEST(x.ok);
        BOOST_TEST(y.ok);
        if (!write) BOOST_TEST(std::memcmp(back_dmi.data(), back_txn.data(), len) == 0);
        direct += x.direct;
        const Result u = access(b.dmi.c, true, cmd, addr / 4, d_dmi, 8, at);
        const Result v = access(b.txn.c, false, cmd, addr / 4, d_txn, 8, at);
        BOOST_TEST(u.delay == v.delay);
        conflicts_seen = int(b.dmi.ports.conflicts());
    }
    BOOST_TEST(direct == 60);        // every access was served through the grant
    BOOST_TEST(conflicts_seen > 0);  // the sequence does contend for RAM1's ports
    BOOST_TEST(b.dmi.ports.conflicts() == b.txn.ports.conflicts());
    BOOST_TEST(b.dmi.ports.conflict_cycles() == b.txn.ports.conflict_cycles());
    same_counters(b.dmi.ram1, b.txn.ram1);
    same_counters(b.dmi.ram2, b.txn.ram2);
    BOOST_TEST(std::memcmp(b.dmi.ram1.data(), b.txn.ram1.data(), b.dmi.ram1.size()) == 0);
}

BOOST_AUTO_TEST_CASE(dmi_is_refused_to_an_initiator_without_taps) {
    // A plain DMI request (no DmiTaps extension) would leave its accesses uncounted.
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, tlm::TLM_READ_COMMAND, 0, nullptr, 0);
    tlm::tlm_dmi dmi;
    BOOST_TEST(!bench().dmi.c->get_direct_mem_ptr(gp, dmi));
    BOOST_TEST(!bench().dmi.a->get_direct_mem_ptr(gp, dmi));  // nor through RAM1's arbiter
}

BOOST_AUTO_TEST_CASE(a_write_lock_withdraws_dmi_writes) {
    Twin& t = bench().dmi;
    std::uint8_t v[8] = {1, 2, 3, 4, 5, 6, 7, 8}, r[8] = {};
    BOOST_TEST(access(t.c, true, tlm::TLM_WRITE_COMMAND, 64, v, 8, sc_core::SC_ZERO_TIME).direct);
    t.ram2.set_write_lock(true);  // invalidates the grant
    const std::uint64_t writes = t.ram2.activity().get("writes");
    const Result locked = access(t.c, true, tlm::TLM_WRITE_COMMAND, 64, r, 8, sc_core::SC_ZERO_TIME);
    BOOST_TEST(!locked.direct);  // the write went as a transaction...
    BOOST_TEST(!locked.ok);      // ...and got the lock's error response
    BOOST_TEST(t.ram2.activity().get("writes") == writes);
    const Result read = access(t.c, true, tlm::TLM_READ_COMMAND, 64, r, 8, sc_core::SC_ZERO_TIME);
    BOOST_TEST(read.direct);  // reads are still direct
    BOOST_TEST(std::memcmp(r, v, 8) == 0);
    t.ram2.set_write_lock(false);
    BOOST_TEST(access(t.c, true, tlm::TLM_WRITE_COMMAND, 64, v, 8, sc_core::SC_ZERO_TIME).direct);
    // Outside the memory: no grant covers it, the transaction answers the address error.
    const Result outside = access(t.c, true, tlm::TLM_READ_COMMAND, 4096, r, 8, sc_core::SC_ZERO_TIME);
    BOOST_TEST(!outside.direct);
    BOOST_TEST(!outside.ok);
}
