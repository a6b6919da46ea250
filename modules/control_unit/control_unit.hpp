// Control Unit (SystemC): owns the register bank, checks a START against the programmed
// buffers, then executes the command list from the Instruction Memory, driving every block
// through its cmd socket. It synchronizes the two stages of shifting line buffers: it shifts
// them one line per step and holds them while the descriptor module works on each feature of
// the row at LB3's centre (HOLD of LB2 and LB3, Fig. 4), or, with descriptor.buffering =
// whole_image, lets the stream run and describes the level after it. Three local timelines
// (detection, the synchronized stages, DMA) give the pipeline's overlap; the thread syncs with
// SystemC time after every command.
// With input.path=camera_stream LOAD_FRAME only arms the DMA: EXTRACT 0 has it take each camera
// line as its rows need it. With schedule.levels=overlapped EXTRACT k drives RESIZE k+1 (the
// next command) a line at a time beside it, and EXTRACT k+1 waits only for the lines it reads.
// With input.path=ddr_stream (schedule.levels=streamed) there is no RAM1: LOAD_FRAME only arms,
// EXTRACT k has the DMA stream level k's lines from DDR into the Input Buffer's line FIFO as
// its rows need them (each line once its slot's last reader has taken the line before), and
// RESIZE k+1 beside it writes each line back to DDR through the DMA, for EXTRACT k+1's stream.
#pragma once
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>
#include <systemc>
#include <tlm_utils/simple_initiator_socket.h>
#include <tlm_utils/simple_target_socket.h>

#include "modules/accelerator/accel_config.hpp"
#include "modules/accelerator/block_registry.hpp"
#include "modules/common/block_command.hpp"
#include "modules/control_unit/command_timeline.hpp"
#include "modules/control_unit/register_map.hpp"
#include "modules/line_buffer/line_buffer_port.hpp"
#include "tlm/irq_line.hpp"
#include "tlm/register_bank.hpp"

namespace orbvp {

class ControlUnit : public sc_core::sc_module {
public:
    using Initiator = tlm_utils::simple_initiator_socket<ControlUnit>;
    tlm_utils::simple_target_socket<ControlUnit> regs;  // the bus side of the register bank
    Initiator imem, dma, resize, feature_detection, gaussian, descriptor;
    // Bound only when features.selection is not raster.
    tlm_utils::simple_initiator_socket_optional<ControlUnit> feature_selection;
    LineBufferPort lb2, lb3;  // the synchronized stages' HOLD (LB3 absent with descriptor.buffering = whole_image)

    // ddr_base/ddr_size: where frames and outputs may be (checked at START); blocks: the
    // registered blocks, each given a cmd socket of its name for its opcode.
    ControlUnit(sc_core::sc_module_name name, const AccelConfig& cfg, IrqLine& irq, std::uint64_t ddr_base,
                std::uint64_t ddr_size, const std::vector<BlockRegistration>& blocks = {});
    SC_HAS_PROCESS(ControlUnit);

    // Called with true when a frame starts and false when it ends (the accelerator locks its
    // Instruction Memory against bus writes meanwhile; fault injection arms on a frame's start).
    void on_busy_change(std::function<void(bool)> f) { busy_hooks_.push_back(std::move(f)); }
    // Called after each command with the simulated time span it took (for the power trace).
    void on_command(std::function<void(const sc_core::sc_time&, const sc_core::sc_time&)> f) {
        command_hook_ = std::move(f);
    }
    // Where a frame may be instead of DDR (the camera's stream windows with input.path =
    // camera_stream); checked at START.
    void set_frame_window(std::uint64_t base, std::uint64_t size) { frame_base_ = base, frame_size_ = size; }
    // input.path = ddr_stream: the DDR region levels 1.. of a frame go to (level k at
    // level_store_offset(k)); outputs may not overlap it (checked at START).
    void set_level_store(std::uint64_t base, std::uint64_t size) { level_base_ = base, level_size_ = size; }
    // The cmd socket of the registered block with opcode `op` (the accelerator binds it).
    Initiator& block_socket(Opcode op);
    RegisterBank& bank() { return bank_; }
    const RegisterBank& bank() const { return bank_; }
    bool busy() const { return busy_; }
    // The running START continues the frame of the START before it (CTRL.CONTINUE).
    bool continuing() const { return continuing_; }
    const bool& busy_ref() const { return busy_; }  // for sc_trace
    std::uint64_t frames_done() const { return frames_; }
    // START to BUSY clear, summed over the frames that finished (their timelines' cycles).
    std::uint64_t busy_cycles() const;
    std::uint64_t commands_executed() const { return commands_; }
    // Shifting-buffer hold cycles of the frames so far (descriptor stalls, waits on detection).
    std::uint64_t hold_cycles() const { return hold_cycles_; }
    std::uint64_t detection_wait_cycles() const { return detection_wait_cycles_; }
    // Cycles the synchronized stages waited for a line still on its way (a camera line with
    // input.path=camera_stream, a line the overlapped resize had not written yet).
    std::uint64_t input_wait_cycles() const { return input_wait_cycles_; }
    // One timeline per frame run, in order: its commands.
    const std::vector<FrameTimeline>& timelines() const { return timelines_; }

private:
    friend class LevelExtraction;  // EXTRACT: drives the blocks and keeps the frame's counters
    struct Job {
        std::uint64_t frame_addr, out_addr;
        int width, height, stride, out_capacity, threshold, levels, max_per_level;
    };

