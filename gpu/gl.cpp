#include "gpu/gl.h"

#include <algorithm>

#include "core/error.h"
#include "gpu/context.h"
#include "gpu/shader_defines.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {
namespace {

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    default: return "unknown GL error";
  }
}

std::string info_log(GLuint id, bool program) {
  GLint length = 0;
  if (program) {
    glGetProgramiv(id, GL_INFO_LOG_LENGTH, &length);
  } else {
    glGetShaderiv(id, GL_INFO_LOG_LENGTH, &length);
  }
  if (length <= 1) return "(the driver gave no log)";
  std::string log(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  if (program) {
    glGetProgramInfoLog(id, length, &written, log.data());
  } else {
    glGetShaderInfoLog(id, length, &written, log.data());
  }
  log.resize(static_cast<std::size_t>(written));
  while (!log.empty() && (log.back() == '\n' || log.back() == '\0')) log.pop_back();
  return log;
}

// GL rows run bottom-up; vitrail's images run top-down.
template <class T>
void flip_rows(std::vector<T>& pixels, int width, int height, int channels) {
  const auto row = static_cast<std::size_t>(width) * static_cast<std::size_t>(channels);
  for (int y = 0; y < height / 2; ++y) {
    auto top = pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row);
    auto bottom = pixels.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(height - 1 - y) * row);
    std::swap_ranges(top, top + static_cast<std::ptrdiff_t>(row), bottom);
  }
}

template <class T>
std::vector<T> read_texture(GLuint texture, int width, int height, int channels, GLenum format, GLenum type,
                            const char* what) {
  std::vector<T> pixels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                        static_cast<std::size_t>(channels));
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);  // rows of 4-byte texels are always 4-aligned
  glGetTextureImage(texture, 0, format, type, static_cast<GLsizei>(pixels.size() * sizeof(T)), pixels.data());
  check_gl(what);
  flip_rows(pixels, width, height, channels);
  return pixels;
}

GLuint make_texture(GLenum internal_format, int width, int height, int levels = 1) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  glTextureStorage2D(id, levels, internal_format, width, height);
  // Integer textures are incomplete with linear filtering; nearest suits every attachment here.
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  return id;
}

// Bilinear filtering, clamped at the edges: the sampled render targets (sun maps, beam map).
void linear_clamped(GLuint id) {
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

/// A framebuffer drawing into `color` alone (level 0); GlError naming `what` when it is incomplete.
GlName<detail::delete_framebuffer> color_framebuffer(GLuint color, const char* what) {
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  GlName<detail::delete_framebuffer> name(fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color, 0);
  check_gl(what);
  if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlError(std::string(what) + " incomplete");
  return name;
}

}  // namespace

namespace detail {
void delete_shader(GLuint id) { glDeleteShader(id); }
void delete_program(GLuint id) { glDeleteProgram(id); }
void delete_buffer(GLuint id) { glDeleteBuffers(1, &id); }
void delete_vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
void delete_texture(GLuint id) { glDeleteTextures(1, &id); }
void delete_framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
}  // namespace detail

void check_gl(std::string_view where) {
  std::string problems;
  bool out_of_memory = false;
  for (int i = 0; i < 16; ++i) {  // glGetError returns each recorded flag once
    const GLenum error = glGetError();
    if (error == GL_NO_ERROR) break;
    out_of_memory = out_of_memory || error == GL_OUT_OF_MEMORY;
    problems += problems.empty() ? "" : ", ";
    problems += gl_error_name(error);
  }
  if (out_of_memory)
    throw GpuOutOfMemory("the GPU ran out of memory (GL_OUT_OF_MEMORY) for " + std::string(where) +
                         ": a smaller image (--width, --height) or scene needs less");
  for (const std::string& message : take_gl_debug_errors()) {
    problems += problems.empty() ? "" : "; ";
    problems += message;
  }
  if (!problems.empty()) throw GlError(std::string(where) + ": " + problems);
}

Shader::Shader(GLenum stage, std::string_view source, std::string name)
    : id_(glCreateShader(stage)), name_(std::move(name)) {
  if (id_.get() == 0) throw GlError(name_ + ": glCreateShader failed (is a context current?)");
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(id_.get(), 1, &text, &length);
  glCompileShader(id_.get());
  GLint ok = GL_FALSE;
  glGetShaderiv(id_.get(), GL_COMPILE_STATUS, &ok);
  take_gl_debug_errors();  // the compile log below says it better than KHR_debug's copy of it
  if (ok != GL_TRUE) throw GlError(name_ + ": GLSL compile failed:\n" + info_log(id_.get(), false));
}

