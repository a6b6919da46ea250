// trace.json, trace.vcd and power.csv are written while the run goes on, from what can no longer
// change at each frame the ARM task reports (what started before the frame reported before).
// A task that reports frames out of step with its work (here two at a time, over and over in the
// middle of the accelerator's frame, approximately timed so that the DMA's transfers are in
// flight meanwhile) breaks that: a block's record then arrives for a time already written. The
// run must fail (exit 1) naming the files rather than write outputs that differ from the run, and
// leave no OUTDIR. (The only simulation of this test process.)
#define BOOST_TEST_MODULE test_trace_streaming
#include "tlm/testing/sc_test_main.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "platform/run/run_command.hpp"
#include "tests/cli/cli_support.hpp"

namespace fs = std::filesystem;

BOOST_AUTO_TEST_CASE(a_task_reporting_frames_out_of_step_fails_the_run_instead_of_writing_wrong_traces) {
    const orbvp::test::ScratchDir tmp("trace_streaming");
    const fs::path sc = tmp.dir / "two.yaml";
    std::ofstream(sc) << "frames:\n  files:\n    - " << orbvp::test::bundled_frame(0) << "\n    - "
                      << orbvp::test::bundled_frame(1) << "\nparameters:\n  power.window_us: 10\n  timing.style: at\n";
    const fs::path out = tmp.dir / "out";
    std::ostringstream err;
    std::streambuf* const old = std::cerr.rdbuf(err.rdbuf());
    const int code = orbvp::run_scenario({sc.string(), out.string(), {}, {}, {}, {}}, [](orbvp::TaskContext& t) {
        orbvp::sw::OrbDriver orb = t.driver();
        orb.probe();
        orb.load_program(t.standard.job.levels);
        orbvp::sw::OrbFrameJob job = t.standard.job;
        job.frame_addr = t.camera().next().buffer_addr;
        orb.start(job);
        orbvp::sw::FrameReport r;
        for (int i = 0; i < 40; ++i) {  // every 0.1 ms or so: something is always in flight
            t.io.compute(100000);
            t.record(r);
            t.record(r);
        }
        orb.wait_and_collect(job);
    });
    std::cerr.rdbuf(old);
    BOOST_TEST(code == 1, err.str());
    BOOST_TEST(err.str().find("trace.json, trace.vcd, power.csv: a record arrived after its time was written") !=
                   std::string::npos,
               err.str());
    BOOST_TEST(!fs::exists(out));
}
