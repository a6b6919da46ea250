#define BOOST_TEST_MODULE test_protocol_checker
#include "tlm/payload.hpp"
#include "tlm/testing/sc_test_main.hpp"

#include "tlm/ddr_memory.hpp"
#include "tlm/protocol_checker.hpp"

#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include <functional>
#include <string>
#include <vector>

using namespace orbvp;
using sc_core::sc_time;
using sc_core::SC_NS;

namespace {

struct Initiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<Initiator> socket{"socket"};
    int invalidations = 0;
    explicit Initiator(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_invalidate_direct_mem_ptr(this, &Initiator::invalidate);
    }
    void invalidate(sc_dt::uint64, sc_dt::uint64) { ++invalidations; }
};

// A target that breaks one rule at a time, chosen by `mode`; Mode::Good behaves.
struct BrokenTarget : sc_core::sc_module {
    enum class Mode {
        Good,
        LeaveIncomplete,
        ChangeAddress,
        ChangeLength,
        ChangeDataPtr,
        ChangeCommand,
        RewindDelay,
        DmiOutsideRange,
        DmiNullPtr,
        DmiReadOnlyForWrite,
        DbgTooMany
    };
    tlm_utils::simple_target_socket<BrokenTarget> socket{"socket"};
    Mode mode = Mode::Good;
    unsigned char other[8] = {};
    unsigned char store[256] = {};
    explicit BrokenTarget(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_b_transport(this, &BrokenTarget::b_transport);
        socket.register_get_direct_mem_ptr(this, &BrokenTarget::dmi);
        socket.register_transport_dbg(this, &BrokenTarget::dbg);
    }
    void b_transport(tlm::tlm_generic_payload& gp, sc_time& delay) {
        delay += sc_time(10, SC_NS);
        switch (mode) {
        case Mode::LeaveIncomplete: return;
        case Mode::ChangeAddress: gp.set_address(gp.get_address() + 0x100); break;
        case Mode::ChangeLength: gp.set_data_length(1); break;
        case Mode::ChangeDataPtr: gp.set_data_ptr(other); break;
        case Mode::ChangeCommand: gp.set_command(tlm::TLM_IGNORE_COMMAND); break;
        case Mode::RewindDelay: delay = sc_core::SC_ZERO_TIME; break;
        default: break;
        }
        gp.set_response_status(tlm::TLM_OK_RESPONSE);
    }
    bool dmi(tlm::tlm_generic_payload& gp, tlm::tlm_dmi& d) {
        d.set_dmi_ptr(mode == Mode::DmiNullPtr ? nullptr : store);
        d.set_start_address(0);
        d.set_end_address(mode == Mode::DmiOutsideRange ? gp.get_address() - 1 : 255);
        if (mode == Mode::DmiReadOnlyForWrite) d.allow_read();
        else d.allow_read_write();
        return true;
    }
    unsigned dbg(tlm::tlm_generic_payload& gp) { return gp.get_data_length() + (mode == Mode::DbgTooMany ? 4 : 0); }
};

// Non-blocking peers driven by the test: the initiator answers BEGIN_RESP with `reply`, the
// target answers every forward call with `reply` (and `reply_phase` for TLM_UPDATED).
struct NbInitiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<NbInitiator> socket{"socket"};
    tlm::tlm_sync_enum reply = tlm::TLM_ACCEPTED;
    explicit NbInitiator(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_nb_transport_bw(this, &NbInitiator::bw);
    }
    tlm::tlm_sync_enum bw(tlm::tlm_generic_payload&, tlm::tlm_phase&, sc_time&) { return reply; }
};
struct NbTarget : sc_core::sc_module {
    tlm_utils::simple_target_socket<NbTarget> socket{"socket"};
    tlm::tlm_sync_enum reply = tlm::TLM_ACCEPTED;
    tlm::tlm_phase reply_phase = tlm::END_REQ;
    explicit NbTarget(sc_core::sc_module_name n) : sc_module(n) {
        socket.register_nb_transport_fw(this, &NbTarget::fw);
    }
    tlm::tlm_sync_enum fw(tlm::tlm_generic_payload& gp, tlm::tlm_phase& phase, sc_time&) {
        if (reply == tlm::TLM_UPDATED) phase = reply_phase;
        if (reply == tlm::TLM_COMPLETED) gp.set_response_status(tlm::TLM_OK_RESPONSE);
        return reply;
    }
};

