// The bundled firmware: sw/'s frame task (run_frame_task with the register-level driver and the
// SLAM front end) as ARM machine code. The job comes from the core port's JOB window, each
// processed frame goes back through REPORT, and a driver failure ends the run with the reason
// on the console. The front end's tracking runs here too, so its CPU time is measured in
// instructions (cpu.cycles_per_feature / cpu.cycles_per_distance are the task model's).
#include <cstdio>

#include "sw/firmware/bare_metal_bus.hpp"
#include "sw/firmware/firmware_frames.hpp"

using namespace orbvp;

int main() {
    const port::FirmwareJob job = fw::read_job();
    std::printf("orbvp firmware: %d frames of %dx%d, %d levels\n", int(job.frames), int(job.width), int(job.height),
                int(job.levels));
    fw::run_and_exit([&] {
        fw::BareMetalBus bus;
        sw::OrbDriver driver(bus, job.orb_regs, job.orb_imem);
        sw::SlamFrontend frontend = fw::frontend(job);
        return sw::run_frame_task(bus, driver, frontend, fw::task_config(job),
                                  [](const sw::FrameReport& r) { fw::send_report(r); });
    });
}
