# The SoC assembly and the orbvp program, in rooms by job, bottom to top: host services, output
# safety, configuration, frames, the SoC, traces, power, reports, then run, sweep, uncertainty,
# calibrate and the command line. Each room is a library linking only the room below it (and so the
# rooms below that); tests/platform/test_layering fails when a file includes a room above its own.
function(orbvp_room name)
  cmake_parse_arguments(R "" "" "LINKS" ${ARGN})
  add_library(orbvp_platform_${name} STATIC ${R_UNPARSED_ARGUMENTS})
  target_link_libraries(orbvp_platform_${name} PUBLIC ${R_LINKS})
endfunction()
orbvp_room(host host/input_error.cpp host/fnv1a.cpp host/version.cpp host/child_process.cpp host/bundled_data.cpp host/gnuplot.cpp host/interrupt_cleanup.cpp host/progress_bar.cpp host/verbosity.cpp
  LINKS orbvp_modules orbvp_sw yaml-cpp Threads::Threads)
orbvp_room(output output/atomic_files.cpp output/atomic_output.cpp output/output_lock.cpp output/output_paths.cpp
  LINKS orbvp_platform_host)
orbvp_room(config config/model_params.cpp config/scenario.cpp config/yaml_file.cpp
  LINKS orbvp_platform_output)
orbvp_room(frames frames/frame_cache.cpp frames/frame_decoder.cpp frames/frame_sequence.cpp
  LINKS orbvp_platform_config)
orbvp_room(soc soc/arm_core.cpp soc/fault_injector.cpp soc/frame_source.cpp soc/soc.cpp soc/soc_config.cpp soc/traffic_generator.cpp
  soc/iss/arm_iss.cpp soc/iss/core_port.cpp soc/iss/elf_image.cpp soc/iss/unicorn_api.cpp
  LINKS orbvp_platform_frames PRIVATE ${CMAKE_DL_LIBS})
# Unicorn is loaded when an ISS is made (soc/iss/unicorn_api.hpp says why): only its header and
# the name of its shared library are needed here.
find_library(ORBVP_UNICORN_LIBRARY unicorn REQUIRED)
get_filename_component(_orbvp_unicorn_file "${ORBVP_UNICORN_LIBRARY}" REALPATH)
get_filename_component(_orbvp_unicorn_file "${_orbvp_unicorn_file}" NAME)
set_source_files_properties(soc/iss/unicorn_api.cpp PROPERTIES COMPILE_DEFINITIONS
  "ORBVP_UNICORN_LIBRARY=\"${_orbvp_unicorn_file}\"")
orbvp_room(trace trace/chrome_trace.cpp trace/timeline_plot.cpp trace/trace_recorder.cpp trace/waveform.cpp
  LINKS orbvp_platform_soc)
orbvp_room(power power/power_model.cpp power/power_trace.cpp
  LINKS orbvp_platform_trace)
# report.json's schema compiled in: sweep objectives and `require` terms are checked against it
# (report/report_figures.hpp).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/report.schema.json)
file(READ ${PROJECT_SOURCE_DIR}/docs/report.schema.json ORBVP_REPORT_SCHEMA)
configure_file(report/report_schema_text.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/report_schema_text.cpp @ONLY)
orbvp_room(report report/buffering_report.cpp report/command_report.cpp report/feature_csv.cpp report/measured_orb_report.cpp report/report_figures.cpp report/report_frames.cpp report/run_report.cpp ${CMAKE_CURRENT_BINARY_DIR}/report_schema_text.cpp
  LINKS orbvp_platform_power)
orbvp_room(run run/command_budget.cpp run/diff_command.cpp run/explain_command.cpp run/report_table.cpp run/run_folder_report.cpp run/point_runner.cpp run/run_command.cpp run/run_outputs.cpp run/output_set.cpp run/scenario_run.cpp run/uncertainty_sibling.cpp
  LINKS orbvp_platform_report)
target_sources(orbvp_platform_run PRIVATE run/firmware_task.cpp)  # cpu.model=iss
orbvp_room(sweep sweep/require_expr.cpp sweep/slurm_backend.cpp sweep/slurm_options.cpp sweep/sweep_backend.cpp sweep/sweep_command.cpp sweep/sweep_find.cpp sweep/sweep_outdir.cpp sweep/sweep_plots.cpp sweep/sweep_progress.cpp sweep/sweep_results.cpp sweep/sweep_spec.cpp sweep/sweep_spec_reader.cpp sweep/spec_values.cpp
  LINKS orbvp_platform_run)
