#include "gpu/interior_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"
#include "core/interior_light.h"
#include "core/masonry.h"
#include "core/occlusion.h"
#include "core/polygon.h"
#include "core/window_visibility.h"
#include "gpu/shader_defines.h"

#include "vitrail/shaders.h"

namespace vitrail::gpu {

namespace {

constexpr int kMaxSunSamples = 16;  // interior.frag MAX_SUN_SAMPLES
constexpr int kMaxWindows = 64;     // interior.vert/frag MAX_WINDOWS

// interior.vert/frag WindowData, std430: 96 bytes.
struct WindowData {
  float center_came[4];
  float n_lox[4];
  float u_loy[4];
  float v_hix[4];
  float sky_hiy[4];
  std::int32_t atlas[4];
};
static_assert(sizeof(WindowData) == 96);

void put(float* out, glm::dvec3 v, double w) {
  out[0] = static_cast<float>(v.x);
  out[1] = static_cast<float>(v.y);
  out[2] = static_cast<float>(v.z);
  out[3] = static_cast<float>(w);
}

// The masonry's constants (core/masonry.h) for interior.frag's VITRAIL_MASONRY variant.
std::string masonry_defines() {
  std::string out = "#define VITRAIL_MASONRY 1\n";
  char line[512];  // the longest, a pattern's four defines, is about 200 characters
  const auto def = [&](const char* name, double v) {
    std::snprintf(line, sizeof line, "#define %s %.9g\n", name, v);
    out += line;
  };
  def("MASONRY_JOINT_M", masonry::kJointM);
  def("MASONRY_MORTAR_RATIO", masonry::kMortarRatio);
  def("MASONRY_LUMINANCE_VARIATION", masonry::kLuminanceVariation);
  def("MASONRY_HUE_VARIATION", masonry::kHueVariation);
  def("MASONRY_VAULT_NZ", masonry::kVaultNz);
  std::snprintf(line, sizeof line, "#define VITRAIL_FLOOR_SURFACE %d\n", static_cast<int>(kFloorSurface));
  out += line;
  const auto pattern = [&](const char* name, const masonry::Pattern& p) {
    std::snprintf(line, sizeof line,
                  "#define MASONRY_%s_COURSE %.9g\n#define MASONRY_%s_LENGTHS vec4(%.9g, %.9g, %.9g, %.9g)\n"
                  "#define MASONRY_%s_SALT %uu\n#define MASONRY_%s_SCALE %.9g\n",
                  name, p.course_m, name, p.lengths_m[0], p.lengths_m[1], p.lengths_m[2], p.lengths_m[3], name,
                  static_cast<unsigned>(p.salt), name, masonry::stone_scale(p));
    out += line;
  };
  pattern("WALL", masonry::kWall);
  pattern("FLOOR", masonry::kFloor);
  pattern("VAULT", masonry::kVault);
  return out;
}

Program interior_program(bool sun_down, bool aovs, bool masonry, bool lobe) {
  char defines[240];
  std::snprintf(defines, sizeof defines, "#define SUN_TAN_RADIUS %.9g\n#define MAX_SUN_SAMPLES %d\n#define MAX_WINDOWS %d\n#line 2\n",
                std::tan(kSunRadiusDeg * 3.14159265358979323846 / 180.0), kMaxSunSamples, kMaxWindows);
  const Shader vert(GL_VERTEX_SHADER, shader_with_prelude(shaders::shader_source("interior.vert"), shader_constants() + defines),
                    "interior.vert");
  const Shader frag(GL_FRAGMENT_SHADER,
                    shader_with_prelude(shaders::shader_source("interior.frag"),
                                        (sun_down ? std::string("#define VITRAIL_SUN_DOWN 1\n") : std::string()) +
                                            (lobe && !sun_down ? std::string("#define VITRAIL_LOBE 1\n") : std::string()) +
                                            (aovs ? std::string("#define VITRAIL_AOV 1\n") : std::string()) +
                                            (masonry ? masonry_defines() : std::string()) +
                                            shader_constants() + defines),
                    "interior.frag");
  return Program({std::cref(vert), std::cref(frag)});
}

std::vector<WindowData> window_data(std::span<const InteriorWindow> windows, const PaneAtlas& atlas,
                                    const std::vector<Xyz>* sky) {
  std::vector<WindowData> out(kMaxWindows);  // the uniform block's whole array
  for (std::size_t w = 0; w < windows.size(); ++w) {
    const InteriorWindow& win = windows[w];
    WindowData& d = out[w];
    put(d.center_came, win.center, win.half_came_m);
    put(d.n_lox, win.n, win.lo.x);
    put(d.u_loy, win.u, win.lo.y);
    put(d.v_hix, win.v, win.hi.x);
    const Xyz l = sky && w < sky->size() ? (*sky)[w] : Xyz{};
    put(d.sky_hiy, {l.x, l.y, l.z}, win.hi.y);
    d.atlas[0] = atlas.windows[w].offset;
    d.atlas[1] = atlas.windows[w].width;
    d.atlas[2] = atlas.windows[w].height;
    d.atlas[3] = 0;
  }
  return out;
}

template <class T>
void upload(Buffer& buffer, const std::vector<T>& values, GLenum usage = GL_STATIC_DRAW) {
  if (values.empty()) {
    const T zero{};
    buffer.set_data(&zero, sizeof(T), usage);  // an SSBO binding needs a non-empty store
  } else {
    buffer.set_data(values, usage);
  }
}

}  // namespace

InteriorPass::InteriorPass(const Scene& scene, const InteriorOptions& options, bool aovs)
    : scene_(scene),
      options_(options),
      aovs_(aovs),
      lobe_(scene.fidelity.lobe_spread &&
            std::ranges::any_of(pane_lobe_exponents(scene), [](double n) { return n > 0; })),
      windows_(interior_windows(scene)),
      geometry_(build_interior_geometry(scene, windows_, options.max_edge_m)),
      atlas_(build_pane_atlas(scene, windows_, options.atlas_cell_m)),
      program_(interior_program(false, aovs, scene.fidelity.masonry, lobe_)),
      sun_down_(interior_program(true, aovs, scene.fidelity.masonry, false)),
      sunmap_(Program::embedded({"sunmap.vert", "sunmap.frag"})),
      interior_map_(options.sun_map_size),
      building_map_(options.sun_map_size) {
  if (windows_.size() > static_cast<std::size_t>(kMaxWindows))
    throw InputError("the interior renderer takes at most " + std::to_string(kMaxWindows) + " windows (the scene has " +
                     std::to_string(windows_.size()) + ")");
  if (options.sun_samples < 1 || options.sun_samples > kMaxSunSamples)
    throw InputError("interior sun samples must be 1.." + std::to_string(kMaxSunSamples));
  if (options.pcf_taps != 1 && options.pcf_taps != 4 && options.pcf_taps != 8)
    throw InputError("interior shadow taps must be 1, 4 or 8");
  // The sky factors with blocking by piers, walls and tracery (fidelity sky_visibility; once per scene).
  if (scene.fidelity.sky_visibility) apply_window_visibility(InteriorReference(scene), geometry_);
  vertices_.set_data(geometry_.vertices);
  indices_.set_data(geometry_.indices);
  constexpr GLsizei stride = sizeof(InteriorVertex);
  vao_.attribute(0, vertices_, 3, GL_FLOAT, stride, offsetof(InteriorVertex, position));
  vao_.attribute(1, vertices_, 3, GL_FLOAT, stride, offsetof(InteriorVertex, normal));
  vao_.attribute(2, vertices_, 3, GL_FLOAT, stride, offsetof(InteriorVertex, reflectance));
  vao_.attribute_int(3, vertices_, 1, GL_INT, stride, offsetof(InteriorVertex, surface));
  vao_.element_buffer(indices_);
  if (scene.building && scene.building->triangle_count() > 0) {
    building_vertices_.set_data(scene.building->vertices);
    building_indices_.set_data(scene.building->triangles);
    building_vao_.attribute(0, building_vertices_, 3, GL_FLOAT, sizeof(glm::vec3), 0);
    building_vao_.element_buffer(building_indices_);
    building_index_count_ = scene.building->triangles.size();
  }
  upload(sky_factors_, geometry_.sky_factors);
  upload(windows_buffer_, window_data(windows_, atlas_, nullptr), GL_DYNAMIC_DRAW);
  upload(beams_, std::vector<glm::vec4>(scene.panes.size()), GL_DYNAMIC_DRAW);
  std::vector<glm::ivec2> ranges;
  for (const auto& r : atlas_.pane_vertices) ranges.emplace_back(r[0], r[1]);
  upload(pane_ranges_, ranges);
  upload(pane_vertices_, atlas_.vertices);
  upload(atlas_cells_, atlas_.cells);
  upload(atlas_candidates_, atlas_.candidates);
  if (lobe_) {
    const std::vector<double> n = pane_lobe_exponents(scene);
    for (std::size_t k = 0; k < scene.panes.size(); ++k) {
      const Pane& pane = scene.panes[k];
      pane_sigma2_.push_back(n[k] > 0 ? std::pow(lobe_sigma(n[k]), 2) : 0.0);
      // The came's strip along the border (half on each side: half_came_m inside this pane).
      double perimeter = 0;
      for (std::size_t i = 0; i < pane.polygon.size(); ++i)
        perimeter += glm::length(pane.polygon[(i + 1) % pane.polygon.size()] - pane.polygon[i]);
      const double area = std::abs(signed_area(pane.polygon));
      const double came = windows_[static_cast<std::size_t>(pane.window)].half_came_m;
      pane_open_.push_back(area > 0 ? std::clamp(1.0 - perimeter * came / area, 0.0, 1.0) : 0.0);
    }
    upload(beams_sharp_, std::vector<glm::vec4>(scene.panes.size()), GL_DYNAMIC_DRAW);
    upload(beams_lobe_, std::vector<glm::vec4>(scene.panes.size()), GL_DYNAMIC_DRAW);
    lobe_map_ = std::make_unique<DepthMap>(options.sun_map_size);
    int levels = 1;
    while ((options.beam_map_size >> levels) > 0) ++levels;
    lobe_beam_map_ = std::make_unique<ColorTarget>(options.beam_map_size, options.beam_map_size, levels);
    build_beam_geometry();
  }
  options_.haze.validate();
  if (options_.haze.on()) build_haze();
  check_gl("InteriorPass");
}

void InteriorPass::build_haze() {
  // The shafts' programs and the beam map: made once, the first time haze is on.
  if (options_.haze_steps < 1 || options_.haze_steps > 256) throw InputError("haze steps must be 1..256");
  if (options_.haze_factor < 1 || options_.haze_factor > 4) throw InputError("haze factor must be 1..4");
  haze_ = std::make_unique<Program>(Program::embedded({"haze.vert", "haze.frag"}));  // the march, into its own target
  hazeup_ = std::make_unique<Program>(Program::embedded({"haze.vert", "hazeup.frag"}));  // filtered onto the frame
  build_beam_geometry();
  beam_map_ = std::make_unique<ColorTarget>(options_.beam_map_size, options_.beam_map_size);
}

void InteriorPass::build_beam_geometry() {
  // The beam maps' program and every pane as world triangles with its window's normal and its index
  // (beammap.vert): made once, for the shafts or the textured glass.
  if (beammap_) return;
  beammap_ = std::make_unique<Program>(Program::embedded({"beammap.vert", "beammap.frag"}));
  struct PaneVertex {
    float position[3], normal[3];
    std::int32_t pane;
  };
  std::vector<PaneVertex> v;
  for (std::size_t k = 0; k < scene_.panes.size(); ++k) {
    const Pane& pane = scene_.panes[k];
    const InteriorWindow& w = windows_[static_cast<std::size_t>(pane.window)];
    for (std::uint32_t i : triangulate(pane.polygon)) {
      const glm::dvec3 p = w.to_world(pane.polygon[i]);
      v.push_back({{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)},
                   {static_cast<float>(w.n.x), static_cast<float>(w.n.y), static_cast<float>(w.n.z)},
                   static_cast<std::int32_t>(k)});
    }
  }
  pane_vertex_count_ = v.size();
  upload(pane_vertices_world_, v);
  pane_vao_.attribute(0, pane_vertices_world_, 3, GL_FLOAT, sizeof(PaneVertex), offsetof(PaneVertex, position));
  pane_vao_.attribute(1, pane_vertices_world_, 3, GL_FLOAT, sizeof(PaneVertex), offsetof(PaneVertex, normal));
  pane_vao_.attribute_int(2, pane_vertices_world_, 1, GL_INT, sizeof(PaneVertex), offsetof(PaneVertex, pane));
}

