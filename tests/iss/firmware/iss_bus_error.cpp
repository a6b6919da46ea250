// A read of a reserved accelerator register: the register bank answers with an error response.
#include <cstdio>

#include "sw/firmware/bare_metal_bus.hpp"

int main() {
    const orbvp::port::FirmwareJob job = orbvp::fw::read_job();
    std::printf("before the bus error\n");
    std::fflush(stdout);
    return int(orbvp::fw::BareMetalBus().read32(job.orb_regs + 0x800));
}
