#include "gpu/context.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <epoxy/egl.h>
#include <epoxy/gl.h>
// After epoxy: GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include "core/error.h"

namespace vitrail::gpu {
namespace {

#ifdef NDEBUG
constexpr bool kDebugBuild = false;
#else
constexpr bool kDebugBuild = true;
#endif

// High-severity KHR_debug messages of this thread, thrown later by check_gl(): throwing out of the
// callback would unwind through the driver's C frames. Bounded so a message storm cannot eat memory.
constexpr std::size_t kMaxPendingDebugErrors = 16;
thread_local std::vector<std::string> t_debug_errors;

const char* debug_type_name(GLenum type) {
  switch (type) {
    case GL_DEBUG_TYPE_ERROR: return "error";
    case GL_DEBUG_TYPE_DEPRECATED_BEHAVIOR: return "deprecated";
    case GL_DEBUG_TYPE_UNDEFINED_BEHAVIOR: return "undefined behaviour";
    case GL_DEBUG_TYPE_PORTABILITY: return "portability";
    case GL_DEBUG_TYPE_PERFORMANCE: return "performance";
    default: return "other";
  }
}

void GLAPIENTRY on_debug_message(GLenum /*source*/, GLenum type, GLuint id, GLenum severity,
                                 GLsizei length, const GLchar* message, const void* /*user*/) {
  try {
    std::string text = std::string("GL debug ") + debug_type_name(type) + " #" + std::to_string(id) + ": " +
                       (length >= 0 ? std::string(message, static_cast<std::size_t>(length))
                                    : std::string(message));
    if (severity == GL_DEBUG_SEVERITY_HIGH || type == GL_DEBUG_TYPE_ERROR) {
      if (t_debug_errors.size() < kMaxPendingDebugErrors) t_debug_errors.push_back(std::move(text));
    } else if (severity == GL_DEBUG_SEVERITY_MEDIUM) {
      std::fprintf(stderr, "vitrail: %s\n", text.c_str());
    }
  } catch (...) {
    // Out of memory inside a driver callback: dropping the message is all that is safe.
  }
}

const char* egl_error_name(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    default: return "unknown EGL error";
  }
}

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t space = rest.find(' ');
    if (rest.substr(0, space) == name) return true;
    if (space == std::string_view::npos) break;
    rest.remove_prefix(space + 1);
  }
  return false;
}

// epoxy resolves GL entry points from libOpenGL.so.0 (GLVND) or libGL.so.1 and aborts the process when
// it finds neither; look first so the user gets a sentence instead of an abort.
void require_gl_library() {
  for (const char* name : {"libOpenGL.so.0", "libGL.so.1"}) {
    if (void* handle = dlopen(name, RTLD_LAZY | RTLD_LOCAL)) {
      dlclose(handle);
      return;
    }
  }
  throw InputError("no OpenGL library: neither libOpenGL.so.0 nor libGL.so.1 can be loaded "
                   "(Debian: apt-get install libopengl0 libgl1)");
}

// Displays stay initialised until the process exits: EGL hands out one EGLDisplay per platform and
// device anyway, and eglTerminate would dlclose Mesa's driver — the next context pays the reload, and
// LeakSanitizer reports the driver's static caches, which it can no longer see, as leaks with stacks
// into the unmapped library that no suppression can name (measured with Mesa 22.3.6, docs/gpu.md).
// Contexts, the real per-use resource, are destroyed with their GlContext.
std::mutex g_glfw_mutex;
int g_glfw_users = 0;  // windows alive; the last one's destruction terminates GLFW
thread_local std::string t_glfw_error;

struct InitialisedDisplay {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string platform;
};

struct Device {
  EGLDeviceEXT handle;
  int index;
  bool software;  // EGL_MESA_device_software: llvmpipe
};

std::vector<Device> enumerate_devices(const char* client) {
  std::vector<Device> devices;
  if (!has_extension(client, "EGL_EXT_platform_device") || !has_extension(client, "EGL_EXT_device_enumeration")) {
    return devices;
  }
  EGLint count = 0;
  if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return devices;
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (!eglQueryDevicesEXT(count, handles.data(), &count)) return devices;
  const bool query = has_extension(client, "EGL_EXT_device_query");
  for (EGLint i = 0; i < count; ++i) {
    EGLDeviceEXT handle = handles[static_cast<std::size_t>(i)];
    const char* extensions = query ? eglQueryDeviceStringEXT(handle, EGL_EXTENSIONS) : nullptr;
    devices.push_back({handle, static_cast<int>(i), has_extension(extensions, "EGL_MESA_device_software")});
  }
  return devices;
}

