#include "modules/dma/data_paths.hpp"

namespace orbvp {

const ParamTable<DataPaths>& DataPaths::params() {
    static const auto table =
        ParamTable<DataPaths>()
            .choice("input.path", &DataPaths::input_path,
                    {{"ddr", InputPath::Ddr}, {"camera_stream", InputPath::CameraStream}},
                    "ddr: the camera writes the frame to DDR and LOAD_FRAME reads it back; camera_stream: the DMA "
                    "takes the camera's lines into the Input Buffer as they arrive and extraction starts on the "
                    "first lines (the paper, section III.A); latency then counts from the camera's first line")
            .choice("output.path", &DataPaths::output_path, {{"ddr", OutputPath::Ddr}, {"l2", OutputPath::L2}},
                    "ddr: the records go over the bus to DDR; l2: through the ACP-like port into the ARM's L2 "
                    "cache (the paper, section III.A), where the driver reads them");
    return table;
}

}  // namespace orbvp
