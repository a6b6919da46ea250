#include "modules/control_unit/control_unit.hpp"

#include <algorithm>
#include <climits>
#include <stdexcept>
#include <vector>

#include "modules/common/accelerator_block.hpp"
#include "modules/common/feature_record.hpp"
#include "modules/control_unit/command_list.hpp"
#include "modules/control_unit/level_extraction.hpp"
#include "tlm/clock.hpp"
#include "tlm/payload.hpp"
#include "tlm/process_guard.hpp"

namespace orbvp {

ControlUnit::ControlUnit(sc_core::sc_module_name name, const AccelConfig& cfg, IrqLine& irq, std::uint64_t ddr_base,
                         std::uint64_t ddr_size, const std::vector<BlockRegistration>& blocks)
    : sc_core::sc_module(name),
      regs("regs"),
      imem("imem"),
      dma("dma"),
      resize("resize"),
      feature_detection("feature_detection"),
      gaussian("gaussian"),
      descriptor("descriptor"),
      feature_selection("feature_selection"),
      lb2("lb2"),
      lb3("lb3"),
      cfg_(cfg),
      irq_(irq),
      ddr_base_(ddr_base),
      ddr_size_(ddr_size),
      period_(sc_core::sc_time(1.0 / cfg.clock_hz, sc_core::SC_SEC)),
      bank_("regs", period_) {
    regs.register_b_transport(this, &ControlUnit::b_transport);
    regs.register_transport_dbg(this, &ControlUnit::transport_dbg);
    declare_registers();
    for (const BlockRegistration& b : blocks)
        blocks_.push_back({b.opcode, b.command, std::make_unique<Initiator>(b.name.c_str())});
    SC_THREAD(run);
}

ControlUnit::Initiator& ControlUnit::block_socket(Opcode op) {
    for (BlockDispatch& b : blocks_)
        if (b.opcode == op) return *b.socket;
    throw std::logic_error("the Control Unit has no block for opcode " + std::to_string(std::uint32_t(op)));
}

void ControlUnit::declare_registers() {
    bank_.add("ID", reg::ID, reg::ID_VALUE, Access::ReadOnly).describe("identification, \"ORB1\"");
    bank_.add("VERSION", reg::VERSION, reg::VERSION_VALUE, Access::ReadOnly).describe("register map version 1.0");
    r_.ctrl = &bank_.add("CTRL", reg::CTRL, 0, Access::ReadWrite, 0xF)
                   .describe(
                       "bit0 START, bit1 SOFT_RESET, bit3 CONTINUE (self-clearing), bit2 IRQ_EN; START with "
                       "CONTINUE runs the command list on in the frame of the last START (its levels, "
                       "records and counters kept)")
                   .on_write([this](std::uint32_t, std::uint32_t v) { on_ctrl_write(v); });
    r_.status = &bank_.add("STATUS", reg::STATUS, 0, Access::Write1Clear, 0xE)
                     .describe("bit0 BUSY (read-only), bit1 DONE, bit2 ERROR, bit3 OVERFLOW: write 1 to clear")
                     .on_write([this](std::uint32_t, std::uint32_t) { on_status_write(); });
    r_.error_code = &bank_.add("ERROR_CODE", reg::ERROR_CODE, 0, Access::ReadOnly)
                         .describe("cause of STATUS.ERROR (see error codes)");
    r_.frame_addr = &bank_.add("FRAME_ADDR", reg::FRAME_ADDR, 0).describe("DDR address of the frame's first pixel");
    r_.frame_width =
        &bank_.add("FRAME_WIDTH", reg::FRAME_WIDTH, 640, Access::ReadWrite, 0xFFFF).describe("frame width in pixels");
    r_.frame_height =
        &bank_.add("FRAME_HEIGHT", reg::FRAME_HEIGHT, 480, Access::ReadWrite, 0xFFFF).describe("frame height in lines");
    r_.frame_stride =
        &bank_.add("FRAME_STRIDE", reg::FRAME_STRIDE, 640).describe("bytes from one frame line to the next");
    r_.out_addr = &bank_.add("OUT_ADDR", reg::OUT_ADDR, 0).describe("DDR address of the feature records");
    r_.out_capacity =
        &bank_.add("OUT_CAPACITY", reg::OUT_CAPACITY, 0).describe("records (48 bytes) that fit at OUT_ADDR");
    r_.fast_threshold = &bank_.add("FAST_THRESHOLD", reg::FAST_THRESHOLD, std::uint32_t(cfg_.orb.fast_threshold))
                             .describe("FAST threshold, 0..255");
    r_.levels = &bank_.add("LEVELS", reg::LEVELS, std::uint32_t(cfg_.orb.pyramid_levels))
                     .describe("pyramid levels, 1..synthesised levels");
    r_.max_per_level = &bank_.add("MAX_PER_LEVEL", reg::MAX_PER_LEVEL, std::uint32_t(cfg_.orb.features_max_per_level))
                            .describe("features kept per level, 1..RAM3 capacity");
    bank_.add("WORD_LENGTH", reg::WORD_LENGTH, std::uint32_t(cfg_.orb.orientation.word_length), Access::ReadOnly)
        .describe("orientation word length N (synthesis parameter)");
    r_.features_total =
        &bank_.add("FEATURES_TOTAL", reg::FEATURES_TOTAL, 0, Access::ReadOnly).describe("records written, last frame");
    r_.dropped_total =
        &bank_.add("DROPPED_TOTAL", reg::DROPPED_TOTAL, 0, Access::ReadOnly).describe("features dropped, last frame");
    r_.frame_cycles_lo = &bank_.add("FRAME_CYCLES_LO", reg::FRAME_CYCLES_LO, 0, Access::ReadOnly)
                              .describe("clock cycles, last frame (low)");
    r_.frame_cycles_hi = &bank_.add("FRAME_CYCLES_HI", reg::FRAME_CYCLES_HI, 0, Access::ReadOnly)
                              .describe("clock cycles, last frame (high)");
    for (int k = 0; k < reg::kMaxLevelRegisters; ++k) {
        r_.features[k] = &bank_.add("FEATURES_L" + std::to_string(k), reg::FEATURES_L0 + 4 * k, 0, Access::ReadOnly)
                              .describe("records of level " + std::to_string(k));
        r_.dropped[k] = &bank_.add("DROPPED_L" + std::to_string(k), reg::DROPPED_L0 + 4 * k, 0, Access::ReadOnly)
                             .describe("features of level " + std::to_string(k) + " dropped (RAM3 or output full)");
    }
}

std::uint64_t ControlUnit::cycles_of(const sc_core::sc_time& t) const { return to_cycles(t, period_); }

std::uint64_t ControlUnit::busy_cycles() const {
    std::uint64_t n = 0;
    for (const FrameTimeline& t : timelines_) n += t.cycles;  // a frame still running has 0
    return n;
}

void ControlUnit::b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay) { bank_.transport(gp, delay); }
unsigned ControlUnit::transport_dbg(tlm::tlm_generic_payload& gp) { return bank_.transport_dbg(gp); }

