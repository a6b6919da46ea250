// What the Control Unit tells a block to do, carried as a TLM extension on a generic payload
// sent to the block's `cmd` socket. The block does the work, fills the result fields and adds
// the cycles it was busy to the annotated delay.
#pragma once
#include <array>
#include <cstdint>
#include <tlm>

namespace orbvp {

enum class BlockOp : std::uint8_t {
    LoadFrame,       // DMA: frame lines DDR -> Input Buffer -> RAM1 level 0 (ddr_stream: level `level`'s lines)
    ResizeLevel,     // resize: RAM1 level k-1 -> RAM1 level k
    BeginLevel,      // a block prepares for level k (clears its line buffers)
    DetectRow,       // LB1 shifts one line in; FAST + NMS + moments of row `row` -> RAM3, orientation -> RAM2
    Orient,          // orientation: RAM3 entry `index` -> sin/cos -> RAM2 entry `index`
    ShiftRow,        // LB2 shifts a line in, the Gaussian filters it, LB3 shifts the result in
    Describe,        // descriptor of feature `index` from LB3/RB3 -> Output Buffer
    StoreFeatures,   // DMA: `count` records from the Output Buffer -> DDR
    EndLevel,        // the level is done; carries the last holds (no work)
    Run,             // a registered block's command: its work on level `level` (modules/accelerator/block_registry.hpp)
    SelectFeatures,  // feature selection: of RAM3's `count` entries keep the selected first (and their RAM2)
    WriteBack,       // DMA (input.path=ddr_stream): resized line `row` of `level` from the write-back buffer -> DDR
};

struct BlockCommand : tlm::tlm_extension<BlockCommand> {
    BlockOp op = BlockOp::BeginLevel;
    int level = 0;
    int row = 0;
    int index = 0;
    int count = 0;
    std::uint64_t address = 0;              // DDR address (LoadFrame, StoreFeatures)
    int width = 0, height = 0, stride = 0;  // geometry of the frame or level
    int threshold = 0;                      // FAST threshold (BeginLevel)
    int capacity = 0;                       // RAM3 features per level (BeginLevel)
    // Results
    int produced = 0;                // features written to RAM3 (DetectRow), records (Describe/Store)
    int dropped = 0;                 // features beyond capacity (DetectRow)
    bool error = false;              // the block could not do it (bus error, bad address)
    std::uint64_t cycles = 0;        // cycles the block was busy (also added to the delay)
    const char* bound_by = nullptr;  // the block or resource that set the command's end
    // Orient: cycles from the command's start until its sin/cos is in RAM2; DetectRow: until the
    // last of its row's is (0: the row has no feature).
    std::uint64_t ready_cycles = 0;
    // Cycles the Control Unit held the block since its previous command, by cause: its stalls.
    struct Held {
        const char* cause = nullptr;
        std::uint64_t cycles = 0;
    };
    std::array<Held, 5> held{};

    tlm_extension_base* clone() const override { return new BlockCommand(*this); }
    void copy_from(const tlm_extension_base& other) override { *this = static_cast<const BlockCommand&>(other); }
};

}  // namespace orbvp
