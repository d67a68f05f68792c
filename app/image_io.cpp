#include "app/image_io.h"

#include "core/render_cpu.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <system_error>

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStandardAttributes.h>
#include <ImfStringAttribute.h>
#include <half.h>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wpedantic"
#pragma GCC diagnostic ignored "-Wimplicit-fallthrough"
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STBI_WRITE_NO_STDIO_FAILURE_MESSAGES
#include <stb/stb_image_write.h>
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

#include "app/raster.h"
#include "core/error.h"
#include "core/exposure.h"
#include "core/false_color.h"
#include "core/spectrum.h"
#include "core/text.h"
#include "core/tone_map.h"

namespace vitrail::app {
namespace {

constexpr float kHalfMax = 65504.0f;
// Not a bare "Y": beside R, G, B a top-level Y channel makes OpenEXR's RgbaInputFile (and the viewers
// built on it) treat the file as luminance/chroma and show grey Y instead of the colour (measured with
// OpenEXR 3.1.5, docs/gpu.md). In a layer it is just another channel.
constexpr const char* kLuminanceChannel = "luminance.Y";
// The AOV layers (FrameImage::direct, sky, bounce), each R, G, B.
constexpr const char* kAovLayers[3] = {"direct", "sky", "bounce"};
const std::vector<float>& aov(const FrameImage& image, int layer) {
  return layer == 0 ? image.direct : layer == 1 ? image.sky : image.bounce;
}
std::vector<float>& aov(FrameImage& image, int layer) {
  return layer == 0 ? image.direct : layer == 1 ? image.sky : image.bounce;
}

std::size_t pixel_count(const FrameImage& image) {
  if (image.width < 1 || image.height < 1) {
    throw std::invalid_argument("FrameImage of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " pixels");
  }
  return static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
}

void require_size(const char* what, std::size_t have, std::size_t want) {
  if (have != want) {
    throw std::invalid_argument(std::string("FrameImage::") + what + " has " + std::to_string(have) +
                                " values, the size needs " + std::to_string(want));
  }
}

// "<path>.tmp-<pid>" beside the target, so the rename stays on one file system and is atomic.
std::filesystem::path temporary_name(const std::filesystem::path& path) {
  std::filesystem::path temp = path;
  temp += ".tmp-" + std::to_string(::getpid());
  return temp;
}

void move_into_place(const std::filesystem::path& temp, const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::filesystem::remove(temp, error);
    throw InputError("cannot write " + path.string() + ": " + error.message());
  }
}

std::vector<Imath::half> to_half(const float* values, std::size_t count, std::size_t stride, long& clamped) {
  std::vector<Imath::half> out(count);
  for (std::size_t i = 0; i < count; ++i) {
    float v = values[i * stride];
    if (v > kHalfMax) {
      v = kHalfMax;
      ++clamped;
    } else if (v < -kHalfMax) {
      v = -kHalfMax;
      ++clamped;
    }
    out[i] = Imath::half(v);
  }
  return out;
}

// stb_easy_font has glyphs for ASCII 32..126 only.
std::string printable(const std::string& label) {
  std::string out;
  for (std::size_t i = 0; i < label.size(); ++i) {
    const auto c = static_cast<unsigned char>(label[i]);
    if (c == '\n' || (c >= 32 && c < 127)) {
      out += static_cast<char>(c);
    } else if (c == 0xC2 && i + 1 < label.size() && static_cast<unsigned char>(label[i + 1]) == 0xB0) {
      out += "deg";  // U+00B0 DEGREE SIGN
      ++i;
    } else if (c >= 0xC0 || c < 0x80) {
      out += '?';  // a lead byte (or a control character); continuation bytes 0x80-0xBF are dropped
    }
  }
  return out;
}

// White text on a box darkened to a quarter, bottom left, glyph pixels scaled by an integer factor
// so the text stays legible at any resolution (about 1/90 of the image height per line).
void burn_label(std::vector<unsigned char>& pixels, int width, int height, const std::string& label) {
  std::string text = printable(label);
  if (text.empty()) return;
  const int scale = std::max(1, height / 270);
  const int pad = 2 * scale;
  const int margin = 4 * scale;
  const int text_w = stb_easy_font_width(text.data()) * scale;
  const int text_h = stb_easy_font_height(text.data()) * scale;
  const int box_x0 = margin;
  const int box_y1 = height - margin;
  const int box_x1 = box_x0 + text_w + 2 * pad;
  const int box_y0 = box_y1 - text_h - 2 * pad;
  auto at = [&](int x, int y) {
    return pixels.begin() + (static_cast<std::ptrdiff_t>(y) * width + x) * 3;
  };
  for (int y = std::max(0, box_y0); y < std::min(height, box_y1); ++y) {
    for (int x = std::max(0, box_x0); x < std::min(width, box_x1); ++x) {
      auto p = at(x, y);
      for (int c = 0; c < 3; ++c) p[c] = static_cast<unsigned char>(p[c] / 4);
    }
  }
  // 4 vertices (x, y, z floats + 4 colour bytes) per quad; ~270 bytes per character (stb_easy_font.h).
  std::vector<char> quads(text.size() * 300 + 1024);
  const int count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(), static_cast<int>(quads.size()));
  struct Vertex {
    float x, y, z;
    unsigned char rgba[4];
  };
  const auto* vertices = reinterpret_cast<const Vertex*>(quads.data());
  const int origin_x = box_x0 + pad;
  const int origin_y = box_y0 + pad;
  for (int q = 0; q < count; ++q) {
    const Vertex* v = vertices + 4 * q;
    const float x0 = std::min({v[0].x, v[1].x, v[2].x, v[3].x});
    const float x1 = std::max({v[0].x, v[1].x, v[2].x, v[3].x});
    const float y0 = std::min({v[0].y, v[1].y, v[2].y, v[3].y});
    const float y1 = std::max({v[0].y, v[1].y, v[2].y, v[3].y});
    const int px0 = std::max(0, origin_x + static_cast<int>(std::lround(x0 * static_cast<float>(scale))));
    const int px1 = std::min(width, origin_x + static_cast<int>(std::lround(x1 * static_cast<float>(scale))));
    const int py0 = std::max(0, origin_y + static_cast<int>(std::lround(y0 * static_cast<float>(scale))));
    const int py1 = std::min(height, origin_y + static_cast<int>(std::lround(y1 * static_cast<float>(scale))));
    for (int y = py0; y < py1; ++y) {
      for (int x = px0; x < px1; ++x) std::fill(at(x, y), at(x, y) + 3, static_cast<unsigned char>(255));
    }
  }
}

// The false-colour legend down the right edge: a column of swatches, the top band first, on a dark
// panel, labelled at every decade ("1e+03 cd/m2" style, std::snprintf %g), with the scale's unit on top.
void burn_false_color_legend(std::vector<unsigned char>& pixels, int width, int height, const FalseColorScale& s) {
  raster::Canvas canvas(width, height);
  canvas.pixels = std::move(pixels);
  const int scale = std::max(1, height / 360);
  const int line = 9 * scale;
  const int bands = s.bands();
  const int top = line * 2, bottom = height - line * 3;
  const int swatch_h = std::max(1, (bottom - top) / std::max(1, bands));
  const int swatch_w = 3 * line / 2;
  const int label_w = raster::text_width("1e+04", scale);
  const int panel_w = swatch_w + label_w + 4 * scale * 3;
  const int x0 = width - panel_w;
  canvas.fill(x0, 0, width, std::min(height, top + swatch_h * bands + line), {16, 16, 16});
  raster::draw_text(canvas, x0 + 2 * scale, scale * 3, "cd/m2", scale, {255, 255, 255});
  for (int b = bands - 1, row = 0; b >= 0; --b, ++row) {
    const auto c = false_color_band_rgb8(b, s);
    const int y = top + row * swatch_h;
    canvas.fill(x0 + 2 * scale, y, x0 + 2 * scale + swatch_w, y + swatch_h, {c[0], c[1], c[2]});
    if (b % s.bands_per_decade == 0) {
      char text[32];
      std::snprintf(text, sizeof text, "%.0e", s.band_floor(b));
      raster::draw_text(canvas, x0 + 4 * scale + swatch_w, y + swatch_h - line, text, scale, {255, 255, 255});
    }
  }
  pixels = std::move(canvas.pixels);
}

struct PngSink {
  std::FILE* file;
  bool ok;
  int error = 0;  ///< errno of the first failed write (ENOSPC on a full disk)
};

void write_png_bytes(void* context, void* data, int size) {
  auto* sink = static_cast<PngSink*>(context);
  const auto bytes = static_cast<std::size_t>(size);
  if (sink->ok && std::fwrite(data, 1, bytes, sink->file) != bytes) {
    sink->ok = false;
    sink->error = errno;
  }
}

}  // namespace

