#include "modules/dma/dma_module.hpp"

#include <algorithm>

#include "modules/common/feature_record.hpp"
#include "modules/dma/dma_cost.hpp"
#include "tlm/payload.hpp"

namespace orbvp {

HardwareCost DmaModule::cost() const { return dma_cost(cfg_); }

DmaModule::DmaModule(sc_core::sc_module_name name, const AccelConfig& cfg)
    : AcceleratorBlock(name, cfg),
      axi("axi"),
      acp("acp"),
      input_buffer("input_buffer"),
      ram1("ram1"),
      output_buffer("output_buffer"),
      writeback("writeback"),
      slots_(std::size_t(std::max(1, cfg.dma.outstanding))) {
    ev_bursts_ = activity_.declare("bursts");
    ev_bytes_in_ = activity_.declare("bytes_in");
    ev_bytes_out_ = activity_.declare("bytes_out");
    stall_ddr_ = declare_stall("ddr");
    if (!cfg.paths.ddr_stream()) stall_ram1_ = declare_stall("ram1_port");  // ddr_stream: no RAM1
    stall_input_buffer_ = declare_stall("input_buffer");
    stall_camera_ = declare_stall("camera");
    stall_l2_ = declare_stall("l2");
    if (cfg.paths.ddr_stream()) ev_writeback_bytes_ = activity_.declare("writeback_bytes");
}

std::uint64_t DmaModule::beat_cycles(unsigned length) const {
    // AXI's own cost of moving `length` bytes, in bus cycles: each burst's data beats on one side
    // of its channel; the address (reads) or write response goes on the other side beside the
    // next burst's beats, so only the last one adds a cycle. Converted to accelerator cycles here,
    // where the DMA meets the bus.
    std::uint64_t bus_cycles = 1;
    for (unsigned done = 0; done < length; done += unsigned(cfg_.dma.burst_bytes)) {
        const unsigned n = std::min<unsigned>(unsigned(cfg_.dma.burst_bytes), length - done);
        bus_cycles += (n + unsigned(cfg_.bus_width_bytes) - 1) / unsigned(cfg_.bus_width_bytes);
    }
    return cycles_of(sc_core::sc_time(double(bus_cycles) / cfg_.bus_clock_hz, sc_core::SC_SEC));
}

std::uint64_t DmaModule::external(std::uint64_t bus_and_far, unsigned length, const OnChip& chip, std::size_t far,
                                  BlockCommand& c) {
    // The DMA's own work is AXI's beats. What the bus and the far end answered beyond them is
    // the far end's latency and data time (under contention also the wait for the bus, which
    // the bus reports per initiator).
    const std::uint64_t beats = std::min(beat_cycles(length), bus_and_far), far_cycles = bus_and_far - beats;
    const char* transfer = far_cycles > beats ? far_name_ : "bus";
    stalls_.add(far, far_cycles);
    if (chip.span <= bus_and_far) {
        c.bound_by = transfer;
        return bus_and_far;
    }
    // The on-chip writes end after the last burst, and the command with them: its critical
    // path is their chain. Their excess over the bursts is shared between the Input Buffer and
    // RAM1 as their write cycles are.
    const std::uint64_t excess = chip.span - bus_and_far, written = chip.input_buffer + chip.ram1;
    // With no write cycles counted the excess was RAM1's, where there is one; ddr_stream has none
    // (its stall_ram1_ is undeclared, so nothing may be added to it).
    const std::uint64_t ram1 = written ? excess * chip.ram1 / written : cfg_.paths.ddr_stream() ? 0 : excess;
    if (ram1) stalls_.add(stall_ram1_, ram1);
    stalls_.add(stall_input_buffer_, excess - ram1);
    // Both write ram.port_bytes a cycle; RAM1 is named when its port conflicts make it longer.
    c.bound_by = chip.data_wait >= std::max(chip.input_buffer, chip.ram1) ? transfer
                 : chip.ram1 > chip.input_buffer                          ? "ram1_port"
                                                                          : "input_buffer";
    return chip.span;
}

template <class Ready, class OnLine>
sc_core::sc_time DmaModule::stream(BusMaster& port, tlm::tlm_command cmd, std::uint64_t address, std::uint64_t stride,
                                   unsigned line_bytes, unsigned lines, std::uint8_t* data, BlockCommand& c,
                                   Ready ready, OnLine on_line) {
    sc_core::sc_time issue = command_start();  // earliest time the next burst may go out
    std::vector<unsigned> in_flight(lines, 0);
    std::vector<sc_core::sc_time> arrived(lines, issue);
    unsigned next_line = 0;  // the first line not yet handed to on_line
    sc_core::sc_time last = issue;
    const auto complete = [&](Slot& s) {
        const sc_core::sc_time t = port.end(s.gp);
        s.busy = false;
        if (!s.gp.is_response_ok()) c.error = true;
        arrived[s.line] = std::max(arrived[s.line], t);
        --in_flight[s.line];
        last = std::max(last, t);
        issue = std::max(issue, t);  // this slot is free from t on
    };
    const auto deliver_ready = [&](unsigned issued_lines) {
        while (next_line < issued_lines && in_flight[next_line] == 0) {
            on_line(next_line, arrived[next_line]);
            ++next_line;
        }
    };
    std::size_t k = 0;  // bursts issued
    for (unsigned y = 0; y < lines && !c.error; ++y) {
        for (unsigned done = 0; done < line_bytes && !c.error;) {
            const unsigned n = std::min<unsigned>(unsigned(cfg_.dma.burst_bytes), line_bytes - done);
            Slot& s = slots_[k++ % slots_.size()];
            if (s.busy) complete(s);  // the oldest burst in flight frees its slot
            deliver_ready(y);
            const std::size_t offset = std::size_t(y) * line_bytes + done;
            prepare_payload(s.gp, cmd, address + y * stride + done, data + offset, n);
            s.busy = true;
            s.line = y;
            ++in_flight[y];
            port.begin(s.gp, std::max(issue, ready(offset, n)));
            activity_.add(ev_bursts_);
            done += n;
        }
    }
    for (std::size_t i = 0; i < slots_.size(); ++i) {  // oldest first
        Slot& s = slots_[(k + i) % slots_.size()];
        if (s.busy) complete(s);
    }
    deliver_ready(c.error ? next_line : lines);
    return last;
}

template <class Socket>
sc_core::sc_time DmaModule::write_out(BusMaster& port, Socket& from, std::uint64_t from_base, std::uint64_t address,
                                      unsigned bytes, std::vector<std::uint8_t>& buffer, BlockCommand& c) {
    // Each burst's bytes come from the on-chip memory just before it goes out (the port reads
    // them in turn), so reading overlaps the bursts already in flight.
    const sc_core::sc_time start = command_start();
    buffer.resize(bytes);
    sc_core::sc_time read_end = start;
    return stream(
        port, tlm::TLM_WRITE_COMMAND, address, bytes, bytes, 1, buffer.data(), c,
        [&](std::size_t offset, unsigned n) {
            const sc_core::sc_time at = read_end > start ? read_end - start : sc_core::SC_ZERO_TIME;
            read_end += period_ * double(access(from, tlm::TLM_READ_COMMAND, from_base + offset, buffer.data() + offset,
                                                n, c, at));
            return read_end;
        },
        [](unsigned, const sc_core::sc_time&) {});
}

void DmaModule::execute(BlockCommand& c) {
    const sc_core::sc_time start = command_start();
    const auto offset_of = [&](const sc_core::sc_time& t) { return t > start ? t - start : sc_core::SC_ZERO_TIME; };
    if (c.op == BlockOp::LoadFrame) {
        // The frame (or lines [row, row + count)) streams; each line goes through the Input
        // Buffer (two lines, ping-pong) into RAM1 level 0 once it has arrived, overlapped with
        // later bursts.
        const unsigned w = unsigned(c.width);
        const unsigned first = c.count > 0 ? unsigned(c.row) : 0;
        const unsigned lines = c.count > 0 ? unsigned(c.count) : unsigned(c.height);
        far_name_ = cfg_.paths.camera_stream() ? "camera" : "ddr";
        frame_.resize(std::size_t(w) * unsigned(c.height));
        // ddr_stream: the lines' level-line addresses, which the stream buffer resolves to its slots.
        const std::uint64_t level_base = cfg_.ram1_offset(cfg_.paths.ddr_stream() ? c.level : 0);
        sc_core::sc_time end = start;
        OnChip chip;
        const sc_core::sc_time last = stream(
            axi, tlm::TLM_READ_COMMAND, c.address + std::uint64_t(first) * unsigned(c.stride), std::uint64_t(c.stride),
            w, lines, frame_.data() + std::size_t(first) * w, c, [&](std::size_t, unsigned) { return start; },
            [&](unsigned i, const sc_core::sc_time& arrived) {
                const unsigned y = first + i;
                std::uint8_t* line = frame_.data() + std::size_t(y) * w;
                const sc_core::sc_time from = std::max(arrived, end);  // the on-chip writes take lines in turn
                const sc_core::sc_time at = offset_of(from);
                if (arrived > end) chip.data_wait += cycles_of(arrived - end);
                std::uint64_t ib = 0, r1 = 0;
                if (cfg_.paths.ddr_stream()) {  // socket ram1 is the stream buffer: the Input Buffer's line FIFO
                    ib = access(ram1, tlm::TLM_WRITE_COMMAND, level_base + std::uint64_t(y) * w, line, w, c, at);
                } else {
                    ib = access(input_buffer, tlm::TLM_WRITE_COMMAND, std::uint64_t(y % 2) * w, line, w, c, at);
                    r1 = access(ram1, tlm::TLM_WRITE_COMMAND, std::uint64_t(y) * w, line, w, c, at);
                }
                chip.input_buffer += ib;
                chip.ram1 += r1;
                end = from + period_ * double(ib + r1);
                activity_.add(ev_bytes_in_, w);
            });
        // The bursts end at `last`; the on-chip writes may run past it.
        chip.span = cycles_of(end - start);
        c.cycles = external(cycles_of(last - start), w * lines, chip,
                            cfg_.paths.camera_stream() ? stall_camera_ : stall_ddr_, c);
    } else if (c.op == BlockOp::StoreFeatures) {
        const unsigned bytes = unsigned(c.count) * kFeatureRecordBytes;
        if (bytes == 0) return void(c.bound_by = cfg_.paths.output_l2() ? "l2" : "ddr");
        far_name_ = cfg_.paths.output_l2() ? "l2" : "ddr";
        const sc_core::sc_time last =
            write_out(cfg_.paths.output_l2() ? acp : axi, output_buffer, 0, c.address, bytes, records_, c);
        activity_.add(ev_bytes_out_, bytes);
        c.cycles = external(cycles_of(last - start), bytes, {}, cfg_.paths.output_l2() ? stall_l2_ : stall_ddr_, c);
        c.produced = c.count;
    } else if (c.op == BlockOp::WriteBack && cfg_.paths.ddr_stream()) {  // a resized line to DDR
        const unsigned w = unsigned(c.width);
        far_name_ = "ddr";
        const sc_core::sc_time last = write_out(
            axi, writeback, cfg_.paths.writeback_address(c.row, cfg_.frame_max_width), c.address, w, line_, c);
        activity_.add(ev_writeback_bytes_, w);
        c.cycles = external(cycles_of(last - start), w, {}, stall_ddr_, c);
    } else {
        c.error = true;
    }
}

}  // namespace orbvp
