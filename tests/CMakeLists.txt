# Boost.Test suites, one executable per block, run by CTest from the repository root so that
# test data paths (scenarios/frames, tests/data) resolve the same everywhere.
# Every test is labelled with its folder (model, tlm, platform) plus any LABELS given (cli, slow):
# `ctest -L model` runs one label, `ctest -LE slow` leaves the slow ones out. ARGS go to the
# test's command line.
function(orbvp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS;ARGS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name} ${T_ARGS} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set_tests_properties(${name} PROPERTIES LABELS "${folder};${T_LABELS}")
  # A suite of tests/cli runs the orbvp program as a user does: it gets the program's path (as
  # does one labelled cli elsewhere: the RTL's, built only with the Verilated blocks).
  if(folder STREQUAL "cli" OR "cli" IN_LIST T_LABELS)
    target_compile_definitions(${name} PRIVATE ORBVP_BIN="$<TARGET_FILE:orbvp>")
    add_dependencies(${name} orbvp)
  endif()
endfunction()

add_subdirectory(model)
add_subdirectory(tlm)
add_subdirectory(platform)
add_subdirectory(sw)
add_subdirectory(cli)
if(ORBVP_FIRMWARE_DIR)  # the ARM cross compiler was found
  add_subdirectory(iss)
endif()
add_subdirectory(fuzz)
if(ORBVP_RTL OR YOSYS_EXECUTABLE)
  add_subdirectory(rtl)
endif()