void write_exr(const std::filesystem::path& path, const FrameImage& image, bool half_float) {
  const std::size_t n = pixel_count(image);
  require_size("rgb", image.rgb.size(), 3 * n);
  require_size("luminance", image.luminance.size(), n);
  require_size("sunlit", image.sunlit.size(), n);
  require_size("pane", image.pane.size(), n);

  std::vector<std::uint32_t> pane(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (image.pane[i] < -1) throw std::invalid_argument("pane id " + std::to_string(image.pane[i]) + " < -1");
    pane[i] = static_cast<std::uint32_t>(image.pane[i] + 1);
  }

  Imf::Header header(image.width, image.height);
  header.compression() = Imf::ZIP_COMPRESSION;
  const Imf::PixelType colour_type = half_float ? Imf::HALF : Imf::FLOAT;
  for (const char* name : {"R", "G", "B", kLuminanceChannel}) header.channels().insert(name, Imf::Channel(colour_type));
  header.channels().insert("pane", Imf::Channel(Imf::UINT));
  header.channels().insert("sunlit", Imf::Channel(Imf::FLOAT));
  std::vector<std::uint32_t> kind;
  if (!image.surface.empty()) {
    require_size("surface", image.surface.size(), n);
    kind.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const int v = image.surface[i];
      if (v < -4) throw std::invalid_argument("surface " + std::to_string(v) + " < -4");
      kind[i] = v >= 0 ? 1u : v == -1 ? 0u : static_cast<std::uint32_t>(-v);  // -2 came, -3 stone, -4 floor
    }
    header.channels().insert("surface", Imf::Channel(Imf::UINT));
  }
  const bool aovs = !image.direct.empty() || !image.sky.empty() || !image.bounce.empty();
  if (aovs) {
    for (int l = 0; l < 3; ++l) {
      require_size(kAovLayers[l], aov(image, l).size(), 3 * n);
      for (const char* c : {".R", ".G", ".B"}) header.channels().insert(std::string(kAovLayers[l]) + c, Imf::Channel(colour_type));
    }
  }
  Imf::addChromaticities(header, Imf::Chromaticities());  // default: Rec. 709 primaries, D65 white
  Imf::addWhiteLuminance(header, 1.0f);
  header.insert("vitrail:units", Imf::StringAttribute(
      "R,G,B linear sRGB (Rec.709/D65) scaled so 0.2126R+0.7152G+0.0722B = luminance in cd/m2; "
      "luminance.Y luminance cd/m2; pane = pane id + 1 (0 = no pane); sunlit = sunlit fraction of the sun's disk 0..1 (on stone and floor: "
      "the share of the sun reaching the point); surface = 0 nothing, 1 pane, 2 came, 3 stone, 4 floor" +
      std::string(aovs ? "; direct, sky, bounce (R,G,B as R,G,B): the light from the sun's beam, from the sky and ground "
                         "through the glass, and off the room (interreflected; on glass the lead's reflection), "
                         "direct+sky+bounce = R,G,B" : "")));

  std::vector<Imath::half> halves[4];
  std::vector<Imath::half> aov_halves[3][3];
  long clamped = 0;
  if (half_float) {
    for (int c = 0; c < 3; ++c) halves[c] = to_half(image.rgb.data() + c, n, 3, clamped);
    halves[3] = to_half(image.luminance.data(), n, 1, clamped);
    if (aovs)
      for (int l = 0; l < 3; ++l)
        for (int c = 0; c < 3; ++c) aov_halves[l][c] = to_half(aov(image, l).data() + c, n, 3, clamped);
    header.insert("vitrail:half_clamped", Imf::StringAttribute(std::to_string(clamped)));
  }
  for (const auto& [key, value] : image.metadata) {
    if (header.find(key) != header.end()) {
      throw std::invalid_argument("metadata key '" + key + "' collides with an attribute write_exr sets");
    }
    header.insert(key, Imf::StringAttribute(value));
  }

  const auto w = static_cast<std::size_t>(image.width);
  Imf::FrameBuffer frame;
  const char* names[4] = {"R", "G", "B", kLuminanceChannel};
  for (int c = 0; c < 4; ++c) {
    if (half_float) {
      frame.insert(names[c], Imf::Slice(Imf::HALF, reinterpret_cast<char*>(halves[c].data()), sizeof(Imath::half),
                                        sizeof(Imath::half) * w));
    } else if (c < 3) {
      // const_cast: OpenEXR's Slice takes char* for reading and writing alike; OutputFile only reads.
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.rgb.data() + c)),
                                        3 * sizeof(float), 3 * sizeof(float) * w));
    } else {
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.luminance.data())),
                                        sizeof(float), sizeof(float) * w));
    }
  }
  frame.insert("pane", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(pane.data()), sizeof(std::uint32_t),
                                  sizeof(std::uint32_t) * w));
  frame.insert("sunlit", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(image.sunlit.data())),
                                    sizeof(float), sizeof(float) * w));
  if (aovs) {
    const char* rgb[3] = {".R", ".G", ".B"};
    for (int l = 0; l < 3; ++l) {
      for (int c = 0; c < 3; ++c) {
        const std::string name = std::string(kAovLayers[l]) + rgb[c];
        if (half_float) {
          frame.insert(name, Imf::Slice(Imf::HALF, reinterpret_cast<char*>(aov_halves[l][c].data()), sizeof(Imath::half),
                                        sizeof(Imath::half) * w));
        } else {
          frame.insert(name, Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(const_cast<float*>(aov(image, l).data() + c)),
                                        3 * sizeof(float), 3 * sizeof(float) * w));
        }
      }
    }
  }
  if (!kind.empty())
    frame.insert("surface", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(kind.data()), sizeof(std::uint32_t),
                                       sizeof(std::uint32_t) * w));

  const std::filesystem::path temp = temporary_name(path);
  try {
    Imf::OutputFile file(temp.c_str(), header);  // closed (and flushed) at the end of this scope
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError("cannot write " + path.string() + ": " + e.what());
  }
  move_into_place(temp, path);
}

