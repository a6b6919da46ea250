# Small firmwares of tests/iss: each exercises one thing of the ISS (built by sw/firmware's
# project with the ARM toolchain).
foreach(name iss_registers iss_interrupt iss_undefined iss_data_abort iss_bus_error iss_runaway)
  orbvp_add_firmware(${name} ${name}.cpp)
endforeach()
