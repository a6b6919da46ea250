# A C firmware for cpu.model=iss, built by the firmware project (sw/firmware) with the ARM
# toolchain; orbvp_add_firmware links the runtime (startup, newlib over the core port) and the
# linker script, and makes custom_firmware.elf.
orbvp_add_firmware(custom_firmware custom_firmware.c)
