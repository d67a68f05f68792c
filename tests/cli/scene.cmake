# Scenes: vitrail occlusion on the analytic scenes and the bundled cathedrals, and the bad-input corpus
# tests/scenes/bad/*.toml, each of which states the error it must give on its first line (# expect: RE).
set(SCENES ${PROJECT_SOURCE_DIR}/tests/scenes)
vitrail_cli_test(cli_occlusion_overhang ARGS occlusion ${SCENES}/overhang.toml --sun 180,45 --format csv
  STDOUT "pane,glass,sunlit_fraction,sky_view,incidence_deg,sky_illuminance_lux,sun_azimuth,sun_elevation\nsouth/p1,clear-float,0\\.(49|50|51)[0-9]*,")
vitrail_cli_test(cli_occlusion_behind ARGS occlusion ${SCENES}/behind.toml --sun 180,40
  STDOUT "occlusion off — no building mesh   shadow rays 0")
vitrail_cli_test(cli_occlusion_default_json ARGS occlusion --time 2026-06-21T16:00:00 --format json
  STDOUT "\"time\": \"2026-06-21T16:00:00\\+02:00\".*\"occluders\": true.*\"pane\": \"")
vitrail_cli_test(cli_occlusion_needs_one ARGS occlusion RC 2 STDERR "exactly one of --time")
vitrail_cli_test(cli_occlusion_bad_sun ARGS occlusion --sun 180 RC 2 STDERR "--sun '180'")
vitrail_cli_test(cli_occlusion_dst_gap ARGS occlusion --time 2026-03-29T02:30:00 RC 2 STDERR "does not exist in Europe/Prague")
vitrail_cli_test(cli_occlusion_missing_scene ARGS occlusion nowhere.toml --sun 180,30 RC 2 STDERR "'nowhere\\.toml': scene file not found")
foreach(cathedral st-vitus chartres sainte-chapelle)
  vitrail_cli_test(cli_occlusion_${cathedral} ARGS occlusion ${PROJECT_SOURCE_DIR}/data/scenes/${cathedral}.toml
    --time 2026-06-21T10:00:00 --format csv STDOUT "^pane,glass,sunlit_fraction")
endforeach()

file(GLOB bad_scenes CONFIGURE_DEPENDS ${SCENES}/bad/*.toml)
foreach(file ${bad_scenes})
  get_filename_component(name ${file} NAME_WE)
  vitrail_expected_error(${file} expect)
  vitrail_cli_test(cli_scene_bad_${name} ARGS occlusion ${file} --sun 180,30 RC 2 STDERR "${expect}")
endforeach()

# vitrail inspect: what the scene requires, and why.
vitrail_cli_test(cli_inspect_default ARGS inspect
  STDOUT "St\\. Vitus.*panes     4718.*occlusion: on   building mesh st-vitus\\.obj.*sky:       on   CIE general sky type 12")
vitrail_cli_test(cli_inspect_no_building ARGS inspect ${SCENES}/no_building.toml
  STDOUT "occlusion: off  no building mesh.*cames:     off  every window has came_width = 0.*shadow rays per frame   0 ")
vitrail_cli_test(cli_inspect_bad ARGS inspect ${SCENES}/bad/unknown_glass.toml RC 2 STDERR "unknown glass 'cobalt-bleu'")

# Bundled scenes by id, --scene and --site on every command that takes a place (issue 15).
vitrail_cli_test(cli_scene_by_id ARGS inspect chartres STDOUT "scenes/chartres\\.toml")
vitrail_cli_test(cli_scene_option ARGS inspect --scene sainte-chapelle --site tromso STDOUT "sainte-chapelle\\.toml.*Troms")
vitrail_cli_test(cli_scene_id_typo ARGS inspect chartes RC 2
  STDERR "scene 'chartes': no such file and no bundled scene of that id \\(did you mean 'chartres'\\?\\)")
vitrail_cli_test(cli_scene_path_missing ARGS inspect no/such.toml RC 2 STDERR "'no/such\\.toml': scene file not found")
vitrail_cli_test(cli_scene_and_option ARGS inspect chartres --scene chartres RC 2 STDERR "excludes")
vitrail_cli_test(cli_sun_scene ARGS sun --scene chartres --date 2026-06-21 STDOUT "Chartres")
vitrail_cli_test(cli_sun_site_coordinates ARGS sun --site 48.4476,1.4877,155,Europe/Paris --date 2026-06-21 STDOUT "48\\.4476")
vitrail_cli_test(cli_occlusion_site ARGS occlusion chartres --site tromso --sun 180,10 STDOUT "Troms")