GLenum Shader::stage_for(std::string_view file_name) {
  const std::size_t dot = file_name.rfind('.');
  const std::string_view extension = dot == std::string_view::npos ? std::string_view{} : file_name.substr(dot);
  if (extension == ".vert") return GL_VERTEX_SHADER;
  if (extension == ".frag") return GL_FRAGMENT_SHADER;
  if (extension == ".comp") return GL_COMPUTE_SHADER;
  if (extension == ".geom") return GL_GEOMETRY_SHADER;
  if (extension == ".tesc") return GL_TESS_CONTROL_SHADER;
  if (extension == ".tese") return GL_TESS_EVALUATION_SHADER;
  throw std::invalid_argument("shader file '" + std::string(file_name) +
                              "' has no stage extension (.vert .frag .comp .geom .tesc .tese)");
}

std::string shader_with_prelude(std::string_view source, const std::string& extra) {
  const std::size_t eol = source.find('\n');
  const std::size_t cut = eol == std::string_view::npos ? source.size() : eol + 1;
  return std::string(source.substr(0, cut)) + extra + std::string(source.substr(cut));
}

Shader Shader::embedded(std::string_view file_name) {
  // Every stage sees the constants it shares with C++ (gpu/shader_defines.h); "#line 2" keeps the
  // compiler's line numbers those of the file.
  return Shader(stage_for(file_name), shader_with_prelude(shaders::shader_source(file_name), shader_constants() + "#line 2\n"),
                std::string(file_name));
}

Program::Program(std::initializer_list<std::reference_wrapper<const Shader>> shaders)
    : Program(std::vector<std::reference_wrapper<const Shader>>(shaders)) {}

Program::Program(const std::vector<std::reference_wrapper<const Shader>>& shaders) : id_(glCreateProgram()) {
  for (const Shader& shader : shaders) {
    name_ += name_.empty() ? "" : " + ";
    name_ += shader.name();
  }
  if (id_.get() == 0) throw GlError(name_ + ": glCreateProgram failed (is a context current?)");
  for (const Shader& shader : shaders) glAttachShader(id_.get(), shader.id());
  glLinkProgram(id_.get());
  for (const Shader& shader : shaders) glDetachShader(id_.get(), shader.id());
  GLint ok = GL_FALSE;
  glGetProgramiv(id_.get(), GL_LINK_STATUS, &ok);
  take_gl_debug_errors();
  if (ok != GL_TRUE) throw GlError(name_ + ": GLSL link failed:\n" + info_log(id_.get(), true));
}

Program Program::embedded(std::initializer_list<std::string_view> file_names) {
  std::vector<Shader> compiled;
  compiled.reserve(file_names.size());
  for (std::string_view file : file_names) compiled.push_back(Shader::embedded(file));
  return Program(std::vector<std::reference_wrapper<const Shader>>(compiled.begin(), compiled.end()));
}

void Program::use() const { glUseProgram(id_.get()); }

GLint Program::uniform_location(const char* uniform) const { return glGetUniformLocation(id_.get(), uniform); }

Buffer::Buffer() {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  id_ = GlName<detail::delete_buffer>(id);
}

void Buffer::set_data(const void* data, std::size_t bytes, GLenum usage) {
  glNamedBufferData(id_.get(), static_cast<GLsizeiptr>(bytes), data, usage);
  check_gl("Buffer::set_data");
  size_ = bytes;
}