void ControlUnit::record_error(std::uint32_t code) {
    r_.error_code->set(code);
    r_.status->set(r_.status->get() | reg::STATUS_ERROR);
}

void ControlUnit::fail(std::uint32_t code) {
    record_error(code);
    finish_irq();
}

void ControlUnit::stop_frame(std::uint32_t code) {
    record_error(code);
    frame_error_ = true;  // the interrupt comes when the frame has stopped and its counters are written
}

void ControlUnit::finish_irq() {
    if (r_.ctrl->get() & reg::CTRL_IRQ_EN) irq_.raise();
}

void ControlUnit::on_status_write() {
    // The interrupt stays pending until the driver clears every reason for it.
    if (!(r_.status->get() & (reg::STATUS_DONE | reg::STATUS_ERROR))) irq_.lower();
}

void ControlUnit::on_ctrl_write(std::uint32_t v) {
    r_.ctrl->set(v & reg::CTRL_IRQ_EN);  // START, SOFT_RESET and CONTINUE read back as 0
    if (v & reg::CTRL_SOFT_RESET) {
        abort_ = busy_;
        frame_open_ = false;
        bank_.reset();
        if (busy_) r_.status->set(reg::STATUS_BUSY);  // until the frame stops at a line boundary
        irq_.lower();
        return;
    }
    if (!(v & reg::CTRL_START)) return;
    if (busy_) return fail(reg::ERR_START_WHILE_BUSY);  // the running frame goes on
    continuing_ = v & reg::CTRL_CONTINUE;
    if (continuing_) {
        // The frame's job stays as its first START checked it; there must be one that ended well.
        if (!frame_open_) return fail(reg::ERR_BAD_COMMAND);
        begin_run();
        return;
    }
    // The registers are unsigned: a value from 0x80000000 up saturates instead of turning
    // negative in an int, so every range check below sees it as too large.
    auto field = [](const Register* r) { return int(std::min<std::uint32_t>(r->get(), INT_MAX)); };
    Job j;
    j.frame_addr = r_.frame_addr->get();
    j.out_addr = r_.out_addr->get();
    j.width = field(r_.frame_width);
    j.height = field(r_.frame_height);
    j.stride = field(r_.frame_stride);
    j.out_capacity = field(r_.out_capacity);
    j.threshold = field(r_.fast_threshold);
    j.levels = field(r_.levels);
    j.max_per_level = field(r_.max_per_level);
    if (const std::uint32_t e = validate(j)) return fail(e);
    job_ = j;
    begin_run();
}

