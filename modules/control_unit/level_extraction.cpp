#include "modules/control_unit/level_extraction.hpp"

#include <algorithm>
#include <string_view>
#include <utility>

#include "modules/common/accelerator_block.hpp"
#include "modules/common/feature_record.hpp"
#include "modules/feature_detection/moments_kernel.hpp"
#include "modules/gaussian/gaussian_kernel.hpp"

namespace orbvp {
LevelExtraction::LevelExtraction(ControlUnit& cu, const ControlUnit::Job& job, int level, int& records,
                                 CommandRecord* resize_rec)
    : cu_(cu),
      job_(job),
      level_(level),
      next_(level + 1),
      records_(records),
      resize_rec_(resize_rec),
      size_(pyramid_sizes(job.width, job.height, next_ + 1, cu.cfg_.orb.pyramid_scale)[std::size_t(level)]),
      next_size_(pyramid_sizes(job.width, job.height, next_ + 1, cu.cfg_.orb.pyramid_scale)[std::size_t(next_)]),
      streaming_(cu.stream_.active && cu.stream_.level == level),
      whole_image_(cu.cfg_.descriptor.whole_image()),
      selecting_(!cu.cfg_.orb.selection.raster()),
      decoupled_(cu.cfg_.descriptor.decoupled()),
      fifo_(cu.cfg_.paths.ddr_stream()),
      input_cause_(fifo_        ? "ddr"
                   : level == 0 ? "camera"
                                : "resize"),
      orient_latency_(cu.period_ * double(cu.cfg_.orientation.latency_cycles)),
      row_first_(std::size_t(size_.height), 0),
      row_count_(std::size_t(size_.height), 0),
      row_ready_(std::size_t(size_.height)) {
    if (resize_rec_)
        taps_ = std::make_unique<BilinearResizer>(size_.width, size_.height, next_size_.width, next_size_.height,
                                                  cu.cfg_.orb.pyramid_rule, cu.cfg_.orb.pyramid_scale);
}

template <class Socket>
BlockCommand LevelExtraction::send(Socket& s, const BlockCommand& cmd, sc_core::sc_time& t) {
    sc_core::sc_time d = t > now() ? t - now() : sc_core::SC_ZERO_TIME;
    const BlockCommand r = send_command(s, cmd, d, cu_.command_payload_);
    t = now() + d;
    return r;
}

void LevelExtraction::begin_level(sc_core::sc_time& local) {
    BlockCommand begin;
    begin.op = BlockOp::BeginLevel;
    begin.level = level_;
    begin.width = size_.width;
    begin.height = size_.height;
    begin.threshold = job_.threshold;
    begin.capacity = job_.max_per_level;
    for (Initiator* s : {&cu_.feature_detection, &cu_.gaussian, &cu_.descriptor})
        send_command(*s, begin, local, cu_.command_payload_);
    if (selecting_) send_command(cu_.feature_selection, begin, local, cu_.command_payload_);
}

bool LevelExtraction::run(sc_core::sc_time& local, CommandRecord& rec) {
    begin_level(local);
    t_det_ = t_sync_ = t_dma_ = t_rsz_ = level_start_ = now() + local;
    if (decoupled_) t_eng_.assign(std::size_t(cu_.cfg_.descriptor.engines), t_sync_);
    if (resize_rec_) cu_.line_ready_[std::size_t(next_)].assign(std::size_t(next_size_.height), t_det_);
    t_wb_ = t_det_;
    if (resize_rec_ && fifo_) wb_done_.assign(std::size_t(next_size_.height), t_det_), rz_done_ = wb_done_;
    for (int y = 0; y < size_.height && ok_ && !cu_.abort_; ++y)
        if (!stream_line(y)) break;
    desc_start_ = t_sync_;
    if (decoupled_) finish_queue();
    if (selecting_ && ok_ && !cu_.abort_) select();
    if (whole_image_ && ok_ && !cu_.abort_) describe_level();
    if (ok_ && buffered_) ok_ = drain(t_sync_);
    advance_resize(size_.height);
    if (resize_rec_ && fifo_) write_back_upto(next_size_.height - 1);
    if (!ok_) cu_.stop_frame(reg::ERR_BUS);
    if (resize_rec_) record_resize();
    end_level(local);
    rec.bound_by = bound_by();
    return ok_;
}

bool LevelExtraction::stream_line(int y) {
    const bool ok = stream_step(y);
    // The resized lines whose start every on-chip timeline has passed go to DDR now: a DMA
    // transfer issued earlier would drag an approximately-timed run's timelines up to it.
    if (resize_rec_ && fifo_) write_back_passed(std::min(t_det_, t_sync_));
    return ok;
}

bool LevelExtraction::stream_step(int y) {
    if (streaming_ && !cu_.load_lines(y)) return ok_ = false;
    std::uint64_t full = 0, late = 0;
    const char* cause = wait_for_line(y, t_det_, full, late);
    det_wait_input_ += late;
    det_wait_full_ += full;
    BlockCommand row;
    row.op = BlockOp::DetectRow;
    row.row = y;
    if (fifo_) row.held = {{{cause, late}, {"stream_buffer", full}, {}}};
    const sc_core::sc_time row_start = t_det_;
    const BlockCommand r = send(cu_.feature_detection, row, t_det_);
    if (fifo_) release(det_free_, y, t_det_);
    if (r.bound_by && std::string_view(r.bound_by) != "detection") ++det_memory_rows_;
    const int centre = y - kPatchRadius;
    if (centre >= 0) {
        row_first_[std::size_t(centre)] = next_index_;
        row_count_[std::size_t(centre)] = r.produced;
        row_ready_[std::size_t(centre)] = row_start + cu_.period_ * double(r.ready_cycles);
        next_index_ += r.produced;
        dropped_ += r.dropped;
    }
    if (streaming_ && !cu_.load_lines(y + kGaussianRadius)) return ok_ = false;
    full = late = 0;
    cause = wait_for_line(y + kGaussianRadius, t_sync_, full, late);  // LB2 takes lines up to y + 3
    wait_input_ += late;
    wait_full_ += full;
    cu_.input_wait_cycles_ += late + full;
    advance_resize(y + 1);
    row.op = BlockOp::ShiftRow;  // LB2 -> Gaussian -> LB3 (LB3's centre is now `described`) or the RAM
    row.held = {{{hold_cause(), shift_hold_}, {"detection", shift_det_}, {"output_buffer", shift_out_}}};
    if (fifo_) {
        row.held[3] = {cause, late};
        row.held[4] = {"stream_buffer", full};
    }
    shift_hold_ = shift_det_ = shift_out_ = 0;
    const BlockCommand g = send(cu_.gaussian, row, t_sync_);
    ok_ = !g.error;
    if (fifo_) release(gauss_free_, std::min(y + kGaussianRadius, size_.height - 1), t_sync_);
    if (g.bound_by && std::string_view(g.bound_by) != "gaussian") ++gauss_memory_rows_;
    const int described = y - cu_.cfg_.lb3_half;  // detection finished this row already
    if (whole_image_ || described < 0 || row_count_[std::size_t(described)] == 0) return true;
    if (decoupled_) {
        enqueue_row(described);
        return true;
    }
    wait_for_orientation(row_ready_[std::size_t(described)]);
    const sc_core::sc_time hold_start = t_sync_;
    hold(true, hold_start);
    const std::uint64_t row_out_wait = describe_row(described);
    hold(false, hold_start);
    const std::uint64_t held = cycles_of(t_sync_ - hold_start);
    hold_desc_ += held - row_out_wait;
    wait_out_ += row_out_wait;
    shift_hold_ += held - row_out_wait;
    shift_out_ += row_out_wait;
    cu_.hold_cycles_ += held;
    return true;
}

void LevelExtraction::wait_for_orientation(const sc_core::sc_time& row_ready) {
    // The sin/cos of everything detected so far, or beyond that, of the row's features an
    // iterative orientation unit has not yet done.
    const sc_core::sc_time detected = t_det_ + orient_latency_, ready = std::max(detected, row_ready);
    if (ready <= t_sync_) return;
    if (ready > detected) wait_orient_ += cycles_of(ready - std::max(detected, t_sync_));
    const std::uint64_t w = cycles_of(ready - t_sync_);
    wait_det_ += w;
    shift_det_ += w;
    desc_det_ += w;
    cu_.detection_wait_cycles_ += w;
    t_sync_ = ready;
}

void LevelExtraction::hold(bool on, const sc_core::sc_time& hold_start) {
    const sc_core::sc_time at = on ? hold_start : t_sync_, d = at > now() ? at - now() : sc_core::SC_ZERO_TIME;
    if (!cu_.lb2.hold(on, d) || !cu_.lb3.hold(on, d)) ok_ = false;
}

std::uint64_t LevelExtraction::describe_row(int r) {
    return describe_range(row_first_[std::size_t(r)], row_first_[std::size_t(r)] + row_count_[std::size_t(r)]);
}

std::uint64_t LevelExtraction::describe_range(int first, int end) {
    std::uint64_t out_wait = 0;
    for (int i = first; i < end && ok_;) {
        const int batch = std::min(cu_.cfg_.descriptor.engines, end - i);
        if (buffered_ + batch > cu_.cfg_.output_buffer_records && buffered_ > 0) {
            // The Output Buffer is full: the DMA must take it before the next records.
            if (t_dma_ > t_sync_) {
                const std::uint64_t w = cycles_of(t_dma_ - t_sync_);
                out_wait += w;
                desc_out_ += w;
                t_sync_ = t_dma_;
            }
            ok_ = drain(t_sync_);
        }
        sc_core::sc_time batch_end = t_sync_;
        for (int e = 0; e < batch && ok_; ++e, ++i) {
            if (records_ >= job_.out_capacity) {
                ++dropped_;
                continue;
            }
            const BlockCommand d = describe_command(i);
            sc_core::sc_time t = t_sync_;
            const BlockCommand res = send(cu_.descriptor, d, t);
            ok_ = !res.error;
            // Bound by loading its patch (whole_image), not by the tests.
            if (res.bound_by && std::string_view(res.bound_by) != "descriptor") ++desc_memory_features_;
            batch_end = std::max(batch_end, t);
            ++buffered_;
            ++records_;
            ++level_records_;
        }
        t_sync_ = batch_end;
    }
    return out_wait;
}

BlockCommand LevelExtraction::describe_command(int i) {
    BlockCommand d;
    d.op = BlockOp::Describe;
    d.index = i;
    d.count = buffered_;
    d.held = {{{"detection", desc_det_}, {"output_buffer", desc_out_}, {}}};
    desc_det_ = desc_out_ = 0;
    return d;
}

void LevelExtraction::enqueue_row(int r) {
    const sc_core::sc_time oriented = row_ready_[std::size_t(r)];  // the row's sin/cos in RAM2
    const int first = row_first_[std::size_t(r)], end = first + row_count_[std::size_t(r)];
    const int depth = cu_.cfg_.descriptor.queue_depth;
    for (int i = first; i < end && ok_; ++i) {
        queued_.erase(queued_.begin(), queued_.upper_bound(t_sync_));  // slots the engines freed
        if (int(queued_.size()) >= depth) {                            // full: the stream waits for the first slot
            const sc_core::sc_time hold_start = t_sync_;
            hold(true, hold_start);
            t_sync_ = *queued_.begin();
            hold(false, hold_start);
            const std::uint64_t w = cycles_of(t_sync_ - hold_start);
            queue_wait_ += w;
            shift_hold_ += w;
            cu_.hold_cycles_ += w;
            queued_.erase(queued_.begin());
        }
        if (records_ >= job_.out_capacity) {
            ++dropped_;
            continue;
        }
        auto engine = std::min_element(t_eng_.begin(), t_eng_.end());
        const sc_core::sc_time free = std::max(*engine, t_sync_);
        sc_core::sc_time t = std::max(free, oriented);
        desc_det_ += cycles_of(t - free);
        if (buffered_ + 1 > cu_.cfg_.output_buffer_records) {
            // The Output Buffer is full: once its records are written the DMA takes them.
            const sc_core::sc_time ready = std::max({t, t_dma_, t_written_});
            desc_out_ += cycles_of(ready - t);
            t = ready;
            ok_ = drain(t);
        }
        const BlockCommand res = send(cu_.descriptor, describe_command(i), t);
        ok_ = ok_ && !res.error;
        *engine = t;
        t_written_ = std::max(t_written_, t);
        queued_.insert(t);
        ++buffered_;
        ++records_;
        ++level_records_;
    }
}

void LevelExtraction::finish_queue() {
    const sc_core::sc_time done = *std::max_element(t_eng_.begin(), t_eng_.end());
    if (done <= t_sync_) return;
    engine_tail_ = cycles_of(done - t_sync_);
    t_sync_ = done;
}

sc_core::sc_time LevelExtraction::all_oriented() const {
    sc_core::sc_time last = t_det_ + orient_latency_;
    for (const sc_core::sc_time& r : row_ready_) last = std::max(last, r);
    return last;
}

void LevelExtraction::select() {
    t_sel_ = all_oriented();
    BlockCommand sel;
    sel.op = BlockOp::SelectFeatures;
    sel.count = next_index_;
    const BlockCommand r = send(cu_.feature_selection, sel, t_sel_);
    ok_ = !r.error;
    selected_ = r.produced;
    dropped_ += r.dropped;
}

void LevelExtraction::describe_level() {
    // The descriptors start once the whole level is smoothed into the RAM and the last sin/cos
    // is in RAM2 (and selected); the stream was never held.
    const sc_core::sc_time detected = t_det_ + orient_latency_, ready = all_oriented();
    if (ready > detected && ready > t_sync_) wait_orient_ += cycles_of(ready - std::max(t_sync_, detected));
    const sc_core::sc_time oriented = std::max(t_sync_, ready);
    desc_start_ = selecting_ ? std::max(oriented, t_sel_) : oriented;
    wait_det_ += cycles_of(oriented - t_sync_);
    wait_sel_ += cycles_of(desc_start_ - oriented);
    t_sync_ = desc_start_;
    if (selecting_) {
        wait_out_ += describe_range(0, selected_);
        return;
    }
    for (int r = 0; r < size_.height && ok_; ++r)
        if (row_count_[std::size_t(r)]) wait_out_ += describe_row(r);
}

bool LevelExtraction::drain(sc_core::sc_time at) {
    BlockCommand st;
    st.op = BlockOp::StoreFeatures;
    st.count = buffered_;
    st.address = job_.out_addr + std::uint64_t(records_ - buffered_) * kFeatureRecordBytes;
    t_dma_ = std::max(t_dma_, at);
    buffered_ = 0;
    const BlockCommand r = send(cu_.dma, st, t_dma_);
    if (r.bound_by) dma_bound_ = r.bound_by;
    return !r.error;
}

const char* LevelExtraction::wait_for_line(int line, sc_core::sc_time& t, std::uint64_t& full, std::uint64_t& late) {
    const sc_core::sc_time at = line_at(line);
    if (at <= t || !fifo_) {
        if (at > t) late = cycles_of(at - t), t = at;
        return input_cause_;
    }
    const std::size_t l = std::size_t(std::min(line, size_.height - 1));
    const sc_core::sc_time freed = std::min(cu_.stream_.slot_free[l], at);
    if (freed > t) full = cycles_of(freed - t);
    late = cycles_of(at - std::max(t, freed));
    t = at;
    const char* cause = cu_.stream_.late_cause[l];
    const std::string_view c(cause);
    (c == "bus" ? late_bus_ : c == "ddr" ? late_ddr_ : late_port_) += late;
    return cause;
}

const char* LevelExtraction::input_cause() const {
    if (!fifo_) return input_cause_;
    return late_port_ > std::max(late_ddr_, late_bus_) ? "input_buffer" : late_bus_ > late_ddr_ ? "bus" : "ddr";
}

void LevelExtraction::release(int& from, int to, const sc_core::sc_time& t) {
    for (; from <= to; ++from) cu_.release_line(from, t);
}

void LevelExtraction::write_back_upto(int row) {
    for (; wb_next_ <= row && wb_next_ < rz_row_ && ok_; ++wb_next_) write_back(wb_next_);
}

void LevelExtraction::write_back_passed(const sc_core::sc_time& frontier) {
    while (wb_next_ < rz_row_ && rz_done_[std::size_t(wb_next_)] <= frontier && ok_) write_back(wb_next_++);
}

void LevelExtraction::write_back(int row) {
    BlockCommand wb;
    wb.op = BlockOp::WriteBack;
    wb.level = next_;
    wb.row = row;
    wb.width = next_size_.width;
    wb.address = cu_.level_base_ + cu_.cfg_.level_store_offset(next_) + std::uint64_t(row) * next_size_.width;
    t_wb_ = std::max(t_wb_, rz_done_[std::size_t(row)]);
    const BlockCommand r = send(cu_.dma, wb, t_wb_);
    ok_ = ok_ && !r.error;
    wb_done_[std::size_t(row)] = t_wb_;
    cu_.line_ready_[std::size_t(next_)][std::size_t(row)] = t_wb_;
}

sc_core::sc_time LevelExtraction::line_at(int line) const {
    const std::vector<sc_core::sc_time>& arrivals = cu_.line_ready_[std::size_t(level_)];
    return arrivals.empty() ? sc_core::SC_ZERO_TIME : arrivals[std::size_t(std::min(line, size_.height - 1))];
}

void LevelExtraction::advance_resize(int progress_rows) {
    while (resize_rec_ && ok_ && rz_row_ < next_size_.height &&
           std::int64_t(rz_row_) * size_.height <= std::int64_t(progress_rows) * next_size_.height) {
        const ResizeTap& tap = taps_->row_tap(rz_row_);
        const int src = std::max(tap.index0, tap.index1);
        if (streaming_ && src >= cu_.stream_.loaded) break;  // not in RAM1 yet
        t_rsz_ = std::max(t_rsz_, line_at(src));
        std::uint64_t wb_wait = 0;
        const int W = cu_.cfg_.paths.stream_writeback_lines;
        if (fifo_ && rz_row_ >= W) write_back_upto(rz_row_ - W);
        if (fifo_ && rz_row_ >= W && wb_done_[std::size_t(rz_row_ - W)] > t_rsz_) {  // its write-back slot
            wb_wait = cycles_of(wb_done_[std::size_t(rz_row_ - W)] - t_rsz_);
            t_rsz_ = wb_done_[std::size_t(rz_row_ - W)];
        }
        wait_wb_ += wb_wait;
        BlockCommand rc;
        rc.op = BlockOp::ResizeLevel;
        rc.level = next_;
        rc.width = job_.width;
        rc.height = job_.height;
        rc.row = rz_row_;
        rc.count = 1;
        if (fifo_) rc.held[0] = {"writeback_buffer", wb_wait};
        const BlockCommand r = send(cu_.resize, rc, t_rsz_);
        ok_ = !r.error;
        rz_work_ += r.cycles;
        if (r.bound_by && std::string_view(r.bound_by) == cu_.cfg_.level_memory()) ++rz_ram1_rows_;
        if (fifo_) {
            release(rz_free_, src, t_rsz_);
            rz_done_[std::size_t(rz_row_)] = t_rsz_;
        } else {
            cu_.line_ready_[std::size_t(next_)][std::size_t(rz_row_)] = t_rsz_;
        }
        ++rz_row_;
    }
}

void LevelExtraction::record_resize() {
    resize_rec_->command = "RESIZE";
    resize_rec_->level = next_;
    resize_rec_->start_cycle = cycles_of(level_start_ - cu_.frame_start_);
    // ddr_stream: the level is built when its last line is in DDR.
    const sc_core::sc_time end = std::max(t_rsz_, t_wb_);
    resize_rec_->end_cycle = cycles_of(end - cu_.frame_start_);
    const std::uint64_t span = cycles_of(end - level_start_);
    resize_rec_->bound_by = 2 * wait_wb_ > span || 2 * cycles_of(end - t_rsz_) > span ? "ddr"
                            : 2 * rz_work_ < span                   ? (fifo_ ? "stream" : input_cause_)
                            : 2 * rz_ram1_rows_ > next_size_.height ? cu_.cfg_.level_memory()
                                                                    : "resize";
    cu_.busy_until_ = std::max(cu_.busy_until_, end);
}

void LevelExtraction::end_level(sc_core::sc_time& local) {
    BlockCommand done;
    done.op = BlockOp::EndLevel;
    done.held = {{{hold_cause(), shift_hold_}, {"detection", shift_det_}, {"output_buffer", shift_out_}}};
    send(cu_.gaussian, done, t_sync_);
    done.held = {{{"detection", desc_det_}, {"output_buffer", desc_out_}, {}}};
    send(cu_.descriptor, done, t_sync_);
    // Counted up, not set: a command list that extracts a level twice writes its records twice,
    // and FEATURES_TOTAL must stay the sum of FEATURES_Lk.
    Register& features = *cu_.r_.features[level_];
    Register& dropped = *cu_.r_.dropped[level_];
    features.set(features.get() + std::uint32_t(level_records_));
    dropped.set(dropped.get() + std::uint32_t(dropped_));
    const sc_core::sc_time end = std::max({t_det_, t_sync_, t_dma_});
    local = end > now() ? end - now() : sc_core::SC_ZERO_TIME;
}

const char* LevelExtraction::bound_by() const {
    // Detection's timeline is one stream; the synchronized stages' timeline is the Gaussian
    // stream plus the holds (descriptor, waits on detection and on the Output Buffer); a final
    // drain adds the DMA.
    const bool sync_critical = t_sync_ > t_det_;
    const sc_core::sc_time stream_end = sync_critical ? t_sync_ : t_det_;
    const std::uint64_t desc_phase = whole_image_ ? cycles_of(t_sync_ - desc_start_) : 0;  // includes its waits
    const std::uint64_t tail = t_dma_ > stream_end ? cycles_of(t_dma_ - stream_end) : 0;
    std::vector<std::pair<std::uint64_t, const char*>> parts = {{tail, dma_bound_}};
    const std::uint64_t span = cycles_of(stream_end - level_start_);
    if (sync_critical) {
        // whole_image: the stream, then the descriptor pass (its Output Buffer waits inside it).
        const std::uint64_t waits = desc_phase + wait_input_ + wait_full_ +
                                    (whole_image_ ? wait_det_ + wait_sel_ : hold_desc_ + wait_out_ + wait_det_) +
                                    queue_wait_ + engine_tail_;
        parts.push_back({span > waits ? span - waits : 0,
                         2 * gauss_memory_rows_ > size_.height ? cu_.cfg_.level_memory() : "gaussian"});
        parts.push_back({wait_input_, input_cause()});
        if (fifo_) parts.push_back({wait_full_, "stream_buffer"});
        parts.push_back({desc_phase > wait_out_ ? desc_phase - wait_out_ : 0,
                         2 * desc_memory_features_ > level_records_ ? "image_ram" : "descriptor"});
        parts.push_back({hold_desc_, "descriptor_hold"});
        parts.push_back({wait_out_, "output_buffer"});
        parts.push_back({wait_det_ - wait_orient_, "detection"});
        parts.push_back({wait_orient_, "orientation"});
        if (selecting_) parts.push_back({wait_sel_, "feature_selection"});
        if (decoupled_) {
            parts.push_back({queue_wait_, "descriptor_queue"});
            parts.push_back({engine_tail_, "descriptor"});
        }
    } else {
        const std::uint64_t det_waits = det_wait_input_ + det_wait_full_;
        parts.push_back({span > det_waits ? span - det_waits : 0,
                         2 * det_memory_rows_ > size_.height ? cu_.cfg_.level_memory() : "detection"});
        parts.push_back({det_wait_input_, input_cause()});
        if (fifo_) parts.push_back({det_wait_full_, "stream_buffer"});
    }
    return std::max_element(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first < b.first; })
        ->second;
}

}  // namespace orbvp
