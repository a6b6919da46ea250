# The suites that run the orbvp program as a user does (each gets its path as ORBVP_BIN): the
# command-line contract of every command, end to end on real frames.
orbvp_add_test(test_end_to_end     SOURCES test_end_to_end.cpp     LIBS orbvp_platform)
orbvp_add_test(test_run_cli        SOURCES test_run_cli.cpp        LIBS orbvp_platform)
orbvp_add_test(test_output_safety  SOURCES test_output_safety.cpp  LIBS orbvp_platform LABELS reliability)
orbvp_add_test(test_energy_cli     SOURCES test_energy_cli.cpp     LIBS orbvp_platform)
orbvp_add_test(test_input_checks   SOURCES test_input_checks.cpp   LIBS orbvp_platform)
orbvp_add_test(test_buffering      SOURCES test_buffering.cpp      LIBS orbvp_platform)
orbvp_add_test(test_selection_cli  SOURCES test_selection_cli.cpp  LIBS orbvp_platform)
orbvp_add_test(test_rs_brief_cli   SOURCES test_rs_brief_cli.cpp   LIBS orbvp_platform)
orbvp_add_test(test_decoupled_cli SOURCES test_decoupled_cli.cpp  LIBS orbvp_platform)
orbvp_add_test(test_score_queue_cli SOURCES test_score_queue_cli.cpp LIBS orbvp_platform)
orbvp_add_test(test_driver_mode_cli SOURCES test_driver_mode_cli.cpp LIBS orbvp_platform)
orbvp_add_test(test_hostile_inputs SOURCES test_hostile_inputs.cpp LIBS orbvp_platform LABELS reliability)

# orbvp extract and the small tools, against the reference model.
orbvp_add_test(test_extract_cli SOURCES test_extract_cli.cpp LIBS orbvp_model ${OpenCV_LIBS} LABELS slow)
orbvp_add_test(test_tools_cli SOURCES test_tools_cli.cpp)

# The default scenario's figures against tests/golden/default.json; after an intended change,
# `cmake --build build --target update_golden` rewrites the file (review it with git diff).
orbvp_add_test(test_golden SOURCES test_golden.cpp LIBS nlohmann_json::nlohmann_json)
set(ORBVP_GOLDEN_FILE ${PROJECT_SOURCE_DIR}/tests/golden/default.json)
target_compile_definitions(test_golden PRIVATE ORBVP_GOLDEN="${ORBVP_GOLDEN_FILE}")
add_custom_target(update_golden
  COMMAND test_golden -- --update
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating ${ORBVP_GOLDEN_FILE} from orbvp run scenarios/default.yaml"
  VERBATIM)

# orbvp sweep on real frames, and through a real single-node Slurm that the test starts and
# stops (slurm-wlm, munge).
orbvp_add_test(test_sweep_cli SOURCES test_sweep_cli.cpp LIBS orbvp_platform)
# did-you-mean, scenario keys through --set, shell completion in bash, the progress bar on a terminal.
orbvp_add_test(test_cli_usability SOURCES test_cli_usability.cpp LIBS orbvp_platform)
orbvp_add_test(test_uncertainty_cli SOURCES test_uncertainty_cli.cpp LIBS orbvp_platform)
# orbvp sweep --uncertainty: a study at each point of a sweep.
orbvp_add_test(test_sweep_uncertainty_cli SOURCES test_sweep_uncertainty_cli.cpp LIBS orbvp_platform)
orbvp_add_test(test_sweep_slurm SOURCES test_sweep_slurm.cpp LIBS orbvp_platform LABELS slow)
orbvp_add_test(test_uncertainty_slurm SOURCES test_uncertainty_slurm.cpp LIBS orbvp_platform LABELS slow)

