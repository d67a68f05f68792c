// The OpenGL layer: headless EGL contexts, the RAII wrappers, the float frame and its readback, and the
// embedded shaders. Runs on whatever EGL finds — Mesa llvmpipe on a machine without a GPU.
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <fstream>
#include <iterator>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/gl.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {
namespace {

// One context for the tests that only need "a context"; tests of contexts themselves make their own.
// Owned by a gtest environment so it is destroyed after the last test, not among the static
// destructors (where EGL teardown would race the thread-local state it touches).
class SharedContext : public ::testing::Environment {
public:
  static GlContext& get() {
    if (!context_) {
      context_.emplace(GlContext::headless());
      std::printf("[ context  ] %s\n[ renderer ] %s\n", context_->platform().c_str(),
                  context_->renderer_string().c_str());
    }
    context_->make_current();
    return *context_;
  }
  void TearDown() override { context_.reset(); }

private:
  static inline std::optional<GlContext> context_;
};
[[maybe_unused]] ::testing::Environment* const g_shared_context =
    ::testing::AddGlobalTestEnvironment(new SharedContext);

GlContext& shared_context() { return SharedContext::get(); }

std::string message_of(const std::function<void()>& run) {
  try {
    run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Context, HeadlessIsOpenGl45Core) {
  GlContext context = GlContext::headless();
  EXPECT_GE(epoxy_gl_version(), 45);
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
  EXPECT_EQ(profile & GL_CONTEXT_COMPATIBILITY_PROFILE_BIT, 0);
  const std::string renderer = context.renderer_string();
  EXPECT_NE(renderer.find(" | "), std::string::npos) << renderer;
  EXPECT_NE(renderer.find(reinterpret_cast<const char*>(glGetString(GL_VERSION))), std::string::npos);
  EXPECT_NE(context.platform().find("EGL"), std::string::npos) << context.platform();
  EXPECT_EQ(context.glfw_window(), nullptr);
  GLint flags = 0;
  glGetIntegerv(GL_CONTEXT_FLAGS, &flags);
#ifdef NDEBUG
  EXPECT_FALSE(context.debug());
#else
  EXPECT_TRUE(context.debug());
  EXPECT_NE(flags & GL_CONTEXT_FLAG_DEBUG_BIT, 0);
  EXPECT_TRUE(glIsEnabled(GL_DEBUG_OUTPUT));
  EXPECT_TRUE(glIsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS));
#endif
  std::printf("[ renderer ] %s (%s)\n", renderer.c_str(), context.platform().c_str());
}

// Contexts share their platform's one EGLDisplay: destroying the second must not take the first one's
// display down with it, and moved contexts must keep working.
TEST(Context, ContextsShareTheDisplaySafely) {
  std::optional<GlContext> first(GlContext::headless());
  {
    GlContext second = GlContext::headless();
    Framebuffer frame(2, 2);
    frame.clear({1, 2, 3, 4});
    EXPECT_EQ(frame.read_rgba()[0], 1.0f);
  }
  first->make_current();
  GlContext moved = std::move(*first);
  first.reset();  // a moved-from context releases nothing
  moved.make_current();
  Framebuffer frame(3, 1);
  frame.clear({0.5f, 0, 0, 1});
  EXPECT_EQ(frame.read_rgba()[8], 0.5f);
  GlContext assigned = GlContext::headless();
  assigned = std::move(moved);  // releases assigned's own context first
  assigned.make_current();
  EXPECT_NO_THROW(check_gl("after move assignment"));
}

// The fallback for drivers without a surfaceless platform (NVIDIA's): Mesa offers its software device.
TEST(Context, DevicePlatformAlsoRenders) {
  setenv("VITRAIL_EGL_PLATFORM", "device", 1);
  std::optional<GlContext> context;
  std::string message;
  try {
    context.emplace(GlContext::headless());
  } catch (const std::exception& e) {
    message = e.what();
  }
  setenv("VITRAIL_EGL_PLATFORM", "sideways", 1);
  EXPECT_THROW(GlContext::headless(), InputError);
  unsetenv("VITRAIL_EGL_PLATFORM");
  ASSERT_TRUE(context) << message;
  EXPECT_NE(context->platform().find("EGL device"), std::string::npos) << context->platform();
  EXPECT_GE(epoxy_gl_version(), 45);
  Framebuffer frame(4, 4);
  frame.clear({0.0f, 0.0f, 0.75f, 1.0f});
  EXPECT_EQ(frame.read_rgba()[2], 0.75f);
  std::printf("[ renderer ] %s (%s)\n", context->renderer_string().c_str(), context->platform().c_str());
}

TEST(Context, WindowWithoutWindowSystemIsInputError) {
  // Saved and restored so a developer's desktop session does not open a window here.
  std::optional<std::string> display, wayland;
  if (const char* d = std::getenv("DISPLAY")) display = d;
  if (const char* w = std::getenv("WAYLAND_DISPLAY")) wayland = w;
  unsetenv("DISPLAY");
  unsetenv("WAYLAND_DISPLAY");
  bool input_error = false;
  std::string message = "(no exception)";
  try {
    GlContext::window(64, 64, "test", false);
  } catch (const InputError& e) {
    input_error = true;
    message = e.what();
  } catch (const std::exception& e) {
    message = e.what();
  }
  if (display) setenv("DISPLAY", display->c_str(), 1);
  if (wayland) setenv("WAYLAND_DISPLAY", wayland->c_str(), 1);
  EXPECT_TRUE(input_error) << message;
  // Either "no X display: set DISPLAY or use xvfb-run" or the display GLFW could not open, with the same advice.
  EXPECT_NE(message.find("xvfb-run"), std::string::npos) << message;
}

// Run by ctest with the environment that breaks them (tests/gpu/CMakeLists.txt); skipped without it.
TEST(GpuEnvironment, OldOpenGlIsInputError) {
  if (std::getenv("MESA_GL_VERSION_OVERRIDE") == nullptr) GTEST_SKIP() << "needs MESA_GL_VERSION_OVERRIDE=3.3";
  const std::string message = message_of([] { GlContext::headless(); });
  EXPECT_NE(message.find("OpenGL 4.5 core not available"), std::string::npos) << message;
  EXPECT_NE(message.find("3.3"), std::string::npos) << message;
  EXPECT_THROW(GlContext::headless(), InputError);
}

TEST(GpuEnvironment, NoEglVendorIsInputError) {
  if (std::getenv("__EGL_VENDOR_LIBRARY_FILENAMES") == nullptr) {
    GTEST_SKIP() << "needs __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json";
  }
  const std::string message = message_of([] { GlContext::headless(); });
  EXPECT_EQ(message, "no EGL display: libEGL found no surfaceless platform (is Mesa's libegl-mesa0 installed?)");
  EXPECT_THROW(GlContext::headless(), InputError);
}

TEST(GpuEnvironment, NoDriverIsInputError) {
  if (std::getenv("LIBGL_DRIVERS_PATH") == nullptr) GTEST_SKIP() << "needs LIBGL_DRIVERS_PATH=/nonexistent";
  const std::string message = message_of([] { GlContext::headless(); });
  EXPECT_TRUE(message.starts_with("no EGL display; surfaceless: eglInitialize failed")) << message;
  EXPECT_NE(message.find("libgl1-mesa-dri"), std::string::npos) << message;
  EXPECT_THROW(GlContext::headless(), InputError);
}

TEST(Shaders, EmbeddedTextIsTheFileByteForByte) {
  std::set<std::string> embedded;
  for (const shaders::ShaderFile& file : shaders::kShaderFiles) {
    std::ifstream in(std::string(VITRAIL_SHADER_DIR) + "/" + std::string(file.name), std::ios::binary);
    ASSERT_TRUE(in) << file.name;
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text, file.source) << file.name;
    EXPECT_EQ(shaders::shader_source(file.name), file.source);
    embedded.insert(std::string(file.name));
  }
  EXPECT_TRUE(embedded.count("passthrough.vert"));
  EXPECT_TRUE(embedded.count("passthrough.frag"));
  EXPECT_EQ(shaders::shader_source("passthrough.vert"), shaders::kPassthroughVert);
  EXPECT_THROW(shaders::shader_source("no_such.frag"), std::invalid_argument);
}

