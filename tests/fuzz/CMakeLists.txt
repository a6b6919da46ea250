# Fuzz targets (libFuzzer entry points) for what reads untrusted input: the scenario parser,
# `--set` values, the frame decoder, the register bank's bus side, sweep and calibration specs,
# `--params` files, technology files, the readers of report.json and the output path checks. Every build replays each
# target's checked-in corpus (corpus/<target>/) as a test; with clang and ORBVP_FUZZ=ON the
# fuzzers themselves are built too (fuzz_<target>, run by .ci/sanitize for a bounded time).
option(ORBVP_FUZZ "Build the libFuzzer fuzz targets (needs clang and libclang-rt-14-dev)" OFF)
if(ORBVP_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ORBVP_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
set(ORBVP_FUZZ_TARGETS scenario set_value image register_bank sweep_spec calibration_spec params_file technology report
    output_paths)
foreach(t ${ORBVP_FUZZ_TARGETS})
  orbvp_add_test(test_fuzz_${t} SOURCES fuzz_${t}.cpp fuzz_replay.cpp LIBS orbvp_platform)
  target_compile_definitions(test_fuzz_${t} PRIVATE ORBVP_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}")
  if(ORBVP_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp systemc_link.cpp)
    target_link_libraries(fuzz_${t} PRIVATE orbvp_platform)
    target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
