# Boost.Test suites, one executable per block, run by CTest from the repository root so that
# test data paths (scenarios/frames, tests/data) resolve the same everywhere.
function(orbvp_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
endfunction()

add_subdirectory(model)
add_subdirectory(tlm)
add_subdirectory(platform)
