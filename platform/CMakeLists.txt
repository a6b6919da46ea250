# The SoC assembly and the orbvp program.
add_library(orbvp_platform STATIC
  image_io.cpp
  atomic_output.cpp
  feature_csv.cpp
  model_params.cpp
  extract_command.cpp
  wordlength_command.cpp
)
target_link_libraries(orbvp_platform PUBLIC orbvp_model ${OpenCV_LIBS})

add_executable(orbvp main.cpp)
target_link_libraries(orbvp PRIVATE orbvp_platform CLI11::CLI11)
