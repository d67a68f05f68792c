# core: physics and geometry in double precision. No OpenGL, no window system.
add_library(vitrail_core STATIC
  data_path.cpp
  daylight.cpp
  deltat.cpp
  error.cpp
  exposure.cpp
  fidelity.cpp
  frame.cpp
  glass.cpp
  haze.cpp
  illuminance.cpp
  interior_geometry.cpp
  interior_light.cpp
  mesh.cpp
  occlusion.cpp
  optics.cpp
  pane_lighting.cpp
  polygon.cpp
  quadrature.cpp
  ray_scene.cpp
  render_cpu.cpp
  requirements.cpp
  scene.cpp
  scene_toml.cpp
  series.cpp
  sites.cpp
  sky.cpp
  solar.cpp
  solar_fast.cpp
  spa.cpp
  spectrum.cpp
  text.cpp
  tone_map.cpp
  window_geometry.cpp
  windows.cpp
  civil_time.cpp
)
target_include_directories(vitrail_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated
                           ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(vitrail_core PUBLIC date::date-tz ${GeographicLib_LIBRARIES} glm::glm tomlplusplus::tomlplusplus
                      PRIVATE embree tinyobjloader::tinyobjloader vitrail_options)
target_compile_definitions(vitrail_core PRIVATE VITRAIL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