# Install this build into a scratch prefix, build examples/custom_task and a model-only consumer
# against it out of tree (with this build's compiler and flags), run them.
orbvp_add_test(test_install SOURCES test_install.cpp LIBS nlohmann_json::nlohmann_json LABELS slow)
set(ORBVP_CONFIGURE_ARGS "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} '-DCMAKE_CXX_FLAGS=${CMAKE_CXX_FLAGS}'")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  string(APPEND ORBVP_CONFIGURE_ARGS " -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
target_compile_definitions(test_install PRIVATE ORBVP_CMAKE="${CMAKE_COMMAND}" ORBVP_BUILD_DIR="${PROJECT_BINARY_DIR}"
                           ORBVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ORBVP_CONFIGURE_ARGS="${ORBVP_CONFIGURE_ARGS}")

# Frame decoding (libspng, libjpeg-turbo, PGM) against OpenCV's imread on real photographs.
orbvp_add_test(test_image_io SOURCES test_image_io.cpp LIBS orbvp_platform ${OpenCV_LIBS})

# power.png, timeline.png and a sweep's plots drawn by gnuplot from small runs, decoded by OpenCV.
orbvp_add_test(test_plots SOURCES test_plots.cpp LIBS ${OpenCV_LIBS})

# trace.json (trace-event format) and trace.vcd of orbvp run: structure, tracks, times, determinism.
orbvp_add_test(test_trace SOURCES test_trace.cpp LIBS orbvp_platform)
# Written as the run goes: a task reporting frames out of step fails the run rather than the traces.
orbvp_add_test(test_trace_streaming SOURCES test_trace_streaming.cpp LIBS orbvp_platform)

# orbvp calibrate: the fit and the spec checks (test_calibrate), on the platform itself (slow).
orbvp_add_test(test_calibrate          SOURCES test_calibrate.cpp          LIBS orbvp_platform)
orbvp_add_test(test_calibrate_platform SOURCES test_calibrate_platform.cpp LIBS orbvp_platform LABELS slow)
foreach(t test_calibrate test_calibrate_platform)
  target_include_directories(${t} PRIVATE ${EIGEN3_INCLUDE_DIRS})
endforeach()

# Faults the driver survives (DMA error, lost interrupt, camera overrun) on real frames, and bad fault values.
orbvp_add_test(test_faults SOURCES test_faults.cpp LIBS orbvp_platform)

orbvp_add_test(test_timing_cli SOURCES test_timing_cli.cpp LIBS orbvp_platform)

orbvp_add_test(test_alternatives_cli SOURCES test_alternatives_cli.cpp LIBS orbvp_platform)
# Levels streamed through DDR (input.path=ddr_stream, schedule.levels=streamed).
orbvp_add_test(test_streamed_cli SOURCES test_streamed_cli.cpp LIBS orbvp_platform)

# orbvp run's input and output paths: frames decoded ahead, byte-identical outputs, gnuplot failures.
orbvp_add_test(test_run_io SOURCES test_run_io.cpp LIBS orbvp_platform nlohmann_json::nlohmann_json)
# debug.dmi: DMI and the transaction path give the same report and features on real frames.
orbvp_add_test(test_dmi_cli SOURCES test_dmi_cli.cpp LIBS orbvp_platform)
# A long run's peak memory against a short one's (two child runs of 20 and 100 VGA frames).
orbvp_add_test(test_run_memory SOURCES test_run_memory.cpp)

# No name a user types is executed: every command under hostile file, folder and scenario names.
orbvp_add_test(test_hostile_names SOURCES test_hostile_names.cpp LIBS orbvp_platform LABELS reliability)

# docs/: the generated references against the program, the links against the files.
orbvp_add_test(test_docs SOURCES test_docs.cpp)

# report.json of every bundled scenario against docs/report.schema.json (its keyword subset is
# checked by tests/cli/schema_subset.hpp).
orbvp_add_test(test_report_schema SOURCES test_report_schema.cpp LIBS nlohmann_json::nlohmann_json)
# orbvp diff of two real runs (the buffering alternative) and what it refuses.
orbvp_add_test(test_diff_cli SOURCES test_diff_cli.cpp LIBS nlohmann_json::nlohmann_json)
