# orbvp_bench: the reference model's speed against OpenCV's ORB on the bundled VGA frames, and
# whole `orbvp run` processes against OpenCV's ORB as a whole process (orbvp_bench_opencv_process).
# Not a test (timings depend on the machine); run it by hand: build/bench/orbvp_bench [reps].
add_executable(orbvp_bench_opencv_process opencv_process.cpp)
target_link_libraries(orbvp_bench_opencv_process PRIVATE ${OpenCV_LIBS})
target_include_directories(orbvp_bench_opencv_process PRIVATE ${PROJECT_SOURCE_DIR})  # bench/opencv_orb.hpp
target_compile_options(orbvp_bench_opencv_process PRIVATE -O3)

# child_process.cpp is compiled in rather than orbvp_platform linked: the bench is a plain
# program, and the platform library would bring SystemC, whose libsystemc wants an sc_main.
add_executable(orbvp_bench orb_benchmark.cpp ${PROJECT_SOURCE_DIR}/platform/host/child_process.cpp)
target_link_libraries(orbvp_bench PRIVATE orbvp_model ${OpenCV_LIBS} nlohmann_json::nlohmann_json)
target_compile_definitions(orbvp_bench PRIVATE ORBVP_BIN="$<TARGET_FILE:orbvp>"
                           OPENCV_PROCESS_BIN="$<TARGET_FILE:orbvp_bench_opencv_process>")
add_dependencies(orbvp_bench orbvp orbvp_bench_opencv_process)
target_compile_options(orbvp_bench PRIVATE -O3)