void ControlUnit::begin_run() {
    set_busy(true);
    r_.status->set((r_.status->get() & ~(reg::STATUS_DONE | reg::STATUS_ERROR | reg::STATUS_OVERFLOW)) |
                   reg::STATUS_BUSY);
    r_.error_code->set(reg::ERR_NONE);
    start_.notify(sc_core::SC_ZERO_TIME);
}

std::uint32_t ControlUnit::validate(const Job& j) const {
    if (j.width < 64 || j.height < 64 || j.width > cfg_.frame_max_width || j.height > cfg_.frame_max_height ||
        j.stride < j.width)
        return reg::ERR_BAD_GEOMETRY;
    if (j.levels < 1 || j.levels > cfg_.orb.pyramid_levels || j.threshold > 255 || j.max_per_level < 1 ||
        j.max_per_level > cfg_.orb.features_max_per_level)
        return reg::ERR_BAD_PARAMETER;
    const std::uint64_t ddr_end = ddr_base_ + ddr_size_;
    const std::uint64_t frame_end = j.frame_addr + std::uint64_t(j.stride) * (j.height - 1) + j.width;
    const std::uint64_t out_end = j.out_addr + std::uint64_t(j.out_capacity) * kFeatureRecordBytes;
    const std::uint64_t frame_lo = frame_size_ ? frame_base_ : ddr_base_;
    const std::uint64_t frame_hi = frame_size_ ? frame_base_ + frame_size_ : ddr_end;
    if (j.frame_addr < frame_lo || frame_end > frame_hi) return reg::ERR_FRAME_OUTSIDE_DDR;
    if (j.out_capacity < 1 || j.out_addr < ddr_base_ || out_end > ddr_end) return reg::ERR_OUTPUT_OUTSIDE_DDR;
    if (j.frame_addr < out_end && j.out_addr < frame_end) return reg::ERR_BUFFERS_OVERLAP;
    const std::uint64_t level_end = level_base_ + level_size_;
    if (level_size_ &&
        ((j.out_addr < level_end && level_base_ < out_end) || (j.frame_addr < level_end && level_base_ < frame_end)))
        return reg::ERR_BUFFERS_OVERLAP;
    return reg::ERR_NONE;
}

void ControlUnit::run() {
    ProcessGuard::run(name(), [this] { run_frames(); });
}

