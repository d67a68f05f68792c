#pragma once
// Small RAII wrappers over OpenGL 4.5 core objects (direct state access), for a current GlContext
// (gpu/context.h). Each owns one GL name, is movable, not copyable, and deletes its name on destruction
// — so it must die while its context is still alive and current.
//
// GL failures are GlError (a std::runtime_error: a bug in vitrail or the driver, not bad user input):
// compile and link errors carry the driver's info log and name the shader files.
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <epoxy/gl.h>

#include "core/error.h"

namespace vitrail::gpu {

class GlError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// GL_OUT_OF_MEMORY: the request (an image size, a scene's buffers) is more than the GPU or the
/// driver's memory holds. Not a bug: an InputError, so the user gets one line and exit status 2.
class GpuOutOfMemory : public InputError {
public:
  using InputError::InputError;
};

/// Throws GlError naming `where` when glGetError reports errors or, in Debug builds, when KHR_debug
/// delivered high-severity messages since the last check (GpuOutOfMemory when one of the errors is
/// GL_OUT_OF_MEMORY); otherwise does nothing.
void check_gl(std::string_view where);

/// Owns one GL name; Delete is called with it unless it is 0.
template <void (*Delete)(GLuint)>
class GlName {
public:
  GlName() = default;
  explicit GlName(GLuint id) : id_(id) {}
  GlName(GlName&& other) noexcept : id_(other.id_) { other.id_ = 0; }
  GlName& operator=(GlName&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = other.id_;
      other.id_ = 0;
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;
  ~GlName() { reset(); }
  GLuint get() const { return id_; }
  void reset() {
    if (id_ != 0) Delete(id_);
    id_ = 0;
  }

private:
  GLuint id_ = 0;
};

namespace detail {
void delete_shader(GLuint id);
void delete_program(GLuint id);
void delete_buffer(GLuint id);
void delete_vertex_array(GLuint id);
void delete_texture(GLuint id);
void delete_framebuffer(GLuint id);
}  // namespace detail

/// The shader file's text with `extra` inserted right after its #version line (defines, snippets).
std::string shader_with_prelude(std::string_view source, const std::string& extra);

/// One compiled shader stage. `name` (the file name) appears in every error.
class Shader {
public:
  Shader(GLenum stage, std::string_view source, std::string name);
  /// gpu/shaders/<file_name> from the embedded sources, stage from the extension, with
  /// shader_constants() (gpu/shader_defines.h) after its #version line.
  static Shader embedded(std::string_view file_name);
  /// .vert .frag .comp .geom .tesc .tese → the GL stage; std::invalid_argument otherwise.
  static GLenum stage_for(std::string_view file_name);

  GLuint id() const { return id_.get(); }
  const std::string& name() const { return name_; }

private:
  GlName<detail::delete_shader> id_;
  std::string name_;
};

/// A linked program. Link errors name all its shaders and carry the info log.
class Program {
public:
  explicit Program(std::initializer_list<std::reference_wrapper<const Shader>> shaders);
  /// Compiles and links embedded files, e.g. Program::embedded({"passthrough.vert", "passthrough.frag"}).
  static Program embedded(std::initializer_list<std::string_view> file_names);

  GLuint id() const { return id_.get(); }
  const std::string& name() const { return name_; }
  void use() const;
  /// The location of a uniform, or -1 when the linker removed it or it does not exist.
  GLint uniform_location(const char* uniform) const;

private:
  explicit Program(const std::vector<std::reference_wrapper<const Shader>>& shaders);
  GlName<detail::delete_program> id_;
  std::string name_;  // "a.vert + b.frag"
};

/// A buffer object; contents are (re)specified with set_data.
class Buffer {
public:
  Buffer();
  /// glNamedBufferData: replaces size and contents.
  void set_data(const void* data, std::size_t bytes, GLenum usage = GL_STATIC_DRAW);
  template <class T>
  void set_data(const std::vector<T>& values, GLenum usage = GL_STATIC_DRAW) {
    set_data(values.data(), values.size() * sizeof(T), usage);
  }
  /// glNamedBufferSubData into the existing storage.
  void set_subdata(std::size_t offset, const void* data, std::size_t bytes);
  GLuint id() const { return id_.get(); }
  std::size_t size() const { return size_; }

private:
  GlName<detail::delete_buffer> id_;
  std::size_t size_ = 0;
};

/// A vertex array: each attribute location reads from its own binding point.
class VertexArray {
public:
  VertexArray();
  /// Float attribute (type GL_FLOAT etc., converted to float in the shader).
  void attribute(GLuint location, const Buffer& buffer, GLint components, GLenum type, GLsizei stride,
                 GLuint offset = 0);
  /// Integer attribute (GL_INT, GL_UNSIGNED_INT …), read as int/uint in the shader.
  void attribute_int(GLuint location, const Buffer& buffer, GLint components, GLenum type, GLsizei stride,
                     GLuint offset = 0);
  void element_buffer(const Buffer& buffer);
  void bind() const;
  GLuint id() const { return id_.get(); }

private:
  void bind_buffer(GLuint location, const Buffer& buffer, GLsizei stride, GLuint offset);
  GlName<detail::delete_vertex_array> id_;
};

/// The frame every vitrail shader renders into, one texture per fragment output location:
///   0: RGBA32F linear colour (unclamped), 1: R32I pane id (-1 = no pane), 2: R32F sunlit fraction,
///   plus a 32-bit float depth buffer.
/// Readbacks are row-major, top row first (GL's rows run bottom-up; they are flipped here), so pixel
/// (x, y) with y counted down from the top is element y·width + x (times the channel count).
class Framebuffer {
public:
  /// Throws InputError when width or height is not positive or exceeds the driver's limits (the
  /// resolution is user input), GlError when the driver refuses the attachments.
  /// With `aovs`, three more RGBA32F attachments (3, 4, 5: the direct, sky and bounce AOVs that the
  /// VITRAIL_AOV shader variants write); without, the frame has none and costs nothing more.
  Framebuffer(int width, int height, bool aovs = false);