FrameImage read_exr(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imf::Header& header = file.header();
    const Imath::Box2i window = header.dataWindow();
    FrameImage image;
    image.width = window.max.x - window.min.x + 1;
    image.height = window.max.y - window.min.y + 1;
    const std::size_t n = pixel_count(image);
    const auto w = static_cast<std::size_t>(image.width);
    const Imf::ChannelList& channels = header.channels();
    for (const char* name : {"R", "G", "B"}) {
      if (channels.findChannel(name) == nullptr) throw InputError(path.string() + ": no channel " + name);
    }

    Imf::FrameBuffer frame;
    image.rgb.resize(3 * n);
    const char* rgb_names[3] = {"R", "G", "B"};
    for (int c = 0; c < 3; ++c) {
      frame.insert(rgb_names[c], Imf::Slice::Make(Imf::FLOAT, image.rgb.data() + c, window, 3 * sizeof(float),
                                                  3 * sizeof(float) * w));
    }
    if (channels.findChannel(kLuminanceChannel) != nullptr) {
      image.luminance.resize(n);
      frame.insert(kLuminanceChannel, Imf::Slice::Make(Imf::FLOAT, image.luminance.data(), window, sizeof(float), sizeof(float) * w));
    }
    std::vector<std::uint32_t> pane;
    if (channels.findChannel("pane") != nullptr) {
      pane.resize(n);
      frame.insert("pane", Imf::Slice::Make(Imf::UINT, pane.data(), window, sizeof(std::uint32_t),
                                            sizeof(std::uint32_t) * w));
    }
    if (channels.findChannel("sunlit") != nullptr) {
      image.sunlit.resize(n);
      frame.insert("sunlit", Imf::Slice::Make(Imf::FLOAT, image.sunlit.data(), window, sizeof(float), sizeof(float) * w));
    }
    std::vector<std::uint32_t> kind;
    if (channels.findChannel("surface") != nullptr) {
      kind.resize(n);
      frame.insert("surface", Imf::Slice::Make(Imf::UINT, kind.data(), window, sizeof(std::uint32_t),
                                               sizeof(std::uint32_t) * w));
    }
    for (int l = 0; l < 3; ++l) {
      const std::string layer = kAovLayers[l];
      if (channels.findChannel(layer + ".R") == nullptr) continue;
      std::vector<float>& values = aov(image, l);
      values.resize(3 * n);
      const char* rgb[3] = {".R", ".G", ".B"};
      for (int c = 0; c < 3; ++c)  // a missing .G or .B reads as OpenEXR's fill value, 0
        frame.insert(layer + rgb[c], Imf::Slice::Make(Imf::FLOAT, values.data() + c, window, 3 * sizeof(float),
                                                      3 * sizeof(float) * w));
    }
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);

    image.pane.reserve(pane.size());
    for (std::uint32_t id : pane) image.pane.push_back(static_cast<int>(id) - 1);
    // surface: a pane (kind 1) is its pane id again (−1 when the file has no pane channel); 0 and
    // kinds past 4 (not written here) are nothing.
    image.surface.reserve(kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i)
      image.surface.push_back(kind[i] == 1 ? (pane.empty() ? -1 : image.pane[i])
                                           : kind[i] >= 2 && kind[i] <= 4 ? -static_cast<int>(kind[i]) : -1);
    for (auto it = header.begin(); it != header.end(); ++it) {
      if (std::string(it.attribute().typeName()) == "string") {
        image.metadata[it.name()] = static_cast<const Imf::StringAttribute&>(it.attribute()).value();
      }
    }
    return image;
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError("cannot read " + path.string() + ": " + e.what());
  }
}

