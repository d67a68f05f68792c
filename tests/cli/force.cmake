# `vitrail timelapse --force` (run with cmake -P): without it an occupied --out is refused; with it a
# complete run replaces the folder; a forced run that is killed, or that fails after the folder check
# (a merge with a gap), leaves the old folder as it was, and the next forced run clears the killed
# one's staging folder.
#   -DEXE=vitrail -DSCENE=tests/scenes/facings.toml -DWORK=<scratch dir>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(base ${SCENE} --date 2026-06-21 --from 12:00 --to 12:30 --frames none)
set(common ${base} --step 10min)

include(${CMAKE_CURRENT_LIST_DIR}/vitrail_run.cmake)

function(expect_old what)
  if(NOT EXISTS ${WORK}/out/old.txt)
    message(FATAL_ERROR "${what}: the old folder was touched (old.txt is gone)")
  endif()
  file(READ ${WORK}/out/manifest.json m)
  string(JSON step GET "${m}" settings step)
  if(NOT step STREQUAL "10min")
    message(FATAL_ERROR "${what}: the old manifest was replaced (step ${step})")
  endif()
endfunction()

vitrail(0 timelapse ${common} --out ${WORK}/out)
file(WRITE ${WORK}/out/old.txt "the old run")

# Refused without --force, naming the way out; the folder untouched.
vitrail(2 timelapse ${base} --step 5min --out ${WORK}/out)
if(NOT last_err MATCHES "already holds a time-lapse \\(manifest.json\\): use --resume to continue it, --force to replace it")
  message(FATAL_ERROR "unexpected message: ${last_err}")
endif()
expect_old("refusal")

# Killed part-way (a whole day at 1 s, 86 341 instants and their frames: far longer than the 3 s it is given).
execute_process(COMMAND ${EXE} timelapse ${SCENE} --date 2026-06-21 --from 00:00 --to 23:59 --step 1s --frames png
                --width 16 --height 16 --force --out ${WORK}/out TIMEOUT 3 RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "the run meant to be killed finished")
endif()
expect_old("killed run")
file(GLOB staging ${WORK}/out.tmp-*)
if(NOT staging)
  message(FATAL_ERROR "the killed run left no staging folder (did it write into --out itself?)")
endif()

# A forced merge that fails after the folder check (only one of two shards).
vitrail(0 timelapse ${common} --shard 0/2 --out ${WORK}/s0)
vitrail(2 timelapse --merge ${WORK}/s0 --force --out ${WORK}/out)
if(NOT last_err MATCHES "missing 2")
  message(FATAL_ERROR "unexpected message: ${last_err}")
endif()
expect_old("failed merge")

# Replaced by a complete forced run: the old files gone, the new settings in, no sibling left (the
# killed run's staging folder cleared too).
vitrail(0 timelapse ${base} --step 5min --force --out ${WORK}/out)
if(EXISTS ${WORK}/out/old.txt)
  message(FATAL_ERROR "--force kept a file of the old folder")
endif()
file(READ ${WORK}/out/manifest.json m)
string(JSON step GET "${m}" settings step)
string(JSON complete GET "${m}" complete)
if(NOT step STREQUAL "5min" OR NOT complete STREQUAL "ON")
  message(FATAL_ERROR "the forced run's manifest: step ${step}, complete ${complete}")
endif()
file(GLOB siblings ${WORK}/out.*)
if(siblings)
  message(FATAL_ERROR "left beside --out: ${siblings}")
endif()
# --force and --resume exclude each other.
vitrail(2 timelapse ${common} --force --resume --out ${WORK}/out)
message(STATUS "time-lapse --force: OK")
