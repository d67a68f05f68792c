# Framing of the time-lapse (issue 12 item 4), run with cmake -P: the default span falls on round clock
# times, an entirely black frame is named once per run of them with the reason, false colour and the
# MP4 rate are recorded in the manifest.
#   -DEXE=vitrail -DSCENE=tests/scenes/facings.toml -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(vitrail)
  execute_process(COMMAND ${EXE} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "vitrail ${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  set(last_err "${err}" PARENT_SCOPE)
endfunction()

# 1. The default span (sunrise - 1 h .. sunset + 1 h) in whole 5-minute steps of the clock.
vitrail(timelapse ${SCENE} --date 2026-12-16 --frames none --out ${WORK}/day)
file(READ ${WORK}/day/manifest.json manifest)
string(JSON n LENGTH "${manifest}" instants)
if(n LESS 100)
  message(FATAL_ERROR "the default December day has only ${n} instants")
endif()
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  string(JSON local GET "${manifest}" instants ${i} local)
  if(NOT local MATCHES "T[0-9][0-9]:[0-5][05]:00")
    message(FATAL_ERROR "instant ${i} is at ${local}, not on a round 5-minute clock time")
  endif()
endforeach()

# 2. A December night: every frame is black, and one warning line says why for all of them.
vitrail(timelapse ${SCENE} --date 2026-12-16 --from 00:00 --to 01:00 --step 30min --frames png --width 64 --height 48
        --out ${WORK}/night)
if(NOT last_err MATCHES "warning: 3 frames at 00:00-01:00 are entirely black: the sun is down and there is no sky light")
  message(FATAL_ERROR "no black-frame warning for the night:\n${last_err}")
endif()
string(REGEX MATCHALL "entirely black" lines "${last_err}")
list(LENGTH lines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one warning line for three black frames, got ${count}:\n${last_err}")
endif()

# 3. A lit noon frame in false colour: no warning, the setting recorded, the frame coloured.
vitrail(timelapse ${SCENE} --date 2026-06-21 --from 12:00 --to 12:00 --frames png --width 64 --height 48 --false-color
        --out ${WORK}/false)
if(last_err MATCHES "entirely black")
  message(FATAL_ERROR "a lit noon frame was called black:\n${last_err}")
endif()
file(READ ${WORK}/false/manifest.json manifest)
string(JSON fc GET "${manifest}" settings false_color)
if(NOT fc STREQUAL "auto")
  message(FATAL_ERROR "settings.false_color is '${fc}', expected 'auto'")
endif()

# 4. The MP4's rate: the day lasts about 20 s by default, --fps overrides it (only with ffmpeg).
find_program(FFMPEG ffmpeg)
if(FFMPEG)
  vitrail(timelapse ${SCENE} --date 2026-06-21 --from 12:00 --to 12:40 --step 10min --frames mp4 --width 64 --height 48
          --out ${WORK}/mp4)
  file(READ ${WORK}/mp4/manifest.json manifest)
  string(JSON fps GET "${manifest}" settings fps)
  if(NOT fps MATCHES "^1(\\.0)?$")  # 5 instants / 20 s, at least 1 a second
    message(FATAL_ERROR "default fps ${fps} for 5 instants, expected 1")
  endif()
  vitrail(timelapse ${SCENE} --date 2026-06-21 --from 12:00 --to 12:40 --step 10min --frames mp4 --width 64 --height 48
          --fps 30 --out ${WORK}/mp4-30)
  file(READ ${WORK}/mp4-30/manifest.json manifest)
  string(JSON fps GET "${manifest}" settings fps)
  if(NOT fps MATCHES "^30(\\.0)?$")
    message(FATAL_ERROR "--fps 30 recorded as ${fps}")
  endif()
endif()
