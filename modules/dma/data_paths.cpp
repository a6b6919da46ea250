#include "modules/dma/data_paths.hpp"

namespace orbvp {

const ParamTable<DataPaths>& DataPaths::params() {
    static const auto table =
        ParamTable<DataPaths>()
            .choice("input.path", &DataPaths::input_path,
                    {{"ddr", InputPath::Ddr},
                     {"camera_stream", InputPath::CameraStream},
                     {"ddr_stream", InputPath::DdrStream}},
                    "ddr: the camera writes the frame to DDR and LOAD_FRAME reads it back; camera_stream: the DMA "
                    "takes the camera's lines into the Input Buffer as they arrive and extraction starts on the "
                    "first lines (the paper, section III.A); latency then counts from the camera's first line; "
                    "ddr_stream: no RAM1, each level streams from DDR through a line FIFO (with schedule.levels = "
                    "streamed only)")
            .choice("output.path", &DataPaths::output_path, {{"ddr", OutputPath::Ddr}, {"l2", OutputPath::L2}},
                    "ddr: the records go over the bus to DDR; l2: through the ACP-like port into the ARM's L2 "
                    "cache (the paper, section III.A), where the driver reads them")
            .integer("stream.buffer_lines", &DataPaths::stream_buffer_lines, 8, DataPaths::kMinStreamLines, 64, "lines",
                     "input.path=ddr_stream: level lines the Input Buffer (the stream's line FIFO) holds; FAST, the "
                     "Gaussian and the resize take each line from it, and detection runs at most this far ahead of "
                     "the Gaussian stage (assumption: 8, twice the 4 the stream's order needs)")
            .range(8, 8, "not sampled: the depth is a design choice, not a tolerance")
            .integer("stream.writeback_lines", &DataPaths::stream_writeback_lines, 2, 1, 64, "lines",
                     "input.path=ddr_stream: resized lines the write-back buffer holds while the DMA writes them to "
                     "DDR (assumption: 2, ping-pong, as the Input Buffer of the DDR path)")
            .range(2, 2, "not sampled: the depth is a design choice, not a tolerance");
    return table;
}

}  // namespace orbvp
