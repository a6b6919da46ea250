// Shared bench of the platform suites: an OrbAccelerator, a DDR and the AXI interconnect, with a
// test initiator on the ARM side. ProtocolCheckers sit between the test initiator and the bus and
// between the accelerator's DMA and the bus. Address map as in platform/soc/soc.hpp.
#pragma once
#include <cstdint>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <systemc>
#include <tlm>
#include <tlm_utils/simple_initiator_socket.h>

#include "modules/accelerator/orb_accelerator.hpp"
#include "modules/common/feature_record.hpp"
#include "modules/control_unit/command_list.hpp"
#include "modules/control_unit/register_map.hpp"
#include "modules/common/image_io.hpp"
#include "tlm/config/param_set.hpp"
#include "tlm/ddr_memory.hpp"
#include "tlm/interconnect/axi_interconnect.hpp"
#include "tlm/protocol_checker.hpp"

namespace orbvp::test {

constexpr std::uint64_t kRegs = 0x40000000ull, kImem = 0x40001000ull, kDdr = 0x80000000ull;
constexpr std::uint64_t kDdrBytes = 16ull << 20;
constexpr std::uint64_t kFrameAddr = kDdr, kOutAddr = kDdr + 0x100000;
constexpr int kOutCapacity = 8192;

inline const char* kFrameFile = "scenarios/frames/tum_fr3_office/1341847980.722988.png";

// A w x h cut (top-left at x0, y0) of a real frame.
inline GrayImage cut_frame(const std::string& file, int x0, int y0, int w, int h) {
    const GrayImage full = load_gray_image(file);
    GrayImage g(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) g.at(x, y) = full.at(x0 + x, y0 + y);
    return g;
}

inline ParamSet bench_params() {
    ParamSet p;
    AccelConfig::declare(p);
    return p;
}

struct TestInitiator : sc_core::sc_module {
    tlm_utils::simple_initiator_socket<TestInitiator> socket{"socket"};
    explicit TestInitiator(sc_core::sc_module_name n) : sc_module(n) {}

    tlm::tlm_response_status access(tlm::tlm_command cmd, std::uint64_t addr, void* data, unsigned len,
                                    unsigned char* be = nullptr, unsigned be_len = 0) {
        tlm::tlm_generic_payload gp;
        gp.set_command(cmd);
        gp.set_address(addr);
        gp.set_data_ptr(static_cast<unsigned char*>(data));
        gp.set_data_length(len);
        gp.set_streaming_width(len);
        gp.set_byte_enable_ptr(be);
        gp.set_byte_enable_length(be_len);
        gp.set_dmi_allowed(false);
        gp.set_response_status(tlm::TLM_INCOMPLETE_RESPONSE);
        sc_core::sc_time delay = sc_core::SC_ZERO_TIME;
        socket->b_transport(gp, delay);
        if (sc_core::sc_get_current_process_handle().valid() && delay > sc_core::SC_ZERO_TIME) sc_core::wait(delay);
        return gp.get_response_status();
    }
    std::uint32_t read32(std::uint64_t addr, tlm::tlm_response_status* st = nullptr) {
        std::uint32_t v = 0xDEADBEEF;
        const auto s = access(tlm::TLM_READ_COMMAND, addr, &v, 4);
        if (st) *st = s;
        return v;
    }
    tlm::tlm_response_status write32(std::uint64_t addr, std::uint32_t v) {
        return access(tlm::TLM_WRITE_COMMAND, addr, &v, 4);
    }
};

struct AccelBench {
    ParamSet params = bench_params();
    AccelConfig cfg = AccelConfig::from(params);
    AxiInterconnect bus{"axi", sc_core::sc_time(1.0 / cfg.clock_hz, sc_core::SC_SEC), unsigned(cfg.bus_width_bytes)};
    DdrMemory ddr{"ddr", kDdrBytes, DdrTimingParams{}};
    OrbAccelerator orb{"orb", cfg, kDdr, kDdrBytes};
    TestInitiator cpu{"cpu"};
    ProtocolChecker cpu_check{"cpu_check"}, dma_check{"dma_check"};
    GrayImage frame;

    AccelBench() {
        cpu.socket.bind(cpu_check.target_socket);
        cpu_check.initiator_socket.bind(bus.targets_in);
        orb.dma_master().bind(dma_check.target_socket);
        dma_check.initiator_socket.bind(bus.targets_in);
        bus.initiators_out.bind(orb.regs());
        bus.initiators_out.bind(orb.imem_port());
        bus.initiators_out.bind(ddr.socket);
        bus.add_region("orb.regs", kRegs, 0x1000, 0);
        bus.add_region("orb.imem", kImem, 0x400, 1);
        bus.add_region("ddr", kDdr, kDdrBytes, 2);
        frame = cut_frame(kFrameFile, 150, 100, 256, 192);
        for (int y = 0; y < frame.height; ++y)
            std::memcpy(ddr.data() + (kFrameAddr - kDdr) + std::size_t(y) * frame.width, frame.row(y), frame.width);
    }

    std::uint32_t rd(std::uint32_t off) { return cpu.read32(kRegs + off); }
    tlm::tlm_response_status wr(std::uint32_t off, std::uint32_t v) { return cpu.write32(kRegs + off, v); }

    void load_program(const std::vector<std::uint32_t>& words) {
        for (std::size_t i = 0; i < words.size(); ++i) cpu.write32(kImem + 4 * i, words[i]);
    }
    // A good job for the bench frame.
    void setup_frame(int levels = 2) {
        wr(reg::FRAME_ADDR, std::uint32_t(kFrameAddr));
        wr(reg::FRAME_WIDTH, std::uint32_t(frame.width));
        wr(reg::FRAME_HEIGHT, std::uint32_t(frame.height));
        wr(reg::FRAME_STRIDE, std::uint32_t(frame.width));
        wr(reg::OUT_ADDR, std::uint32_t(kOutAddr));
        wr(reg::OUT_CAPACITY, std::uint32_t(kOutCapacity));
        wr(reg::FAST_THRESHOLD, 20);
        wr(reg::LEVELS, std::uint32_t(levels));
        wr(reg::MAX_PER_LEVEL, std::uint32_t(cfg.orb.features_max_per_level));
    }
    // Polls STATUS until BUSY clears (inside a process); returns false on timeout.
    bool wait_idle(const sc_core::sc_time& limit = sc_core::sc_time(50, sc_core::SC_MS)) {
        const sc_core::sc_time end = sc_core::sc_time_stamp() + limit;
        while (rd(reg::STATUS) & reg::STATUS_BUSY) {
            if (sc_core::sc_time_stamp() > end) return false;
            sc_core::wait(1, sc_core::SC_US);
        }
        return true;
    }
    // Soft reset while idle and clear the IRQ state, then program and load the standard program.
    void fresh(int levels = 2) {
        wr(reg::CTRL, reg::CTRL_SOFT_RESET);
        wr(reg::STATUS, 0xF);
        load_program(standard_program(levels));
        setup_frame(levels);
    }
};

}  // namespace orbvp::test
