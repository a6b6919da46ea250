# The descriptor engine's RTL (Verilog, parameters T tests a clock, F fraction bits, H RB3 half
# size): Verilated into the platform as descriptor.impl = rtl, and synthesized with Yosys.
set(ORBVP_DESCRIPTOR_RTL ${CMAKE_CURRENT_SOURCE_DIR}/descriptor_engine.v ${CMAKE_CURRENT_SOURCE_DIR}/descriptor_lane.v)
set(ORBVP_RTL_DESCRIPTOR_TESTS_PER_CYCLE "1;8;32" CACHE STRING
    "descriptor.tests_per_cycle points Verilated for descriptor.impl = rtl (at orientation.frac_bits = 14)")
set(ORBVP_RTL_DESCRIPTOR_FRAC_BITS 14)
# RB3's largest half size: a pattern coordinate is at most 15, so a rotated point reaches
# ceil(15 sqrt 2) = 22 pixels (the square region's LB3 of 45 lines).
set(ORBVP_RTL_DESCRIPTOR_HALF 22)

orbvp_rtl_library(orbvp_descriptor_rtl descriptor_rtl.cpp descriptor_rtl_models.cpp)

set(entries "")
set(headers "")
if(ORBVP_RTL)
  foreach(t ${ORBVP_RTL_DESCRIPTOR_TESTS_PER_CYCLE})
    set(f ${ORBVP_RTL_DESCRIPTOR_FRAC_BITS})
    set(h ${ORBVP_RTL_DESCRIPTOR_HALF})
    set(prefix Vdescriptor_t${t}_f${f}_h${h})
    orbvp_verilate_point(RTL_LIBRARY orbvp_descriptor_rtl PREFIX ${prefix} TOP descriptor_engine
                         SOURCES ${ORBVP_DESCRIPTOR_RTL} ARGS -GT=${t} -GF=${f} -GH=${h})
    list(APPEND headers ${prefix}.h)
    list(APPEND entries "X(${t}, ${f}, ${h}, ${prefix})")
  endforeach()
  list(APPEND headers modules/descriptor/rtl/verilated_descriptor.hpp)
endif()
orbvp_rtl_registry(INC descriptor_rtl_models.inc MACRO ORBVP_DESCRIPTOR_RTL_MODELS ENTRIES ${entries}
                   HEADERS ${headers})

# Synthesis, hierarchical (-noflatten): the T lanes are one module, synthesized once, and the
# engine is T of them plus what they share, so T = 32 costs about what T = 1 does (flat, T = 8
# alone took 13 minutes of CPU and 8 GB). The products are mapped to ALM logic (-nodsp): a
# 5-bit coordinate times sin or cos is a few shift-adds, and the paper's whole design has 8 DSP
# blocks. Points: T = 1, 8, 32 at the paper's 31-line RB3 (H = 15), the square region's RB3
# (H = 22) and three more fraction widths, for the resource model's fit (descriptor_cost.cpp).
foreach(point "1;15;14" "8;15;14" "32;15;14" "8;22;14" "8;15;6" "8;15;10" "8;15;20")
  list(GET point 0 t)
  list(GET point 1 h)
  list(GET point 2 f)
  set(name t${t})
  if(NOT h EQUAL 15)
    string(APPEND name _h${h})
  endif()
  if(NOT f EQUAL ${ORBVP_RTL_DESCRIPTOR_FRAC_BITS})
    string(APPEND name _f${f})
  endif()
  orbvp_synth_point(BLOCK descriptor POINT ${name} TOP descriptor_engine PARAMS T=${t} F=${f} H=${h}
                    SOURCES ${ORBVP_DESCRIPTOR_RTL} OPTIONS -noflatten -nodsp)
endforeach()
orbvp_synth_table(BLOCK descriptor COLUMNS T F H TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results.csv)
orbvp_synth_results_inc(TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results.csv)
