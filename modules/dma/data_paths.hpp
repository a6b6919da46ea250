// Where the DMA takes the frame from and where it sends the results (`input.path`,
// `output.path`). ddr/ddr: the camera writes the frame to DDR, LOAD_FRAME reads it back, the
// records go to DDR. camera_stream: the DMA takes the camera's lines into the Input Buffer as
// they arrive, so extraction starts on the first lines. l2: the records go through the ACP-like
// port into the ARM's L2 cache, where the driver reads them.
#pragma once
#include "tlm/config/param_table.hpp"

namespace orbvp {

enum class InputPath { Ddr, CameraStream };
enum class OutputPath { Ddr, L2 };

struct DataPaths {
    InputPath input_path;
    OutputPath output_path;

    DataPaths() { params().set_defaults(*this); }
    static const ParamTable<DataPaths>& params();
    bool camera_stream() const { return input_path == InputPath::CameraStream; }
    bool output_l2() const { return output_path == OutputPath::L2; }
};

}  // namespace orbvp
