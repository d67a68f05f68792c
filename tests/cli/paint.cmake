# SVG paint layers (docs/scenes.md "Paint layers"): the broken drawings of tests/data/paint/bad/ through a
# scene each (the first line of every file says the error it must give, naming the SVG's line and
# column); `render` of a broken one writes nothing; a good one's summary in `vitrail inspect`, and a
# render of it.
set(PAINT_DATA ${PROJECT_SOURCE_DIR}/tests/data/paint)
set(PAINT_OUT ${CMAKE_CURRENT_BINARY_DIR}/paint)
file(MAKE_DIRECTORY ${PAINT_OUT})
# A 1 m × 2 m single-light grid window, 10 mm paint texels (the tests stay small).
string(CONCAT paint_window_head "site = \"chartres\"\n[[window]]\nname = \"w\"\ncenter = [0, -5, 8]\nfacing_azimuth = 180\nlayout = \"grid\"\n"
       "width = 1\nheight = 2\nrows = 1\ncolumns = 1\nglass = \"clear-float\"\npaint_resolution_mm = 10\n")

vitrail_bad_svg_tests(cli_paint ${PAINT_DATA}/bad ${PAINT_OUT} "${paint_window_head}" paint)
add_test(NAME cli_paint_bad_render_writes_nothing COMMAND ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:vitrail>"
         "-DARGS=render|${PAINT_OUT}/bad_colour.toml|--cpu|--time|2026-06-21T12:00:00|--width|32|--height|24|--out|${PAINT_OUT}/bad.png"
         "-DOUT=${PAINT_OUT}/bad.png" -P ${CMAKE_CURRENT_SOURCE_DIR}/writes_nothing.cmake)

# The camera 3 m inside, looking out at the window.
file(WRITE ${PAINT_OUT}/ok.toml "${paint_window_head}paint = \"${PAINT_DATA}/ok.svg\"\n[camera]\nposition = [0, -2, 8]\nlook_at = [0, -5, 8]\nfov = 50\n")
vitrail_cli_test(cli_paint_svg_inspect ARGS inspect ${PAINT_OUT}/ok.toml
  STDOUT "\n    paint ok\\.svg: SVG drawing, 1 fills and 3 strokes on 100 x 200 texels of 10\\.00 mm\n")
vitrail_cli_test(cli_paint_svg_render ARGS render ${PAINT_OUT}/ok.toml --cpu --time 2026-06-21T12:00:00 --width 48 --height 48
  --out ${PAINT_OUT}/ok.png STDOUT "ok\\.png: 48x48, cpu")