void ControlUnit::run_frames() {
    for (;;) {
        sc_core::wait(start_);
        if (continuing_) {
            // The Control Unit waited for the driver since the frame's last SIGNAL: its share.
            CommandRecord wait;
            wait.command = "DRIVER";
            wait.level = command_level(first_command());
            wait.start_cycle = timelines_.back().cycles;
            wait.end_cycle = cycles_of(sc_core::sc_time_stamp() - frame_start_);
            wait.bound_by = "software";
            timelines_.back().commands.push_back(std::move(wait));
        } else {
            frame_start_ = sc_core::sc_time_stamp();
            timelines_.emplace_back();
            std::fill(std::begin(built_), std::end(built_), false);
            records_ = 0;
            line_ready_.assign(std::size_t(job_.levels), {});
            stream_.active = false;
            for (int k = 0; k < reg::kMaxLevelRegisters; ++k) {
                r_.features[k]->set(0);
                r_.dropped[k]->set(0);
            }
        }
        const sc_core::sc_time t0 = frame_start_;
        FrameTimeline& timeline = timelines_.back();
        bool* built = built_;
        int& records = records_;
        busy_until_ = sc_core::sc_time_stamp();
        bool ok = true;
        for (int pc = 0; ok && !abort_; ++pc) {
            if (pc >= kInstructionMemoryWords) {
                stop_frame(reg::ERR_BAD_COMMAND);  // ran off the end: no END
                break;
            }
            std::uint32_t word = 0;
            sc_core::sc_time local = sc_core::SC_ZERO_TIME;
            tlm::tlm_generic_payload gp;
            prepare_payload(gp, tlm::TLM_READ_COMMAND, std::uint64_t(pc) * 4, &word, 4);
            CommandRecord rec;
            rec.start_cycle = cycles_of(sc_core::sc_time_stamp() - t0);
            imem->b_transport(gp, local);
            ++commands_;
            if (command_opcode(word) == Opcode::End) break;
            // Overlapped: an EXTRACT k followed by RESIZE k+1 runs both at once.
            CommandRecord resize_rec;
            bool with_resize = false;
            if (cfg_.schedule.resize_beside_extract() && command_opcode(word) == Opcode::Extract &&
                pc + 1 < kInstructionMemoryWords) {
                std::uint32_t next = 0;
                prepare_payload(gp, tlm::TLM_READ_COMMAND, std::uint64_t(pc + 1) * 4, &next, 4);
                imem->b_transport(gp, local);
                with_resize = command_opcode(next) == Opcode::Resize &&
                              command_level(next) == command_level(word) + 1 && command_level(next) < job_.levels;
            }
            ok = execute(job_, word, built, records, local, rec, with_resize ? &resize_rec : nullptr);
            rec.end_cycle = cycles_of(sc_core::sc_time_stamp() + local - t0);
            if (command_hook_) command_hook_(sc_core::sc_time_stamp(), sc_core::sc_time_stamp() + local);
            timeline.commands.push_back(std::move(rec));
            if (with_resize) {
                ++pc;
                ++commands_;
                timeline.commands.push_back(std::move(resize_rec));
            }
            sc_core::wait(local);  // sync with the rest of the system once per command
        }
        // The frame ends when every timeline has (a resize no EXTRACT needed, say).
        if (busy_until_ > sc_core::sc_time_stamp()) sc_core::wait(busy_until_ - sc_core::sc_time_stamp());
        std::uint64_t total_dropped = 0;
        for (int k = 0; k < reg::kMaxLevelRegisters; ++k) total_dropped += r_.dropped[k]->get();
        const std::uint64_t cycles = cycles_of(sc_core::sc_time_stamp() - t0);
        timeline.cycles = cycles;
        r_.features_total->set(std::uint32_t(records));
        r_.dropped_total->set(std::uint32_t(total_dropped));
        r_.frame_cycles_lo->set(std::uint32_t(cycles));
        r_.frame_cycles_hi->set(std::uint32_t(cycles >> 32));
        std::uint32_t status = r_.status->get() & ~reg::STATUS_BUSY;
        if (total_dropped) status |= reg::STATUS_OVERFLOW;
        r_.status->set(status);
        frame_open_ = ok && !frame_error_ && !abort_;
        set_busy(false);
        if (frame_error_) finish_irq();
        frame_error_ = false;
        abort_ = false;
        if (!continuing_) ++frames_;
    }
}

std::uint32_t ControlUnit::first_command() {
    std::uint32_t word = 0;
    tlm::tlm_generic_payload gp;
    prepare_payload(gp, tlm::TLM_READ_COMMAND, 0, &word, 4);
    imem->transport_dbg(gp);
    return word;
}

