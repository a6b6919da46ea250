#pragma once
// Boost.Test inside a SystemC process.
//
// Why: libsystemc defines main() (it calls sc_main), and Boost.Test's dynamic-link build defines
// main() too when BOOST_TEST_MODULE is set, so a test executable would have two. This header
// suppresses Boost's main and runs the Boost.Test runner from sc_main instead, so test cases
// execute inside SystemC's sc_main context and may call sc_start.
//
// Use it in exactly one .cpp per test executable, before any other Boost.Test include:
//
//     #define BOOST_TEST_MODULE test_my_block
//     #include "tlm/testing/sc_test_main.hpp"
//
//     struct Bench { MyBlock dut{"dut"}; Stimulus tb{"tb"}; Bench() { tb.socket.bind(dut.socket); } };
//     ORBVP_TEST_BENCH(Bench, bench)   // defines Bench& bench(); builds it and elaborates before
//                                      // the first test case (a Boost.Test global fixture)
//
//     BOOST_AUTO_TEST_CASE(reads_back) { ... bench().tb.socket->b_transport(gp, delay); ... }
//     BOOST_AUTO_TEST_CASE(waits) {
//         orbvp::testing::spawn("stim", [] { sc_core::wait(10, sc_core::SC_NS); ... });
//         orbvp::testing::run();                                  // until no more events
//     }
//
// Rules that follow from SystemC (a simulation is elaborated once per process):
//  - build every module of the executable before the first sc_start (the global fixture does it
//    and then completes elaboration with sc_start(SC_ZERO_TIME));
//  - test cases may call b_transport directly when nothing on the path calls wait(); code that
//    waits must run in a process: spawn() it and run() the simulation;
//  - simulated time keeps advancing from one test case to the next: assert on differences of
//    sc_time_stamp(), never on absolute times;
//  - do not run free-running clocks in a bench, or run() never starves: pass it a time limit.
// Link the executable with orbvp::systemc (orbvp_tlm brings it) and BOOST_TEST_DYN_LINK.

#ifndef BOOST_TEST_MODULE
#error "define BOOST_TEST_MODULE before including tlm/testing/sc_test_main.hpp"
#endif
#define BOOST_TEST_NO_MAIN
#include <boost/test/unit_test.hpp>

#include <systemc>
#include <sysc/kernel/sc_dynamic_processes.h>  // sc_spawn, whatever order <systemc> came in

#include <functional>
#include <string>

#include "tlm/sanitizer_main_stack.hpp"

namespace orbvp::testing {

// Completes elaboration (binding checks, end_of_elaboration) once; later calls do nothing.
inline void elaborate() {
    if (sc_core::sc_get_status() != sc_core::SC_ELABORATION) return;
    const SanitizerMainStack main_stack_after;
    sc_core::sc_start(sc_core::SC_ZERO_TIME);
}

// Starts fn as a dynamic SC_THREAD; it runs at the next run().
inline void spawn(const std::string& name, std::function<void()> fn) {
    sc_core::sc_spawn_options opts;
    sc_core::sc_spawn(std::move(fn), sc_core::sc_gen_unique_name(name.c_str()), &opts);
}

// Runs until no event is pending (or for at most `limit`), returns the simulated time elapsed.
inline sc_core::sc_time run(const sc_core::sc_time& limit = sc_core::sc_time(1, sc_core::SC_SEC)) {
    const sc_core::sc_time start = sc_core::sc_time_stamp();
    const SanitizerMainStack main_stack_after;
    sc_core::sc_start(limit, sc_core::SC_EXIT_ON_STARVATION);
    return sc_core::sc_time_stamp() - start;
}

}  // namespace orbvp::testing

// Defines `Type& accessor()` returning the executable's single bench (built on first use and
// deliberately leaked: SystemC tears its objects down itself) and a global fixture that builds
// it and elaborates before any test case runs.
#define ORBVP_TEST_BENCH(Type, accessor)        \
    Type& accessor() {                          \
        static Type* bench_instance = new Type; \
        return *bench_instance;                 \
    }                                           \
    struct accessor##_elaboration_fixture {     \
        accessor##_elaboration_fixture() {      \
            accessor();                         \
            ::orbvp::testing::elaborate();      \
        }                                       \
    };                                          \
    BOOST_TEST_GLOBAL_FIXTURE(accessor##_elaboration_fixture);

int sc_main(int argc, char** argv) { return boost::unit_test::unit_test_main(&init_unit_test, argc, argv); }
