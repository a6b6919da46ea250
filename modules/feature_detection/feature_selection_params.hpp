// Which of a level's corners become features: all of them in raster order up to RAM3's capacity
// (the paper), the N strongest by FAST score, or the strongest few of every grid cell so that
// features spread over the image (ORB-SLAM's aim). Ties go to the corner earlier in raster order.
#pragma once
#include "tlm/config/param_table.hpp"

namespace orbvp {

enum class FeatureSelection { Raster, TopN, Grid };

struct SelectionConfig {
    FeatureSelection selection;
    int top_n;
    int grid_cell_px;
    int grid_per_cell;

    SelectionConfig() { params().set_defaults(*this); }
    static const ParamTable<SelectionConfig>& params();
    bool raster() const { return selection == FeatureSelection::Raster; }
};

}  // namespace orbvp