bool ControlUnit::load_lines(int upto) {
    upto = std::min(upto, stream_.height - 1);
    const bool fifo = cfg_.paths.ddr_stream();
    const int slots = cfg_.paths.stream_buffer_lines;
    for (; stream_.loaded <= upto; ++stream_.loaded) {
        const int y = stream_.loaded;
        BlockCommand c;
        c.op = BlockOp::LoadFrame;
        c.level = stream_.level;
        c.address = stream_.address;
        c.stride = stream_.stride;
        c.width = stream_.width;
        c.height = stream_.height;
        c.row = y;
        c.count = 1;
        sc_core::sc_time from = stream_.t;
        if (fifo) {
            // The line is read once it is in DDR and its slot's line has had all its readers.
            if (!stream_.in_ddr.empty()) from = std::max(from, stream_.in_ddr[std::size_t(y)]);
            if (y >= slots) {
                const std::size_t old = std::size_t(y - slots);
                if (stream_.taken[old] < stream_.readers)
                    throw std::logic_error("the Control Unit's stream order needs more than stream.buffer_lines");
                from = std::max(from, stream_.released[old]);
            }
            stream_.slot_free[std::size_t(y)] = from;
        }
        const sc_core::sc_time now = sc_core::sc_time_stamp();
        sc_core::sc_time d = from > now ? from - now : sc_core::SC_ZERO_TIME;
        const BlockCommand r = send_command(dma, c, d, command_payload_);
        stream_.t = sc_core::sc_time_stamp() + d;
        if (r.bound_by) stream_.bound_by = r.bound_by;
        if (r.error) return false;
        line_ready_[std::size_t(stream_.level)][std::size_t(y)] = stream_.t;
        if (fifo) stream_.late_cause[std::size_t(y)] = r.bound_by ? r.bound_by : "ddr";
    }
    if (stream_.loaded == stream_.height && stream_.active) {
        stream_.active = false;
        if (cfg_.paths.camera_stream()) {
            CommandRecord& rec = timelines_.back().commands.at(stream_.record);
            rec.end_cycle = cycles_of(stream_.t - frame_start_);
            rec.bound_by = stream_.bound_by;
        }
        busy_until_ = std::max(busy_until_, stream_.t);
    }
    return true;
}

void ControlUnit::arm_level_stream(const Job& j, int k, int readers, const sc_core::sc_time& at) {
    const LevelSize s = pyramid_sizes(j.width, j.height, k + 1, cfg_.orb.pyramid_scale)[std::size_t(k)];
    stream_.active = true;
    stream_.level = k;
    stream_.address = k == 0 ? j.frame_addr : level_base_ + cfg_.level_store_offset(k);
    stream_.stride = k == 0 ? j.stride : s.width;
    stream_.width = s.width;
    stream_.height = s.height;
    stream_.loaded = 0;
    stream_.t = at;
    stream_.bound_by = "ddr";
    stream_.readers = readers;
    // Level k's lines were written back by RESIZE k beside EXTRACT k-1: their times in DDR.
    stream_.in_ddr = k == 0 ? std::vector<sc_core::sc_time>{} : std::move(line_ready_[std::size_t(k)]);
    const std::size_t h = std::size_t(s.height);
    stream_.slot_free.assign(h, at);
    stream_.released.assign(h, at);
    stream_.taken.assign(h, 0);
    stream_.late_cause.assign(h, "ddr");
    line_ready_[std::size_t(k)].assign(h, at);
}

void ControlUnit::release_line(int line, const sc_core::sc_time& t) {
    if (line < 0 || line >= int(stream_.taken.size())) return;
    const std::size_t i = std::size_t(line);
    stream_.released[i] = std::max(stream_.released[i], t);
    ++stream_.taken[i];
}