void InteriorPass::set_haze(const Haze& haze) {
  haze.validate();
  options_.haze = haze;
  if (haze.on() && !haze_) build_haze();
}

void InteriorPass::prepare(const InteriorLighting& light) {
  VITRAIL_CHECK_OP(light.beam.size(), ==, scene_.panes.size());
  std::vector<glm::vec4> beams(std::max<std::size_t>(1, light.beam.size()), glm::vec4(0.0f));
  for (std::size_t k = 0; k < light.beam.size(); ++k)
    beams[k] = glm::vec4(static_cast<float>(light.beam[k].x), static_cast<float>(light.beam[k].y),
                         static_cast<float>(light.beam[k].z), 0.0f);
  beams_.set_subdata(0, beams.data(), beams.size() * sizeof(glm::vec4));
  if (lobe_) {
    // The textured panes' beams leave the sharp path for the lobe beam map, less their cames' share;
    // the frame's lobe width is their beam-weighted RMS (Y), with the sun's disk added.
    std::vector<glm::vec4> sharp = beams, spread(beams.size(), glm::vec4(0.0f));
    double weight = 0, sigma2 = 0;
    for (std::size_t k = 0; k < light.beam.size(); ++k) {
      if (pane_sigma2_[k] <= 0) continue;
      spread[k] = beams[k] * static_cast<float>(pane_open_[k]);
      sharp[k] = glm::vec4(0.0f);
      weight += light.beam[k].y;
      sigma2 += light.beam[k].y * pane_sigma2_[k];
    }
    const double sun = spread_tan_radius(0) / 2;  // the sun's disk alone: per-axis RMS tan α / 2
    lobe_sigma_ = std::sqrt((weight > 0 ? sigma2 / weight : 0.0) + sun * sun);
    beams_sharp_.set_subdata(0, sharp.data(), sharp.size() * sizeof(glm::vec4));
    beams_lobe_.set_subdata(0, spread.data(), spread.size() * sizeof(glm::vec4));
  }
  const std::vector<WindowData> wd = window_data(windows_, atlas_, &light.window_sky);
  windows_buffer_.set_subdata(0, wd.data(), wd.size() * sizeof(WindowData));
  ambient_ = glm::vec3(static_cast<float>(light.interreflected.x), static_cast<float>(light.interreflected.y),
                       static_cast<float>(light.interreflected.z));
  sun_up_ = light.sun_up;
  if (!sun_up_) return;
  bool moved = false;
  if (light.sun != sun_ || sun_dirs_.empty()) {
    moved = true;
    sun_ = light.sun;
    sun_dirs_.clear();
    for (const glm::dvec3& d : sun_disk_directions(sun_, options_.sun_samples)) sun_dirs_.emplace_back(d);
    facing_.clear();
    for (std::size_t w = 0; w < windows_.size(); ++w)
      if (glm::dot(windows_[w].n, sun_) > 0) facing_.push_back(static_cast<GLint>(w));
    draw_sun_maps();
  }
  // The beams change with the hour even for the same sun; the same sun and beams keep the maps drawn.
  const bool same = !moved && beams == drawn_beams_;
  if (options_.haze.on() && !(same && haze_map_drawn_)) draw_beam_map(*beam_map_, beams_);
  haze_map_drawn_ = options_.haze.on();
  if (lobe_ && !same) {
    draw_beam_map(*lobe_beam_map_, beams_lobe_);
    lobe_beam_map_->generate_mipmaps();
  }
  drawn_beams_ = std::move(beams);
}

