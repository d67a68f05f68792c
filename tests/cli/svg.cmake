# SVG window designs (docs/scenes.md): the bad designs of tests/data/svg/bad/ through a scene each (the
# first line of every file says the error it must give), `vitrail window export` and the re-import of
# what it wrote, and the colour report of `vitrail inspect`.
set(SVG_DATA ${PROJECT_SOURCE_DIR}/tests/data/svg)
set(SVG_OUT ${CMAKE_CURRENT_BINARY_DIR}/svg)
file(MAKE_DIRECTORY ${SVG_OUT})
set(svg_window_head "site = \"chartres\"\n[[window]]\nname = \"w\"\ncenter = [0, -5, 8]\nfacing_azimuth = 180\n")

vitrail_bad_svg_tests(cli_svg ${SVG_DATA}/bad ${SVG_OUT} "${svg_window_head}" svg)

# Export a generated grid and a drawn lancet, then load what was written as svg windows.
vitrail_cli_test(cli_svg_export_grid ARGS window export ${PROJECT_SOURCE_DIR}/tests/scenes/no_building.toml south --out ${SVG_OUT}/exported.svg
  STDOUT "exported\\.svg: [0-9]+ panes of south")
vitrail_cli_test(cli_svg_export_drawn ARGS window export chartres west-lancet-north --out ${SVG_OUT}/drawn.svg
  STDOUT "drawn\\.svg: [0-9]+ panes of west-lancet-north, 8\\.0 mm cames")
file(WRITE ${SVG_OUT}/reimport.toml "${svg_window_head}svg = \"exported.svg\"\n")
vitrail_cli_test(cli_svg_reimport ARGS inspect ${SVG_OUT}/reimport.toml STDOUT "  w +svg .*design exported\\.svg: ")
set_tests_properties(cli_svg_export_grid PROPERTIES FIXTURES_SETUP svg_exported)
set_tests_properties(cli_svg_reimport PROPERTIES FIXTURES_REQUIRED svg_exported)
vitrail_cli_test(cli_svg_export_unknown_window ARGS window export chartres west-lancet-nrth --out ${SVG_OUT}/x.svg RC 2
  STDERR "window 'west-lancet-nrth': the scene has west-rose, .*\\(did you mean 'west-lancet-north'\\?\\)")
vitrail_cli_test(cli_svg_export_needs_out ARGS window export chartres west-rose RC 2 STDERR "--out is required")

# The colour report: a table colour, a named one and the nearest glass with its CIEDE2000.
file(WRITE ${SVG_OUT}/colors.toml "${svg_window_head}svg = \"${SVG_DATA}/colors.svg\"\nunits = \"cm\"\n[window.colors]\n\"#1f3fa0\" = \"cobalt-blue\"\nnavy = \"manganese-purple\"\n")
vitrail_cli_test(cli_svg_inspect_colours ARGS inspect ${SVG_OUT}/colors.toml
  STDOUT "fill #1f3fa0 +-> cobalt-blue +colors +dE00 +[0-9.]+  \\(1 panes\\).*fill #000080 +-> manganese-purple +colors.*fill #e8c020 +-> pot-metal-amber +nearest +dE00 +[0-9.]+")
