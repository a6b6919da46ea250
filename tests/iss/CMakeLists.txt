# cpu.model=iss: the ARM firmware on the instruction-set simulator (platform/soc/iss), through
# the orbvp program. The small firmwares of firmware/ are built by sw/firmware's project.
set(iss_fw "${ORBVP_FIRMWARE_DIR}/tests/iss/firmware")
orbvp_add_test(test_iss SOURCES test_iss.cpp LABELS "cli;iss")
target_compile_definitions(test_iss PRIVATE ORBVP_ISS_FIRMWARE="${iss_fw}"
  ORBVP_CUSTOM_FIRMWARE="${ORBVP_FIRMWARE_DIR}/examples/custom_firmware/custom_firmware.elf")
add_dependencies(test_iss orbvp_firmware)
# The second bundled scenario's frames, firmware against task model (about a minute).
orbvp_add_test(test_iss_fang SOURCES test_iss_fang.cpp LABELS "cli;iss;slow")
# extractor.engine=arm: the reference model's kernels on the ISS against the reference model.
orbvp_add_test(test_iss_software_orb SOURCES test_iss_software_orb.cpp LABELS "cli;iss")
add_dependencies(test_iss_software_orb orbvp_firmware)