orbvp_room(uncertainty uncertainty/histogram_plot.cpp uncertainty/latin_hypercube.cpp uncertainty/sensitivity.cpp uncertainty/sweep_point_studies.cpp uncertainty/tornado_plot.cpp uncertainty/uncertainty_command.cpp uncertainty/uncertainty_plan.cpp uncertainty/uncertainty_report.cpp
  LINKS orbvp_platform_sweep)
orbvp_room(calibrate calibrate/calibrate_command.cpp calibrate/calibration_fit.cpp calibrate/calibration_spec.cpp
  LINKS orbvp_platform_uncertainty)
orbvp_room(cli cli/c_header_command.cpp cli/completion.cpp cli/extract_command.cpp cli/info_commands.cpp cli/wordlength_command.cpp
  LINKS orbvp_platform_calibrate)

# orbvp's version (platform/host/version.hpp): project()'s, with `git describe` of the source
# tree when it is a git checkout of its own (not a folder inside another project's repository).
set(ORBVP_VERSION_STRING ${orbvp_VERSION})
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --show-toplevel WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE git_top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_failed)
  if(NOT git_failed)
    file(REAL_PATH "${git_top}" git_top)
    file(REAL_PATH "${PROJECT_SOURCE_DIR}" source_top)
  endif()
  if(NOT git_failed AND git_top STREQUAL source_top)
    execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE git_describe OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_failed)
    if(NOT git_failed AND git_describe)
      string(APPEND ORBVP_VERSION_STRING "+${git_describe}")
    endif()
  endif()
