# The firmware, built with the ARM toolchain (arm-none-eabi.cmake) as a project of its own: the
# platform's build runs it as an ExternalProject (sw/CMakeLists.txt). A CMake project has one
# toolchain, so a second compiler needs a second project; an ExternalProject keeps CMake's own
# dependency scanning and flags for it, where custom commands would redo them by hand.
cmake_minimum_required(VERSION 3.16)
project(orbvp_firmware C CXX ASM)

set(ORBVP_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../.." CACHE PATH "the orbvp sources")
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-ffunction-sections -fdata-sections -Wall -Wextra)

# What every firmware links: reset and IRQ entry, newlib's system calls over the core port,
# sw::BusIo over MMIO. orbvp_add_firmware(NAME SOURCES...) makes NAME.elf for the platform.
add_library(orbvp_fw_runtime STATIC startup.S syscalls.cpp bare_metal_bus.cpp)
# orbvp_regs.h, for C firmware: `orbvp regmap --c-header`, written here by the platform's build.
target_include_directories(orbvp_fw_runtime PUBLIC "${ORBVP_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/include")
set(ORBVP_LINKER_SCRIPT "${CMAKE_CURRENT_SOURCE_DIR}/firmware.ld")
function(orbvp_add_firmware name)
  add_executable(${name} ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${ORBVP_LINKER_SCRIPT}")
  target_link_libraries(${name} PRIVATE orbvp_fw_runtime)
  target_link_options(${name} PRIVATE -T "${ORBVP_LINKER_SCRIPT}" --specs=nosys.specs -Wl,--gc-sections)
endfunction()

# The bundled firmware: sw/'s driver, camera driver, frame task and front end, unchanged.
add_library(orbvp_fw_frames STATIC firmware_frames.cpp frontend_cost.cpp
  "${ORBVP_SOURCE_DIR}/sw/camera_driver.cpp" "${ORBVP_SOURCE_DIR}/sw/slam_frontend.cpp")
target_link_libraries(orbvp_fw_frames PUBLIC orbvp_fw_runtime)
orbvp_add_firmware(orbvp_firmware main.cpp "${ORBVP_SOURCE_DIR}/sw/orb_driver.cpp" "${ORBVP_SOURCE_DIR}/sw/frame_task.cpp")
target_link_libraries(orbvp_firmware PRIVATE orbvp_fw_frames)

# extractor.engine=arm: ORB in software, the reference model's kernels for the ARM (only the
# kernels: the configuration, with its parameter code, stays on the host, which sends the job).
set(kernels "${ORBVP_SOURCE_DIR}/modules")
orbvp_add_firmware(orbvp_software_orb software_orb_main.cpp "${ORBVP_SOURCE_DIR}/sw/software_orb_task.cpp"
  "${kernels}/resize/resize_kernel.cpp" "${kernels}/feature_detection/fast_kernel.cpp"
  "${kernels}/feature_detection/moments_kernel.cpp" "${kernels}/orientation/orientation_kernel.cpp"
  "${kernels}/gaussian/gaussian_kernel.cpp" "${kernels}/descriptor/descriptor_kernel.cpp"
  "${kernels}/descriptor/rs_brief.cpp")
target_link_libraries(orbvp_software_orb PRIVATE orbvp_fw_frames)

# Small programs of the ISS's tests, and the C firmware example (with orbvp_regs.h).
add_subdirectory("${ORBVP_SOURCE_DIR}/tests/iss/firmware" "${CMAKE_CURRENT_BINARY_DIR}/tests/iss/firmware")
if(EXISTS "${CMAKE_CURRENT_BINARY_DIR}/include/orbvp_regs.h")
  add_subdirectory("${ORBVP_SOURCE_DIR}/examples/custom_firmware" "${CMAKE_CURRENT_BINARY_DIR}/examples/custom_firmware")
endif()
