# Issue 14: the one CSV reader (RFC 4180, by header name), SPA's pressure range, and the defects of
# the reliability run (item 5), each as a regression case. The multi-step cases (shell injection,
# merges, leftovers, long names, hundreds of instants) are in reliability_e2e.cmake.
set(SUN_DATA ${CLI_DATA}/sun)
set(REL_OUT ${CMAKE_CURRENT_BINARY_DIR}/reliability)
file(MAKE_DIRECTORY ${REL_OUT})

# Batch CSV: unique output names with units; P = 0 (no refraction: 90 - e0 of the SPA report, e0 =
# 39.872046) and P = 5000 mbar accepted; a BOM, CRLF and quoted fields; duplicated columns.
vitrail_cli_test(cli_batch_header_units ARGS sun --batch ${SUN_DATA}/batch.csv
  STDOUT "^time,latitude,longitude,site_elevation_m,pressure,temperature,delta_t,sun_zenith_deg,sun_azimuth_deg,sun_elevation_deg,sunrise,transit,sunset,day\n")
vitrail_cli_test(cli_batch_pressure_zero_matches_spa ARGS sun --batch ${SUN_DATA}/pressure_range.csv
  STDOUT "1830\\.14,0,11,67,50\\.12795[0-9],194\\.34024[0-9],39\\.87204[0-9],.*\n.*,5000,11,67,")
vitrail_cli_test(cli_batch_bom_crlf_quoted ARGS sun --batch ${SUN_DATA}/bom_quoted.csv
  STDOUT "^time,latitude,longitude,site_elevation_m,sun_zenith_deg.*\n2003-10-17T12:30:30-07:00,39\\.742476,-105\\.1786,1830\\.14,50\\.1")
vitrail_cli_test(cli_batch_duplicate_column ARGS sun --batch ${SUN_DATA}/duplicate_column.csv RC 2
  STDERR "duplicate_column\\.csv:1: column 'latitude': the column appears twice \\(columns 2 and 4\\)")
vitrail_cli_test(cli_batch_dev_zero ARGS sun --batch /dev/zero RC 2 STDERR "/dev/zero:1: the file holds a NUL byte|limit of 1 MiB")
vitrail_cli_test(cli_batch_directory ARGS sun --batch ${SUN_DATA} RC 2 STDERR "cannot open the batch file \\(it is a directory\\)")
vitrail_cli_test(cli_batch_last_year ARGS sun --batch ${SUN_DATA}/last_year.csv RC 2
  STDERR "last_year\\.csv:2: .*after \\+32767-12-31 is outside the calendar")
vitrail_cli_test(cli_batch_huge_delta_t ARGS sun --batch ${SUN_DATA}/huge_delta_t.csv RC 2
  STDERR "huge_delta_t\\.csv:2: column 'delta_t': .*\\[-8000, 8000\\]")

# 5.6: integers with range checks.
foreach(shard 0/4294967296 0/4294967297 1/2147483648)
  string(REPLACE "/" "_" id ${shard})
  vitrail_cli_test(cli_shard_range_${id} ARGS timelapse --frames none --shard ${shard} --out ${REL_OUT}/shard RC 2
    STDERR "--shard '${shard}': N is over the limit of 1000000 shards")
endforeach()
vitrail_cli_test(cli_render_samples_wrap ARGS render --time 2026-06-21T15:00:00 --samples 4294967300 RC 2 STDERR "--samples '4294967300'")

# 5.7: every number finite and in range.
foreach(v nan inf 1e308)
  vitrail_cli_test(cli_sun_delta_t_${v} ARGS sun --date 2026-06-21 --delta-t ${v} RC 2 STDERR "--delta-t must be a finite number")
