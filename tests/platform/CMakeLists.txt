# Platform-level suites: the accelerator's register interface, each block through its sockets,
# the whole SoC against the reference model, the `orbvp run` command line and TLM base-protocol
# conformance. Each executable elaborates one SystemC bench (see tlm/testing/sc_test_main.hpp).
orbvp_add_test(test_register_map SOURCES test_register_map.cpp LIBS orbvp_platform)
orbvp_add_test(test_param_keys   SOURCES test_param_keys.cpp   LIBS orbvp_platform)
orbvp_add_test(test_blocks       SOURCES test_blocks.cpp       LIBS orbvp_platform)
orbvp_add_test(test_end_to_end   SOURCES test_end_to_end.cpp   LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_run_cli      SOURCES test_run_cli.cpp      LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_protocol     SOURCES test_protocol.cpp     LIBS orbvp_platform)
orbvp_add_test(test_output_safety SOURCES test_output_safety.cpp LIBS orbvp_platform LABELS cli reliability)
orbvp_add_test(test_resources    SOURCES test_resources.cpp    LIBS orbvp_platform)
orbvp_add_test(test_energy_cli   SOURCES test_energy_cli.cpp   LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_input_checks SOURCES test_input_checks.cpp LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_line_buffers SOURCES test_line_buffers.cpp LIBS orbvp_platform LABELS tlm)
orbvp_add_test(test_dmi          SOURCES test_dmi.cpp          LIBS orbvp_platform LABELS tlm)
orbvp_add_test(test_feature_csv  SOURCES test_feature_csv.cpp  LIBS orbvp_platform)
orbvp_add_test(test_buffering    SOURCES test_buffering.cpp    LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_hostile_inputs SOURCES test_hostile_inputs.cpp LIBS orbvp_platform LABELS cli reliability)
foreach(t test_register_map test_blocks test_end_to_end test_run_cli test_protocol test_output_safety test_resources test_energy_cli
          test_input_checks)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# The default scenario's figures against tests/golden/default.json; after an intended change,
# `cmake --build build --target update_golden` rewrites the file (review it with git diff).
orbvp_add_test(test_golden SOURCES test_golden.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
set(ORBVP_GOLDEN_FILE ${PROJECT_SOURCE_DIR}/tests/golden/default.json)
target_compile_definitions(test_golden PRIVATE ORBVP_GOLDEN="${ORBVP_GOLDEN_FILE}")
add_custom_target(update_golden
  COMMAND test_golden -- --update
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating ${ORBVP_GOLDEN_FILE} from orbvp run scenarios/default.yaml"
  VERBATIM)

# orbvp sweep: its pieces (test_sweep) and the command on real frames (test_sweep_cli).
orbvp_add_test(test_sweep     SOURCES test_sweep.cpp     LIBS orbvp_platform)
orbvp_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS orbvp_platform LABELS cli)

# Install this build into a scratch prefix, build examples/custom_task and a model-only consumer
# against it out of tree (with this build's compiler and flags), run them.
orbvp_add_test(test_install SOURCES test_install.cpp LIBS nlohmann_json::nlohmann_json LABELS cli slow)
set(ORBVP_CONFIGURE_ARGS "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} '-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}'")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  string(APPEND ORBVP_CONFIGURE_ARGS " -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
target_compile_definitions(test_install PRIVATE ORBVP_CMAKE="${CMAKE_COMMAND}" ORBVP_BUILD_DIR="${PROJECT_BINARY_DIR}"
                           ORBVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ORBVP_CONFIGURE_ARGS="${ORBVP_CONFIGURE_ARGS}")

# The real-chip HAL (sw/hal/linux_mmio_bus) on mapped files against the platform, access by access.
orbvp_add_test(test_mmio_hal SOURCES test_mmio_hal.cpp LIBS orbvp_platform)

# Frame decoding (libspng, libjpeg-turbo, PGM) against OpenCV's imread on real photographs.
orbvp_add_test(test_image_io SOURCES test_image_io.cpp LIBS orbvp_platform ${OpenCV_LIBS} LABELS cli)

# orbvp sweep through a real single-node Slurm that the test starts and stops (slurm-wlm, munge).
orbvp_add_test(test_sweep_slurm SOURCES test_sweep_slurm.cpp LIBS orbvp_platform LABELS cli slow)

# trace.json (trace-event format) and trace.vcd of orbvp run: structure, tracks, times, determinism.
orbvp_add_test(test_trace SOURCES test_trace.cpp LIBS orbvp_platform LABELS cli)
# Written as the run goes: a task reporting frames out of step fails the run rather than the traces.
orbvp_add_test(test_trace_streaming SOURCES test_trace_streaming.cpp LIBS orbvp_platform LABELS cli)

# orbvp calibrate: the fit and the spec checks (test_calibrate), on the platform itself (slow).
orbvp_add_test(test_calibrate          SOURCES test_calibrate.cpp          LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_calibrate_platform SOURCES test_calibrate_platform.cpp LIBS orbvp_platform LABELS cli slow)
foreach(t test_calibrate test_calibrate_platform)
  target_include_directories(${t} PRIVATE ${EIGEN3_INCLUDE_DIRS})
endforeach()

# The camera: frame delivery into the two DDR buffers, its registers, injected overruns.
orbvp_add_test(test_camera SOURCES test_camera.cpp LIBS orbvp_platform)

# Faults the driver survives (DMA error, lost interrupt, camera overrun) on real frames, and bad fault values.
orbvp_add_test(test_faults SOURCES test_faults.cpp LIBS orbvp_platform LABELS cli)

orbvp_add_test(test_timing_cli SOURCES test_timing_cli.cpp LIBS orbvp_platform LABELS cli)

orbvp_add_test(test_alternatives_cli SOURCES test_alternatives_cli.cpp LIBS orbvp_platform LABELS cli)

# orbvp run's input and output paths: frames decoded ahead, byte-identical outputs, gnuplot failures.
orbvp_add_test(test_run_io SOURCES test_run_io.cpp LIBS orbvp_platform nlohmann_json::nlohmann_json LABELS cli)
# debug.dmi: DMI and the transaction path give the same report and features on real frames.
orbvp_add_test(test_dmi_cli SOURCES test_dmi_cli.cpp LIBS orbvp_platform LABELS cli)
orbvp_add_test(test_frame_decoder SOURCES test_frame_decoder.cpp LIBS orbvp_platform)
# A long run's peak memory against a short one's (two child runs of 20 and 100 VGA frames).
orbvp_add_test(test_run_memory SOURCES test_run_memory.cpp LABELS cli)

# No name a user types is executed: every command under hostile file, folder and scenario names.
orbvp_add_test(test_hostile_names SOURCES test_hostile_names.cpp LIBS orbvp_platform LABELS cli reliability)

# platform/'s rooms include only the rooms below them (the order of platform/CMakeLists.txt).
orbvp_add_test(test_layering SOURCES test_layering.cpp)

# docs/: the generated references against the program, the links against the files.
orbvp_add_test(test_docs SOURCES test_docs.cpp LABELS cli)
