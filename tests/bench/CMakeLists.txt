# Google Benchmark programs; results are copied into docs/performance.md as ratios from one run.
find_package(benchmark CONFIG REQUIRED)
foreach(name bench_solar bench_optics bench_occlusion bench_interior bench_svg bench_sky_visibility)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE vitrail_core benchmark::benchmark vitrail_options)
endforeach()
target_link_libraries(bench_occlusion PRIVATE embree)
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE vitrail_gpu benchmark::benchmark vitrail_options)
add_executable(bench_presets bench_presets.cpp)
target_link_libraries(bench_presets PRIVATE vitrail_core vitrail_options)
add_executable(bench_gui bench_gui.cpp)
target_link_libraries(bench_gui PRIVATE vitrail_gpu benchmark::benchmark vitrail_options)
# The display transform's measurements (docs/accuracy.md "Display"); --frames renders on the GPU.
# The sky's measurements (docs/accuracy.md "Twilight", "Ground light", "Perez sky"), CPU only.
add_executable(sky_report sky_report.cpp)
target_link_libraries(sky_report PRIVATE vitrail_core vitrail_options)
# The year's speed and accuracy (docs/performance.md, docs/accuracy.md "The year").
add_executable(bench_year bench_year.cpp)
target_link_libraries(bench_year PRIVATE vitrail_core benchmark::benchmark vitrail_options)
add_executable(tone_report tone_report.cpp)
target_link_libraries(tone_report PRIVATE vitrail_gpu vitrail_image_io vitrail_options)
