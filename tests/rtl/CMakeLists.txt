# RTL suites (label rtl): the Verilated blocks bit for bit against the golden kernels and their
# measured cycles (builds with Verilator, ORBVP_RTL), and the committed Yosys tables against a
# fresh synthesis (builds with yosys).
if(ORBVP_RTL)
  orbvp_add_test(test_orientation_rtl SOURCES test_orientation_rtl.cpp LIBS orbvp_platform)
  orbvp_add_test(test_fast_rtl SOURCES test_fast_rtl.cpp LIBS orbvp_platform)
  orbvp_add_test(test_descriptor_rtl SOURCES test_descriptor_rtl.cpp LIBS orbvp_platform)
  # The moments unit: the unfolded and the most folded of this build's points in the default
  # tests, the points between (-DORBVP_RTL_MOMENTS_CYCLES_PER_FEATURE="1;2;4;8;16") under slow.
  set(points ${ORBVP_RTL_MOMENTS_CYCLES_PER_FEATURE})
  list(SORT points COMPARE NATURAL)
  list(GET points 0 unfolded)
  list(GET points -1 most_folded)
  set(ends ${unfolded} ${most_folded})
  list(REMOVE_DUPLICATES ends)
  set(between ${points})
  list(REMOVE_ITEM between ${ends})
  orbvp_add_test(test_moments_rtl SOURCES test_moments_rtl.cpp LIBS orbvp_platform ARGS -- ${ends})
  if(between)
    add_test(NAME test_moments_rtl_between COMMAND test_moments_rtl -- ${between}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(test_moments_rtl_between PROPERTIES LABELS "rtl;slow")
  endif()
  # The Verilated units inside the platform, through the orbvp program.
  orbvp_add_test(test_rtl_platform SOURCES test_rtl_platform.cpp LIBS nlohmann_json::nlohmann_json LABELS cli)
  # orbvp as a build without Verilator links it: the same program with the RTL registries
  # compiled against their empty variants (none/), so the Verilated models are never linked.
  add_executable(orbvp_without_verilator ${PROJECT_SOURCE_DIR}/platform/cli/main.cpp
                 ${PROJECT_SOURCE_DIR}/modules/orientation/rtl/orientation_rtl_models.cpp
                 ${PROJECT_SOURCE_DIR}/modules/feature_detection/rtl/fast_rtl_models.cpp
                 ${PROJECT_SOURCE_DIR}/modules/feature_detection/rtl/moments_rtl_models.cpp
                 ${PROJECT_SOURCE_DIR}/modules/descriptor/rtl/descriptor_rtl_models.cpp)
  target_include_directories(orbvp_without_verilator PRIVATE ${PROJECT_BINARY_DIR}/modules/orientation/rtl/none
                                                             ${PROJECT_BINARY_DIR}/modules/feature_detection/rtl/none
                                                             ${PROJECT_BINARY_DIR}/modules/descriptor/rtl/none)
  target_link_libraries(orbvp_without_verilator PRIVATE orbvp_platform CLI11::CLI11)
  target_compile_definitions(test_rtl_platform PRIVATE ORBVP_WITHOUT_VERILATOR_BIN="$<TARGET_FILE:orbvp_without_verilator>")
  add_dependencies(test_rtl_platform orbvp_without_verilator)
endif()

if(YOSYS_EXECUTABLE)
  # The orientation unit at the paper's two points of Table I, its iterative styles at N = 8, the
  # moments unit folded by 16 (its quickest point, about a minute of CPU; C = 1 takes three), and
  # the descriptor engine at one test a clock (one lane, hierarchically), through the synth targets.
  foreach(point orientation_n8 orientation_n21 orientation_iterative_n8 orientation_folded_n8 moments_c16 descriptor_t1)
    add_test(NAME synth_${point} COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target synth_${point})
    set_tests_properties(synth_${point} PROPERTIES FIXTURES_SETUP synth_points LABELS "rtl;slow")
  endforeach()
  orbvp_add_test(test_rtl_synth SOURCES test_rtl_synth.cpp LIBS nlohmann_json::nlohmann_json LABELS slow)
  target_compile_definitions(test_rtl_synth PRIVATE ORBVP_SYNTH_DIR="${ORBVP_SYNTH_DIR}")
  set_tests_properties(test_rtl_synth PROPERTIES FIXTURES_REQUIRED synth_points)
endif()