TEST(Shaders, EveryStageIs450CoreAndCompilesOnTheDriver) {
  shared_context();
  for (const shaders::ShaderFile& file : shaders::kShaderFiles) {
    if (file.name.ends_with(".glsl")) continue;  // shared snippets are not a stage on their own
    EXPECT_TRUE(file.source.starts_with("#version 450 core\n")) << file.name;
    EXPECT_NO_THROW(Shader::embedded(file.name)) << file.name;
  }
  EXPECT_EQ(Shader::stage_for("a.comp"), static_cast<GLenum>(GL_COMPUTE_SHADER));
  EXPECT_THROW(Shader::stage_for("common.glsl"), std::invalid_argument);
}

TEST(Gl, CompileErrorCarriesTheCompilerLogAndTheFileName) {
  shared_context();
  const std::string message = message_of([] {
    Shader(GL_FRAGMENT_SHADER, "#version 450 core\nout vec4 o;\nvoid main() { o = undefined_thing; }\n",
           "broken.frag");
  });
  EXPECT_NE(message.find("broken.frag: GLSL compile failed"), std::string::npos) << message;
  EXPECT_NE(message.find("undefined_thing"), std::string::npos) << message;  // the driver's log
  EXPECT_NE(message.find("error"), std::string::npos) << message;
  EXPECT_THROW(Shader(GL_VERTEX_SHADER, "#version 450 core\nvoid main() {", "open.vert"), GlError);
  EXPECT_NO_THROW(check_gl("after compile errors"));  // a failed compile is not a GL error
}

