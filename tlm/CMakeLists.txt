# Shared TLM mechanisms: register banks, DDR, AXI interconnect, IRQ lines, protocol checker,
# activity counters, the technology file and the cost model. Blocks under modules/ and platform/ link orbvp_tlm.
add_subdirectory(config)

add_library(orbvp_tlm STATIC
  register.cpp
  register_bank.cpp
  ddr_timing.cpp
  ddr_memory.cpp
  l2_cache.cpp
  at_target.cpp
  bus_master.cpp
  interconnect/address_decoder.cpp
  interconnect/bus_channels.cpp
  interconnect/transfer_log.cpp
  interconnect/at_arbiter.cpp
  interconnect/axi_interconnect.cpp
  protocol_checker.cpp
  yaml_checks.cpp
  technology.cpp
  hw_cost.cpp
  cost_model.cpp
  memory_costs.cpp
  onchip_ram.cpp
  dmi_cache.cpp
  process_guard.cpp
  sanitizer_main_stack.cpp
)
target_link_libraries(orbvp_tlm
  PUBLIC orbvp::systemc nlohmann_json::nlohmann_json orbvp_config
  PRIVATE yaml-cpp)
