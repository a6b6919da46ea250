/* A team's own firmware, in C, on the platform's Cortex-A9: the accelerator driven register by
   register for every camera frame, the results printed to the console. orbvp_regs.h is the
   platform's register map for C (`orbvp regmap --c-header`); the runtime it links
   (sw/firmware: startup, newlib's system calls over the core port) gives printf.
   Run: orbvp run scenarios/default.yaml --set cpu.model=iss \
            --set cpu.firmware=build/sw/firmware/examples/custom_firmware/custom_firmware.elf
   then read OUTDIR/console.log; report.json has the frames it reported (features stay in DDR:
   this firmware reads back none, so the feature files are empty). */
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "orbvp_regs.h"

static uint32_t rd(uint32_t address) { return *(volatile uint32_t*)address; }
static void wr(uint32_t address, uint32_t value) { *(volatile uint32_t*)address = value; }
static uint32_t orb(uint32_t offset) { return rd(ORBVP_ORB_REGS_BASE + offset); }
static void orb_set(uint32_t offset, uint32_t value) { wr(ORBVP_ORB_REGS_BASE + offset, value); }
static uint32_t port(uint32_t offset) { return rd(ORBVP_PORT_BASE + offset); }

static double now_s(void) {
    const uint32_t lo = port(ORBVP_PORT_TIME_PS_LO);
    return (double)(((uint64_t)port(ORBVP_PORT_TIME_PS_HI) << 32) | lo) * 1e-12;
}

/* A field of the frame report (the layout orbvp_regs.h gives). */
static void put(uint8_t* report, uint32_t offset, const void* value, size_t bytes) {
    memcpy(report + offset, value, bytes);
}

/* Sleeps until `line` (ORBVP_PORT_IRQ_*) is high. IRQs stay masked (as reset leaves them): WFI
   wakes on the pending line all the same, and no handler is needed. */
static void wait_for(uint32_t line) {
    wr(ORBVP_PORT_BASE + ORBVP_PORT_IRQ_ENABLE, line);
    while (!(port(ORBVP_PORT_IRQ_STATUS) & line)) __asm__ volatile("wfi");
    wr(ORBVP_PORT_BASE + ORBVP_PORT_IRQ_ENABLE, 0);
}