  int width() const { return width_; }
  bool aovs() const { return aov_[0].get() != 0; }
  int height() const { return height_; }
  /// Binds it for drawing and sets the viewport to the whole frame.
  void bind() const;
  /// Colour ← rgba, pane ← -1, sunlit ← 0, depth ← 1.
  void clear(const std::array<float, 4>& rgba = {0.0f, 0.0f, 0.0f, 0.0f}) const;

  std::vector<float> read_rgba() const;       ///< 4 floats per pixel
  std::vector<std::int32_t> read_int() const;  ///< pane ids
  std::vector<float> read_float() const;       ///< sunlit fractions
  /// AOV attachment `layer` (0 direct, 1 sky, 2 bounce) as 3 floats per pixel; needs aovs().
  std::vector<float> read_aov(int layer) const;
  /// The pane id at pixel (x, y), y counted down from the top (the GUI's picking); -1 outside the frame.
  std::int32_t read_int_at(int x, int y) const;

  GLuint id() const { return fbo_.get(); }
  GLuint color_texture() const { return color_.get(); }
  GLuint depth_texture() const { return depth_.get(); }

private:
  int width_;
  int height_;
  GlName<detail::delete_texture> color_;
  GlName<detail::delete_texture> pane_;
  GlName<detail::delete_texture> sunlit_;
  GlName<detail::delete_texture> depth_;
  GlName<detail::delete_texture> aov_[3];
  GlName<detail::delete_framebuffer> fbo_;
};

/// A colour render target of its own (RGBA16F, linear filtering) with a depth buffer: the light
/// shafts' beam map; or, with `color` given, an extra framebuffer object drawing into that existing
/// texture alone (the shaft pass blends into a frame's colour while it samples the frame's depth).
class ColorTarget {
public:
  /// An RGBA16F colour texture of `levels` mip levels (trilinear when more than 1) and a depth buffer.
  ColorTarget(int width, int height, int levels = 1);
  ColorTarget(GLuint color, int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  /// Binds it for drawing and sets the viewport; clears colour and depth when `clear`.
  void begin(bool clear) const;
  GLuint texture() const { return color_.get() != 0 ? color_.get() : borrowed_; }
  /// Level 0 filtered down into the others (box filter), after drawing.
  void generate_mipmaps() const;

private:
  int width_, height_, levels_ = 1;
  GLuint borrowed_ = 0;
  GlName<detail::delete_texture> color_, depth_;
  GlName<detail::delete_framebuffer> fbo_;
};

/// An RGBA32F colour texture (nearest filtering, clamped) with a framebuffer drawing into it and no
/// depth: the levels of the display's glare (gpu/glare_pass.h). `upload` fills it from rgba rows top
/// first, as read_rgba returns them (the tests' frames).
class FloatTarget {
public:
  FloatTarget(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  /// Binds it for drawing and sets the viewport to all of it.
  void begin() const;
  GLuint texture() const { return color_.get(); }
  void upload(const std::vector<float>& rgba) const;
  std::vector<float> read_rgba() const;  ///< 4 floats per pixel, top row first

private:
  int width_, height_;
  GlName<detail::delete_texture> color_;
  GlName<detail::delete_framebuffer> fbo_;
};

/// A square depth-only render target (the interior's sun maps): a DEPTH_COMPONENT32F texture with
/// depth comparison (GL_LEQUAL) and linear filtering, so a sampler2DShadow fetch returns the 2×2
/// bilinear percentage of texels whose stored depth is ≥ the reference.
class DepthMap {
public:
  explicit DepthMap(int size);
  int size() const { return size_; }
  /// Binds it for drawing, sets the viewport and clears the depth to 1.
  void begin() const;
  GLuint texture() const { return depth_.get(); }

private:
  int size_;
  GlName<detail::delete_texture> depth_;
  GlName<detail::delete_framebuffer> fbo_;
};

}  // namespace vitrail::gpu
