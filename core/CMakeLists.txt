# core: physics and geometry in double precision. No OpenGL, no window system.
add_library(vitrail_core STATIC
  annual.cpp
  bounce_reference.cpp
  chromatic_adaptation.cpp
  data_path.cpp
  daylight.cpp
  deltat.cpp
  error.cpp
  exposure.cpp
  false_color.cpp
  fidelity.cpp
  frame.cpp
  glare.cpp
  glass.cpp
  glass_tables.cpp
  haze.cpp
  illuminance.cpp
  interior_geometry.cpp
  interior_light.cpp
  mesh.cpp
  occlusion.cpp
  optics.cpp
  paint.cpp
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
  sky_patches.cpp
  sky_shares.cpp
  solar.cpp
  solar_fast.cpp
  spa.cpp
  spectrum.cpp
  sun_bins.cpp
  text.cpp
  tone_map.cpp
  toml_guard.cpp
  window_geometry.cpp
  windows.cpp
  window_visibility.cpp
  svg_design.cpp
  svg_document.cpp
  svg_paint.cpp
  glass_colour.cpp
  svg_export.cpp
  svg_path.cpp
  civil_time.cpp
  csv.cpp
  epw.cpp
  perez_sky.cpp
  sky_light.cpp
  twilight.cpp
)
target_include_directories(vitrail_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated
                           ${GeographicLib_INCLUDE_DIRS})
target_link_libraries(vitrail_core PUBLIC TBB::tbb date::date-tz ${GeographicLib_LIBRARIES} glm::glm tomlplusplus::tomlplusplus
                      PRIVATE embree tinyobjloader::tinyobjloader vitrail_options)
target_compile_definitions(vitrail_core PRIVATE VITRAIL_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# The installed data folder relative to the installed executable (top-level CMakeLists.txt installs both).
file(RELATIVE_PATH _vitrail_data_rel "/${CMAKE_INSTALL_BINDIR}" "/${CMAKE_INSTALL_DATADIR}/vitrail/data")
set_property(SOURCE data_path.cpp APPEND PROPERTY COMPILE_DEFINITIONS VITRAIL_INSTALL_DATA_REL="${_vitrail_data_rel}")
# SVG window designs (svg_design.cpp): pugixml for the XML, Clipper (libpolyclipping) for the pieces.
find_package(PkgConfig REQUIRED)
pkg_check_modules(vitrail_svg_libs REQUIRED IMPORTED_TARGET pugixml polyclipping)
target_link_libraries(vitrail_core PRIVATE PkgConfig::vitrail_svg_libs)
