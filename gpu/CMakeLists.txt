# gpu: OpenGL 4.5 core rendering — EGL surfaceless (headless) and GLFW (windows) contexts, libepoxy as
# the one loader, the GLSL sources in gpu/shaders/ embedded at build time. Knows core, never the CLI.
find_package(PkgConfig REQUIRED)
pkg_check_modules(epoxy REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(egl REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 CONFIG REQUIRED)

# vitrail_embed_shaders(<target> <file>...)
# Generates <build>/<target>_shaders/vitrail/shaders.h with one `inline constexpr std::string_view
# k<Name>` per file (a raw string literal holding the file byte for byte) and
# `std::string_view shader_source(std::string_view file_name)`, in namespace vitrail::gpu::shaders,
# and puts it on <target>'s public include path. The header is rebuilt when any listed file or the
# generator changes; its text only changes (and dependants only recompile) when a shader's text does.
set(VITRAIL_EMBED_SHADERS_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/embed_shaders.cmake)
function(vitrail_embed_shaders target)
  set(files "")
  foreach(file IN LISTS ARGN)
    get_filename_component(absolute "${file}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND files "${absolute}")
  endforeach()
  list(JOIN files "|" joined)
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_shaders)
  set(header ${dir}/vitrail/shaders.h)
  set(stamp ${dir}/shaders.stamp)
  add_custom_command(
    OUTPUT ${stamp}
    BYPRODUCTS ${header}
    COMMAND ${CMAKE_COMMAND} -DOUTPUT=${header} "-DFILES=${joined}" -DNAMESPACE=vitrail::gpu::shaders
            -P ${VITRAIL_EMBED_SHADERS_SCRIPT}
    COMMAND ${CMAKE_COMMAND} -E touch ${stamp}
    DEPENDS ${files} ${VITRAIL_EMBED_SHADERS_SCRIPT}
    COMMENT "Embedding GLSL shaders into ${header}"
    VERBATIM)
  target_sources(${target} PRIVATE ${stamp} ${header})
  target_include_directories(${target} PUBLIC ${dir})
endfunction()

# Every shader file in gpu/shaders/; CONFIGURE_DEPENDS re-globs on each build, so a new file is embedded
# (and validated, tests/gpu/CMakeLists.txt) without touching this list.
file(GLOB VITRAIL_SHADER_FILES CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.frag
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.comp
     ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
list(SORT VITRAIL_SHADER_FILES)

add_library(vitrail_gpu STATIC
  context.cpp
  display.cpp
  glare_pass.cpp
  gl.cpp
  interior_pass.cpp
  renderer.cpp
  shader_defines.cpp
)
vitrail_embed_shaders(vitrail_gpu ${VITRAIL_SHADER_FILES})
target_link_libraries(vitrail_gpu PUBLIC vitrail_core PkgConfig::epoxy PkgConfig::egl glfw
                      PRIVATE vitrail_options)