FrameImage frame_image(const RenderedFrame& f) {
  FrameImage img;
  img.width = f.width;
  img.height = f.height;
  img.rgb.resize(f.rgb.size());
  for (std::size_t i = 0; i < f.rgb.size(); ++i) img.rgb[i] = static_cast<float>(kMaxLuminousEfficacy) * f.rgb[i];
  img.luminance = f.luminance;
  img.sunlit = f.sunlit;
  img.pane.resize(f.surface.size());
  for (std::size_t i = 0; i < f.surface.size(); ++i) img.pane[i] = f.surface[i] >= 0 ? f.surface[i] : -1;
  img.surface.assign(f.surface.begin(), f.surface.end());
  const auto scaled = [](const std::vector<float>& v) {
    std::vector<float> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<float>(kMaxLuminousEfficacy) * v[i];
    return out;
  };
  img.direct = scaled(f.direct);
  img.sky = scaled(f.sky);
  img.bounce = scaled(f.bounce);
  return img;
}

std::optional<double> image_key(const FrameImage& image) {
  const std::size_t n = pixel_count(image);
  require_size("luminance", image.luminance.size(), n);
  if (!image.surface.empty()) {
    require_size("surface", image.surface.size(), n);
    return frame_key(image.luminance, image.surface);
  }
  require_size("pane", image.pane.size(), n);
  return frame_key(image.luminance, image.pane);
}

