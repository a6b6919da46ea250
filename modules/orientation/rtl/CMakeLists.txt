# The orientation unit's RTL (Verilog, parameters N and F) in its three orientation.rtl_style
# variants: Verilated into the platform as orientation.impl = rtl, and synthesized with Yosys
# (target synth).
set(ORBVP_ORIENTATION_RTL
  ${CMAKE_CURRENT_SOURCE_DIR}/orientation_unit.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sqrt_pipeline.v
  ${CMAKE_CURRENT_SOURCE_DIR}/divider_pipeline.v
  ${PROJECT_SOURCE_DIR}/modules/common/rtl/delay_line.v)
set(ORBVP_ORIENTATION_ITERATIVE_RTL
  ${CMAKE_CURRENT_SOURCE_DIR}/orientation_iterative.v
  ${CMAKE_CURRENT_SOURCE_DIR}/moment_magnitudes.v
  ${CMAKE_CURRENT_SOURCE_DIR}/moment_keep.v
  ${CMAKE_CURRENT_SOURCE_DIR}/sincos_output.v)
# Verilating a point costs about 10 s of CPU; these cover the paper's N = 8 and both extremes
# for the pipelined unit, and Table I's two word lengths for the iterative ones.
set(ORBVP_RTL_ORIENTATION_WORD_LENGTHS "4;8;21" CACHE STRING
    "orientation.word_length points Verilated for orientation.impl = rtl (at orientation.frac_bits = 14)")
set(ORBVP_RTL_ORIENTATION_STYLE_WORD_LENGTHS "8;21" CACHE STRING
    "orientation.word_length points Verilated for orientation.rtl_style = iterative and folded")
set(ORBVP_RTL_ORIENTATION_FRAC_BITS 14)

orbvp_rtl_library(orbvp_orientation_rtl orientation_rtl.cpp orientation_rtl_models.cpp)

# The styles: orientation.rtl_style, the OrientationStyle enumerator, the top module, its
# square-root and quotient bits a clock (orientation_params.cpp has the same), its sources.
set(styles pipelined iterative folded)
set(enum_pipelined Pipelined)
set(enum_iterative Iterative)
set(enum_folded Folded)
set(top_pipelined orientation_unit)
set(top_iterative orientation_iterative)
set(top_folded orientation_iterative)
set(params_pipelined "")
set(params_iterative R=1)
set(params_folded R=4)
set(rtl_pipelined ${ORBVP_ORIENTATION_RTL})
set(rtl_iterative ${ORBVP_ORIENTATION_ITERATIVE_RTL})
set(rtl_folded ${ORBVP_ORIENTATION_ITERATIVE_RTL})
set(points_pipelined ${ORBVP_RTL_ORIENTATION_WORD_LENGTHS})
set(points_iterative ${ORBVP_RTL_ORIENTATION_STYLE_WORD_LENGTHS})
set(points_folded ${ORBVP_RTL_ORIENTATION_STYLE_WORD_LENGTHS})
# The pipelined unit's points keep their names (orientation_n8, Vorientation_n8_f14).
set(name_pipelined orientation)
set(name_iterative orientation_iterative)
set(name_folded orientation_folded)

set(entries "")
set(headers "")
set(f ${ORBVP_RTL_ORIENTATION_FRAC_BITS})
foreach(style ${styles})
  set(args "")
  foreach(p ${params_${style}})
    list(APPEND args -G${p})
  endforeach()
  if(ORBVP_RTL)
    foreach(n ${points_${style}})
      set(prefix V${name_${style}}_n${n}_f${f})
      orbvp_verilate_point(RTL_LIBRARY orbvp_orientation_rtl PREFIX ${prefix} TOP ${top_${style}}
                           SOURCES ${rtl_${style}} ARGS -GN=${n} -GF=${f} ${args})
      list(APPEND headers ${prefix}.h)
      list(APPEND entries "X(${enum_${style}}, ${n}, ${f}, ${prefix})")
    endforeach()
  endif()

  # Synthesis of the pipelined unit at every word length the platform accepts
  # (orientation.word_length 4..21) at the default F = 14, and a grid over orientation.frac_bits
  # (6..20) so that the resource model's fit (orientation_cost.cpp) sees both widths move; the
  # iterative units, a few widths of one step each, on a coarser grid.
  if(style STREQUAL pipelined)
    set(word_lengths "")
    foreach(n RANGE 4 21)
      list(APPEND word_lengths ${n})
    endforeach()
    set(grid_frac_bits 6 10 17 20)
    set(grid_word_lengths 4 8 14 21)
  else()
    set(word_lengths 4 8 14 21)
    set(grid_frac_bits 6 20)
    set(grid_word_lengths 4 8 21)
  endif()
  foreach(n ${word_lengths})
    orbvp_synth_point(BLOCK ${name_${style}} POINT n${n} TOP ${top_${style}}
                      PARAMS N=${n} F=${f} ${params_${style}} SOURCES ${rtl_${style}})
  endforeach()
  foreach(fb ${grid_frac_bits})
    foreach(n ${grid_word_lengths})
      orbvp_synth_point(BLOCK ${name_${style}} POINT n${n}_f${fb} TOP ${top_${style}}
                        PARAMS N=${n} F=${fb} ${params_${style}} SOURCES ${rtl_${style}})
    endforeach()
  endforeach()
  if(style STREQUAL pipelined)
    set(table synth_results)
  else()
    set(table synth_results_${style})
  endif()
  orbvp_synth_table(BLOCK ${name_${style}} COLUMNS N F TABLE ${CMAKE_CURRENT_SOURCE_DIR}/${table}.csv)
  orbvp_synth_results_inc(TABLE ${CMAKE_CURRENT_SOURCE_DIR}/${table}.csv INC ${table}.inc)
endforeach()
if(ORBVP_RTL)
  list(APPEND headers modules/orientation/rtl/verilated_orientation.hpp)
endif()
orbvp_rtl_registry(INC orientation_rtl_models.inc MACRO ORBVP_ORIENTATION_RTL_MODELS ENTRIES ${entries}
                   HEADERS ${headers})
