# libFuzzer harnesses, one per parser (docs/fuzzing.md). Built only by the `fuzz` preset
# (VITRAIL_FUZZ=ON: clang, -fsanitize=fuzzer,address,undefined; tests/fuzz/deps.cmake), run by
# tests/fuzz/run.sh, which reads the manifest this file writes.
#
# vitrail_fuzzer(NAME fuzz_x SOURCES fuzz_x.cpp LIBS vitrail_core
#                CORPUS corpus/x ../../data/x [more folders or files] DICT dict/x.dict [MAX_LEN bytes])
# CORPUS and DICT are relative to this folder (or absolute). The checked-in corpus/x folder holds the
# small seeds and the regression inputs of past findings; data/ and tests/ files are added as they are.
add_custom_target(fuzzers)
set(VITRAIL_FUZZ_MANIFEST ${CMAKE_BINARY_DIR}/fuzzers.tsv)
file(WRITE ${VITRAIL_FUZZ_MANIFEST} "")

function(vitrail_fuzzer)
  cmake_parse_arguments(F "" "NAME;DICT;MAX_LEN" "SOURCES;LIBS;CORPUS" ${ARGN})
  if(NOT F_NAME OR NOT F_SOURCES)
    message(FATAL_ERROR "vitrail_fuzzer: NAME and SOURCES are required")
  endif()
  if(NOT F_MAX_LEN)
    set(F_MAX_LEN 4096)
  endif()
  add_executable(${F_NAME} ${F_SOURCES})
  target_link_libraries(${F_NAME} PRIVATE ${F_LIBS} vitrail_options)
  target_link_options(${F_NAME} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${F_NAME} PRIVATE VITRAIL_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
  add_dependencies(fuzzers ${F_NAME})
  set(line "${F_NAME}\t${CMAKE_CURRENT_BINARY_DIR}/${F_NAME}\t${F_MAX_LEN}")
  if(F_DICT)
    get_filename_component(dict "${F_DICT}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    string(APPEND line "\t${dict}")
  else()
    string(APPEND line "\t-")
  endif()
  foreach(seed IN LISTS F_CORPUS)
    get_filename_component(seed "${seed}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    if(NOT EXISTS "${seed}")
      message(FATAL_ERROR "vitrail_fuzzer(${F_NAME}): corpus '${seed}' does not exist")
    endif()
    string(APPEND line "\t${seed}")
  endforeach()
  file(APPEND ${VITRAIL_FUZZ_MANIFEST} "${line}\n")
endfunction()

# The app parsers the harnesses reach (the vitrail executable itself is not built here).
add_library(vitrail_fuzz_app STATIC ${PROJECT_SOURCE_DIR}/app/sun_batch.cpp ${PROJECT_SOURCE_DIR}/app/gui_model.cpp
            ${PROJECT_SOURCE_DIR}/app/series_pass.cpp)  # gui_model.cpp's day series runs the shared series pass
target_link_libraries(vitrail_fuzz_app PUBLIC vitrail_core PRIVATE vitrail_options)
# `vitrail year`'s shard reader and the outputs of its merge (year.csv, summary.csv, carpet PNGs through
# image_io, annual.svg, the floor sensors' files), for fuzz_year_shard.
vitrail_find_openexr()
add_library(vitrail_fuzz_year STATIC ${PROJECT_SOURCE_DIR}/app/year_shards.cpp ${PROJECT_SOURCE_DIR}/app/year_outputs.cpp
            ${PROJECT_SOURCE_DIR}/app/year_carpet.cpp ${PROJECT_SOURCE_DIR}/app/year_annual.cpp
            ${PROJECT_SOURCE_DIR}/app/year_sensors.cpp ${PROJECT_SOURCE_DIR}/app/illuminance_plan.cpp
            ${PROJECT_SOURCE_DIR}/app/image_io.cpp ${PROJECT_SOURCE_DIR}/app/raster.cpp)
target_link_libraries(vitrail_fuzz_year PUBLIC vitrail_core PRIVATE OpenEXR::OpenEXR nlohmann_json::nlohmann_json vitrail_options)

set(data ${PROJECT_SOURCE_DIR}/data)
set(tests ${PROJECT_SOURCE_DIR}/tests)
vitrail_fuzzer(NAME fuzz_scene SOURCES fuzz_scene.cpp LIBS vitrail_core MAX_LEN 16384 DICT dict/scene.dict
               CORPUS corpus/scene ${data}/scenes ${tests}/scenes ${tests}/scenes/bad)
vitrail_fuzzer(NAME fuzz_obj SOURCES fuzz_obj.cpp LIBS vitrail_core MAX_LEN 16384 DICT dict/obj.dict
               CORPUS corpus/obj ${data}/meshes/st-vitus.obj ${data}/meshes/chartres.obj ${tests}/scenes)
vitrail_fuzzer(NAME fuzz_glass_toml SOURCES fuzz_glass_toml.cpp LIBS vitrail_core DICT dict/glass.dict
               CORPUS corpus/glass_toml ${data}/glass)
vitrail_fuzzer(NAME fuzz_glass_csv SOURCES fuzz_glass_csv.cpp LIBS vitrail_core DICT dict/csv.dict
               CORPUS corpus/glass_csv ${tests}/data/glass)
vitrail_fuzzer(NAME fuzz_spectrum_csv SOURCES fuzz_spectrum_csv.cpp LIBS vitrail_core MAX_LEN 16384 DICT dict/csv.dict
               CORPUS corpus/spectrum_csv)
vitrail_fuzzer(NAME fuzz_sun_batch SOURCES fuzz_sun_batch.cpp LIBS vitrail_fuzz_app DICT dict/sun_batch.dict
               CORPUS corpus/sun_batch ${tests}/data/sun)
vitrail_fuzzer(NAME fuzz_epw SOURCES fuzz_epw.cpp LIBS vitrail_core MAX_LEN 16384 DICT dict/epw.dict
               CORPUS corpus/epw)
vitrail_fuzzer(NAME fuzz_time SOURCES fuzz_time.cpp LIBS vitrail_core DICT dict/time.dict CORPUS corpus/time)
vitrail_fuzzer(NAME fuzz_gui_script SOURCES fuzz_gui_script.cpp LIBS vitrail_fuzz_app DICT dict/gui_script.dict
               CORPUS corpus/gui_script ${tests}/data/gui)
vitrail_fuzzer(NAME fuzz_svg SOURCES fuzz_svg.cpp LIBS vitrail_core MAX_LEN 16384 DICT dict/svg.dict
               CORPUS corpus/svg ${tests}/data/svg ${tests}/data/svg/bad)
vitrail_fuzzer(NAME fuzz_svg_paint SOURCES fuzz_svg_paint.cpp LIBS vitrail_core MAX_LEN 16384 DICT dict/svg.dict
               CORPUS corpus/svg_paint ${tests}/data/paint ${tests}/data/paint/bad)
vitrail_fuzzer(NAME fuzz_year_shard SOURCES fuzz_year_shard.cpp LIBS vitrail_fuzz_year MAX_LEN 65536 DICT dict/year_shard.dict
               CORPUS corpus/year_shard)
