# Toolchain of the firmware build: Debian's arm-none-eabi GCC with newlib, for a Cortex-A9 in
# ARM state with VFPv3 and NEON (hard-float: newlib's v7-a+simd multilib).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER arm-none-eabi-gcc)
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(ORBVP_ARM_FLAGS "-mcpu=cortex-a9 -marm -mfpu=neon -mfloat-abi=hard")
set(CMAKE_C_FLAGS_INIT "${ORBVP_ARM_FLAGS}")
set(CMAKE_CXX_FLAGS_INIT "${ORBVP_ARM_FLAGS}")
set(CMAKE_ASM_FLAGS_INIT "${ORBVP_ARM_FLAGS}")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${ORBVP_ARM_FLAGS} -nostartfiles")