TEST(Gl, LinkErrorCarriesTheLinkerLogAndTheFileNames) {
  shared_context();
  const Shader vertex(GL_VERTEX_SHADER, "#version 450 core\nvoid main() { gl_Position = vec4(0.0); }\n", "a.vert");
  const Shader fragment(GL_FRAGMENT_SHADER,
                        "#version 450 core\nin vec4 v_missing;\nout vec4 o;\nvoid main() { o = v_missing; }\n",
                        "b.frag");
  const std::string message = message_of([&] { Program program({vertex, fragment}); });
  EXPECT_NE(message.find("a.vert + b.frag: GLSL link failed"), std::string::npos) << message;
  EXPECT_NE(message.find("v_missing"), std::string::npos) << message;
}

TEST(Gl, CheckGlReportsErrorsOnce) {
  shared_context();
  EXPECT_NO_THROW(check_gl("clean"));
  glEnable(0xDEAD);  // not a capability: GL_INVALID_ENUM
  const std::string message = message_of([] { check_gl("the test's glEnable"); });
  EXPECT_NE(message.find("the test's glEnable: "), std::string::npos) << message;
  EXPECT_NE(message.find("GL_INVALID_ENUM"), std::string::npos) << message;
#ifndef NDEBUG
  EXPECT_NE(message.find("GL debug error"), std::string::npos) << message;  // KHR_debug's text too
#endif
  EXPECT_NO_THROW(check_gl("after the error was reported"));
}

TEST(Gl, FrameSizeOutsideTheDriverLimitsIsInputError) {
  shared_context();
  EXPECT_THROW(Framebuffer(0, 10), InputError);
  EXPECT_THROW(Framebuffer(10, -1), InputError);
  const std::string message = message_of([] { Framebuffer(1 << 20, 1); });
  EXPECT_NE(message.find("frame size 1048576x1"), std::string::npos) << message;
}

struct TriangleScene {
  Program program = Program::embedded({"passthrough.vert", "passthrough.frag"});
  Buffer vertices;
  VertexArray layout;
  TriangleScene() {
    // The upper-left half of clip space: corners (-1, 1), (1, 1), (-1, -1).
    vertices.set_data(std::vector<float>{-1.0f, 1.0f, 1.0f, 1.0f, -1.0f, -1.0f});
    layout.attribute(0, vertices, 2, GL_FLOAT, 2 * sizeof(float));
  }
  void draw(const Framebuffer& frame, const std::array<float, 4>& color, int pane, float sunlit) const {
    glProgramUniform4f(program.id(), 0, color[0], color[1], color[2], color[3]);
    glProgramUniform1i(program.id(), 1, pane);
    glProgramUniform1f(program.id(), 2, sunlit);
    frame.bind();
    program.use();
    layout.bind();
    glDrawArrays(GL_TRIANGLES, 0, 3);
    check_gl("TriangleScene::draw");
  }
};

