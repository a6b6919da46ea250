# One Boost.Test executable per TLM mechanism; each one elaborates a single SystemC testbench
# (see tlm/testing/sc_test_main.hpp).
orbvp_add_test(test_register_bank    SOURCES test_register_bank.cpp    LIBS orbvp_tlm)
orbvp_add_test(test_ddr_memory       SOURCES test_ddr_memory.cpp       LIBS orbvp_tlm)
orbvp_add_test(test_axi_interconnect SOURCES test_axi_interconnect.cpp LIBS orbvp_tlm)
orbvp_add_test(test_address_decoder  SOURCES test_address_decoder.cpp  LIBS orbvp_tlm)
orbvp_add_test(test_bus_channels     SOURCES test_bus_channels.cpp     LIBS orbvp_tlm)
orbvp_add_test(test_memory_system    SOURCES test_memory_system.cpp    LIBS orbvp_tlm)
orbvp_add_test(test_protocol_checker SOURCES test_protocol_checker.cpp LIBS orbvp_tlm)
orbvp_add_test(test_cost_model       SOURCES test_cost_model.cpp       LIBS orbvp_tlm)
orbvp_add_test(test_irq_line         SOURCES test_irq_line.cpp         LIBS orbvp_tlm)
# The parameter set and its tables (tlm/config), on a table of its own and the model's keys.
orbvp_add_test(test_param_set        SOURCES test_param_set.cpp        LIBS orbvp_model)
