// EXTRACT k of the Control Unit: one pyramid level through the two stages of shifting line
// buffers. Detection (LB1) runs a line at a time on its own timeline; the synchronized stages
// (LB2 -> Gaussian -> LB3) follow, held while the descriptor works on the features of the row
// at LB3's centre, or (descriptor.buffering = whole_image) describe the level after it; the DMA
// drains the Output Buffer on a third timeline. With schedule.levels=overlapped it also drives
// RESIZE k+1 a line at a time beside it. With input.path=ddr_stream every level is such a
// stream from DDR: each reader hands its lines back (the Input Buffer's slots), and each resized
// line goes to DDR through the write-back buffer and the DMA. Constructed for one level, run once.
#pragma once
#include <cstdint>
#include <memory>
#include <set>
#include <vector>
#include <systemc>

#include "modules/control_unit/control_unit.hpp"
#include "modules/resize/resize_kernel.hpp"

namespace orbvp {

class LevelExtraction {
public:
    // records: the frame's records so far (counted up); resize_rec: where the overlapped RESIZE
    // of the next level is recorded, null when it is not overlapped.
    LevelExtraction(ControlUnit& cu, const ControlUnit::Job& job, int level, int& records, CommandRecord* resize_rec);

    // Runs the level from `local` on and leaves `local` at its end; false if a command failed
    // (the frame is stopped).
    bool run(sc_core::sc_time& local, CommandRecord& rec);

private:
    using Initiator = ControlUnit::Initiator;

    // The timelines are kept as absolute times: an approximately-timed bus may move SystemC
    // time on inside a DMA transfer, which would shift offsets taken before it.
    static sc_core::sc_time now() { return sc_core::sc_time_stamp(); }
    template <class Socket>
    BlockCommand send(Socket& s, const BlockCommand& cmd, sc_core::sc_time& t);
    std::uint64_t cycles_of(const sc_core::sc_time& t) const { return cu_.cycles_of(t); }
    void begin_level(sc_core::sc_time& local);
    // One line into LB1 and LB2 (and the row at LB3's centre described); false stops the level.
    bool stream_line(int y);
    bool stream_step(int y);
    void wait_for_orientation(const sc_core::sc_time& row_ready);  // the row's sin/cos before its descriptors
    void hold(bool on, const sc_core::sc_time& hold_start);        // LB2 and LB3
    // The features of row `r`, `engines` at a time, from t_sync on (the Output Buffer drained
    // to DDR whenever full); returns the cycles waited for the Output Buffer.
    std::uint64_t describe_row(int r);
    std::uint64_t describe_range(int first, int end);  // RAM3 entries [first, end)
    // top_n, grid: once every sin/cos of the level is in RAM2, the selection keeps its features
    // first in RAM3 and RAM2.
    void select();
    // decoupled: the features of row `r` into the queue, each to the first free engine; the
    // stream waits only while the queue is full.
    void enqueue_row(int r);
    // The Describe command of feature i, carrying (and clearing) the holds since the last one.
    BlockCommand describe_command(int i);
    void finish_queue();  // decoupled: the level ends when the engines have emptied the queue
    // When the last sin/cos detected so far is in RAM2 (an iterative orientation unit may lag).
    sc_core::sc_time all_oriented() const;
    void describe_level();            // whole_image: every row (or the selected features) once the level is smoothed
    bool drain(sc_core::sc_time at);  // the Output Buffer to DDR
    // When `line` of this level is in RAM1 (the camera's or the overlapped resize's lines) or,
    // ddr_stream, in the Input Buffer.
    sc_core::sc_time line_at(int line) const;
    // A wait from `t` for `line`, split into the part its slot was not free (the Input Buffer
    // full: a reader behind) and the part it was on its way (`late`); moves t to the line and
    // returns what made it late (ddr_stream: the DDR, the bus or the Input Buffer's write port).
    const char* wait_for_line(int line, sc_core::sc_time& t, std::uint64_t& full, std::uint64_t& late);
    const char* input_cause() const;  // of the waits for lines: the largest cause
    // ddr_stream: lines [from, to] handed back by a reader at t (from advances past them).
    void release(int& from, int to, const sc_core::sc_time& t);
    // ddr_stream: resized line `row` from the write-back buffer to DDR; the lines not yet
    // written up to `row`; those the resize finished by `frontier`.
    void write_back(int row);
    void write_back_upto(int row);
    void write_back_passed(const sc_core::sc_time& frontier);
    // Overlapped: RESIZE level+1's output lines up to detection's progress, each once the source
    // lines it interpolates are in RAM1.
    void advance_resize(int progress_rows);
    void record_resize();
    void end_level(sc_core::sc_time& local);
    // What the Gaussian stage's holds for the descriptor are called.
    const char* hold_cause() const { return decoupled_ ? "descriptor_queue" : "descriptor_hold"; }
    // The largest contributor to the level's critical path.
    const char* bound_by() const;