struct Bench {
    NbInitiator nb_init{"nb_init"};
    ProtocolChecker nb_chk{"nb_chk"};
    NbTarget nb_target{"nb_target"};
    Initiator clean_init{"clean_init"};
    ProtocolChecker clean_chk{"clean_chk"};
    DdrMemory ddr{"ddr", 1024, DdrTimingParams{}};
    Initiator init{"init"};
    ProtocolChecker chk{"chk"};
    BrokenTarget target{"target"};
    Bench() {
        nb_init.socket.bind(nb_chk.target_socket);
        nb_chk.initiator_socket.bind(nb_target.socket);
        clean_init.socket.bind(clean_chk.target_socket);
        clean_chk.initiator_socket.bind(ddr.socket);
        init.socket.bind(chk.target_socket);
        chk.initiator_socket.bind(target.socket);
    }
};

}  // namespace
ORBVP_TEST_BENCH(Bench, bench)
namespace {

struct Txn {
    tlm::tlm_generic_payload gp;
    unsigned char buf[16] = {};
    sc_time delay = sc_core::SC_ZERO_TIME;
    Txn(tlm::tlm_command cmd, std::uint64_t addr, unsigned len) { orbvp::prepare_payload(gp, cmd, addr, buf, len); }
};

// Runs one call and returns the violations it added, for exact-count assertions.
std::vector<std::string> new_violations(ProtocolChecker& c, const std::function<void()>& call) {
    const std::size_t before = c.violations().size();
    call();
    return {c.violations().begin() + static_cast<std::ptrdiff_t>(before), c.violations().end()};
}

}  // namespace

BOOST_AUTO_TEST_CASE(clean_traffic_passes) {
    Bench& b = bench();
    for (unsigned len : {1u, 4u, 16u}) {
        Txn w(tlm::TLM_WRITE_COMMAND, 64, len);
        b.clean_init.socket->b_transport(w.gp, w.delay);
        BOOST_TEST(w.gp.is_response_ok());
        Txn r(tlm::TLM_READ_COMMAND, 64, len);
        unsigned char be[4] = {0xFF, 0, 0xFF, 0};
        r.gp.set_byte_enable_ptr(be);
        r.gp.set_byte_enable_length(len < 4 ? len : 4);
        b.clean_init.socket->b_transport(r.gp, r.delay);
    }
    Txn stream(tlm::TLM_WRITE_COMMAND, 0, 16);
    stream.gp.set_streaming_width(4);
    b.clean_init.socket->b_transport(stream.gp, stream.delay);
    Txn out(tlm::TLM_READ_COMMAND, 4096, 4);  // an error response is still legal protocol
    b.clean_init.socket->b_transport(out.gp, out.delay);
    BOOST_TEST(out.gp.get_response_status() == tlm::TLM_ADDRESS_ERROR_RESPONSE);
    Txn dbg(tlm::TLM_READ_COMMAND, 1020, 16);
    BOOST_TEST(b.clean_init.socket->transport_dbg(dbg.gp) == 4u);
    tlm::tlm_dmi dmi;
    BOOST_TEST(b.clean_init.socket->get_direct_mem_ptr(dbg.gp, dmi));
    tlm::tlm_dmi denied;
    dbg.gp.set_address(5000);
    BOOST_TEST(!b.clean_init.socket->get_direct_mem_ptr(dbg.gp, denied));
    BOOST_TEST(b.clean_chk.violation_count() == 0u);
    BOOST_TEST(b.clean_chk.checked() == 11u);
}

