# The interior (docs/interior.md): inspect's report, vitrail illuminance and its errors, --view and --haze.
set(SCENES ${PROJECT_SOURCE_DIR}/tests/scenes)
set(ILLUMINANCE_OUT ${CMAKE_CURRENT_BINARY_DIR}/illuminance)
file(MAKE_DIRECTORY ${ILLUMINANCE_OUT})
vitrail_cli_test(cli_inspect_interior_on ARGS inspect
  STDOUT "interior:  on   st-vitus-interior\\.obj, 13615 triangles, 6 objects; materials: sandstone")
vitrail_cli_test(cli_inspect_interior_off ARGS inspect ${SCENES}/no_building.toml STDOUT "interior:  off  no interior mesh")
# The box room at noon from due south, 30°: the first sensor row is the south wall's (y = -4 m), in
# the sky light of the pane; the header is the issue's.
vitrail_cli_test(cli_illuminance_csv ARGS illuminance ${SCENES}/box_room.toml --sun 180,30 --grid 1
  STDOUT "^x,y,z,illuminance_lux,direct_lux,sky_lux,interreflected_lux,r,g,b\n-4\\.000,-4\\.000,0\\.001,[0-9.]+,0,[0-9.]+,")
vitrail_cli_test(cli_illuminance_png ARGS illuminance ${SCENES}/box_pier.toml --sun 170,35 --grid 0.25 --format png
  --out ${ILLUMINANCE_OUT}/plan.png STDOUT_EMPTY)
vitrail_cli_test(cli_illuminance_no_interior ARGS illuminance ${SCENES}/no_building.toml --sun 180,30 RC 2
  STDERR "no_building\\.toml: the scene has no \\[interior\\] mesh")
vitrail_cli_test(cli_illuminance_bad_grid ARGS illuminance ${SCENES}/box_room.toml --sun 180,30 --grid 0.001 RC 2
  STDERR "--grid must be 0\\.05 \\.\\. 50 m")
vitrail_cli_test(cli_illuminance_png_needs_out ARGS illuminance ${SCENES}/box_room.toml --sun 180,30 --format png RC 2
  STDERR "--format png needs --out FILE")
vitrail_cli_test(cli_illuminance_needs_one ARGS illuminance ${SCENES}/box_room.toml RC 2 STDERR "exactly one of --time")
# --bounce-reference: the interreflected column from the Embree bounce (core/bounce_reference.h), not
# the uniform split-flux (510 lx here): the south floor sensor off the pool gets about 97 lx.
vitrail_cli_test(cli_illuminance_bounce_reference ARGS illuminance ${SCENES}/box_room.toml --sun 180,60 --grid 2
  --bounce-reference 256 STDOUT "\n-3\\.000,-3\\.000,0\\.001,[0-9.]+,0,[0-9.]+,[0-9][0-9]\\.[0-9]+,")
vitrail_cli_test(cli_illuminance_bounces_need_reference ARGS illuminance ${SCENES}/box_room.toml --sun 180,60 --bounces 3 RC 2
  STDERR "--bounces needs --bounce-reference N")
vitrail_cli_test(cli_illuminance_bad_bounce_reference ARGS illuminance ${SCENES}/box_room.toml --sun 180,60
  --bounce-reference -3 RC 2 STDERR "--bounce-reference -3: expected 1\\.\\.65536 rays per sensor")
vitrail_cli_test(cli_render_bad_view ARGS render --time 2026-06-21T12:00:00 --view flor --out ${ILLUMINANCE_OUT}/x.png RC 2
  STDERR "--view 'flor': the scene has the views default, windows, floor, plan \\(did you mean 'floor'")
vitrail_cli_test(cli_render_bad_haze ARGS render --time 2026-06-21T12:00:00 --haze fog --out ${ILLUMINANCE_OUT}/x.png RC 2
  STDERR "--haze 'fog': expected SCATTERING")
