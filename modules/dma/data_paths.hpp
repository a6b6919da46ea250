// Where the DMA takes the frame from and where it sends the results (`input.path`,
// `output.path`). ddr/ddr: the camera writes the frame to DDR, LOAD_FRAME reads it back, the
// records go to DDR. camera_stream: the DMA takes the camera's lines into the Input Buffer as
// they arrive, so extraction starts on the first lines. ddr_stream (with schedule.levels =
// streamed): no RAM1; each level's lines stream from DDR into the Input Buffer, a line FIFO of
// `stream.buffer_lines`, and the resized level goes back to DDR through a write-back buffer of
// `stream.writeback_lines`. l2: the records go through the ACP-like port into the ARM's L2
// cache, where the driver reads them.
#pragma once
#include "tlm/config/param_table.hpp"

namespace orbvp {

enum class InputPath { Ddr, CameraStream, DdrStream };
enum class OutputPath { Ddr, L2 };

struct DataPaths {
    InputPath input_path;
    OutputPath output_path;
    int stream_buffer_lines;     // ddr_stream: the Input Buffer's lines
    int stream_writeback_lines;  // ddr_stream: the write-back buffer's lines

    DataPaths() { params().set_defaults(*this); }
    static const ParamTable<DataPaths>& params();
    bool camera_stream() const { return input_path == InputPath::CameraStream; }
    bool ddr_stream() const { return input_path == InputPath::DdrStream; }
    bool output_l2() const { return output_path == OutputPath::L2; }
    // ddr_stream: where resized line `row` waits in the write-back buffer (slots of max_width).
    std::uint64_t writeback_address(int row, int max_width) const {
        return std::uint64_t(row % stream_writeback_lines) * std::uint64_t(max_width);
    }
    // ddr_stream: the fewest Input Buffer lines the stream's order needs: at level line y
    // detection takes line y while the Gaussian stage takes line y + 3 (its 7-line window).
    static constexpr int kMinStreamLines = 4;
};

}  // namespace orbvp
