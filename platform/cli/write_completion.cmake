# cmake -DORBVP=path/to/orbvp -DSHELL_NAME=bash|zsh -DOUT=file -P write_completion.cmake: the
# completion script `orbvp completion` prints, as a file to install.
execute_process(COMMAND ${ORBVP} completion ${SHELL_NAME} OUTPUT_FILE ${OUT}.tmp RESULT_VARIABLE failed)
if(failed)
  message(FATAL_ERROR "orbvp completion ${SHELL_NAME} failed: ${failed}")
endif()
file(RENAME ${OUT}.tmp ${OUT})
