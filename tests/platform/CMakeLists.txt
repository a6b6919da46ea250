# Platform-level suites: the accelerator's register interface, each block through its sockets,
# the SoC's parts and TLM base-protocol conformance. Each executable elaborates one SystemC bench
# (see tlm/testing/sc_test_main.hpp). The suites that run the orbvp program are in tests/cli.
orbvp_add_test(test_register_map SOURCES test_register_map.cpp LIBS orbvp_platform)
orbvp_add_test(test_unicorn_loading SOURCES test_unicorn_loading.cpp LIBS orbvp_platform LABELS iss)
orbvp_add_test(test_param_keys   SOURCES test_param_keys.cpp   LIBS orbvp_platform)
orbvp_add_test(test_blocks       SOURCES test_blocks.cpp       LIBS orbvp_platform)
orbvp_add_test(test_protocol     SOURCES test_protocol.cpp     LIBS orbvp_platform)
orbvp_add_test(test_resources    SOURCES test_resources.cpp    LIBS orbvp_platform)
orbvp_add_test(test_line_buffers SOURCES test_line_buffers.cpp LIBS orbvp_platform LABELS tlm)
orbvp_add_test(test_dmi          SOURCES test_dmi.cpp          LIBS orbvp_platform LABELS tlm)
orbvp_add_test(test_feature_csv  SOURCES test_feature_csv.cpp  LIBS orbvp_platform)
foreach(t test_register_map test_blocks test_protocol test_resources)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()

# orbvp sweep's pieces (the command on real frames is tests/cli/test_sweep_cli).
orbvp_add_test(test_sweep SOURCES test_sweep.cpp LIBS orbvp_platform)

# orbvp uncertainty's pieces: the Latin hypercube, the ranking, ranges (the command is tests/cli).
orbvp_add_test(test_uncertainty SOURCES test_uncertainty.cpp LIBS orbvp_platform)

# The camera: frame delivery into the two DDR buffers, its registers, injected overruns.
orbvp_add_test(test_camera SOURCES test_camera.cpp LIBS orbvp_platform)

orbvp_add_test(test_frame_decoder SOURCES test_frame_decoder.cpp LIBS orbvp_platform)

# platform/'s rooms include only the rooms below them (the order of platform/CMakeLists.txt).
orbvp_add_test(test_layering SOURCES test_layering.cpp)