std::string black_frame_reason(const FrameImage& image, bool daylight, double ev100) {
  if (!daylight) return "the sun is down and there is no sky light";
  const bool pane = std::any_of(image.pane.begin(), image.pane.end(), [](int p) { return p >= 0; });
  if (!pane) return "no pane is in view";
  return "the light in view is below the exposure (EV100 " + fixed(ev100, 2) + ")";
}

bool write_png(const std::filesystem::path& path, const FrameImage& image, double ev100, const std::string& label,
               const FalseColorScale* false_color) {
  const std::size_t n = pixel_count(image);
  require_size("rgb", image.rgb.size(), 3 * n);
  if (!std::isfinite(ev100)) throw InputError("exposure EV100 " + std::to_string(ev100) + " is not finite");
  const double l_max = saturation_luminance(ev100);
  std::vector<unsigned char> pixels(3 * n);
  const bool adapted = !image.adaptation.identity();  // the identity would turn an infinite channel into NaN
  if (false_color) require_size("luminance", image.luminance.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    const float* c = image.rgb.data() + 3 * i;
    const Rgb linear{c[0], c[1], c[2]};
    const auto px = false_color ? false_color_rgb8(image.luminance[i], *false_color)
                                : display_rgb8(adapted ? image.adaptation.apply(linear) : linear, l_max);
    std::copy(px.begin(), px.end(), pixels.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  const bool black = std::all_of(pixels.begin(), pixels.end(), [](unsigned char v) { return v == 0; });
  if (false_color) burn_false_color_legend(pixels, image.width, image.height, *false_color);
  burn_label(pixels, image.width, image.height, label);
  write_png_rgb8(path, image.width, image.height, pixels);
  return black;
}

void write_png_rgb8(const std::filesystem::path& path, int width, int height, const std::vector<unsigned char>& rgb) {
  if (width < 1 || height < 1) throw std::invalid_argument("write_png_rgb8: empty image");
  require_size("rgb", rgb.size(), 3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const std::filesystem::path temp = temporary_name(path);
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) throw InputError("cannot write " + path.string() + ": " + std::strerror(errno));
  PngSink sink{file, true};
  const int encoded = stbi_write_png_to_func(write_png_bytes, &sink, width, height, 3, rgb.data(), width * 3);
  const bool written = sink.ok;
  const bool closed = std::fclose(file) == 0;
  const int error = !written ? sink.error : errno;  // the disk's reason: "No space left on device"
  if (encoded == 0 || !written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError("cannot write " + path.string() + ": " + (encoded == 0 && written ? "PNG encoding failed" : std::strerror(error)));
  }
  move_into_place(temp, path);
}

void check_image_size(long long width, long long height) {
  const std::string size = "--width/--height " + std::to_string(width) + " x " + std::to_string(height);
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide)
    throw InputError(size + ": each must be 1.." + std::to_string(kMaxImageSide) + " pixels");
  if (width * height > kMaxImagePixels)
    throw InputError(size + ": " + std::to_string(width * height) + " pixels is over the limit of " + std::to_string(kMaxImagePixels) +
                     " (7680 x 4320)");
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  const std::filesystem::path temp = temporary_name(path);
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) throw InputError("cannot write " + path.string() + ": " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  int error = written ? 0 : errno;
  const bool closed = std::fclose(file) == 0;
  if (written && !closed) error = errno;  // buffered bytes meet the full disk at the close
  if (!written || !closed) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    throw InputError("cannot write " + path.string() + ": " + std::strerror(error));
  }
  move_into_place(temp, path);
}

}  // namespace vitrail::app
