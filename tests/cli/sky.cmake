# Skies (docs/daylight.md "Skies", "Twilight", "Weather files"): --sky and --weather on the commands that
# light a scene, the twilight at dusk, and one-line errors for bad skies and bad weather files.
set(SCENES ${PROJECT_SOURCE_DIR}/tests/scenes)
set(WEATHER ${PROJECT_SOURCE_DIR}/data/weather/DEU_BW_Mannheim.107290_TRY2035.epw)
# Dusk on 16 December in Prague (sunset 15:58): the sky is the twilight's, not black.
vitrail_cli_test(cli_sky_twilight_json ARGS occlusion --time 2026-12-16T16:20:00 --format json
  STDOUT "\"sky_model\": \"twilight\",\n  \"diffuse_horizontal_lux\": [1-9][0-9]")
vitrail_cli_test(cli_sky_night_json ARGS occlusion --time 2026-12-16T21:00:00 --format json
  STDOUT "\"sky_model\": \"night\",\n  \"diffuse_horizontal_lux\": 0")
vitrail_cli_test(cli_sky_overcast ARGS occlusion --time 2026-06-21T12:00:00 --sky overcast --format json
  STDOUT "\"sky\": \"overcast\",\n  \"sky_model\": \"overcast\"")
vitrail_cli_test(cli_sky_cie ARGS occlusion --time 2026-06-21T12:00:00 --sky cie:3 --format json
  STDOUT "\"sky_model\": \"clear cie:3\"")
vitrail_cli_test(cli_sky_weather ARGS occlusion --time 2026-06-21T13:00:00 --weather ${WEATHER} --format json
  STDOUT "\"sky_model\": \"perez bin [1-8]\"")
vitrail_cli_test(cli_sky_bad ARGS occlusion --time 2026-06-21T12:00:00 --sky cloudy RC 2
  STDERR "--sky 'cloudy': expected clear, overcast, cie:N")
vitrail_cli_test(cli_sky_bad_cie ARGS occlusion --time 2026-06-21T12:00:00 --sky cie:0 RC 2
  STDERR "--sky 'cie:0': the CIE sky type must be 1-16")
vitrail_cli_test(cli_sky_epw_needs_weather ARGS occlusion --time 2026-06-21T12:00:00 --sky epw RC 2
  STDERR "--sky epw needs --weather FILE\\.epw")
vitrail_cli_test(cli_sky_epw_needs_time ARGS occlusion --sun 180,30 --weather ${WEATHER} RC 2
  STDERR "--sky epw needs an instant")
vitrail_cli_test(cli_sky_weather_truncated ARGS occlusion --time 2026-06-21T12:00:00 --weather ${CLI_DATA}/epw/truncated.epw
  RC 2 STDERR "truncated\\.epw:31: truncated: 22 hourly records, expected 8760")
vitrail_cli_test(cli_sky_weather_missing ARGS render --time 2026-06-21T12:00:00 --weather /nonexistent.epw --out x.png
  RC 2 STDERR "/nonexistent\\.epw: cannot open the weather file")