    ControlUnit& cu_;
    const ControlUnit::Job& job_;
    const int level_, next_;
    int& records_;
    CommandRecord* resize_rec_;
    const LevelSize size_, next_size_;
    const bool streaming_;  // level 0's lines still on their way from the camera
    const bool whole_image_;
    const bool selecting_;  // features.selection is top_n or grid
    const bool decoupled_;  // descriptor.buffering = decoupled
    const bool fifo_;       // input.path = ddr_stream: the level's lines pass through the Input Buffer
    const char* const input_cause_;
    const sc_core::sc_time orient_latency_;
    std::unique_ptr<BilinearResizer> taps_;  // overlapped only

    bool ok_ = true;
    sc_core::sc_time t_det_, t_sync_, t_dma_, t_rsz_, level_start_, desc_start_;
    std::vector<int> row_first_, row_count_;   // each row's features in RAM3
    std::vector<sc_core::sc_time> row_ready_;  // when the last of each row's sin/cos is in RAM2
    int next_index_ = 0, level_records_ = 0, dropped_ = 0, buffered_ = 0, selected_ = 0;
    sc_core::sc_time t_sel_;  // when the selection has finished
    // decoupled: each engine's timeline, the queued features' ends, when the last record
    // waiting in the Output Buffer is written
    std::vector<sc_core::sc_time> t_eng_;
    std::multiset<sc_core::sc_time> queued_;
    sc_core::sc_time t_written_;
    std::uint64_t queue_wait_ = 0, engine_tail_ = 0;
    // Commands bound by memory rather than by their block's work.
    int det_memory_rows_ = 0, gauss_memory_rows_ = 0, desc_memory_features_ = 0;
    const char* dma_bound_ = "ddr";
    // Hold cycles of the synchronized stages by cause, over the level and since the last shift
    // (given to the Gaussian stage and the descriptor as their stalls).
    std::uint64_t hold_desc_ = 0, wait_det_ = 0, wait_out_ = 0;
    std::uint64_t wait_orient_ = 0;  // of wait_det_, the part an iterative orientation unit added
    std::uint64_t shift_hold_ = 0, shift_det_ = 0, shift_out_ = 0, desc_det_ = 0, desc_out_ = 0;
    std::uint64_t wait_input_ = 0, det_wait_input_ = 0, wait_sel_ = 0;
    int rz_row_ = 0, rz_ram1_rows_ = 0;
    // ddr_stream: the next line each reader hands back, the DMA's write-back timeline and when
    // each resized line is in DDR, the waits for a free Input Buffer slot ("stream_buffer"),
    // for lines from DDR (the level's stream) and for a free write-back slot.
    int det_free_ = 0, gauss_free_ = 0, rz_free_ = 0;
    sc_core::sc_time t_wb_;
    std::vector<sc_core::sc_time> wb_done_, rz_done_;  // each resized line in DDR, out of the resize
    int wb_next_ = 0;                                  // the first resized line not yet written back
    std::uint64_t det_wait_full_ = 0, wait_full_ = 0, wait_wb_ = 0;
    std::uint64_t late_ddr_ = 0, late_bus_ = 0, late_port_ = 0;  // the lines' lateness by cause
    std::uint64_t rz_work_ = 0;  // cycles the resize worked; the rest of its span it waited for lines
};

}  // namespace orbvp
