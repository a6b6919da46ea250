# An example block added through the registration (docs/adding-a-block.md): an intensity
# histogram of a pyramid level. An object library, so that its registration (a namespace-scope
# initializer) is linked into every program that links it; orbvp itself does not.
add_library(orbvp_custom_block OBJECT histogram_module.cpp histogram_cost.cpp)
target_link_libraries(orbvp_custom_block PUBLIC orbvp_modules)
target_include_directories(orbvp_custom_block PUBLIC ${PROJECT_SOURCE_DIR})

orbvp_add_test(test_histogram_block SOURCES test_histogram_block.cpp LIBS orbvp_custom_block orbvp_platform LABELS platform)