void Buffer::set_subdata(std::size_t offset, const void* data, std::size_t bytes) {
  if (offset + bytes > size_) {
    throw std::out_of_range("Buffer::set_subdata: " + std::to_string(offset) + " + " + std::to_string(bytes) +
                            " bytes past a buffer of " + std::to_string(size_));
  }
  glNamedBufferSubData(id_.get(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(bytes), data);
}

VertexArray::VertexArray() {
  GLuint id = 0;
  glCreateVertexArrays(1, &id);
  id_ = GlName<detail::delete_vertex_array>(id);
}

void VertexArray::bind_buffer(GLuint location, const Buffer& buffer, GLsizei stride, GLuint offset) {
  glVertexArrayVertexBuffer(id_.get(), location, buffer.id(), static_cast<GLintptr>(offset), stride);
  glVertexArrayAttribBinding(id_.get(), location, location);
  glEnableVertexArrayAttrib(id_.get(), location);
}

void VertexArray::attribute(GLuint location, const Buffer& buffer, GLint components, GLenum type, GLsizei stride,
                            GLuint offset) {
  glVertexArrayAttribFormat(id_.get(), location, components, type, GL_FALSE, 0);
  bind_buffer(location, buffer, stride, offset);
  check_gl("VertexArray::attribute");
}

void VertexArray::attribute_int(GLuint location, const Buffer& buffer, GLint components, GLenum type,
                                GLsizei stride, GLuint offset) {
  glVertexArrayAttribIFormat(id_.get(), location, components, type, 0);
  bind_buffer(location, buffer, stride, offset);
  check_gl("VertexArray::attribute_int");
}

void VertexArray::element_buffer(const Buffer& buffer) { glVertexArrayElementBuffer(id_.get(), buffer.id()); }

void VertexArray::bind() const { glBindVertexArray(id_.get()); }

Framebuffer::Framebuffer(int width, int height, bool aovs) : width_(width), height_(height) {
  GLint max_texture = 0, max_width = 0, max_height = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &max_width);
  glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &max_height);
  const int limit_w = std::min(max_texture, max_width);
  const int limit_h = std::min(max_texture, max_height);
  if (width < 1 || height < 1 || width > limit_w || height > limit_h) {
    throw InputError("frame size " + std::to_string(width) + "x" + std::to_string(height) +
                     " is outside 1x1 .. " + std::to_string(limit_w) + "x" + std::to_string(limit_h) +
                     " (the OpenGL driver's limit)");
  }
  color_ = GlName<detail::delete_texture>(make_texture(GL_RGBA32F, width, height));
  pane_ = GlName<detail::delete_texture>(make_texture(GL_R32I, width, height));
  sunlit_ = GlName<detail::delete_texture>(make_texture(GL_R32F, width, height));
  depth_ = GlName<detail::delete_texture>(make_texture(GL_DEPTH_COMPONENT32F, width, height));
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  fbo_ = GlName<detail::delete_framebuffer>(fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color_.get(), 0);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT1, pane_.get(), 0);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT2, sunlit_.get(), 0);
  glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth_.get(), 0);
  if (aovs)
    for (int l = 0; l < 3; ++l) {
      aov_[l] = GlName<detail::delete_texture>(make_texture(GL_RGBA32F, width, height));
      glNamedFramebufferTexture(fbo, static_cast<GLenum>(GL_COLOR_ATTACHMENT3 + l), aov_[l].get(), 0);
    }
  const GLenum outputs[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2,
                            GL_COLOR_ATTACHMENT3, GL_COLOR_ATTACHMENT4, GL_COLOR_ATTACHMENT5};
  glNamedFramebufferDrawBuffers(fbo, aovs ? 6 : 3, outputs);
  check_gl("the " + std::to_string(width) + "x" + std::to_string(height) + " frame's buffers (" +
           std::to_string(28 * static_cast<long long>(width) * height >> 20) + " MiB: RGBA32F + R32I + R32F + depth)");
  const GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw GlError("Framebuffer (RGBA32F + R32I + R32F + depth) incomplete: glCheckFramebufferStatus = " +
                  std::to_string(status));
  }
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, width_, height_);
}

void Framebuffer::clear(const std::array<float, 4>& rgba) const {
  const GLint no_pane[4] = {-1, 0, 0, 0};
  const GLfloat no_sun[4] = {0.0f, 0.0f, 0.0f, 0.0f};
  const GLfloat far_depth = 1.0f;
  glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 0, rgba.data());
  glClearNamedFramebufferiv(fbo_.get(), GL_COLOR, 1, no_pane);
  glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 2, no_sun);
  glClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &far_depth);
  if (aovs())
    for (GLint l = 0; l < 3; ++l) glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 3 + l, no_sun);
  check_gl("Framebuffer::clear");
}

std::vector<float> Framebuffer::read_rgba() const {
  return read_texture<float>(color_.get(), width_, height_, 4, GL_RGBA, GL_FLOAT, "Framebuffer::read_rgba");
}

std::vector<std::int32_t> Framebuffer::read_int() const {
  return read_texture<std::int32_t>(pane_.get(), width_, height_, 1, GL_RED_INTEGER, GL_INT,
                                    "Framebuffer::read_int");
}

