#include "modules/feature_detection/feature_selection_params.hpp"

namespace orbvp {

const ParamTable<SelectionConfig>& SelectionConfig::params() {
    static const auto table =
        ParamTable<SelectionConfig>()
            .choice("features.selection", &SelectionConfig::selection,
                    {{"raster", FeatureSelection::Raster},
                     {"top_n", FeatureSelection::TopN},
                     {"grid", FeatureSelection::Grid}},
                    "which corners of a level become features: raster = the first features.max_per_level in "
                    "raster order (the paper); top_n = the features.top_n strongest by FAST score; grid = the "
                    "features.grid.per_cell strongest of each features.grid.cell_px cell (ties: the earlier "
                    "corner in raster order). top_n and grid select after the level's detection, so the "
                    "platform needs descriptor.buffering = whole_image")
            .integer("features.top_n", &SelectionConfig::top_n, 500, 1, 1 << 20, "features",
                     "features a level keeps with features.selection = top_n (assumption: 500, OpenCV's ORB "
                     "nfeatures default)")
            .range(500, 500, "not sampled: the budget is a design choice, not a tolerance")
            .integer("features.grid.cell_px", &SelectionConfig::grid_cell_px, 32, 4, 1024, "px",
                     "side of a selection cell with features.selection = grid, in level pixels (assumption: 32, "
                     "near ORB-SLAM2's 30-pixel detection cells; a power of two makes the cell index a shift)")
            .range(32, 32, "not sampled: the cell is a design choice, not a tolerance")
            .integer("features.grid.per_cell", &SelectionConfig::grid_per_cell, 2, 1, 64, "features",
                     "features a cell keeps with features.selection = grid (assumption: 2, which gives a VGA "
                     "level about the 500 features of top_n over its 18 x 13 inner cells)")
            .range(2, 2, "not sampled: the budget is a design choice, not a tolerance");
    return table;
}

}  // namespace orbvp
