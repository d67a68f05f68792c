# cmake -DVALIDATOR=glslangValidator -DPRELUDE=<shader_prelude> -DSHADER=<stage file> -DOUT=<dir> -P glslang_check.cmake
# Validates one shader stage as the C++ side assembles it (gl.h shader_with_prelude()): the file's
# #version line, gpu::shader_constants() (printed by PRELUDE), "#line 2", then the rest of the file.
execute_process(COMMAND ${PRELUDE} OUTPUT_VARIABLE prelude RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${PRELUDE} failed: ${rc}")
endif()
file(READ ${SHADER} text)
string(FIND "${text}" "\n" eol)
math(EXPR cut "${eol} + 1")
string(SUBSTRING "${text}" 0 ${cut} version)
string(SUBSTRING "${text}" ${cut} -1 rest)
get_filename_component(name ${SHADER} NAME)
file(MAKE_DIRECTORY ${OUT})
file(WRITE ${OUT}/${name} "${version}${prelude}#line 2\n${rest}")
execute_process(COMMAND ${VALIDATOR} ${OUT}/${name} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${name} (assembled in ${OUT}/${name}) does not validate:\n${out}${err}")
endif()
