# vitrail gui: bad options and scripts are exit 2 with one line before any window opens (no display needed).
vitrail_cli_test(cli_gui_bad_script_verb ARGS gui --script ${CLI_DATA}/gui/bad_verb.txt RC 2
  STDERR "bad_verb\\.txt:3: unknown action 'stpe' \\(did you mean 'step'\\?\\)")
vitrail_cli_test(cli_gui_bad_script_arity ARGS gui --script ${CLI_DATA}/gui/bad_arity.txt RC 2
  STDERR "bad_arity\\.txt:2: 'scrub' takes FROM_HOURS TO_HOURS FRAMES")
vitrail_cli_test(cli_gui_missing_script ARGS gui --script ${CLI_DATA}/gui/none.txt RC 2 STDERR "none\\.txt: cannot read the script")
vitrail_cli_test(cli_gui_bad_exposure ARGS gui --exposure bright RC 2 STDERR "--exposure 'bright'")
vitrail_cli_test(cli_gui_bad_adaptation ARGS gui --adaptation grey RC 2 STDERR "--adaptation 'grey': expected room or none")
vitrail_cli_test(cli_gui_bad_screenshot ARGS gui --screenshot shot.jpg RC 2 STDERR "--screenshot 'shot\\.jpg': the file must end in \\.png")
vitrail_cli_test(cli_gui_bad_size ARGS gui --width 50 RC 2 STDERR "--width/--height must be 200\\.\\.8192")
vitrail_cli_test(cli_gui_bad_site ARGS gui --site 91,0,UTC RC 2 STDERR "latitude 91\\.0000 is outside -90\\.\\.90")
vitrail_cli_test(cli_gui_bad_fidelity ARGS gui --fidelity fast RC 2 STDERR "fast")
vitrail_cli_test(cli_gui_dst_gap ARGS gui --time 2026-03-29T02:30:00 RC 2 STDERR "does not exist in Europe/Prague")
# Without a display: one line saying what to do, exit 2 (not a GLFW internal).
add_test(NAME cli_gui_no_display COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
         ${CMAKE_COMMAND} "-DEXE=$<TARGET_FILE:vitrail>" "-DARGS=gui|--quit-after-frames|1" "-DRC=2"
         "-DSTDERR_REGEX=no X display: set DISPLAY or use xvfb-run" "-DSTDOUT_EMPTY=ON" -P ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
