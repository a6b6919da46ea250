# Yosys synthesis of the blocks' RTL (modules/<block>/rtl), one JSON per parameter point:
#   cmake --build build --target synth        -> build/synth/<block>_<point>.json (every point)
#   cmake --build build --target synth_table  -> also rewrites each block's committed
#                                                modules/<block>/rtl/synth_results.csv
# A block's CMakeLists.txt calls orbvp_synth_point() per point and orbvp_synth_table() once.
include_guard(GLOBAL)
set(ORBVP_SYNTH_DIR ${PROJECT_BINARY_DIR}/synth)
set(ORBVP_SYNTH_POINT_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/synth_point.cmake)
set(ORBVP_SYNTH_TABLE_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/synth_table.cmake)
if(YOSYS_EXECUTABLE)
  add_custom_target(synth)
  add_custom_target(synth_table)
endif()

# orbvp_synth_point(BLOCK b POINT p TOP module PARAMS N=8 F=14 SOURCES a.v b.v [OPTIONS -noflatten]):
# target synth_<b>_<p>; OPTIONS go to synth_intel_alm.
function(orbvp_synth_point)
  cmake_parse_arguments(S "" "BLOCK;POINT;TOP" "PARAMS;SOURCES;OPTIONS" ${ARGN})
  if(NOT YOSYS_EXECUTABLE)
    return()
  endif()
  set(out ${ORBVP_SYNTH_DIR}/${S_BLOCK}_${S_POINT}.json)
  # Lists travel as comma-separated text: a ';' would split the command's arguments.
  string(REPLACE ";" "," params "${S_PARAMS}")
  string(REPLACE ";" "," sources "${S_SOURCES}")
  string(REPLACE ";" "," options "${S_OPTIONS}")
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DYOSYS=${YOSYS_EXECUTABLE} -DBLOCK=${S_BLOCK} -DPOINT=${S_POINT} -DTOP=${S_TOP}
            -DPARAMS=${params} -DSOURCES=${sources} -DOPTIONS=${options} -DOUT=${out} -P ${ORBVP_SYNTH_POINT_SCRIPT}
    DEPENDS ${S_SOURCES} ${ORBVP_SYNTH_POINT_SCRIPT}
    COMMENT "Yosys synth_intel_alm: ${S_BLOCK} ${S_POINT}" VERBATIM)
  add_custom_target(synth_${S_BLOCK}_${S_POINT} DEPENDS ${out})
  add_dependencies(synth synth_${S_BLOCK}_${S_POINT})
  set_property(GLOBAL APPEND PROPERTY ORBVP_SYNTH_${S_BLOCK} ${out})
endfunction()

# orbvp_synth_table(BLOCK b COLUMNS N F TABLE path): synth_table writes the block's points as CSV.
function(orbvp_synth_table)
  cmake_parse_arguments(S "" "BLOCK;TABLE" "COLUMNS" ${ARGN})
  if(NOT YOSYS_EXECUTABLE)
    return()
  endif()
  get_property(outs GLOBAL PROPERTY ORBVP_SYNTH_${S_BLOCK})
  string(REPLACE ";" "," jsons "${outs}")
  string(REPLACE ";" "," columns "${S_COLUMNS}")
  add_custom_target(synth_table_${S_BLOCK}
    COMMAND ${CMAKE_COMMAND} -DJSONS=${jsons} -DCOLUMNS=${columns} -DOUT=${S_TABLE} -P ${ORBVP_SYNTH_TABLE_SCRIPT}
    DEPENDS ${outs} ${ORBVP_SYNTH_TABLE_SCRIPT}
    COMMENT "Yosys results of ${S_BLOCK} -> ${S_TABLE}" VERBATIM)
  add_dependencies(synth_table synth_table_${S_BLOCK})
endfunction()

# orbvp_synth_results_inc(TABLE path [INC name]): the committed table as C++ rows for the block's
# resource model, {{parameters...}, aluts, registers, dsps, memory_bits}, in INC (default
# synth_results.inc) of the block's build folder (written at configure time; editing the table
# re-configures).
function(orbvp_synth_results_inc)
  cmake_parse_arguments(S "" "TABLE;INC" "" ${ARGN})
  if(NOT S_INC)
    set(S_INC synth_results.inc)
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${S_TABLE})
  file(STRINGS ${S_TABLE} lines)
  list(POP_FRONT lines header)
  string(REPLACE "," ";" columns "${header}")
  list(LENGTH columns n)
  math(EXPR nparams "${n} - 4")
  set(rows "")
  foreach(line ${lines})
    string(REPLACE "," ";" v "${line}")
    list(SUBLIST v 0 ${nparams} params)
    list(SUBLIST v ${nparams} 4 resources)
    string(REPLACE ";" ", " params "${params}")
    string(REPLACE ";" ", " resources "${resources}")
    string(APPEND rows "    {{${params}}, ${resources}},\n")
  endforeach()
  file(RELATIVE_PATH rel ${PROJECT_SOURCE_DIR} ${S_TABLE})
  file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${S_INC}
       CONTENT "// Generated from ${rel} (columns ${header}): one SynthResult a row.\n${rows}")
endfunction()
