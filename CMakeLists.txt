cmake_minimum_required(VERSION 3.25)
project(orbvp VERSION 0.1.0 LANGUAGES CXX)

# orbvp: SystemC TLM-2.0 virtual platform of the FPGA ORB feature extractor (Fang et al. 2017).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

# Every dependency comes from Debian's packages (see bootstrap.sh).
include(cmake/orbvpSystemC.cmake)
if(NOT orbvp_SYSTEMC_FOUND)
  message(FATAL_ERROR "SystemC not found: neither its CMake package (SystemCLanguage_DIR) nor "
                      "pkg-config's systemc (Debian package libsystemc-dev)")
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
find_package(JPEG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
# RTL of the key blocks (modules/*/rtl): Verilated into the platform when Debian's verilator is
# installed (ORBVP_RTL), synthesized by the `synth` target when yosys is.
# Both default to off when orbvp is a subproject (add_subdirectory): its user wants the libraries.
find_package(verilator HINTS $ENV{VERILATOR_ROOT} /usr/share/verilator QUIET)
set(orbvp_rtl_default OFF)
if(verilator_FOUND AND PROJECT_IS_TOP_LEVEL)
  set(orbvp_rtl_default ON)
endif()
option(ORBVP_RTL "Verilate the blocks' RTL into the platform (Debian package verilator)" ${orbvp_rtl_default})
if(ORBVP_RTL AND NOT verilator_FOUND)
  message(FATAL_ERROR "ORBVP_RTL is ON but Verilator is not installed (Debian package verilator)")
endif()
option(ORBVP_SYNTH "Synthesize the blocks' RTL with Yosys (target synth, its tests) when yosys is installed"
       ${PROJECT_IS_TOP_LEVEL})
if(ORBVP_SYNTH)
  find_program(YOSYS_EXECUTABLE yosys)
endif()
include(modules/common/rtl/synth.cmake)
include(modules/common/rtl/verilated_points.cmake)

# Tests and the benchmark are built when orbvp is the top project; a project that includes it
# with add_subdirectory(orbvp) gets only the libraries and the program unless it asks.
option(ORBVP_BUILD_TESTS "Build orbvp's tests and benchmark" ${PROJECT_IS_TOP_LEVEL})

add_subdirectory(tlm)
add_subdirectory(modules)
add_subdirectory(sw)
add_subdirectory(platform)
if(ORBVP_BUILD_TESTS)
  # OpenCV is the tests' reference (its ORB, imread), never the platform's.
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs features2d)
  find_package(Boost REQUIRED COMPONENTS unit_test_framework)
  enable_testing()
  add_subdirectory(bench)
  add_subdirectory(tests)
  add_subdirectory(examples/custom_block)
endif()
