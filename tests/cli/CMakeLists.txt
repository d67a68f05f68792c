# CLI tests through ctest. vitrail_cli_test(NAME ARGS a b c [RC n] [STDOUT re] [STDERR re] [STDOUT_EMPTY])
# checks the exit status (0 unless RC), the output and, for RC 2, a one-line error and no stdout.
set(VITRAIL $<TARGET_FILE:vitrail>)
set(CLI_DATA ${PROJECT_SOURCE_DIR}/tests/data)

function(vitrail_cli_test name)
  cmake_parse_arguments(T "STDOUT_EMPTY" "RC;STDOUT;STDERR" "ARGS" ${ARGN})
  list(JOIN T_ARGS "|" joined)
  # Each -D is its own quoted argument (never a CMake list: a regex may hold an unbalanced "]").
  set(rc_arg "-DRC=0")
  set(out_arg "-DNO_STDOUT_REGEX=1")
  set(err_arg "-DNO_STDERR_REGEX=1")
  set(empty_arg "-DSTDOUT_EMPTY=OFF")
  if(DEFINED T_RC)
    set(rc_arg "-DRC=${T_RC}")
  endif()
  if(DEFINED T_STDOUT)
    set(out_arg "-DSTDOUT_REGEX=${T_STDOUT}")
  endif()
  if(DEFINED T_STDERR)
    set(err_arg "-DSTDERR_REGEX=${T_STDERR}")
  endif()
  if(T_STDOUT_EMPTY OR "${T_RC}" STREQUAL "2")
    set(empty_arg "-DSTDOUT_EMPTY=ON")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:vitrail>" "-DARGS=${joined}" "${rc_arg}"
           "${out_arg}" "${err_arg}" "${empty_arg}" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
endfunction()

# The error a bad-input file must give, from its first line: "<!-- expect: REGEX -->" (SVG) or
# "# expect: REGEX" (TOML). vitrail_expected_error(FILE OUT_VAR)
function(vitrail_expected_error file out)
  file(STRINGS ${file} first LIMIT_COUNT 1)
  string(REGEX REPLACE "^(<!-- |# )expect: (.*)$" "\\2" expect "${first}")
  string(REGEX REPLACE " -->$" "" expect "${expect}")
  if(expect STREQUAL first)
    message(FATAL_ERROR "${file}: the first line must be '<!-- expect: REGEX -->' (SVG) or '# expect: REGEX' (TOML)")
  endif()
  set(${out} "${expect}" PARENT_SCOPE)
endfunction()

# One `inspect` test per DIR/*.svg: the scene HEAD plus `KEY = "the file"` must fail with the file's
# expected error. vitrail_bad_svg_tests(PREFIX DIR OUT HEAD KEY)
function(vitrail_bad_svg_tests prefix dir out head key)
  file(GLOB files CONFIGURE_DEPENDS ${dir}/*.svg)
  foreach(file ${files})
    get_filename_component(name ${file} NAME_WE)
    vitrail_expected_error(${file} expect)
    file(WRITE ${out}/bad_${name}.toml "${head}${key} = \"${file}\"\n")
    vitrail_cli_test(${prefix}_bad_${name} ARGS inspect ${out}/bad_${name}.toml RC 2 STDERR "${expect}")
  endforeach()
endfunction()

include(${CMAKE_CURRENT_SOURCE_DIR}/sun.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/glass.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/scene.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/toml_depth.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/render.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/gui.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/interior.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/svg.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/paint.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/sky.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/reliability.cmake)
# `timelapse --force`: refusal without it, replacement with it, the old folder intact after a killed or
# failed forced run.
add_test(NAME cli_timelapse_force COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml -DWORK=${CMAKE_CURRENT_BINARY_DIR}/force -P
         ${CMAKE_CURRENT_SOURCE_DIR}/force.cmake)
set_tests_properties(cli_timelapse_force PROPERTIES TIMEOUT 300)
# `year`: the outputs, an occupied --out, three shards merged byte for byte, bad options (no GPU).
add_test(NAME cli_year COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/overhang.toml -DROOM=${PROJECT_SOURCE_DIR}/tests/scenes/box_room.toml
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/year -P
         ${CMAKE_CURRENT_SOURCE_DIR}/year.cmake)
set_tests_properties(cli_year PROPERTIES TIMEOUT 300)
# `timelapse` over any span: Reykjavik's sunset after midnight, a dated run across midnight, polar day's
# note, the spring-forward night in real time, bad dated readings (series only, no GPU).
add_test(NAME cli_timelapse_spans COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml -DWORK=${CMAKE_CURRENT_BINARY_DIR}/spans -P
         ${CMAKE_CURRENT_SOURCE_DIR}/timelapse_spans.cmake)
set_tests_properties(cli_timelapse_spans PROPERTIES TIMEOUT 120)
# `timelapse --sensors`: sensors.csv against `illuminance`, plans, --resume, refusals, plan.mp4 (ffmpeg).
find_program(FFMPEG_FOR_SENSORS ffmpeg)
add_test(NAME cli_timelapse_sensors COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DROOM=${PROJECT_SOURCE_DIR}/tests/scenes/box_room.toml -DBARE=${PROJECT_SOURCE_DIR}/tests/scenes/no_building.toml
         -DFFMPEG=${FFMPEG_FOR_SENSORS} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sensors -P
         ${CMAKE_CURRENT_SOURCE_DIR}/timelapse_sensors.cmake)
set_tests_properties(cli_timelapse_sensors PROPERTIES TIMEOUT 300)

# The quick start's install and the README's "Using it" examples, run as written with the installed vitrail.
add_test(NAME readme_examples COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_examples.sh ${CMAKE_BINARY_DIR}
         ${PROJECT_SOURCE_DIR})
# Release only (label install, excluded by the asan test preset): it installs and runs whole commands.
set_tests_properties(readme_examples PROPERTIES TIMEOUT 900 LABELS install)
