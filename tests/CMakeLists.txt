# Unit tests (one gtest binary per library) and CLI tests (ctest, PASS_REGULAR_EXPRESSION / WILL_FAIL).
include(GoogleTest)

add_executable(test_core
  core/test_time.cpp
  core/test_daylight.cpp
  core/test_deltat.cpp
  core/test_glass.cpp
  core/test_occlusion.cpp
  core/test_optics.cpp
  core/test_scene.cpp
  core/test_series.cpp
  core/test_sky.cpp
  core/test_spa.cpp
  core/test_solar.cpp
  core/test_angles.cpp
  core/test_spectrum.cpp
  core/test_windows.cpp
  core/test_events.cpp
  core/test_render_cpu.cpp
  core/test_paint.cpp
  core/test_window_geometry.cpp
  core/test_tone_map.cpp
  core/test_chromatic_adaptation.cpp
  core/test_false_color.cpp
  core/test_exposure.cpp
  core/test_glare.cpp
  core/test_interior.cpp
  core/test_interior_lobe.cpp
  core/test_bounce_reference.cpp
  core/test_sensor_grid.cpp
  core/test_sky_visibility.cpp
  core/test_window_visibility.cpp
  core/test_sky_light.cpp
  core/test_epw.cpp
  core/test_svg_design.cpp
  core/test_svg_paint.cpp
  core/test_toml_guard.cpp
  core/test_csv.cpp
  core/test_default_view.cpp
  core/test_stone.cpp
  core/test_masonry.cpp
  core/test_annual.cpp
)
target_link_libraries(test_core PRIVATE vitrail_core GTest::gtest_main vitrail_options)
target_compile_definitions(test_core PRIVATE VITRAIL_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
gtest_discover_tests(test_core DISCOVERY_TIMEOUT 60)


# Shared test helpers (PNG decoding).
add_library(vitrail_test_support STATIC support/png_decode.cpp)
target_include_directories(vitrail_test_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vitrail_test_support PRIVATE vitrail_options)

add_subdirectory(app)
add_subdirectory(cli)
add_subdirectory(gpu)
if(VITRAIL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
