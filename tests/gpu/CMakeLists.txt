# test_gpu: the OpenGL layer (gpu/) on a headless EGL context, the embedded shaders, and the frame
# outputs (app/image_io). Plus one glslangValidator run per shader stage file in gpu/shaders/.
vitrail_find_openexr()  # imported targets are directory-scoped; app/ found it too
add_executable(test_gpu
  test_gpu.cpp
  test_image_io.cpp
  test_golden.cpp
  test_render.cpp
  test_display.cpp
  test_interior_gpu.cpp
  test_masonry_gpu.cpp
  test_shader_defines.cpp
  test_aov.cpp
)
target_link_libraries(test_gpu PRIVATE vitrail_gpu vitrail_image_io vitrail_test_support OpenEXR::OpenEXR GTest::gtest_main
                      vitrail_options)
target_compile_definitions(test_gpu PRIVATE VITRAIL_SHADER_DIR="${PROJECT_SOURCE_DIR}/gpu/shaders"
                           VITRAIL_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")

gtest_discover_tests(test_gpu DISCOVERY_TIMEOUT 60 TEST_FILTER "-GpuEnvironment.*")

# Failure messages need an environment that breaks the driver, so each runs in its own process. A
# skip (the environment did not arrive) counts as a failure.
add_test(NAME GpuEnvironment.OldOpenGlIsInputError
         COMMAND test_gpu --gtest_filter=GpuEnvironment.OldOpenGlIsInputError)
add_test(NAME GpuEnvironment.NoEglVendorIsInputError
         COMMAND test_gpu --gtest_filter=GpuEnvironment.NoEglVendorIsInputError)
set_tests_properties(GpuEnvironment.OldOpenGlIsInputError PROPERTIES
                     ENVIRONMENT "MESA_GL_VERSION_OVERRIDE=3.3"
                     FAIL_REGULAR_EXPRESSION "SKIPPED")
set_tests_properties(GpuEnvironment.NoEglVendorIsInputError PROPERTIES
                     ENVIRONMENT "__EGL_VENDOR_LIBRARY_FILENAMES=${CMAKE_CURRENT_BINARY_DIR}/no-such-vendor.json"
                     FAIL_REGULAR_EXPRESSION "SKIPPED")

add_test(NAME GpuEnvironment.NoDriverIsInputError
         COMMAND test_gpu --gtest_filter=GpuEnvironment.NoDriverIsInputError)
set_tests_properties(GpuEnvironment.NoDriverIsInputError PROPERTIES
                     ENVIRONMENT "LIBGL_DRIVERS_PATH=${CMAKE_CURRENT_BINARY_DIR}/no-such-driver-dir"
                     FAIL_REGULAR_EXPRESSION "SKIPPED")

# glslangValidator on every stage file (stage from the extension); .glsl snippets are not stages.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
file(GLOB shader_stages CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/gpu/shaders/*.vert
     ${PROJECT_SOURCE_DIR}/gpu/shaders/*.frag
     ${PROJECT_SOURCE_DIR}/gpu/shaders/*.comp)
# Each stage is validated as the C++ side assembles it, after gpu::shader_constants() (the constants and
# uniform locations the GLSL takes from C++ instead of copying them), which shader_prelude prints.
add_executable(vitrail_shader_prelude shader_prelude.cpp)
target_link_libraries(vitrail_shader_prelude PRIVATE vitrail_gpu vitrail_options)
foreach(file IN LISTS shader_stages)
  get_filename_component(name ${file} NAME)
  add_test(NAME glslang.${name}
           COMMAND ${CMAKE_COMMAND} -DVALIDATOR=${GLSLANG_VALIDATOR} -DPRELUDE=$<TARGET_FILE:vitrail_shader_prelude>
                   -DSHADER=${file} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/glslang -P ${CMAKE_CURRENT_SOURCE_DIR}/glslang_check.cmake)
endforeach()
add_test(NAME glslang.rejects_broken_shader COMMAND ${GLSLANG_VALIDATOR} ${CMAKE_CURRENT_SOURCE_DIR}/broken.frag)
set_tests_properties(glslang.rejects_broken_shader PROPERTIES WILL_FAIL TRUE)
