# Parameter set shared by the reference model and the platform (plain C++, no SystemC).
add_library(orbvp_config STATIC param_set.cpp input_file.cpp closest_names.cpp)
target_link_libraries(orbvp_config PUBLIC nlohmann_json::nlohmann_json)