void InteriorPass::draw_beam_map(const ColorTarget& target, const Buffer& beams) {
  target.begin(true);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  beammap_->use();
  glUniformMatrix4fv(beammap_uniform::kSunViewProjection, 1, GL_FALSE, glm::value_ptr(sun_clip_));
  glUniform3f(beammap_uniform::kSun, static_cast<float>(sun_.x), static_cast<float>(sun_.y), static_cast<float>(sun_.z));
  glUniformMatrix4fv(beammap_uniform::kSunMatrix, 1, GL_FALSE, glm::value_ptr(sun_lookup_));
  glUniform1f(beammap_uniform::kTexelM, static_cast<float>(texel_m_));
  glUniform1f(beammap_uniform::kDepthM, static_cast<float>(depth_m_));
  glBindTextureUnit(1, building_map_.texture());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, beams.id());
  pane_vao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(pane_vertex_count_));
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void InteriorPass::draw_haze(const Framebuffer& frame, const glm::dmat4& view_projection, glm::dvec3 camera) {
  if (!options_.haze.on() || !sun_up_) return;
  if (!haze_target_ || haze_target_->texture() != frame.color_texture() || haze_target_->width() != frame.width() ||
      haze_target_->height() != frame.height())
    haze_target_ = std::make_unique<ColorTarget>(frame.color_texture(), frame.width(), frame.height());
  const int f = options_.haze_factor;
  const int low_w = (frame.width() + f - 1) / f, low_h = (frame.height() + f - 1) / f;
  // The march into its own target (rgb in-scattered radiance, alpha luminance), no blending: one ray
  // per f × f block; hazeup.frag then filters it onto the frame.
  if (!haze_low_ || haze_low_->width() != low_w || haze_low_->height() != low_h)
    haze_low_ = std::make_unique<ColorTarget>(low_w, low_h);
  haze_low_->begin(false);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  const glm::mat4 inverse(glm::inverse(view_projection));
  const Haze& h = options_.haze;
  // The uniforms haze.frag and hazeup.frag share (the same locations in both programs).
  const auto shared_uniforms = [&] {
    glUniformMatrix4fv(haze_uniform::kInverseViewProjection, 1, GL_FALSE, glm::value_ptr(inverse));
    glUniform3f(haze_uniform::kCamera, static_cast<float>(camera.x), static_cast<float>(camera.y), static_cast<float>(camera.z));
    glUniform3f(haze_uniform::kHaze, static_cast<float>(h.scattering_per_m), static_cast<float>(h.extinction_per_m()), static_cast<float>(h.g));
    glUniform2f(haze_uniform::kSize, static_cast<float>(frame.width()), static_cast<float>(frame.height()));
    glUniform1i(haze_uniform::kFactor, f);
  };
  haze_->use();
  shared_uniforms();
  glUniform3f(haze_uniform::kSun, static_cast<float>(sun_.x), static_cast<float>(sun_.y), static_cast<float>(sun_.z));
  glUniformMatrix4fv(haze_uniform::kSunMatrix, 1, GL_FALSE, glm::value_ptr(sun_lookup_));
  glUniform1f(haze_uniform::kTexelM, static_cast<float>(texel_m_));
  glUniform1f(haze_uniform::kDepthM, static_cast<float>(depth_m_));
  glUniform1i(haze_uniform::kSteps, options_.haze_steps);
  glBindTextureUnit(0, interior_map_.texture());
  glBindTextureUnit(2, frame.depth_texture());
  glBindTextureUnit(3, beam_map_->texture());
  empty_vao_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
  // Onto the frame at its resolution, depth-aware: frame · e^{−σ_t D} + in-scattered light.
  haze_target_->begin(false);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_SRC1_COLOR);
  hazeup_->use();
  shared_uniforms();
  glBindTextureUnit(2, frame.depth_texture());
  glBindTextureUnit(4, haze_low_->texture());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
  // Back to the default: a dual-source blend function left set makes Mesa refuse the next draw into the
  // renderer's several colour attachments (GL_INVALID_OPERATION), even with blending off (the GUI's next frame).
  glBlendFunc(GL_ONE, GL_ZERO);
  glEnable(GL_DEPTH_TEST);
}