bool ControlUnit::execute(const Job& j, std::uint32_t word, bool built[], int& records, sc_core::sc_time& local,
                          CommandRecord& rec, CommandRecord* resize_rec) {
    const int k = command_level(word);
    // Every command but EXTRACT 0 reads level 0 whole (or ends the frame): the stream first.
    if (stream_.active && !(command_opcode(word) == Opcode::Extract && k == 0)) {
        if (!load_lines(j.height - 1)) return stop_frame(reg::ERR_BUS), false;
        const sc_core::sc_time now = sc_core::sc_time_stamp();
        if (stream_.t > now + local) local = stream_.t - now;
    }
    BlockCommand c;
    c.width = j.width;
    c.height = j.height;
    rec.level = k;
    switch (command_opcode(word)) {
    case Opcode::LoadFrame: {
        rec.command = "LOAD_FRAME";
        if (cfg_.paths.ddr_stream()) {
            // No RAM1 to load: each EXTRACT streams its level from DDR.
            rec.bound_by = "dma";
            built[0] = true;
            return true;
        }
        if (cfg_.paths.camera_stream()) {
            // Armed only: EXTRACT 0 takes the lines as they come (load_lines).
            stream_.active = true;
            stream_.level = 0;
            stream_.address = j.frame_addr;
            stream_.stride = j.stride;
            stream_.width = j.width;
            stream_.height = j.height;
            stream_.loaded = 0;
            stream_.t = sc_core::sc_time_stamp() + local;
            stream_.bound_by = "camera";
            stream_.record = timelines_.back().commands.size();  // this command's record, pushed next
            rec.bound_by = "camera";
            line_ready_[0].assign(std::size_t(j.height), stream_.t);
            built[0] = true;
            return true;
        }
        c.op = BlockOp::LoadFrame;
        c.address = j.frame_addr;
        c.stride = j.stride;
        const BlockCommand r = send_command(dma, c, local, command_payload_);
        if (r.bound_by) rec.bound_by = r.bound_by;
        if (r.error) return stop_frame(reg::ERR_BUS), false;
        built[0] = true;
        return true;
    }
    case Opcode::Resize: {
        rec.command = "RESIZE";
        // Streamed, a level is resized only from its stream, by RESIZE k+1 right after EXTRACT k.
        if (k < 1 || k >= j.levels || !built[k - 1] || cfg_.schedule.streamed())
            return stop_frame(reg::ERR_BAD_COMMAND), false;
        c.op = BlockOp::ResizeLevel;
        c.level = k;
        line_ready_[std::size_t(k)].clear();
        const BlockCommand r = send_command(resize, c, local, command_payload_);
        if (r.bound_by) rec.bound_by = r.bound_by;
        if (r.error) return stop_frame(reg::ERR_BUS), false;
        built[k] = true;
        return true;
    }
    case Opcode::Extract:
        rec.command = "EXTRACT";
        if (k >= j.levels || !built[k]) return stop_frame(reg::ERR_BAD_COMMAND), false;
        if (resize_rec) built[k + 1] = true;
        if (cfg_.paths.ddr_stream()) arm_level_stream(j, k, resize_rec ? 3 : 2, sc_core::sc_time_stamp() + local);
        return LevelExtraction(*this, j, k, records, resize_rec).run(local, rec);
    case Opcode::Signal:
        rec.command = "SIGNAL";
        rec.bound_by = "control_unit";
        if (busy_until_ > sc_core::sc_time_stamp() + local) local = busy_until_ - sc_core::sc_time_stamp();
        r_.status->set(r_.status->get() | reg::STATUS_DONE);
        finish_irq();
        return true;
    default: return run_block(j, word, built, local, rec);
    }
}

bool ControlUnit::run_block(const Job& j, std::uint32_t word, const bool built[], sc_core::sc_time& local,
                            CommandRecord& rec) {
    const auto b = std::find_if(blocks_.begin(), blocks_.end(),
                                [&](const BlockDispatch& d) { return d.opcode == command_opcode(word); });
    const int k = command_level(word);
    rec.command = b == blocks_.end() ? "UNKNOWN" : b->command;
    // Streamed, no RAM1 holds a level for a block to read.
    if (b == blocks_.end() || k >= j.levels || !built[k] || cfg_.schedule.streamed())
        return stop_frame(reg::ERR_BAD_COMMAND), false;
    BlockCommand c;
    c.op = BlockOp::Run;
    c.level = k;
    c.width = j.width;
    c.height = j.height;
    const BlockCommand r = send_command(*b->socket, c, local, command_payload_);
    if (r.bound_by) rec.bound_by = r.bound_by;
    if (r.error) return stop_frame(reg::ERR_BUS), false;
    return true;
}

}  // namespace orbvp
