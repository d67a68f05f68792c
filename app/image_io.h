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

namespace vitrail {
struct RenderedFrame;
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
  /// Written as EXR string attributes under these names ("vitrail:utc" …, docs/gpu.md).
  std::map<std::string, std::string> metadata;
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
/// plus the standard attributes chromaticities (Rec. 709/D65) and whiteLuminance = 1 (cd/m² of RGB 1),
/// "vitrail:units", and one string attribute per metadata entry. HALF tops out at 65504: larger
/// values (the sun's disk seen through clear glass is ~1e9 cd/m²) are clamped to it and counted in
/// "vitrail:half_clamped". Throws InputError when the file cannot be written, std::invalid_argument
/// when the image's vectors do not match its size.
void write_exr(const std::filesystem::path& path, const FrameImage& image, bool half_float);

/// Reads a file written by write_exr (or any scan-line/tiled EXR with R, G, B): luminance.Y, pane and
/// sunlit are read when present and left empty otherwise; every string attribute lands in metadata.
/// Throws InputError when the file cannot be read.
FrameImage read_exr(const std::filesystem::path& path);

/// The key (cd/m²) of the image's pane pixels, core/exposure.h frame_key(); nullopt without lit glass.
/// What `--exposure auto` meters for one frame.
std::optional<double> image_key(const FrameImage& image);

/// 8-bit RGB PNG of the rgb channels through core/tone_map.h's display transform (display_rgb8) at
/// `ev100` (saturation luminance 1.2 · 2^EV100 cd/m², core/exposure.h), with `label` (may be
/// empty; '\n' breaks lines; "°" prints as "deg", other non-ASCII as '?') burnt in bottom left as
/// white text on a dark box, scaled with the image height. Throws InputError when the file cannot be
/// written or ev100 is not finite, std::invalid_argument when rgb does not match the size.
void write_png(const std::filesystem::path& path, const FrameImage& image, double ev100, const std::string& label);

/// 8-bit RGB pixels (rows top to bottom) as a PNG, by the same rule (the GUI's screenshots).
void write_png_rgb8(const std::filesystem::path& path, int width, int height, const std::vector<unsigned char>& rgb);

/// Writes `bytes` to `path` through "<path>.tmp-<pid>" and a rename, the rule above, for outputs made
/// elsewhere (the time-lapse charts). Throws InputError when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

}  // namespace vitrail::app
