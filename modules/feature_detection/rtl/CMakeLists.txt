# The FAST unit's RTL (Verilog): Verilated into the platform as fast.impl = rtl, and synthesized
# with Yosys (target synth).
set(ORBVP_FAST_RTL ${CMAKE_CURRENT_SOURCE_DIR}/fast_unit.v)

orbvp_rtl_library(orbvp_fast_rtl fast_rtl.cpp fast_rtl_models.cpp)

set(entries "")
set(headers "")
if(ORBVP_RTL)
  # The score line buffer is Verilated at its largest (MAXW 8192 = frame.max_width's limit).
  orbvp_verilate_point(RTL_LIBRARY orbvp_fast_rtl PREFIX Vfast_unit TOP fast_unit SOURCES ${ORBVP_FAST_RTL}
                       ARGS -GMAXW=8192 -GXW=13)
  set(entries "X(Vfast_unit)")
  set(headers Vfast_unit.h modules/feature_detection/rtl/verilated_fast.hpp)
endif()
orbvp_rtl_registry(INC fast_rtl_models.inc MACRO ORBVP_FAST_RTL_MODELS ENTRIES ${entries} HEADERS ${headers})

# Synthesis at the paper's VGA line (frame.max_width 640: a 640 x 16-bit score line buffer).
orbvp_synth_point(BLOCK fast POINT w640 TOP fast_unit PARAMS MAXW=640 XW=10 SOURCES ${ORBVP_FAST_RTL})
orbvp_synth_table(BLOCK fast COLUMNS MAXW XW TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results.csv)
orbvp_synth_results_inc(TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results.csv)

# The moments unit's RTL (Verilog, parameter C = moments.cycles_per_feature, the folding factor):
# Verilated into the platform as moments.impl = rtl, and synthesized with Yosys (target synth).
set(ORBVP_MOMENTS_RTL ${CMAKE_CURRENT_SOURCE_DIR}/moments_unit.v ${CMAKE_CURRENT_SOURCE_DIR}/moments_axis.v
  ${PROJECT_SOURCE_DIR}/modules/common/rtl/carry_adder.v)
# The unfolded unit and the most folded one; the generated C++ of C = 1 is 4 MB and takes minutes
# to compile, so the points between are Verilated on request (-DORBVP_RTL_MOMENTS_CYCLES_PER_FEATURE)
# and then checked under the test label slow (tests/rtl/CMakeLists.txt).
set(ORBVP_RTL_MOMENTS_CYCLES_PER_FEATURE "1;16" CACHE STRING
    "moments.cycles_per_feature points Verilated for moments.impl = rtl")
orbvp_rtl_library(orbvp_moments_rtl moments_rtl.cpp moments_rtl_models.cpp)
set(entries "")
set(headers "")
if(ORBVP_RTL)
  foreach(c ${ORBVP_RTL_MOMENTS_CYCLES_PER_FEATURE})
    orbvp_verilate_point(RTL_LIBRARY orbvp_moments_rtl PREFIX Vmoments_c${c} TOP moments_unit
                         SOURCES ${ORBVP_MOMENTS_RTL} ARGS -GC=${c})
    list(APPEND headers Vmoments_c${c}.h)
    list(APPEND entries "X(${c}, Vmoments_c${c})")
  endforeach()
  list(APPEND headers modules/feature_detection/rtl/verilated_moments.hpp)
endif()
orbvp_rtl_registry(INC moments_rtl_models.inc MACRO ORBVP_MOMENTS_RTL_MODELS ENTRIES ${entries} HEADERS ${headers})

# Synthesis at every folding factor the table holds, hierarchically (the two axes one module, each adder one)
# with the products in logic: the weights are constants and the slice index has at most 4 bits.
foreach(c 1 2 4 8 16)
  orbvp_synth_point(BLOCK moments POINT c${c} TOP moments_unit PARAMS C=${c} SOURCES ${ORBVP_MOMENTS_RTL}
                    OPTIONS -noflatten -nodsp)
endforeach()
orbvp_synth_table(BLOCK moments COLUMNS C TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results_moments.csv)
orbvp_synth_results_inc(TABLE ${CMAKE_CURRENT_SOURCE_DIR}/synth_results_moments.csv INC synth_results_moments.inc)