int main(void) {
    const uint32_t frames = port(ORBVP_JOB_FRAMES), levels = port(ORBVP_JOB_LEVELS);
    if (orb(ORBVP_ORB_ID) != ORBVP_ORB_ID_VALUE) {
        printf("no ORB accelerator at 0x%08x\n", (unsigned)ORBVP_ORB_REGS_BASE);
        return 1;
    }
    /* The command list: load, then build and extract each level, signal, end. */
    uint32_t word = 0;
    wr(ORBVP_ORB_IMEM_BASE + 4 * word++, ORBVP_CMD_LOAD_FRAME);
    for (uint32_t k = 0; k < levels; ++k) {
        if (k > 0) wr(ORBVP_ORB_IMEM_BASE + 4 * word++, ORBVP_CMD_RESIZE | ORBVP_CMD_LEVEL(k));
        wr(ORBVP_ORB_IMEM_BASE + 4 * word++, ORBVP_CMD_EXTRACT | ORBVP_CMD_LEVEL(k));
    }
    wr(ORBVP_ORB_IMEM_BASE + 4 * word++, ORBVP_CMD_SIGNAL);
    wr(ORBVP_ORB_IMEM_BASE + 4 * word++, ORBVP_CMD_END);
    printf("custom firmware: %u frames, %u levels\n", (unsigned)frames, (unsigned)levels);
    for (uint32_t done = 0; done < frames;) {
        wait_for(ORBVP_PORT_IRQ_CAMERA);
        const uint32_t sequence = rd(ORBVP_CAMERA_REGS_BASE + ORBVP_CAMERA_SEQUENCE);
        orb_set(ORBVP_ORB_FRAME_ADDR, rd(ORBVP_CAMERA_REGS_BASE + ORBVP_CAMERA_BUFFER_ADDR));
        wr(ORBVP_CAMERA_REGS_BASE + ORBVP_CAMERA_IRQ_ACK, 1);
        orb_set(ORBVP_ORB_FRAME_WIDTH, port(ORBVP_JOB_WIDTH));
        orb_set(ORBVP_ORB_FRAME_HEIGHT, port(ORBVP_JOB_HEIGHT));
        orb_set(ORBVP_ORB_FRAME_STRIDE, port(ORBVP_JOB_STRIDE));
        orb_set(ORBVP_ORB_OUT_ADDR, port(ORBVP_JOB_OUT_ADDR));
        orb_set(ORBVP_ORB_OUT_CAPACITY, port(ORBVP_JOB_OUT_CAPACITY));
        orb_set(ORBVP_ORB_FAST_THRESHOLD, port(ORBVP_JOB_THRESHOLD));
        orb_set(ORBVP_ORB_LEVELS, levels);
        orb_set(ORBVP_ORB_MAX_PER_LEVEL, port(ORBVP_JOB_MAX_PER_LEVEL));
        const double start = now_s();
        orb_set(ORBVP_ORB_CTRL, ORBVP_ORB_CTRL_IRQ_EN | ORBVP_ORB_CTRL_START);
        wait_for(ORBVP_PORT_IRQ_ORB);
        const double interrupt = now_s();
        /* SIGNAL interrupts before END: the frame's counters are final once BUSY clears. */
        uint32_t status;
        while ((status = orb(ORBVP_ORB_STATUS)) & ORBVP_ORB_STATUS_BUSY) {
        }
        const uint64_t cycles = orb(ORBVP_ORB_FRAME_CYCLES_LO) | (uint64_t)orb(ORBVP_ORB_FRAME_CYCLES_HI) << 32;
        printf("frame %u: status 0x%x, %u features, %u accelerator cycles, %.3f ms from START to the interrupt\n",
               (unsigned)(sequence - 1), (unsigned)status, (unsigned)orb(ORBVP_ORB_FEATURES_TOTAL), (unsigned)cycles,
               (interrupt - start) * 1e3);
        /* The frame for report.json. */
        static uint8_t report[ORBVP_FRAME_BYTES];
        memset(report, 0, sizeof report);
        const uint32_t index = sequence - 1, frame_status = ORBVP_FRAME_OK;
        put(report, ORBVP_FRAME_INDEX, &index, 4);
        put(report, ORBVP_FRAME_STATUS, &frame_status, 4);
        put(report, ORBVP_FRAME_RESULT_STATUS, &status, 4);
        put(report, ORBVP_FRAME_LEVELS, &levels, 4);
        for (uint32_t k = 0; k < levels; ++k) {
            const int32_t features = (int32_t)orb(ORBVP_ORB_FEATURES_L0 + 4 * k);
            const int32_t dropped = (int32_t)orb(ORBVP_ORB_DROPPED_L0 + 4 * k);
            put(report, ORBVP_FRAME_FEATURES_PER_LEVEL + 4 * k, &features, 4);
            put(report, ORBVP_FRAME_DROPPED_PER_LEVEL + 4 * k, &dropped, 4);
        }
        put(report, ORBVP_FRAME_CYCLES, &cycles, 8);
        orb_set(ORBVP_ORB_STATUS, ORBVP_ORB_STATUS_DONE | ORBVP_ORB_STATUS_ERROR | ORBVP_ORB_STATUS_OVERFLOW);
        const double end = now_s();
        put(report, ORBVP_FRAME_START_S, &start, 8);
        put(report, ORBVP_FRAME_INTERRUPT_S, &interrupt, 8);
        put(report, ORBVP_FRAME_END_S, &end, 8);
        put(report, ORBVP_FRAME_TRACKED_S, &end, 8);
        wr(ORBVP_PORT_BASE + ORBVP_PORT_REPORT, (uint32_t)(uintptr_t)report);
        done = sequence;
    }
    return 0;
}
