# vitrail render and vitrail bench render (GPU on Mesa llvmpipe, or --cpu).
set(RENDER_OUT ${CMAKE_CURRENT_BINARY_DIR}/render)
file(MAKE_DIRECTORY ${RENDER_OUT})
vitrail_cli_test(cli_render_exr ARGS render --time 2026-06-21T15:00:00 --width 64 --height 48 --out ${RENDER_OUT}/frame.exr
  STDOUT "frame\\.exr: 64x48, .*Mesa.*, sun azimuth 230\\.9")
vitrail_cli_test(cli_render_png_label ARGS render ${PROJECT_SOURCE_DIR}/data/scenes/chartres.toml --time 2026-06-21T10:00:00+02:00
  --width 80 --height 60 --out ${RENDER_OUT}/chartres.png --label --exposure 3.74 --optics paper --samples rgb
  STDOUT "chartres\\.png: 80x60, .*, EV100 3\\.74")
vitrail_cli_test(cli_render_auto_exposure ARGS render --time 2026-06-21T13:00:00 --width 64 --height 48 --out ${RENDER_OUT}/auto.png
  STDOUT "auto\\.png: 64x48, .*, EV100 (8|9|10)\\.[0-9][0-9]")  # the June noon interior, stone and glass metered
vitrail_cli_test(cli_render_bad_exposure ARGS render --time 2026-06-21T15:00:00 --exposure adapt:0 RC 2
  STDERR "--exposure 'adapt:0': adapt:SECONDS needs a positive number of seconds")
vitrail_cli_test(cli_render_bad_adaptation ARGS render --time 2026-06-21T15:00:00 --adaptation d65 --out ${RENDER_OUT}/never.png RC 2
  STDERR "^vitrail: error: --adaptation 'd65': expected room or none\n$")
vitrail_cli_test(cli_render_bad_glare ARGS render --time 2026-06-21T15:00:00 --glare young --out ${RENDER_OUT}/never.png RC 2
  STDERR "^vitrail: error: --glare 'young': expected on, off or the observer's age in years \\(1-100\\)\n$")
vitrail_cli_test(cli_timelapse_bad_adaptation ARGS timelapse --adaptation eye --out ${RENDER_OUT}/never RC 2
  STDERR "--adaptation 'eye': expected room or none")
vitrail_cli_test(cli_render_cpu ARGS render --time 2026-06-21T15:00:00 --width 64 --height 48 --cpu --out ${RENDER_OUT}/cpu.exr
  STDOUT "cpu\\.exr: 64x48, cpu \\(double precision reference\\)")
vitrail_cli_test(cli_render_bad_extension ARGS render --time 2026-06-21T15:00:00 --out ${RENDER_OUT}/frame.tif RC 2
  STDERR "--out '.*frame\\.tif': the file must end in \\.exr or \\.png")
vitrail_cli_test(cli_render_needs_time ARGS render RC 2 STDERR "--time ISO8601 is required")
vitrail_cli_test(cli_render_bad_samples ARGS render --time 2026-06-21T15:00:00 --samples 99 RC 2 STDERR "--samples '99'")
vitrail_cli_test(cli_render_bad_optics ARGS render --time 2026-06-21T15:00:00 --optics fancy RC 2 STDERR "fancy")
vitrail_cli_test(cli_render_bad_size ARGS render --time 2026-06-21T15:00:00 --width 0 RC 2 STDERR "--width/--height")
vitrail_cli_test(cli_render_dst_gap ARGS render --time 2026-03-29T02:30:00 RC 2 STDERR "does not exist in Europe/Prague")
vitrail_cli_test(cli_bench_render ARGS bench render --seconds 0.02
  STDOUT "llvmpipe.*\\| balanced \\| 1280x720 \\| [0-9.]+ \\| [0-9.]+ \\| [0-9]+ \\| [0-9.]+ \\| [0-9.]+ \\|")

# vitrail timelapse: the series-only fast path, the full end-to-end script, and bad options.
vitrail_cli_test(cli_timelapse_series_only ARGS timelapse ${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml --date 2026-12-21
  --frames none --step 30min --force --out ${RENDER_OUT}/series-only STDOUT "series-only: [0-9]+ instants, 0 frames rendered")
add_test(NAME cli_timelapse_end_to_end COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml -DWORK=${RENDER_OUT}/e2e -P ${CMAKE_CURRENT_SOURCE_DIR}/timelapse_e2e.cmake)
vitrail_cli_test(cli_timelapse_bad_frames ARGS timelapse --frames gif --out ${RENDER_OUT}/bad RC 2 STDERR "--frames 'gif'")
vitrail_cli_test(cli_timelapse_bad_shard ARGS timelapse --shard 3/2 --out ${RENDER_OUT}/bad RC 2 STDERR "--shard '3/2'")
vitrail_cli_test(cli_timelapse_bad_from ARGS timelapse --from 25:00 --out ${RENDER_OUT}/bad RC 2 STDERR "--from '25:00'")
vitrail_cli_test(cli_timelapse_bad_glare ARGS timelapse --glare 120 --out ${RENDER_OUT}/bad RC 2
  STDERR "--glare '120': expected on, off or the observer's age in years \\(1-100\\)")
vitrail_cli_test(cli_timelapse_bad_exposure ARGS timelapse --exposure 15ev --out ${RENDER_OUT}/bad RC 2
  STDERR "--exposure '15ev': expected auto-fixed, adapt\\[:SECONDS\\] or an EV100 number")
# MP4 through ffmpeg, an optional tool: tested where it is installed.
find_program(FFMPEG ffmpeg)
if(FFMPEG)
  add_test(NAME cli_timelapse_mp4 COMMAND ${CMAKE_COMMAND} -E env bash -c
           "rm -rf '${RENDER_OUT}/mp4' && '$<TARGET_FILE:vitrail>' timelapse '${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml' --date 2026-06-21 --from 12:00 --to 12:10 --step 1min --frames png,mp4 --width 64 --height 48 --out '${RENDER_OUT}/mp4' && test -s '${RENDER_OUT}/mp4/timelapse.mp4'")
endif()

# False colour (issue 12): PNG only, a bad range names the option and the text.
vitrail_cli_test(cli_render_false_color_exr ARGS render --time 2026-06-21T12:00:00 --false-color --out f.exr RC 2
  STDERR "--false-color: --out 'f\\.exr' must be a \\.png")
vitrail_cli_test(cli_render_false_color_range ARGS render --time 2026-06-21T12:00:00 --false-color-range 1,50 --out f.png RC 2
  STDERR "--false-color-range '1,50': MIN and MAX must be 1 to 12 whole decades apart")
add_test(NAME cli_timelapse_framing COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:vitrail>
         -DSCENE=${PROJECT_SOURCE_DIR}/tests/scenes/facings.toml -DWORK=${RENDER_OUT}/framing -P ${CMAKE_CURRENT_SOURCE_DIR}/framing.cmake)