BOOST_AUTO_TEST_CASE(catches_each_seeded_initiator_violation) {
    Bench& b = bench();
    b.target.mode = BrokenTarget::Mode::Good;
    unsigned char be[8] = {0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF};
    unsigned char bad_be[4] = {0xFF, 0x0F, 0xFF, 0xFF};
    struct Seed {
        const char* rule;
        std::function<void(tlm::tlm_generic_payload&)> spoil;
    };
    const std::vector<Seed> seeds = {
        {"response status is not TLM_INCOMPLETE_RESPONSE on entry",
         [](auto& gp) { gp.set_response_status(tlm::TLM_OK_RESPONSE); }},
        {"data pointer is null", [](auto& gp) { gp.set_data_ptr(nullptr); }},
        {"data length is 0", [](auto& gp) { gp.set_data_length(0), gp.set_streaming_width(0), (void)0; }},
        {"streaming width is 0", [](auto& gp) { gp.set_streaming_width(0); }},
        {"streaming width exceeds data length", [](auto& gp) { gp.set_streaming_width(8); }},
        {"streaming width does not divide data length", [](auto& gp) { gp.set_streaming_width(3); }},
        {"byte enable pointer set with byte enable length 0",
         [&](auto& gp) { gp.set_byte_enable_ptr(be), gp.set_byte_enable_length(0); }},
        {"byte enable length exceeds data length",
         [&](auto& gp) { gp.set_byte_enable_ptr(be), gp.set_byte_enable_length(8); }},
        {"byte enable value is neither 0x00 nor 0xff",
         [&](auto& gp) { gp.set_byte_enable_ptr(bad_be), gp.set_byte_enable_length(4); }},
        // 3: outside READ, WRITE, IGNORE but inside the enum's value range (0..3); 7 would be
        // undefined behaviour itself, which UBSan (.ci/sanitize) rightly stops at.
        {"command is not READ, WRITE or IGNORE", [](auto& gp) { gp.set_command(static_cast<tlm::tlm_command>(3)); }},
        {"DMI hint is true on entry", [](auto& gp) { gp.set_dmi_allowed(true); }},
    };
    for (const Seed& s : seeds) {
        BOOST_TEST_CONTEXT(s.rule) {
            Txn t(tlm::TLM_WRITE_COMMAND, 0x20, 4);
            s.spoil(t.gp);
            const auto v = new_violations(b.chk, [&] { b.init.socket->b_transport(t.gp, t.delay); });
            // length 0 also makes the (zero) streaming width a violation: exactly those two.
            const std::size_t expected = std::string(s.rule) == "data length is 0" ? 2 : 1;
            BOOST_TEST_REQUIRE(v.size() == expected);
            BOOST_TEST(v[0].find(s.rule) != std::string::npos, v[0]);
            BOOST_TEST(v[0].find("chk: b_transport: ") == 0u, v[0]);
        }
    }
}

BOOST_AUTO_TEST_CASE(catches_each_seeded_target_violation) {
    Bench& b = bench();
    using M = BrokenTarget::Mode;
    const std::vector<std::pair<M, const char*>> seeds = {
        {M::LeaveIncomplete, "response status still TLM_INCOMPLETE_RESPONSE on return"},
        {M::ChangeAddress, "target did not restore the address"},
        {M::ChangeLength, "target modified the data length"},
        {M::ChangeDataPtr, "target modified the data pointer"},
        {M::ChangeCommand, "target modified the command"},
        {M::RewindDelay, "target moved the local time backwards"},
    };
    for (const auto& [mode, rule] : seeds) {
        BOOST_TEST_CONTEXT(rule) {
            b.target.mode = mode;
            Txn t(tlm::TLM_READ_COMMAND, 0x20, 4);
            t.delay = sc_time(3, SC_NS);
            const auto v = new_violations(b.chk, [&] { b.init.socket->b_transport(t.gp, t.delay); });
            BOOST_TEST_REQUIRE(v.size() == 1u);
            BOOST_TEST(v[0].find(rule) != std::string::npos, v[0]);
        }
    }
    b.target.mode = M::Good;
}

BOOST_AUTO_TEST_CASE(catches_dmi_and_debug_violations) {
    Bench& b = bench();
    using M = BrokenTarget::Mode;
    const std::vector<std::pair<M, const char*>> seeds = {
        {M::DmiOutsideRange, "DMI range does not contain the requested address"},
        {M::DmiNullPtr, "DMI granted with a null pointer"},
        {M::DmiReadOnlyForWrite, "DMI granted for a write without write access"},
    };
    for (const auto& [mode, rule] : seeds) {
        BOOST_TEST_CONTEXT(rule) {
            b.target.mode = mode;
            Txn t(tlm::TLM_WRITE_COMMAND, 0x20, 4);
            tlm::tlm_dmi dmi;
            const auto v = new_violations(b.chk, [&] { b.init.socket->get_direct_mem_ptr(t.gp, dmi); });
            BOOST_TEST_REQUIRE(v.size() == 1u);
            BOOST_TEST(v[0].find(rule) != std::string::npos, v[0]);
        }
    }
    b.target.mode = M::DbgTooMany;
    Txn d(tlm::TLM_READ_COMMAND, 0, 4);
    auto v = new_violations(b.chk, [&] { b.init.socket->transport_dbg(d.gp); });
    BOOST_TEST_REQUIRE(v.size() == 1u);
    BOOST_TEST(v[0].find("more bytes than the data length") != std::string::npos);

    b.target.mode = M::Good;
    const int before = b.init.invalidations;
    v = new_violations(b.chk, [&] { b.target.socket->invalidate_direct_mem_ptr(10, 5); });
    BOOST_TEST_REQUIRE(v.size() == 1u);
    BOOST_TEST(v[0].find("invalidated range start is above its end") != std::string::npos);
    BOOST_TEST(b.init.invalidations == before + 1);  // still forwarded
}