endforeach()
vitrail_cli_test(cli_sun_delta_ut1_nan ARGS sun --date 2026-06-21 --delta-ut1 nan RC 2 STDERR "--delta-ut1 must be a finite number")
vitrail_cli_test(cli_sun_temperature_273 ARGS sun --date 2026-06-21 --temperature -273 RC 2 STDERR "temperature: -273 degC is outside \\(-273, 6000\\]")
vitrail_cli_test(cli_sun_pressure_zero ARGS sun --date 2026-06-21 --pressure 0 --step 6h STDOUT "sunrise")
vitrail_cli_test(cli_glass_sun_elevation_tiny ARGS glass cobalt-blue --sun-elevation 1e-15 RC 2 STDERR "--sun-elevation .*too little for a colour")

# 5.8: caps on line length, instant count and image size, each naming its limit.
vitrail_cli_test(cli_glass_csv_dev_zero ARGS glass --csv /dev/zero RC 2 STDERR "/dev/zero:1: (the file holds a NUL byte|.*limit)")
vitrail_cli_test(cli_sun_step_tiny ARGS sun --date 2026-06-21 --step 0.001s RC 2 STDERR "--step 0\\.001s gives 86400000 rows for the day; the limit is 100000")
vitrail_cli_test(cli_timelapse_step_tiny ARGS timelapse --frames none --step 0.001s --out ${REL_OUT}/tiny RC 2
  STDERR "--step 0\\.001s gives [0-9]+ instants .*; the limit is 100000")
vitrail_cli_test(cli_render_image_cap ARGS render --cpu --time 2026-06-21T15:00:00 --width 16384 --height 16384 --out ${REL_OUT}/big.exr RC 2
  STDERR "--width/--height 16384 x 16384: each must be 1\\.\\.8192 pixels")
vitrail_cli_test(cli_render_pixel_cap ARGS render --cpu --time 2026-06-21T15:00:00 --width 8192 --height 8192 --out ${REL_OUT}/big.exr RC 2
  STDERR "67108864 pixels is over the limit of 33177600")

# 5.12: the GPU out of memory is the request's size, not a bug: exit 2 with one line. The process's
# address space is capped (prlimit, 1.2 GB) so that llvmpipe's allocation of a 7680x4320 frame's buffers
# (885 MiB) fails with GL_OUT_OF_MEMORY. Not under the sanitizers: ASan reserves terabytes of address
# space up front.
find_program(PRLIMIT prlimit)
if(PRLIMIT AND NOT VITRAIL_SANITIZE)
  add_test(NAME cli_render_gpu_out_of_memory COMMAND ${CMAKE_COMMAND} -DEXE=${PRLIMIT}
           "-DARGS=--as=1200000000|$<TARGET_FILE:vitrail>|render|${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml|--time|2026-12-16T12:00|--width|7680|--height|4320|--out|${REL_OUT}/oom.png"
           -DRC=2 "-DSTDERR_REGEX=^vitrail: error: the GPU ran out of memory \\(GL_OUT_OF_MEMORY\\) for the 7680x4320 frame's buffers \\(885 MiB"
           -DSTDOUT_EMPTY=ON -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
endif()

# 5.14: messages that say what happened.
vitrail_cli_test(cli_sun_last_day ARGS sun --date +32767-12-31 RC 2 STDERR "the day after \\+32767-12-31 is outside the calendar's years")
vitrail_cli_test(cli_scene_directory ARGS inspect ${PROJECT_SOURCE_DIR}/tests/scenes RC 2 STDERR "the scene is a directory")
vitrail_cli_test(cli_scene_dev_zero ARGS inspect /dev/zero RC 2 STDERR "/dev/zero: the scene is not a regular file")
vitrail_cli_test(cli_step_huge ARGS sun --date 2026-06-21 --step 1e300s RC 2 STDERR "duration '1e300s' is longer than the limit of 100 years")

# The multi-step cases.
add_test(NAME cli_reliability_end_to_end COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml -DWORK=${REL_OUT}/e2e -P ${CMAKE_CURRENT_SOURCE_DIR}/reliability_e2e.cmake)
set_tests_properties(cli_reliability_end_to_end PROPERTIES TIMEOUT 600)