    void declare_registers();
    void on_ctrl_write(std::uint32_t value);
    void on_status_write();
    std::uint32_t validate(const Job& j) const;  // reg::ErrorCode
    void begin_run();                            // BUSY, the thread told to run the command list
    std::uint32_t first_command();               // word 0 of the Instruction Memory (a debug read)
    void record_error(std::uint32_t code);       // ERROR_CODE and STATUS.ERROR
    void fail(std::uint32_t code);               // a START refused: ERROR and the interrupt at once
    void stop_frame(std::uint32_t code);         // a running frame fails: ERROR now, the interrupt when it has stopped
    void finish_irq();
    void run();  // the SC_THREAD: run_frames() under ProcessGuard
    void run_frames();
    // resize_rec: with schedule.levels=overlapped, EXTRACT k also runs RESIZE k+1 and records it there.
    bool execute(const Job& j, std::uint32_t word, bool built[], int& records, sc_core::sc_time& local,
                 CommandRecord& rec, CommandRecord* resize_rec = nullptr);
    // A registered block's command on level k (or an unknown opcode).
    bool run_block(const Job& j, std::uint32_t word, const bool built[], sc_core::sc_time& local, CommandRecord& rec);
    // camera_stream, ddr_stream: the DMA takes the stream's lines up to `upto` (its own timeline).
    bool load_lines(int upto);
    // ddr_stream: level k's stream from DDR (level 0: the frame); `readers` of each line
    // (detection, the Gaussian stage, and the resize when it runs beside).
    void arm_level_stream(const Job& j, int k, int readers, const sc_core::sc_time& at);
    // ddr_stream: a reader has taken `line` of the stream at `t`; its slot is free once all have.
    void release_line(int line, const sc_core::sc_time& t);
    std::uint64_t cycles_of(const sc_core::sc_time& t) const;
    void b_transport(tlm::tlm_generic_payload& gp, sc_core::sc_time& delay);
    unsigned transport_dbg(tlm::tlm_generic_payload& gp);

    const AccelConfig& cfg_;
    IrqLine& irq_;
    std::uint64_t ddr_base_, ddr_size_;
    std::uint64_t frame_base_ = 0, frame_size_ = 0;  // 0: frames are in DDR
    std::uint64_t level_base_ = 0, level_size_ = 0;  // ddr_stream's level store
    sc_core::sc_time period_;
    RegisterBank bank_;
    // The registers the Control Unit itself reads and writes, kept when declared: the model side
    // reaches them directly, not by an offset search.
    struct Registers {
        Register *ctrl, *status, *error_code, *frame_addr, *frame_width, *frame_height, *frame_stride, *out_addr,
            *out_capacity, *fast_threshold, *levels, *max_per_level, *features_total, *dropped_total, *frame_cycles_lo,
            *frame_cycles_hi;
        Register* features[reg::kMaxLevelRegisters];
        Register* dropped[reg::kMaxLevelRegisters];
    } r_{};
    struct BlockDispatch {
        Opcode opcode;
        std::string command;
        std::unique_ptr<Initiator> socket;
    };
    std::vector<BlockDispatch> blocks_;
    tlm::tlm_generic_payload command_payload_;  // for every block command (one thread sends them)
    sc_core::sc_event start_;
    Job job_{};
    void set_busy(bool b) {
        busy_ = b;
        for (const auto& hook : busy_hooks_) hook(b);
    }
    std::vector<std::function<void(bool)>> busy_hooks_;
    std::function<void(const sc_core::sc_time&, const sc_core::sc_time&)> command_hook_;
    bool busy_ = false, abort_ = false, frame_error_ = false;
    // continuing_: this START has CONTINUE; frame_open_: the last frame ended well, so one may.
    bool continuing_ = false, frame_open_ = false;
    bool built_[16] = {};  // the frame's levels in RAM1
    int records_ = 0;      // the frame's records written
    std::vector<FrameTimeline> timelines_;
    sc_core::sc_time frame_start_;
    // When each line of each level is in RAM1; empty: all of it once the level is built.
    std::vector<std::vector<sc_core::sc_time>> line_ready_;
    struct Stream {  // the level being taken from the camera (camera_stream) or DDR (ddr_stream)
        bool active = false;
        int level = 0;
        std::uint64_t address = 0;
        int stride = 0, width = 0, height = 0;
        int loaded = 0;          // lines in RAM1 (or that entered the Input Buffer)
        sc_core::sc_time t;      // the DMA's input timeline
        std::size_t record = 0;  // camera_stream: LOAD_FRAME's place in the frame's timeline
        const char* bound_by = "camera";
        // ddr_stream: when each line is in DDR (written back; empty for the frame), when its
        // slot was free (its read could start), how many readers it has and have taken it,
        // and when the last did.
        std::vector<sc_core::sc_time> in_ddr, slot_free, released;
        std::vector<int> taken;
        std::vector<const char*> late_cause;  // what set each line's arrival: ddr, bus or input_buffer
        int readers = 0;
    } stream_;
    sc_core::sc_time busy_until_;  // the side timelines (stream, overlapped resize) end here
    std::uint64_t frames_ = 0, commands_ = 0, hold_cycles_ = 0, detection_wait_cycles_ = 0, input_wait_cycles_ = 0;
};

}  // namespace orbvp
