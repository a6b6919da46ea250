# The accelerator's blocks. Each folder is one block of the paper: its data path (plain C++,
# the *_kernel files, library orbvp_model, no SystemC) beside its SystemC module (library
# orbvp_modules), which calls the same kernels.
add_library(orbvp_model STATIC
  common/image_io.cpp
  resize/resize_kernel.cpp
  feature_detection/fast_kernel.cpp
  feature_detection/moments_kernel.cpp
  feature_detection/fast_score_queue.cpp
  feature_detection/feature_selection_params.cpp
  feature_detection/feature_selection_kernel.cpp
  orientation/orientation_kernel.cpp
  orientation/orientation_config.cpp
  gaussian/gaussian_kernel.cpp
  descriptor/brief_pattern.cpp
  descriptor/descriptor_kernel.cpp
  descriptor/rs_brief.cpp
  feature_extractor/orb_config.cpp
  feature_extractor/orb_extractor.cpp
)
target_link_libraries(orbvp_model PUBLIC orbvp_config PRIVATE PkgConfig::SPNG JPEG::JPEG ZLIB::ZLIB)
target_compile_options(orbvp_model PRIVATE -O3)

add_subdirectory(orientation/rtl)
add_subdirectory(feature_detection/rtl)
add_subdirectory(descriptor/rtl)

add_library(orbvp_modules STATIC
  accelerator/accel_config.cpp
  feature_detection/feature_detection_params.cpp
  orientation/orientation_params.cpp
  descriptor/descriptor_params.cpp
  ram1/ram1_ports.cpp
  control_unit/level_schedule.cpp
  dma/data_paths.cpp
  accelerator/block_registry.cpp
  dma/dma_params.cpp
  accelerator/orb_accelerator.cpp
  common/accelerator_block.cpp
  common/rtl/synth_fit.cpp
  dma/dma_module.cpp
  dma/stream_buffer.cpp
  resize/resize_module.cpp
  feature_detection/feature_detection_module.cpp
  feature_detection/feature_selection_module.cpp
  orientation/orientation_module.cpp
  gaussian/gaussian_module.cpp
  descriptor/descriptor_module.cpp
  line_buffer/line_buffer_module.cpp
  line_buffer/line_buffer_port.cpp
  line_buffer/line_buffer_cost.cpp
  control_unit/control_unit.cpp
  control_unit/level_extraction.cpp
  accelerator/accelerator_costs.cpp
  dma/dma_cost.cpp
  resize/resize_cost.cpp
  feature_detection/feature_detection_cost.cpp
  feature_detection/feature_selection_cost.cpp
  orientation/orientation_cost.cpp
  gaussian/gaussian_cost.cpp
  descriptor/descriptor_cost.cpp
  control_unit/control_unit_cost.cpp
)
target_link_libraries(orbvp_modules PUBLIC orbvp_model orbvp_tlm orbvp_orientation_rtl orbvp_fast_rtl orbvp_moments_rtl orbvp_descriptor_rtl)
# The resource models read the blocks' Yosys tables (modules/<block>/rtl/synth_results.inc) and
# fit them with Eigen (header-only: include path only).
target_include_directories(orbvp_modules PRIVATE ${PROJECT_BINARY_DIR} ${EIGEN3_INCLUDE_DIRS})
