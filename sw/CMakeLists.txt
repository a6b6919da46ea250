# Software that runs on the ARM cores: the accelerator's register-level driver and the SLAM
# front end. No SystemC here: the platform backs sw::BusIo with TLM transactions, the real chip
# with the Linux MMIO backend of hal/ (mmap'ed windows, UIO interrupts).
add_library(orbvp_sw STATIC software_config.cpp orb_driver.cpp camera_driver.cpp slam_frontend.cpp frame_task.cpp frontend_cost.cpp software_orb_task.cpp software_orb.cpp
  hal/mapped_window.cpp hal/uio_interrupt.cpp hal/linux_mmio_bus.cpp hal/recording_bus_io.cpp)
target_link_libraries(orbvp_sw PUBLIC orbvp_model)

# The firmware of cpu.model=iss: sw/'s driver and frame task for the ARM (sw/firmware), built
# when Debian's arm-none-eabi toolchain is installed (bootstrap.sh installs it). Its own CMake
# project, since it needs its own toolchain (sw/firmware/CMakeLists.txt says why).
find_program(ORBVP_ARM_GXX arm-none-eabi-g++)
set(ORBVP_FIRMWARE_ELF "" PARENT_SCOPE)
set(ORBVP_SOFTWARE_ORB_ELF "" PARENT_SCOPE)
if(ORBVP_ARM_GXX)  # with its C++ library (libstdc++-arm-none-eabi-newlib): the driver uses std::vector
  execute_process(COMMAND ${ORBVP_ARM_GXX} -mcpu=cortex-a9 -mfpu=neon -mfloat-abi=hard -print-file-name=libstdc++.a
    OUTPUT_VARIABLE arm_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT IS_ABSOLUTE "${arm_libstdcxx}")
    message(STATUS "arm-none-eabi-g++ has no libstdc++: the firmware of cpu.model=iss is not built")
    set(ORBVP_ARM_GXX "")
  endif()
endif()
if(ORBVP_ARM_GXX)
  include(ExternalProject)
  set(fw_dir "${CMAKE_CURRENT_BINARY_DIR}/firmware")
  ExternalProject_Add(orbvp_firmware
    SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/firmware"
    BINARY_DIR "${fw_dir}"
    CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${CMAKE_CURRENT_SOURCE_DIR}/firmware/arm-none-eabi.cmake
      -DCMAKE_BUILD_TYPE=Release -DORBVP_SOURCE_DIR=${PROJECT_SOURCE_DIR}
      -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER} -DCMAKE_C_COMPILER_LAUNCHER=${CMAKE_C_COMPILER_LAUNCHER}
    BUILD_ALWAYS ON  # the sub-build is incremental: it rebuilds what changed in sw/
    INSTALL_COMMAND ""
    BUILD_BYPRODUCTS "${fw_dir}/orbvp_firmware.elf" "${fw_dir}/orbvp_software_orb.elf")
  set(ORBVP_FIRMWARE_ELF "${fw_dir}/orbvp_firmware.elf" PARENT_SCOPE)
  set(ORBVP_SOFTWARE_ORB_ELF "${fw_dir}/orbvp_software_orb.elf" PARENT_SCOPE)  # extractor.engine=arm
  set(ORBVP_FIRMWARE_DIR "${fw_dir}" PARENT_SCOPE)
endif()