std::int32_t Framebuffer::read_int_at(int x, int y) const {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return -1;
  std::int32_t id = -1;
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glGetTextureSubImage(pane_.get(), 0, x, height_ - 1 - y, 0, 1, 1, 1, GL_RED_INTEGER, GL_INT, sizeof id, &id);
  check_gl("Framebuffer::read_int_at");
  return id;
}

std::vector<float> Framebuffer::read_float() const {
  return read_texture<float>(sunlit_.get(), width_, height_, 1, GL_RED, GL_FLOAT, "Framebuffer::read_float");
}

std::vector<float> Framebuffer::read_aov(int layer) const {
  VITRAIL_CHECK(aovs() && layer >= 0 && layer < 3);
  return read_texture<float>(aov_[layer].get(), width_, height_, 3, GL_RGB, GL_FLOAT, "Framebuffer::read_aov");
}

ColorTarget::ColorTarget(int width, int height, int levels) : width_(width), height_(height), levels_(levels) {
  const GLuint color = make_texture(GL_RGBA16F, width, height, levels);
  color_ = GlName<detail::delete_texture>(color);
  linear_clamped(color);
  if (levels > 1) glTextureParameteri(color, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  depth_ = GlName<detail::delete_texture>(make_texture(GL_DEPTH_COMPONENT32F, width, height));
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  fbo_ = GlName<detail::delete_framebuffer>(fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, color, 0);
  glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, depth_.get(), 0);
  check_gl("ColorTarget");
  if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlError("ColorTarget incomplete");
}

ColorTarget::ColorTarget(GLuint color, int width, int height)
    : width_(width), height_(height), borrowed_(color), fbo_(color_framebuffer(color, "ColorTarget (borrowed)")) {}

void ColorTarget::generate_mipmaps() const {
  if (levels_ > 1) glGenerateTextureMipmap(texture());
}

void ColorTarget::begin(bool clear) const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, width_, height_);
  if (!clear) return;
  const GLfloat zero[4] = {0, 0, 0, 0}, one = 1.0f;
  glClearNamedFramebufferfv(fbo_.get(), GL_COLOR, 0, zero);
  if (depth_.get() != 0) glClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &one);
}

FloatTarget::FloatTarget(int width, int height) : width_(width), height_(height) {
  const GLuint color = make_texture(GL_RGBA32F, width, height);
  color_ = GlName<detail::delete_texture>(color);
  glTextureParameteri(color, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(color, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(color, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(color, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  fbo_ = color_framebuffer(color, "FloatTarget");
}

void FloatTarget::begin() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, width_, height_);
}

void FloatTarget::upload(const std::vector<float>& rgba) const {
  VITRAIL_CHECK_OP(rgba.size(), ==, static_cast<std::size_t>(width_) * height_ * 4);
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  const std::size_t row = static_cast<std::size_t>(width_) * 4;
  for (int y = 0; y < height_; ++y)  // GL's rows run bottom-up
    glTextureSubImage2D(color_.get(), 0, 0, height_ - 1 - y, width_, 1, GL_RGBA, GL_FLOAT, rgba.data() + row * y);
  check_gl("FloatTarget::upload");
}

std::vector<float> FloatTarget::read_rgba() const {
  return read_texture<float>(color_.get(), width_, height_, 4, GL_RGBA, GL_FLOAT, "FloatTarget::read_rgba");
}

DepthMap::DepthMap(int size) : size_(size) {
  GLint max_texture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  if (size < 16 || size > max_texture)
    throw InputError("sun map size " + std::to_string(size) + " is outside 16 .. " + std::to_string(max_texture));
  const GLuint id = make_texture(GL_DEPTH_COMPONENT32F, size, size);
  depth_ = GlName<detail::delete_texture>(id);
  linear_clamped(id);
  glTextureParameteri(id, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTextureParameteri(id, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  fbo_ = GlName<detail::delete_framebuffer>(fbo);
  glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, id, 0);
  glNamedFramebufferDrawBuffer(fbo, GL_NONE);
  check_gl("DepthMap");
  if (glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) throw GlError("DepthMap incomplete");
}

void DepthMap::begin() const {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.get());
  glViewport(0, 0, size_, size_);
  const GLfloat one = 1.0f;
  glClearNamedFramebufferfv(fbo_.get(), GL_DEPTH, 0, &one);
}

}  // namespace vitrail::gpu
