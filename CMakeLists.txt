cmake_minimum_required(VERSION 3.25)
project(vitrail VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Architectural daylight simulator for cathedral stained glass")
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VITRAIL_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(VITRAIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VITRAIL_BUILD_TESTS "Build the unit and CLI tests" ON)
option(VITRAIL_BUILD_BENCH "Build the Google Benchmark programs in tests/bench" ON)
option(VITRAIL_FUZZ "Build only the libFuzzer harnesses of tests/fuzz and what they need (clang; the fuzz preset)" OFF)

# Warnings and sanitizers apply to vitrail's own targets only, through this interface target.
add_library(vitrail_options INTERFACE)
target_compile_options(vitrail_options INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${VITRAIL_WERROR}>:-Werror>)
if(VITRAIL_SANITIZE)
  target_compile_options(vitrail_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(vitrail_options INTERFACE -fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
find_package(date CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json CONFIG REQUIRED)
if(VITRAIL_FUZZ)
  include(tests/fuzz/deps.cmake)  # instrumented toml++ and tinyobjloader, found below as already defined
endif()
find_package(tomlplusplus CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(embree 3 CONFIG REQUIRED)
find_package(tinyobjloader CONFIG REQUIRED)
find_package(TBB CONFIG REQUIRED)  # core/parallel.h (libtbb-dev)

# OpenEXR through Imath. Debian 12's ImathTargets.cmake lists PyImath (package python3-imath, which vitrail
# does not use) and, when it is absent, prints a ten-line "references the file ... but this file does not
# exist" STATUS block on every configure. Only that find runs at NOTICE level, so the block is hidden and
# real warnings and errors still show.
macro(vitrail_find_openexr)
  set(_vitrail_saved_log_level "${CMAKE_MESSAGE_LOG_LEVEL}")
  set(CMAKE_MESSAGE_LOG_LEVEL NOTICE)
  find_package(OpenEXR CONFIG REQUIRED)
  set(CMAKE_MESSAGE_LOG_LEVEL "${_vitrail_saved_log_level}")
endmacro()

# Version string written into every output's metadata.
configure_file(core/version.h.in ${CMAKE_BINARY_DIR}/generated/vitrail/version.h @ONLY)

if(VITRAIL_FUZZ)  # core and the harnesses only: no GPU, app, tests or benchmarks
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(gpu)
add_subdirectory(app)

# `cmake --install`: the executable into <prefix>/bin and data/ into <prefix>/share/vitrail/data, where
# core/data_path.cpp looks for it relative to the executable.
install(TARGETS vitrail RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vitrail/data
        PATTERN "__pycache__" EXCLUDE PATTERN "*.pyc" EXCLUDE)

if(VITRAIL_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
