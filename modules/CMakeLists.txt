# The accelerator's blocks. Each folder is one block of the paper: its data path (plain C++,
# the *_kernel files, library orbvp_model) beside its SystemC module.
add_library(orbvp_model STATIC
  resize/resize_kernel.cpp
  feature_detection/fast_kernel.cpp
  feature_detection/moments_kernel.cpp
  orientation/orientation_kernel.cpp
  gaussian/gaussian_kernel.cpp
  descriptor/brief_pattern.cpp
  descriptor/descriptor_kernel.cpp
  feature_extractor/orb_config.cpp
  feature_extractor/orb_extractor.cpp
)
target_link_libraries(orbvp_model PUBLIC orbvp_config)
target_compile_options(orbvp_model PRIVATE -O3)
