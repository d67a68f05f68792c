#pragma once
// Frame outputs: OpenEXR (linear, physical units, AOVs, metadata) and PNG (tone-mapped sRGB, label).
// Both are written to "<path>.tmp-<pid>" and renamed, so a reader never sees half a file and a failed
// write leaves nothing under the final name. No physics here: pixels arrive ready (docs/gpu.md).
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/chromatic_adaptation.h"

namespace vitrail {
struct RenderedFrame;
struct FalseColorScale;
}

namespace vitrail::app {

/// One rendered frame, rows top to bottom, pixel (x, y) at index y·width + x (times 3 for rgb).
struct FrameImage {
  int width = 0;
  int height = 0;
  /// Linear sRGB (Rec. 709 primaries, D65 white), scene-referred, scaled so that
  /// 0.2126 R + 0.7152 G + 0.0722 B is the luminance in cd/m²: RGB (1, 1, 1) is 1 cd/m² of D65 white.
  std::vector<float> rgb;
  std::vector<float> luminance;  ///< cd/m², one per pixel
  std::vector<float> sunlit;     ///< fraction of the sun's disk seen through the pane, [0, 1]
  std::vector<int> pane;         ///< pane id, -1 = no pane
  /// What each pixel shows, as RenderedFrame::surface: a pane id ≥ 0, -1 nothing, -2 came, -3 stone,
  /// -4 floor (the EXR's "surface" channel: 0 nothing, 1 pane, 2 came, 3 stone, 4 floor). May be empty.
  std::vector<int> surface;
  /// The AOVs of the light (3 per pixel, the units of rgb; all three empty unless the frame was rendered
  /// with them, Renderer/render_cpu `aovs`): what reached the pixel's surface straight from the sun
  /// (direct), from the sky and ground through the glass (sky), and after a bounce off the room
  /// (bounce). direct + sky + bounce = rgb to float rounding on every pixel (without haze);
  /// docs/rendering.md "AOVs" says what each is on glass, lead, stone and floor.
  std::vector<float> direct, sky, bounce;
  /// Written as EXR string attributes under these names ("vitrail:utc" …, docs/gpu.md).
  std::map<std::string, std::string> metadata;
  /// The eye's chromatic adaptation that write_png applies before the tone curve
  /// (core/chromatic_adaptation.h); the identity unless the caller sets it. Not part of the EXR.
  Adaptation adaptation;
};

/// A renderer's frame (core/render_cpu.h: radiance in W m⁻² sr⁻¹, 683 × Y = cd/m²) as an image on
/// this file's photometric scale (RGB × 683 lm/W), pane ids ≥ 0 kept and cames/enclosure as −1.
FrameImage frame_image(const RenderedFrame& frame);

/// OpenEXR scan-line file, ZIP compression, channels:
///   R, G, B    linear sRGB as above          HALF if half_float, else FLOAT
///   luminance.Y  luminance, cd/m²            HALF if half_float, else FLOAT
///              (layer "luminance": a bare Y beside R, G, B turns viewers grey, docs/gpu.md)
///   pane       pane id + 1 (0 = no pane)     UINT
///   sunlit     sunlit fraction               FLOAT
///   surface    what the pixel shows (0 nothing, 1 pane, 2 came, 3 stone, 4 floor)  UINT, when present
///   direct.R/G/B, sky.R/G/B, bounce.R/G/B  the AOVs, units of R, G, B   as R, G, B; when present
/// plus the standard attributes chromaticities (Rec. 709/D65) and whiteLuminance = 1 (cd/m² of RGB 1),
/// "vitrail:units", and one string attribute per metadata entry. HALF tops out at 65504: larger
/// values (the sun's disk seen through clear glass is ~1e9 cd/m²) are clamped to it and counted in
/// "vitrail:half_clamped". Throws InputError when the file cannot be written, std::invalid_argument
/// when the image's vectors do not match its size.
void write_exr(const std::filesystem::path& path, const FrameImage& image, bool half_float);

/// Reads a file written by write_exr (or any scan-line/tiled EXR with R, G, B): luminance.Y, pane,
/// sunlit, surface and the direct/sky/bounce layers are read when present and left empty otherwise; every string attribute lands in metadata.
/// Throws InputError when the file cannot be read.
FrameImage read_exr(const std::filesystem::path& path);

/// The key (cd/m²) of the image's pane pixels, core/exposure.h frame_key(); nullopt without lit glass.
/// What `--exposure auto` meters for one frame.
std::optional<double> image_key(const FrameImage& image);

/// 8-bit RGB PNG of the rgb channels through the image's chromatic adaptation (if not the identity)
/// and core/tone_map.h's display transform (display_rgb8) at `ev100` (saturation luminance 1.2 · 2^EV100 cd/m², core/exposure.h), with `label` (may be
/// empty; '\n' breaks lines; "°" prints as "deg", other non-ASCII as '?') burnt in bottom left as
/// white text on a dark box, scaled with the image height. Throws InputError when the file cannot be
/// written or ev100 is not finite, std::invalid_argument when rgb does not match the size.
///
/// With `false_color`, the pixels are instead the bands of core/false_color.h over the luminance
/// channel (which must match the size), and a legend is drawn down the right edge: one swatch per
/// band, labelled at each decade in cd/m², white above the scale and black below it.
/// Returns whether the picture (before the label and legend) is entirely black.
bool write_png(const std::filesystem::path& path, const FrameImage& image, double ev100, const std::string& label,
               const FalseColorScale* false_color = nullptr);

/// Why a frame came out entirely black, for a one-line warning: "the sun is down and there is no sky
/// light" when the frame had neither beam nor sky, else "no pane is in view" when no pixel shows glass,
/// else "the light in view is below the exposure (EV100 x)".
std::string black_frame_reason(const FrameImage& image, bool daylight, double ev100);

/// 8-bit RGB pixels (rows top to bottom) as a PNG, by the same rule (the GUI's screenshots).
void write_png_rgb8(const std::filesystem::path& path, int width, int height, const std::vector<unsigned char>& rgb);

/// The largest frame vitrail renders: 8192 pixels a side and 7680 × 4320 (8K UHD, 33 177 600) pixels in
/// all; a frame of that size holds about 1 GB in the float buffers and their copies.
constexpr int kMaxImageSide = 8192;
constexpr long long kMaxImagePixels = 7680LL * 4320LL;
/// InputError "--width/--height W x H: …" naming the limit when a frame size is outside it.
void check_image_size(long long width, long long height);

/// Writes `bytes` to `path` through "<path>.tmp-<pid>" and a rename, the rule above, for outputs made
/// elsewhere (the time-lapse charts). Throws InputError when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace vitrail::app
