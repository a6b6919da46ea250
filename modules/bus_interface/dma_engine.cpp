#include "modules/bus_interface/dma_engine.hpp"

#include "modules/common/feature_record.hpp"

namespace orbvp {

DmaEngine::DmaEngine(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg), axi("axi"), input_buffer("input_buffer"), ram1("ram1"),
      output_buffer("output_buffer") {
    ev_bursts_ = activity_.declare("bursts");
    ev_bytes_in_ = activity_.declare("bytes_in");
    ev_bytes_out_ = activity_.declare("bytes_out");
}

std::uint64_t DmaEngine::burst_transfer(tlm::tlm_command cmd, std::uint64_t address, std::uint8_t* data,
                                        unsigned length, BlockCommand& c, const sc_core::sc_time& at) {
    std::uint64_t cycles = 0;
    for (unsigned done = 0; done < length && !c.error;) {
        const unsigned n = std::min<unsigned>(unsigned(cfg_.dma_burst_bytes), length - done);
        cycles += access(axi, cmd, address + done, data + done, n, c, at + period_ * double(cycles));
        activity_.add(ev_bursts_);
        done += n;
    }
    return cycles;
}

void DmaEngine::execute(BlockCommand& c) {
    if (c.op == BlockOp::LoadFrame) {
        buffer_.resize(c.width);
        for (int y = 0; y < c.height && !c.error; ++y) {
            const sc_core::sc_time at = period_ * double(c.cycles);
            const std::uint64_t bus = burst_transfer(tlm::TLM_READ_COMMAND, c.address + std::uint64_t(y) * c.stride,
                                                     buffer_.data(), unsigned(c.width), c, at);
            // Input Buffer (two lines, ping-pong) then RAM1 level 0: overlapped with the next burst.
            const std::uint64_t local =
                access(input_buffer, tlm::TLM_WRITE_COMMAND, std::uint64_t(y % 2) * c.width, buffer_.data(),
                       unsigned(c.width), c, at) +
                access(ram1, tlm::TLM_WRITE_COMMAND, std::uint64_t(y) * c.width, buffer_.data(), unsigned(c.width), c,
                       at);
            c.cycles += std::max(bus, local);
            activity_.add(ev_bytes_in_, std::uint64_t(c.width));
        }
    } else if (c.op == BlockOp::StoreFeatures) {
        const unsigned bytes = unsigned(c.count) * kFeatureRecordBytes;
        if (bytes == 0) return;
        buffer_.resize(bytes);
        c.cycles += access(output_buffer, tlm::TLM_READ_COMMAND, 0, buffer_.data(), bytes, c);
        c.cycles += burst_transfer(tlm::TLM_WRITE_COMMAND, c.address, buffer_.data(), bytes, c,
                                   period_ * double(c.cycles));
        activity_.add(ev_bytes_out_, bytes);
        c.produced = c.count;
    } else {
        c.error = true;
    }
}

}  // namespace orbvp