BOOST_AUTO_TEST_CASE(reports_as_sc_error_when_asked) {
    Bench& b = bench();
    b.target.mode = BrokenTarget::Mode::LeaveIncomplete;
    b.chk.set_report_errors(true);
    Txn t(tlm::TLM_READ_COMMAND, 0, 4);
    BOOST_CHECK_THROW(b.init.socket->b_transport(t.gp, t.delay), sc_core::sc_report);
    b.chk.set_report_errors(false);
    b.target.mode = BrokenTarget::Mode::Good;
    const auto n = b.chk.violation_count();
    b.chk.clear();
    BOOST_TEST(n > 0u);
    BOOST_TEST(b.chk.violation_count() == 0u);
    BOOST_TEST(b.chk.violations().empty());
}

// ---- non-blocking phases ----------------------------------------------------------------------
namespace {

struct Nb {
    Bench& b = bench();
    Nb() {
        b.nb_chk.clear();
        b.nb_chk.set_report_errors(false);
        b.nb_init.reply = tlm::TLM_ACCEPTED;
        b.nb_target.reply = tlm::TLM_ACCEPTED;
    }
    tlm::tlm_sync_enum fw(Txn& x, tlm::tlm_phase ph, sc_time t = sc_core::SC_ZERO_TIME) {
        return b.nb_init.socket->nb_transport_fw(x.gp, ph, t);
    }
    tlm::tlm_sync_enum bw(Txn& x, tlm::tlm_phase ph, sc_time t = sc_core::SC_ZERO_TIME) {
        if (ph == tlm::BEGIN_RESP) x.gp.set_response_status(tlm::TLM_OK_RESPONSE);
        return b.nb_target.socket->nb_transport_bw(x.gp, ph, t);
    }
    // The single violation the last calls added, or "" when there were none or several.
    std::string only() const { return b.nb_chk.violations().size() == 1 ? b.nb_chk.violations().front() : ""; }
};

bool has(const std::string& msg, const std::string& part) { return msg.find(part) != std::string::npos; }

}  // namespace

BOOST_AUTO_TEST_CASE(nb_four_phases_and_early_completion_pass) {
    Nb n;
    Txn a(tlm::TLM_READ_COMMAND, 0, 4), c(tlm::TLM_WRITE_COMMAND, 8, 4), d(tlm::TLM_READ_COMMAND, 16, 4);
    BOOST_TEST(n.fw(a, tlm::BEGIN_REQ) == tlm::TLM_ACCEPTED);
    n.bw(a, tlm::END_REQ, sc_time(5, SC_NS));
    n.bw(a, tlm::BEGIN_RESP, sc_time(20, SC_NS));  // the initiator accepts: END_RESP follows
    n.fw(a, tlm::END_RESP, sc_time(20, SC_NS));
    n.b.nb_target.reply = tlm::TLM_UPDATED;  // END_REQ on the return path
    n.fw(c, tlm::BEGIN_REQ);
    n.b.nb_init.reply = tlm::TLM_COMPLETED;  // BEGIN_RESP implies END_REQ; TLM_COMPLETED ends it
    n.bw(c, tlm::BEGIN_RESP);
    n.b.nb_target.reply = tlm::TLM_COMPLETED;  // early completion
    n.fw(d, tlm::BEGIN_REQ);
    BOOST_TEST(n.b.nb_chk.violation_count() == 0u);
    BOOST_TEST(n.b.nb_chk.checked() == 7u);
}

BOOST_AUTO_TEST_CASE(nb_one_request_in_flight_until_end_req) {
    Nb n;
    Txn a(tlm::TLM_READ_COMMAND, 0, 4), c(tlm::TLM_READ_COMMAND, 8, 4);
    n.fw(a, tlm::BEGIN_REQ);
    n.fw(c, tlm::BEGIN_REQ);
    BOOST_TEST(has(n.only(), "nb_chk: nb_transport_fw: BEGIN_REQ while another request awaits its END_REQ"), n.only());
    n.b.nb_chk.clear();
    n.fw(a, tlm::BEGIN_REQ);
    n.fw(a, tlm::BEGIN_REQ);
    BOOST_TEST(n.b.nb_chk.violation_count() == 2u);  // the same transaction twice, and the exclusion
    BOOST_TEST(has(n.b.nb_chk.violations().front(), "already in flight"));
}