// In order: a hardware device of the device platform (NVIDIA's documented headless path; asking for
// surfaceless first could, through GLVND, give Mesa's llvmpipe beside an NVIDIA GPU); Mesa's
// surfaceless platform (no window system, no device file: a GPU's render node where there is one,
// else llvmpipe — the only choice on a machine without a GPU); last the software device.
InitialisedDisplay open_display() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr) {
    throw InputError("no EGL client extensions: libEGL is older than EGL 1.5/EGL_EXT_client_extensions "
                     "(Debian: libegl1)");
  }
  // VITRAIL_EGL_PLATFORM=surfaceless|device restricts the search to one platform (tests, driver bugs).
  const char* only = std::getenv("VITRAIL_EGL_PLATFORM");
  const std::string_view choice = only ? only : "";
  if (!choice.empty() && choice != "surfaceless" && choice != "device") {
    throw InputError("VITRAIL_EGL_PLATFORM=" + std::string(choice) + ": expected surfaceless or device");
  }
  // eglGetPlatformDisplayEXT exists only with EGL_EXT_platform_base (epoxy aborts on a missing entry).
  const bool platforms = has_extension(client, "EGL_EXT_platform_base");
  const std::vector<Device> devices =
      platforms && choice != "surfaceless" ? enumerate_devices(client) : std::vector<Device>{};
  const bool surfaceless =
      platforms && choice != "device" && has_extension(client, "EGL_MESA_platform_surfaceless");

  std::string tried;
  auto try_devices = [&](bool software) -> std::optional<InitialisedDisplay> {
    for (const Device& device : devices) {
      if (device.software != software) continue;
      EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device.handle, nullptr);
      if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
        return InitialisedDisplay{display, "EGL device " + std::to_string(device.index) +
                                               (software ? " (software)" : "") + " (EGL_EXT_platform_device)"};
      }
      tried += "; EGL device " + std::to_string(device.index) + ": eglInitialize failed (" +
               egl_error_name(eglGetError()) + ")";
    }
    return std::nullopt;
  };
  if (auto opened = try_devices(false)) return *opened;
  if (surfaceless) {
    EGLDisplay display = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY && eglInitialize(display, nullptr, nullptr)) {
      return {display, "EGL surfaceless (EGL_MESA_platform_surfaceless)"};
    }
    tried += std::string("; surfaceless: eglInitialize failed (") + egl_error_name(eglGetError()) +
             ": no usable driver — is Mesa's libgl1-mesa-dri installed?)";
  }
  if (auto opened = try_devices(true)) return *opened;

  if (tried.empty() && choice == "device") {
    throw InputError("no EGL display: libEGL lists no device (EGL_EXT_platform_device), "
                     "asked for by VITRAIL_EGL_PLATFORM=device");
  }
  if (tried.empty()) {
    throw InputError("no EGL display: libEGL found no surfaceless platform (is Mesa's libegl-mesa0 installed?)");
  }
  throw InputError("no EGL display" + tried);
}

EGLContext create_context(EGLDisplay display, EGLConfig config, int major, int minor, bool core, bool debug) {
  std::vector<EGLint> attributes;
  if (major > 0) {
    attributes.insert(attributes.end(), {EGL_CONTEXT_MAJOR_VERSION_KHR, major, EGL_CONTEXT_MINOR_VERSION_KHR, minor});
  }
  if (core) {
    attributes.insert(attributes.end(), {EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR});
  }
  if (debug) attributes.insert(attributes.end(), {EGL_CONTEXT_FLAGS_KHR, EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR});
  attributes.push_back(EGL_NONE);
  return eglCreateContext(display, config, EGL_NO_CONTEXT, attributes.data());
}

// What the driver offers when 4.5 core is refused: its default context's renderer and version.
std::string offered_version(EGLDisplay display, EGLConfig config) {
  EGLContext probe = create_context(display, config, 0, 0, false, false);
  if (probe == EGL_NO_CONTEXT) return "no desktop OpenGL context at all";
  std::string offered = "an unknown version";
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, probe)) {
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    offered = std::string(version ? version : "?") + " (" + (renderer ? renderer : "?") + ")";
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(display, probe);
  return offered;
}

// Checks the current context really is 4.5 core (a driver may hand out less than asked) and turns on
// debug output.
void finish_setup(bool debug) {
  const int version = epoxy_gl_version();
  GLint profile = 0;
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (version < 45 || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0) {
    const auto* text = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    throw InputError(std::string("OpenGL 4.5 core not available: the context offers ") + (text ? text : "?"));
  }
  if (debug) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(on_debug_message, nullptr);
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_TRUE);
  }
}

}  // namespace

std::vector<std::string> take_gl_debug_errors() { return std::exchange(t_debug_errors, {}); }

