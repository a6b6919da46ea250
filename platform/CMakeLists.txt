# The SoC assembly and the orbvp program.
add_library(orbvp_platform STATIC
  data_paths.cpp
  image_io.cpp
  interrupt_cleanup.cpp
  output_paths.cpp
  frame_sequence.cpp
  frame_decoder.cpp
  atomic_output.cpp
  output_lock.cpp
  atomic_files.cpp
  feature_csv.cpp
  model_params.cpp
  extract_command.cpp
  wordlength_command.cpp
  scenario.cpp
  soc_config.cpp
  soc.cpp
  arm_core.cpp
  frame_source.cpp
  fault_injector.cpp
  traffic_generator.cpp
  power_model.cpp
  power_trace.cpp
  yaml_file.cpp
  calibration_spec.cpp
  calibration_fit.cpp
  calibrate_command.cpp
  run_report.cpp
  report_frames.cpp
  buffering_report.cpp
  scenario_run.cpp
  command_report.cpp
  explain_command.cpp
  run_command.cpp
  info_commands.cpp
  verbosity.cpp
  child_process.cpp
  gnuplot.cpp
  point_runner.cpp
  require_expr.cpp
  sweep_spec.cpp
  sweep_progress.cpp
  sweep_results.cpp
  sweep_plots.cpp
  sweep_backend.cpp
  sweep_find.cpp
  sweep_outdir.cpp
  sweep_command.cpp
  slurm_backend.cpp
  chrome_trace.cpp
  trace_recorder.cpp
  waveform.cpp
  timeline_plot.cpp
)
# The build tree's fallback for the bundled data (platform/data_paths.hpp).
set_source_files_properties(data_paths.cpp PROPERTIES COMPILE_DEFINITIONS ORBVP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# No OpenCV here: frames are decoded with libspng and libjpeg-turbo (platform/image_io.cpp).
target_link_libraries(orbvp_platform PUBLIC orbvp_modules orbvp_sw yaml-cpp Threads::Threads PRIVATE PkgConfig::SPNG JPEG::JPEG ZLIB::ZLIB)
# Eigen (header-only) for orbvp calibrate's least squares; include path only, so the exported
# targets do not depend on Eigen's CMake package.
target_include_directories(orbvp_platform PRIVATE ${EIGEN3_INCLUDE_DIRS})

add_executable(orbvp main.cpp)
target_link_libraries(orbvp PRIVATE orbvp_platform CLI11::CLI11)

# Headers are included by their path from the repository root ("modules/resize/resize_kernel.hpp"),
# in the build tree and, installed, below include/orbvp.
include(GNUInstallDirs)
set(ORBVP_MODEL_LIBRARIES orbvp_config orbvp_model orbvp_sw)
set(ORBVP_PLATFORM_LIBRARIES orbvp_tlm orbvp_orientation_rtl orbvp_fast_rtl orbvp_descriptor_rtl orbvp_modules orbvp_platform)
foreach(verilated orbvp_orientation_verilated orbvp_fast_verilated orbvp_descriptor_verilated)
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
  target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/orbvp>)
  string(REPLACE "orbvp_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})
  add_library(orbvp::${short} ALIAS ${lib})
endforeach()

# `cmake --install`: the program, the libraries, their headers, the scenarios (with the bundled
# frames and the technology file) as share/orbvp/scenarios, and the package orbvp with the
# components model (orbvp::model, and orbvp::sw: the driver and the real-chip HAL; no SystemC)
# and platform (orbvp::platform).
install(TARGETS orbvp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${ORBVP_MODEL_LIBRARIES} EXPORT orbvpModelTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS ${ORBVP_PLATFORM_LIBRARIES} EXPORT orbvpPlatformTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir modules platform sw tlm)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/orbvp
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/orbvp)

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
        DESTINATION ${ORBVP_CMAKE_DIR})