endif()
set_source_files_properties(host/version.cpp PROPERTIES COMPILE_DEFINITIONS ORBVP_VERSION="${ORBVP_VERSION_STRING}")
# The build tree's fallback for the bundled data (platform/host/bundled_data.hpp).
set_source_files_properties(host/bundled_data.cpp PROPERTIES COMPILE_DEFINITIONS ORBVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# cpu.model=iss's bundled firmwares (sw/firmware), empty when the ARM cross compiler is missing.
set_source_files_properties(run/firmware_task.cpp PROPERTIES COMPILE_DEFINITIONS
  "ORBVP_FIRMWARE_ELF=\"${ORBVP_FIRMWARE_ELF}\";ORBVP_SOFTWARE_ORB_ELF=\"${ORBVP_SOFTWARE_ORB_ELF}\"")
# No OpenCV here: frames are decoded with libspng and libjpeg-turbo (modules/common/image_io.cpp).
# Eigen (header-only) for the least squares of orbvp calibrate and orbvp uncertainty; include path
# only, so the exported targets do not depend on Eigen's CMake package.
target_include_directories(orbvp_platform_calibrate PRIVATE ${EIGEN3_INCLUDE_DIRS})
target_include_directories(orbvp_platform_uncertainty PRIVATE ${EIGEN3_INCLUDE_DIRS})
# Every room, for the tests and for a consumer's orbvp::platform.
add_library(orbvp_platform INTERFACE)
target_link_libraries(orbvp_platform INTERFACE orbvp_platform_cli)

add_executable(orbvp cli/main.cpp)
target_link_libraries(orbvp PRIVATE orbvp_platform CLI11::CLI11)

# C firmware's register header (examples/custom_firmware), from the program's own declarations,
# before the firmware project builds. No leak check in the sanitizer build: SystemC keeps its
# kernel objects until exit.
if(TARGET orbvp_firmware)
  set(regs_h "${ORBVP_FIRMWARE_DIR}/include/orbvp_regs.h")
  add_custom_command(OUTPUT "${regs_h}"
    COMMAND ${CMAKE_COMMAND} -E make_directory "${ORBVP_FIRMWARE_DIR}/include"
    COMMAND sh -c "ASAN_OPTIONS=detect_leaks=0 '$<TARGET_FILE:orbvp>' regmap --c-header > '${regs_h}.tmp'"
    COMMAND ${CMAKE_COMMAND} -E rename "${regs_h}.tmp" "${regs_h}"
    DEPENDS orbvp VERBATIM)
  add_custom_target(orbvp_firmware_regs DEPENDS "${regs_h}")
  add_dependencies(orbvp_firmware orbvp_firmware_regs)
endif()

# Headers are included by their path from the repository root ("modules/resize/resize_kernel.hpp"),
# in the build tree and, installed, below include/orbvp.
include(GNUInstallDirs)
set(ORBVP_MODEL_LIBRARIES orbvp_config orbvp_model orbvp_sw)
set(ORBVP_PLATFORM_LIBRARIES orbvp_tlm orbvp_orientation_rtl orbvp_fast_rtl orbvp_moments_rtl orbvp_descriptor_rtl orbvp_modules orbvp_platform_host orbvp_platform_output orbvp_platform_config orbvp_platform_frames orbvp_platform_soc orbvp_platform_trace orbvp_platform_power orbvp_platform_report orbvp_platform_run orbvp_platform_sweep orbvp_platform_uncertainty orbvp_platform_calibrate orbvp_platform_cli orbvp_platform)
foreach(verilated orbvp_orientation_verilated orbvp_fast_verilated orbvp_moments_verilated orbvp_descriptor_verilated)
  if(TARGET ${verilated})
    # Verilator's generated headers serve only the build of the RTL models: installed, the library
    # is just its object code.
    list(APPEND ORBVP_PLATFORM_LIBRARIES ${verilated})
    get_target_property(dirs ${verilated} INTERFACE_INCLUDE_DIRECTORIES)
    list(TRANSFORM dirs PREPEND "$<BUILD_INTERFACE:")
    list(TRANSFORM dirs APPEND ">")
    set_target_properties(${verilated} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${dirs}")
  endif()
endforeach()
foreach(lib ${ORBVP_MODEL_LIBRARIES} ${ORBVP_PLATFORM_LIBRARIES})
  get_target_property(type ${lib} TYPE)
  set(scope PUBLIC)
  if(type STREQUAL "INTERFACE_LIBRARY")
    set(scope INTERFACE)
  endif()
  target_include_directories(${lib} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orbvp>)
  string(REPLACE "orbvp_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(orbvp::${short} ALIAS ${lib})
endforeach()

# `cmake --install`: the program, the libraries, their headers, the scenarios (with the bundled
# frames and the technology file) as share/orbvp/scenarios, report.json's schema, and the package
# orbvp with the components model (orbvp::model, and orbvp::sw: the driver and the real-chip
# HAL; no SystemC) and platform (orbvp::platform).
install(TARGETS orbvp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${ORBVP_MODEL_LIBRARIES} EXPORT orbvpModelTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ${ORBVP_PLATFORM_LIBRARIES} EXPORT orbvpPlatformTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir modules platform sw tlm)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/orbvp
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/orbvp)
# report.json's JSON Schema, for tools that read the reports.
install(FILES ${PROJECT_SOURCE_DIR}/docs/report.schema.json DESTINATION ${CMAKE_INSTALL_DATADIR}/orbvp)

# Shell completion, made by the program from its own command and parameter tables, installed
# where bash-completion and zsh look for it.
set(ORBVP_COMPLETION_DIR ${CMAKE_CURRENT_BINARY_DIR}/completion)
add_custom_command(OUTPUT ${ORBVP_COMPLETION_DIR}/orbvp ${ORBVP_COMPLETION_DIR}/_orbvp
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ORBVP_COMPLETION_DIR}
  COMMAND ${CMAKE_COMMAND} -DORBVP=$<TARGET_FILE:orbvp> -DSHELL_NAME=bash -DOUT=${ORBVP_COMPLETION_DIR}/orbvp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_completion.cmake
  COMMAND ${CMAKE_COMMAND} -DORBVP=$<TARGET_FILE:orbvp> -DSHELL_NAME=zsh -DOUT=${ORBVP_COMPLETION_DIR}/_orbvp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_completion.cmake
  DEPENDS orbvp ${CMAKE_CURRENT_SOURCE_DIR}/cli/write_completion.cmake
  COMMENT "orbvp completion bash, zsh" VERBATIM)
add_custom_target(orbvp_completion ALL DEPENDS ${ORBVP_COMPLETION_DIR}/orbvp ${ORBVP_COMPLETION_DIR}/_orbvp)
install(FILES ${ORBVP_COMPLETION_DIR}/orbvp DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${ORBVP_COMPLETION_DIR}/_orbvp DESTINATION ${CMAKE_INSTALL_DATADIR}/zsh/site-functions)

set(ORBVP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/orbvp)
foreach(component Model Platform)
  install(EXPORT orbvp${component}Targets NAMESPACE orbvp:: DESTINATION ${ORBVP_CMAKE_DIR})
endforeach()
include(CMakePackageConfigHelpers)
configure_package_config_file(orbvpConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/orbvpConfig.cmake
                              INSTALL_DESTINATION ${ORBVP_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/orbvpConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/orbvpConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/orbvpConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/orbvpSystemC.cmake DESTINATION ${ORBVP_CMAKE_DIR})
