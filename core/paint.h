#pragma once
// Painted detail of a window (docs/model.md "Painted detail"): grisaille (trace lines and matting, a
// vitreous iron-oxide paint fired on the inner face) and silver stain (silver nanoparticles diffused into
// the glass), both as a per-window raster in the window's own (u, v) metres.
//
// The layer holds two values per texel in [0, 1]:
//   c  grisaille coverage: the paint's optical density is c · kTraceDensity (a trace line c ≈ 1, a matt
//      wash 0.1-0.4); transmittance 10^(−c D(λ)), D(λ) = kTraceDensity (1 + kGrisailleSlope (550 − λ)/100),
//   s  stain strength: transmittance τ_Ag(λ)^s, τ_Ag the internal transmittance of twice the bundled
//      silver-stain-yellow glass's stain layer (its flash: the Ag⁰ plasmon band at 410 nm).
// Both multiply the pane's glass transmission. Per pane and frame frame_lighting() reduces them to an
// effective optical depth per X, Y, Z channel (PaneShading::paint_tau, stain_tau, exact at c = 1 and
// s = 1); per pixel the light is scaled by exp(−c τ_g − s τ_s).
//
// Files (`[[window]] paint = "file.png"`): an 8- or 16-bit PNG stretched over the window's extent
// (PaintLayer::lo..hi: an svg window's placed viewBox, else the bounding box of its panes), seen from
// inside the building as an SVG design is: column 0 at u = hi.x (the viewer's left), row 0 at v = hi.y.
// The image is drawn as the paint looks on a light table: grey level y ∈ [0, 1] gives c = 1 − y; in a
// colour image the stain is the yellowness s = (min(R, G) − B)/max(R, G, ε) and c = 1 − max(R, G, B);
// alpha (if any) multiplies both (transparent: no paint). `paint = "file.svg"` is a drawing of the same
// paint rasterised to such texels (core/svg_paint.h).
//
// Sampling. A pyramid of levels (each half the size of the one above) is built in the neutral
// transmittance domain (a 2×2 block's coverage is −log10 of the mean of 10^(−c kTraceDensity) over it)
// so that a far view of a trace line darkens by the area it covers, not by its density; the stain is
// averaged. A pixel of footprint ω metres reads level λ = log2(ω · texels per metre), trilinear
// (bilinear within the two nearest levels, linear between them), clamped to [0, levels − 1].
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <glm/vec2.hpp>

#include "core/spectrum.h"

namespace vitrail {

/// Optical density of a full trace line (10^−3: 0.1 % transmitted, "near-opaque").
inline constexpr double kTraceDensity = 3.0;
/// Relative change of the grisaille's density per 100 nm toward the blue (the warm brown of fired
/// iron-oxide paint seen in transmission).
inline constexpr double kGrisailleSlope = 0.15;
/// A full-strength stain (s = 1) is this many times the stain layer of the bundled silver-stain-yellow glass
/// (30 µm assumed there): 60 µm, a heavy stain (reported penetration depths run from ~10 to over 100 µm).
inline constexpr double kStainDepthScale = 2.0;
/// The largest paint layer, texels (width × height).
inline constexpr std::int64_t kMaxPaintTexels = 16'000'000;

/// Grisaille transmittance at `nm` for coverage c: 10^(−c D(λ)).
double grisaille_transmittance(double nm, double coverage);
/// The silver stain's internal transmittance τ_Ag(λ) at full strength: the stain layer of the bundled
/// silver-stain-yellow glass, kStainDepthScale times as deep, exp(−α_flash(λ) d_flash kStainDepthScale).
double stain_transmittance(double nm);

struct PaintSample {
  double coverage = 0;  ///< c
  double stain = 0;     ///< s
};

struct PaintLayer {
  std::filesystem::path file;
  glm::dvec2 lo{0}, hi{0};  ///< the window-local (u, v) rectangle the image covers, metres
  /// Level k (0 the file's own resolution) is widths[k] × heights[k] texels starting at offsets[k] in
  /// `texels`, row 0 at v = hi.y (the image's top), column 0 at u = hi.x. A texel packs c (low 16 bits) and s (high 16 bits),
  /// each as round(65535 · value): the same bits the GPU reads (gpu/renderer.cpp).
  std::vector<int> widths, heights;
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> texels;
  double mean_coverage = 0, mean_stain = 0;  ///< over the file's texels (`vitrail inspect`)

  int levels() const { return static_cast<int>(widths.size()); }
  /// Texels per metre of level 0 along u and v.
  glm::dvec2 texels_per_metre() const;
  /// The paint at window-local uv seen through a pixel whose larger step spans `omega` metres; no paint
  /// outside [lo, hi].
  PaintSample sample(glm::dvec2 uv, double omega) const;
};

/// The paint that an opaque colour (encoded sRGB, 0..1 per channel) stands for, as the header's comment
/// says: c = 1 − max(R, G, B), s = (min(R, G) − B)/max(R, G, ε) clamped to [0, 1]; grey y gives c = 1 − y,
/// s = 0. Alpha, where there is one, multiplies both (the caller's).
PaintSample paint_of_colour(double r, double g, double b);

/// Builds the layer from per-texel c and s (row 0 the top) with its pyramid. Sizes ≥ 1.
PaintLayer make_paint_layer(int width, int height, const std::vector<double>& coverage,
                            const std::vector<double>& stain, glm::dvec2 lo, glm::dvec2 hi);
/// Reads a PNG as the header's comment says. Throws InputError prefixed with `where` (the scene file,
/// line and field) and the user's path when the file is missing, is not a PNG, or is too large.
PaintLayer load_paint_png(const std::filesystem::path& path, glm::dvec2 lo, glm::dvec2 hi, const std::string& where);

/// The checks of load_paint_png that need only the file's header: it exists, is at most 1 GiB, is a PNG,
/// and has at most kMaxPaintTexels pixels. Throws the same InputErrors.
void check_paint_png(const std::filesystem::path& path, const std::string& where);

/// A window's paint layer as the scene names it. The file is checked when the scene loads (a PNG's
/// header: check_paint_png; an SVG drawing is read whole, core/svg_paint.h); the image is decoded (or the
/// drawing rasterised), and its pyramid built, on the first call of layer() — so a command that draws no
/// glass (sun, occlusion, inspect, the per-pane series) never pays for it (about 0.13 s of CPU per
/// St. Vitus window). layer() is safe to call from several threads; a decoding error is an InputError
/// naming the scene's file, line and field, thrown by every call.
class PaintSource {
public:
  /// A PNG file (load_paint_png over lo..hi).
  PaintSource(std::filesystem::path file, glm::dvec2 lo, glm::dvec2 hi, std::string where);
  /// A layer that `make` builds on the first call of layer() (an SVG drawing's rasterisation);
  /// `summary` says what it is for `vitrail inspect`.
  PaintSource(std::filesystem::path file, std::function<PaintLayer()> make, std::string summary);
  /// A layer already in memory (built with make_paint_layer).
  explicit PaintSource(PaintLayer layer);
  const PaintLayer& layer() const;
  const std::filesystem::path& file() const { return file_; }
  /// What the layer is, without building it ("PNG image", or an SVG drawing's items and texels).
  const std::string& summary() const { return summary_; }

private:
  std::filesystem::path file_;
  std::string summary_;
  std::function<PaintLayer()> make_;
  mutable std::once_flag once_;
  mutable std::unique_ptr<const PaintLayer> layer_;
};

}  // namespace vitrail