void InteriorPass::draw_sun_maps() {
  // An orthographic view along −sun over the interior's bounds, deep enough toward the sun to hold
  // every part of the building in front of it.
  const glm::dvec3 f = -sun_;
  const glm::dvec3 world_up = std::abs(f.z) > 0.999 ? glm::dvec3(0, 1, 0) : glm::dvec3(0, 0, 1);
  const glm::dvec3 right = glm::normalize(glm::cross(f, world_up)), up = glm::cross(right, f);
  const glm::dvec3 lo = geometry_.lo, hi = geometry_.hi, centre = (lo + hi) / 2.0;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (int c = 0; c < 8; ++c) {
    const glm::dvec3 p{c & 1 ? hi.x : lo.x, c & 2 ? hi.y : lo.y, c & 4 ? hi.z : lo.z};
    const glm::dvec3 q = p - centre;
    x0 = std::min(x0, glm::dot(q, right));
    x1 = std::max(x1, glm::dot(q, right));
    y0 = std::min(y0, glm::dot(q, up));
    y1 = std::max(y1, glm::dot(q, up));
    z0 = std::min(z0, glm::dot(q, f));
    z1 = std::max(z1, glm::dot(q, f));
  }
  if (scene_.building)
    for (glm::vec3 v : scene_.building->vertices) z0 = std::min(z0, glm::dot(glm::dvec3(v) - centre, f));
  // Square texels: the longer side sets the scale.
  const double half = std::max(x1 - x0, y1 - y0) / 2 * 1.01 + 0.1;
  const double cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  z0 -= 1.0;
  z1 += 1.0;
  const glm::dmat4 view = glm::lookAt(centre, centre + f, up);
  const glm::dmat4 projection = glm::ortho(cx - half, cx + half, cy - half, cy + half, z0, z1);
  const glm::dmat4 clip = projection * view;
  const glm::dmat4 bias = glm::translate(glm::dmat4(1.0), glm::dvec3(0.5)) * glm::scale(glm::dmat4(1.0), glm::dvec3(0.5));
  sun_clip_ = glm::mat4(clip);
  sun_lookup_ = glm::mat4(bias * clip);
  texel_m_ = 2 * half / options_.sun_map_size;
  depth_m_ = z1 - z0;

  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);  // closed solids and thin stone alike, from either side
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  sunmap_.use();
  glUniformMatrix4fv(sunmap_uniform::kSunViewProjection, 1, GL_FALSE, glm::value_ptr(sun_clip_));
  interior_map_.begin();
  vao_.bind();
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(geometry_.indices.size()), GL_UNSIGNED_INT, nullptr);
  if (lobe_map_) {
    // The textured glass's visibility: only the faces turned to the sun (the interior's triangles wind
    // counter-clockwise about their normals). The wall a window sits in faces away from the sun, so
    // the glow spread past the pane's sharp image is not cut off by it; piers and the stone's lit
    // sides still cast their shadows (docs/interior.md "Textured glass").
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(GL_CCW);
    lobe_map_->begin();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(geometry_.indices.size()), GL_UNSIGNED_INT, nullptr);
    glDisable(GL_CULL_FACE);
  }
  building_map_.begin();
  if (building_index_count_ > 0) {
    building_vao_.bind();
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(building_index_count_), GL_UNSIGNED_INT, nullptr);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void InteriorPass::draw(const glm::mat4& view_projection) const {
  vao_.bind();
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glFrontFace(GL_CCW);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_POLYGON_OFFSET_FILL);
  // Depth first (position only), so the lighting below runs once per pixel, not once per layer.
  sunmap_.use();  // its one uniform is the clip transform: here the camera's
  glUniformMatrix4fv(sunmap_uniform::kSunViewProjection, 1, GL_FALSE, glm::value_ptr(view_projection));
  glColorMaski(0, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glColorMaski(1, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  glColorMaski(2, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  if (aovs_)
    for (GLuint b = 3; b < 6; ++b) glColorMaski(b, GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);  // the AOV attachments
  glDepthFunc(GL_LESS);
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(geometry_.indices.size()), GL_UNSIGNED_INT, nullptr);
  glColorMaski(0, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColorMaski(1, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glColorMaski(2, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  if (aovs_)
    for (GLuint b = 3; b < 6; ++b) glColorMaski(b, GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  const Program& program = sun_up_ ? program_ : sun_down_;
  program.use();
  glUniformMatrix4fv(interior_uniform::kViewProjection, 1, GL_FALSE, glm::value_ptr(view_projection));
  glUniform1i(interior_uniform::kFacingCount, static_cast<GLint>(facing_.size()));
  if (!facing_.empty()) glUniform1iv(interior_uniform::kFacing, static_cast<GLsizei>(facing_.size()), facing_.data());
  glUniform1i(interior_uniform::kWindowCount, static_cast<GLint>(windows_.size()));
  glUniform3f(interior_uniform::kSun, static_cast<float>(sun_.x), static_cast<float>(sun_.y), static_cast<float>(sun_.z));
  glUniform1i(interior_uniform::kSunSampleCount, sun_up_ ? static_cast<GLint>(sun_dirs_.size()) : 0);
  glUniform3fv(interior_uniform::kAmbient, 1, glm::value_ptr(ambient_));
  glUniformMatrix4fv(interior_uniform::kSunMatrix, 1, GL_FALSE, glm::value_ptr(sun_lookup_));
  glUniform1f(interior_uniform::kTexelM, static_cast<float>(texel_m_));
  glUniform1f(interior_uniform::kDepthM, static_cast<float>(depth_m_));
  glUniform1f(interior_uniform::kAtlasCellM, static_cast<float>(atlas_.cell_m));
  glUniform1i(interior_uniform::kPcfTaps, options_.pcf_taps);
  if (!sun_dirs_.empty())
    glUniform3fv(interior_uniform::kSunDirs, static_cast<GLsizei>(sun_dirs_.size()), glm::value_ptr(sun_dirs_.front()));
  glBindTextureUnit(0, interior_map_.texture());
  glBindTextureUnit(1, building_map_.texture());
  if (lobe_ && sun_up_) {
    glUniform1f(interior_uniform::kLobeSigma, static_cast<float>(lobe_sigma_));
    glUniform1f(interior_uniform::kBeamTexelM, static_cast<float>(texel_m_ * options_.sun_map_size / options_.beam_map_size));
    glBindTextureUnit(5, lobe_map_->texture());
    glBindTextureUnit(6, lobe_beam_map_->texture());
  }
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, windows_buffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, sky_factors_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, lobe_ ? beams_sharp_.id() : beams_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, pane_ranges_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 5, pane_vertices_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 6, atlas_cells_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 7, atlas_candidates_.id());
  glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(geometry_.indices.size()), GL_UNSIGNED_INT, nullptr);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

}  // namespace vitrail::gpu