// A 20×10 frame: pixel centre (x + ½, row + ½), rows counted from the top, is at clip
// (x_c, y_c) = ((x + ½)/10 − 1, 1 − (row + ½)/5); the triangle holds y_c > x_c, i.e. x + 2·row ≤ 18,
// with no centre on the edge (x + 2·row = 18.5 has no integer solution), so every pixel is exact. The
// pattern is not symmetric top to bottom: reading GL's bottom-up rows unflipped fails it.
TEST(Gl, TriangleFillsExactPixelsInEveryAttachmentTopRowFirst) {
  shared_context();
  constexpr int kW = 20, kH = 10;
  Framebuffer frame(kW, kH);
  EXPECT_EQ(frame.width(), kW);
  EXPECT_EQ(frame.height(), kH);
  frame.clear({0.0f, 0.0f, 0.0f, 0.0f});
  const TriangleScene scene;
  // Beyond [0, 1] and negative: a float attachment keeps them, an 8-bit one would clamp.
  scene.draw(frame, {1234.5f, 0.25f, -2.0f, 1.0f}, 42, 0.375f);
  const std::vector<float> rgba = frame.read_rgba();
  const std::vector<std::int32_t> pane = frame.read_int();
  const std::vector<float> sunlit = frame.read_float();
  ASSERT_EQ(rgba.size(), std::size_t{4 * kW * kH});
  ASSERT_EQ(pane.size(), std::size_t{kW * kH});
  ASSERT_EQ(sunlit.size(), std::size_t{kW * kH});
  int inside_count = 0;
  for (int row = 0; row < kH; ++row) {
    for (int x = 0; x < kW; ++x) {
      const bool inside = x + 2 * row <= 18;
      inside_count += inside;
      const std::size_t i = static_cast<std::size_t>(row * kW + x);
      SCOPED_TRACE("x " + std::to_string(x) + " row " + std::to_string(row));
      EXPECT_EQ(rgba[4 * i + 0], inside ? 1234.5f : 0.0f);
      EXPECT_EQ(rgba[4 * i + 1], inside ? 0.25f : 0.0f);
      EXPECT_EQ(rgba[4 * i + 2], inside ? -2.0f : 0.0f);
      EXPECT_EQ(rgba[4 * i + 3], inside ? 1.0f : 0.0f);
      EXPECT_EQ(pane[i], inside ? 42 : -1);
      EXPECT_EQ(sunlit[i], inside ? 0.375f : 0.0f);
    }
  }
  EXPECT_EQ(inside_count, 19 + 17 + 15 + 13 + 11 + 9 + 7 + 5 + 3 + 1);
  EXPECT_EQ(pane[18], 42);  // top row, second from the right: inside only when rows run top-down
  EXPECT_EQ(pane[static_cast<std::size_t>((kH - 1) * kW + 0)], 42);  // bottom row: x = 0 only
  EXPECT_EQ(pane[static_cast<std::size_t>((kH - 1) * kW + 1)], -1);
}

// Clear sets depth 1 and the attachment exists: with GL_LESS a second draw at the same depth loses.
TEST(Gl, DepthAttachmentKeepsTheFirstSurfaceAtEqualDepth) {
  shared_context();
  Framebuffer frame(8, 8);
  const TriangleScene scene;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  frame.clear();
  scene.draw(frame, {1.0f, 0.0f, 0.0f, 1.0f}, 1, 1.0f);
  scene.draw(frame, {0.0f, 1.0f, 0.0f, 1.0f}, 2, 0.5f);
  glDisable(GL_DEPTH_TEST);
  const std::vector<float> rgba = frame.read_rgba();
  const std::vector<std::int32_t> pane = frame.read_int();
  EXPECT_EQ(pane[0], 1);
  EXPECT_EQ(rgba[0], 1.0f);
  EXPECT_EQ(rgba[1], 0.0f);
  frame.clear({0.0f, 0.0f, 0.0f, 0.0f});  // depth back to 1: the next draw lands
  glEnable(GL_DEPTH_TEST);
  scene.draw(frame, {0.0f, 1.0f, 0.0f, 1.0f}, 2, 0.5f);
  glDisable(GL_DEPTH_TEST);
  EXPECT_EQ(frame.read_int()[0], 2);
}

TEST(Gl, BufferSubdataStaysInsideTheBuffer) {
  shared_context();
  Buffer buffer;
  buffer.set_data(std::vector<float>(4, 0.0f), GL_DYNAMIC_DRAW);
  EXPECT_EQ(buffer.size(), 4 * sizeof(float));
  const float value = 3.0f;
  EXPECT_NO_THROW(buffer.set_subdata(3 * sizeof(float), &value, sizeof value));
  float back = 0.0f;
  glGetNamedBufferSubData(buffer.id(), 3 * sizeof(float), sizeof back, &back);
  EXPECT_EQ(back, 3.0f);
  EXPECT_THROW(buffer.set_subdata(4 * sizeof(float), &value, sizeof value), std::out_of_range);
}

}  // namespace
}  // namespace vitrail::gpu
