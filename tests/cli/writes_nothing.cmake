# A command given bad input exits 2 with one line on stderr, nothing on stdout, and leaves no output file.
#   -DEXE=… -DARGS="a|b|c" -DOUT=the file it must not write
string(REPLACE "|" ";" args "${ARGS}")
file(REMOVE "${OUT}")
execute_process(COMMAND ${EXE} ${args} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(STRIP "${err}" stripped)
string(FIND "${stripped}" "\n" newline)
if(NOT rc STREQUAL "2" OR NOT out STREQUAL "" OR NOT newline EQUAL -1 OR stripped STREQUAL "")
  message(FATAL_ERROR "expected exit status 2, no stdout and one line on stderr; got ${rc}\nstdout:\n${out}\nstderr:\n${err}")
endif()
if(EXISTS "${OUT}")
  message(FATAL_ERROR "${OUT} was written")
endif()
