# Included by the top-level CMakeLists.txt, before its find_package calls, when VITRAIL_FUZZ is on (the
# `fuzz` preset). Debian's libtomlplusplus.so and libtinyobjloader.so are not instrumented, so libFuzzer
# could not follow their branches nor the sanitizers see inside them; here both are compiled from their
# headers with the fuzz instrumentation instead. find_package then finds these targets already defined
# and keeps them.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "VITRAIL_FUZZ needs clang (libFuzzer): configure with the fuzz preset")
endif()
set(VITRAIL_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
target_compile_options(vitrail_options INTERFACE ${VITRAIL_FUZZ_FLAGS})
target_link_options(vitrail_options INTERFACE -fsanitize=address,undefined)

add_library(tomlplusplus::tomlplusplus INTERFACE IMPORTED)
set_target_properties(tomlplusplus::tomlplusplus PROPERTIES INTERFACE_COMPILE_DEFINITIONS TOML_HEADER_ONLY=1)

add_library(vitrail_fuzz_tinyobjloader STATIC ${CMAKE_CURRENT_LIST_DIR}/tinyobjloader_impl.cpp)
target_compile_options(vitrail_fuzz_tinyobjloader PRIVATE ${VITRAIL_FUZZ_FLAGS})
target_link_options(vitrail_fuzz_tinyobjloader INTERFACE -fsanitize=address,undefined)
add_library(tinyobjloader::tinyobjloader ALIAS vitrail_fuzz_tinyobjloader)
# Debian's config defines the double-precision library too and wants both or neither; vitrail uses the float one.
add_library(tinyobjloader::tinyobjloader_double ALIAS vitrail_fuzz_tinyobjloader)
