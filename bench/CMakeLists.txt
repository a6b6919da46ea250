# orbvp_bench: the reference model's speed against OpenCV's ORB on the bundled VGA frames.
# Not a test (timings depend on the machine); run it by hand: build/bench/orbvp_bench [reps].
add_executable(orbvp_bench orb_benchmark.cpp)
target_link_libraries(orbvp_bench PRIVATE orbvp_model ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_compile_definitions(orbvp_bench PRIVATE ORBVP_BIN="$<TARGET_FILE:orbvp>")
add_dependencies(orbvp_bench orbvp)
target_compile_options(orbvp_bench PRIVATE -O3)