GlContext GlContext::headless() {
  require_gl_library();
  GlContext result;
  InitialisedDisplay opened = open_display();
  auto display = static_cast<EGLDisplay>(opened.display);
  result.display_ = display;
  result.platform_ = opened.platform;
  result.debug_ = kDebugBuild;

  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!has_extension(extensions, "EGL_KHR_surfaceless_context")) {
    throw InputError("EGL display (" + result.platform_ + ") lacks EGL_KHR_surfaceless_context, "
                     "needed to render without a window");
  }
  if (!has_extension(extensions, "EGL_KHR_create_context")) {
    throw InputError("EGL display (" + result.platform_ + ") lacks EGL_KHR_create_context, "
                     "needed to ask for OpenGL 4.5 core");
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    throw InputError("EGL display (" + result.platform_ + ") offers no desktop OpenGL, only OpenGL ES");
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!has_extension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint found = 0;
    if (!eglChooseConfig(display, wanted, &config, 1, &found) || found < 1) {
      throw InputError("EGL display (" + result.platform_ + ") has no config for desktop OpenGL");
    }
  }
  EGLContext context = create_context(display, config, 4, 5, true, result.debug_);
  if (context == EGL_NO_CONTEXT) {
    const EGLint error = eglGetError();
    throw InputError("OpenGL 4.5 core not available (" + std::string(egl_error_name(error)) +
                     "): the driver offers " + offered_version(display, config) +
                     (std::getenv("MESA_GL_VERSION_OVERRIDE")
                          ? " — MESA_GL_VERSION_OVERRIDE is set and limits it"
                          : " — a newer driver is needed (Mesa drivers accept MESA_GL_VERSION_OVERRIDE=4.5, at your risk)"));
  }
  result.context_ = context;
  result.make_current();
  finish_setup(result.debug_);
  return result;
}

GlContext GlContext::window(int w, int h, const char* title, bool visible) {
  require_gl_library();
  GlContext result;
  {
    std::lock_guard lock(g_glfw_mutex);
    glfwSetErrorCallback([](int /*code*/, const char* description) { t_glfw_error = description ? description : "?"; });
    if (g_glfw_users == 0 && !glfwInit()) {
      const char* x = std::getenv("DISPLAY");
      const char* wayland = std::getenv("WAYLAND_DISPLAY");
      if ((!x || !*x) && (!wayland || !*wayland))
        throw InputError("no X display: set DISPLAY or use xvfb-run (e.g. xvfb-run -a vitrail gui); render, "
                         "timelapse and illuminance need no display");
      throw InputError("no window system: GLFW could not open the display '" + std::string(x && *x ? x : wayland) +
                       "' (" + t_glfw_error + "); check DISPLAY, or use xvfb-run");
    }
    ++g_glfw_users;
  }
  result.platform_ = "GLFW";
  result.debug_ = kDebugBuild;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, result.debug_ ? GLFW_TRUE : GLFW_FALSE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  result.window_ = glfwCreateWindow(w, h, title, nullptr, nullptr);
  if (result.window_ == nullptr) {
    std::string error = t_glfw_error;
    {
      std::lock_guard lock(g_glfw_mutex);
      if (--g_glfw_users == 0) glfwTerminate();
    }
    throw InputError("OpenGL 4.5 core window not available: GLFW: " + error);
  }
  result.make_current();
  finish_setup(result.debug_);
  return result;
}

GlContext::GlContext(GlContext&& other) noexcept
    : display_(std::exchange(other.display_, nullptr)),
      context_(std::exchange(other.context_, nullptr)),
      window_(std::exchange(other.window_, nullptr)),
      platform_(std::move(other.platform_)),
      debug_(other.debug_) {}

GlContext& GlContext::operator=(GlContext&& other) noexcept {
  if (this != &other) {
    release();
    display_ = std::exchange(other.display_, nullptr);
    context_ = std::exchange(other.context_, nullptr);
    window_ = std::exchange(other.window_, nullptr);
    platform_ = std::move(other.platform_);
    debug_ = other.debug_;
  }
  return *this;
}

GlContext::~GlContext() { release(); }

void GlContext::release() noexcept {
  if (window_ != nullptr) {
    if (glfwGetCurrentContext() == window_) glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
    window_ = nullptr;
    std::lock_guard lock(g_glfw_mutex);
    if (--g_glfw_users == 0) glfwTerminate();
  }
  auto display = static_cast<EGLDisplay>(display_);
  auto context = static_cast<EGLContext>(context_);
  if (context != EGL_NO_CONTEXT) {
    if (eglGetCurrentContext() == context) {
      eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(display, context);
    context_ = nullptr;
  }
  display_ = nullptr;  // the display stays initialised for the process (see above g_glfw_mutex)
}

void GlContext::make_current() const {
  if (window_ != nullptr) {
    glfwMakeContextCurrent(window_);
    if (glfwGetCurrentContext() != window_) {
      throw std::runtime_error("GLFW could not make the window's context current: " + t_glfw_error);
    }
    return;
  }
  auto display = static_cast<EGLDisplay>(display_);
  auto context = static_cast<EGLContext>(context_);
  if (context == EGL_NO_CONTEXT) throw std::logic_error("make_current on a moved-from GlContext");
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    throw std::runtime_error(std::string("eglMakeCurrent failed: ") + egl_error_name(eglGetError()));
  }
}

std::string GlContext::renderer_string() const {
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + " | " + (version ? version : "?");
}

}  // namespace vitrail::gpu