BOOST_AUTO_TEST_CASE(nb_responses_only_for_transactions_in_flight) {
    Nb n;
    Txn a(tlm::TLM_READ_COMMAND, 0, 4), stray(tlm::TLM_READ_COMMAND, 8, 4);
    n.fw(a, tlm::BEGIN_REQ);
    n.bw(stray, tlm::BEGIN_RESP);
    BOOST_TEST(has(n.only(), "nb_transport_bw: BEGIN_RESP for a transaction not in flight (responses per ID)"),
               n.only());
    n.b.nb_chk.clear();
    n.bw(stray, tlm::END_REQ);
    BOOST_TEST(has(n.only(), "END_REQ for a transaction not in flight"), n.only());
}

BOOST_AUTO_TEST_CASE(nb_phases_in_order_on_their_path_and_in_time) {
    Nb n;
    Txn a(tlm::TLM_READ_COMMAND, 0, 4);
    n.fw(a, tlm::BEGIN_REQ);
    n.fw(a, tlm::END_RESP);
    BOOST_TEST(has(n.only(), "END_RESP after BEGIN_REQ (phases out of order)"), n.only());
    n.b.nb_chk.clear();
    Txn c(tlm::TLM_READ_COMMAND, 8, 4);
    n.fw(c, tlm::BEGIN_REQ, sc_time(10, SC_NS));
    n.bw(c, tlm::END_REQ, sc_time(3, SC_NS));
    BOOST_TEST(has(n.only(), "END_REQ earlier in time than BEGIN_REQ"), n.only());
    n.b.nb_chk.clear();
    Txn d(tlm::TLM_READ_COMMAND, 16, 4);
    n.fw(d, tlm::BEGIN_REQ);
    n.fw(d, tlm::BEGIN_RESP);
    BOOST_TEST(n.b.nb_chk.violation_count() >= 1u);
    BOOST_TEST(has(n.b.nb_chk.violations().front(), "BEGIN_RESP on the forward path"));
    n.b.nb_chk.clear();
    Txn e(tlm::TLM_READ_COMMAND, 24, 4);
    n.fw(e, tlm::BEGIN_REQ);
    n.bw(e, tlm::BEGIN_RESP);
    n.bw(e, tlm::END_REQ);
    BOOST_TEST(has(n.only(), "END_REQ after BEGIN_RESP (phases out of order)"), n.only());
}

BOOST_AUTO_TEST_CASE(nb_one_response_in_flight_until_end_resp) {
    Nb n;
    Txn a(tlm::TLM_READ_COMMAND, 0, 4), c(tlm::TLM_READ_COMMAND, 8, 4);
    n.fw(a, tlm::BEGIN_REQ);
    n.bw(a, tlm::END_REQ);
    n.fw(c, tlm::BEGIN_REQ);
    n.bw(c, tlm::END_REQ);
    n.bw(a, tlm::BEGIN_RESP);  // the initiator answers TLM_ACCEPTED: END_RESP still to come
    n.bw(c, tlm::BEGIN_RESP);
    BOOST_TEST(has(n.only(), "BEGIN_RESP while another response awaits its END_RESP (response exclusion)"), n.only());
}

BOOST_AUTO_TEST_CASE(nb_target_must_restore_attributes_and_finish) {
    Nb n;
    Txn a(tlm::TLM_READ_COMMAND, 0x40, 4);
    n.fw(a, tlm::BEGIN_REQ);
    a.gp.set_address(0x0);  // e.g. an interconnect that forgot to translate back
    n.bw(a, tlm::BEGIN_RESP);
    BOOST_TEST(has(n.only(), "target did not restore the address"), n.only());
    n.b.nb_chk.clear();
    Txn c(tlm::TLM_READ_COMMAND, 0x80, 4);
    tlm::tlm_phase ph = tlm::BEGIN_REQ;
    sc_time t = sc_core::SC_ZERO_TIME;
    n.b.nb_target.reply = tlm::TLM_UPDATED;
    n.b.nb_target.reply_phase = tlm::BEGIN_REQ;  // "updated" without a new phase
    n.b.nb_init.socket->nb_transport_fw(c.gp, ph, t);
    BOOST_TEST(has(n.only(), "TLM_UPDATED returned without a new phase"), n.only());
}

BOOST_AUTO_TEST_CASE(nb_violation_reported_as_sc_error_names_link_and_rule) {
    Nb n;
    n.b.nb_chk.set_report_errors(true);
    Txn stray(tlm::TLM_READ_COMMAND, 8, 4);
    BOOST_CHECK_EXCEPTION(n.bw(stray, tlm::BEGIN_RESP), sc_core::sc_report, [](const sc_core::sc_report& r) {
        return has(r.what(), "nb_chk") && has(r.what(), "responses per ID");
    });
    n.b.nb_chk.set_report_errors(false);
}
