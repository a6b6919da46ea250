# The orientation unit's RTL (Verilog, parameters N and F): Verilated into the platform as
# orientation.impl = rtl, and synthesized with Yosys (target synth).
set(ORBVP_ORIENTATION_RTL
  ${CMAKE_CURRENT_SOURCE_DIR}/orientation_unit.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sqrt_pipeline.v
  ${CMAKE_CURRENT_SOURCE_DIR}/divider_pipeline.v
  ${PROJECT_SOURCE_DIR}/modules/common/rtl/delay_line.v)
# Verilating a point costs about 10 s of CPU; these cover the paper's N = 8 and both extremes.
set(ORBVP_RTL_ORIENTATION_WORD_LENGTHS "4;8;21" CACHE STRING
    "orientation.word_length points Verilated for orientation.impl = rtl (at orientation.frac_bits = 14)")
set(ORBVP_RTL_ORIENTATION_FRAC_BITS 14)

orbvp_rtl_library(orbvp_orientation_rtl orientation_rtl.cpp orientation_rtl_models.cpp)

set(entries "")
set(headers "")
if(ORBVP_RTL)
  foreach(n ${ORBVP_RTL_ORIENTATION_WORD_LENGTHS})
    set(f ${ORBVP_RTL_ORIENTATION_FRAC_BITS})
    set(prefix Vorientation_n${n}_f${f})
    orbvp_verilate_point(RTL_LIBRARY orbvp_orientation_rtl PREFIX ${prefix} TOP orientation_unit
                         SOURCES ${ORBVP_ORIENTATION_RTL} ARGS -GN=${n} -GF=${f})
    list(APPEND headers ${prefix}.h)
    list(APPEND entries "X(${n}, ${f}, ${prefix})")
  endforeach()
  list(APPEND headers modules/orientation/rtl/verilated_orientation.hpp)
endif()
orbvp_rtl_registry(INC orientation_rtl_models.inc MACRO ORBVP_ORIENTATION_RTL_MODELS ENTRIES ${entries}
                   HEADERS ${headers})

# Synthesis at every word length the platform accepts (orientation.word_length 4..21) at the
# default F = 14, and a grid over orientation.frac_bits (6..20) so that the resource model's fit
# (orientation_cost.cpp) sees both widths move.
foreach(n RANGE 4 21)
  orbvp_synth_point(BLOCK orientation POINT n${n} TOP orientation_unit
                    PARAMS N=${n} F=${ORBVP_RTL_ORIENTATION_FRAC_BITS} SOURCES ${ORBVP_ORIENTATION_RTL})
endforeach()
foreach(f 6 10 17 20)
  foreach(n 4 8 14 21)
    orbvp_synth_point(BLOCK orientation POINT n${n}_f${f} TOP orientation_unit
                      PARAMS N=${n} F=${f} SOURCES ${ORBVP_ORIENTATION_RTL})
  endforeach()
endforeach()
orbvp_synth_table(BLOCK orientation COLUMNS N F TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results.csv)
orbvp_synth_results_inc(TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results.csv)
