#include "app/raster.h"

#include <algorithm>
#include <array>
#include <cmath>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_easy_font.h>
#pragma GCC diagnostic pop

namespace vitrail::app::raster {


// matplotlib's viridis (_viridis_data, CC0, van der Walt & Smith 2015) at entries 0, 16, …, 240, 255,
// interpolated linearly: under 2/255 off the full 256-entry table at the entries checked (8, 232).
Rgb viridis(double t) {
  static constexpr std::array<std::array<double, 4>, 17> kTable = {{
      {0, 68, 1, 84},      {16, 72, 24, 106},   {32, 71, 45, 123},   {48, 66, 64, 134},   {64, 59, 82, 139},
      {80, 51, 99, 141},   {96, 44, 114, 142},  {112, 38, 130, 142}, {128, 33, 145, 140}, {144, 31, 160, 136},
      {160, 40, 174, 128}, {176, 63, 188, 115}, {192, 94, 201, 98},  {208, 132, 212, 75}, {224, 173, 220, 48},
      {240, 216, 226, 25}, {255, 253, 231, 37},
  }};
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0) * 255.0;
  std::size_t i = 0;
  while (i + 2 < kTable.size() && kTable[i + 1][0] <= x) ++i;
  const double f = (x - kTable[i][0]) / (kTable[i + 1][0] - kTable[i][0]);
  auto channel = [&](int k) {
    return static_cast<unsigned char>(std::lround(kTable[i][k] + f * (kTable[i + 1][k] - kTable[i][k])));
  };
  return {channel(1), channel(2), channel(3)};
}

Canvas::Canvas(int w, int h) : width(w), height(h), pixels(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 255) {}

void Canvas::fill(int x0, int y0, int x1, int y1, Rgb c) {
  for (int y = std::max(0, y0); y < std::min(height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(width, x1); ++x) {
      unsigned char* p = &pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3];
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
  }
}

void Canvas::line(double x0, double y0, double x1, double y1, Rgb c, int w) {
  const double steps = std::ceil(std::max(std::abs(x1 - x0), std::abs(y1 - y0))) + 1;
  if (!std::isfinite(steps) || steps > 1e6) return;
  for (int k = 0; k <= static_cast<int>(steps); ++k) {
    const double t = k / steps;
    const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * t)) - w / 2;
    const int y = static_cast<int>(std::lround(y0 + (y1 - y0) * t)) - w / 2;
    fill(x, y, x + w, y + w, c);
  }
}

// stb_easy_font has ASCII 32..126 only: "°" becomes "deg", "²" "2", other non-ASCII '?'.
std::string ascii(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto ch = static_cast<unsigned char>(text[i]);
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    if (ch >= 32 && ch < 127) {
      out += static_cast<char>(ch);
    } else if (ch == 0xC2 && (next == 0xB0 || next == 0xB2)) {
      out += next == 0xB0 ? "deg" : "2";
      ++i;
    } else if (ch >= 0xC0 || ch < 0x80) {
      out += '?';  // a lead byte or a control character; continuation bytes are dropped
    }
  }
  return out;
}

int text_width(const std::string& text, int scale) {
  std::string t = ascii(text);
  return stb_easy_font_width(t.data()) * scale;
}

// Text with its top left at (x, y), glyph pixels scaled by an integer factor. anchor: 0 left, 1 centre, 2 right.
void draw_text(Canvas& canvas, int x, int y, const std::string& label, int scale, Rgb colour, int anchor) {
  std::string text = ascii(label);
  if (text.empty()) return;
  x -= anchor * text_width(label, scale) / 2;
  std::vector<char> quads(text.size() * 300 + 1024);  // ~270 bytes per character (stb_easy_font.h)
  const int count = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, quads.data(), static_cast<int>(quads.size()));
  struct Vertex {
    float x, y, z;
    unsigned char rgba[4];
  };
  const auto* v = reinterpret_cast<const Vertex*>(quads.data());
  for (int q = 0; q < count; ++q, v += 4) {
    const float fs = static_cast<float>(scale);
    canvas.fill(x + static_cast<int>(std::lround(std::min(v[0].x, v[2].x) * fs)),
                y + static_cast<int>(std::lround(std::min(v[0].y, v[2].y) * fs)),
                x + static_cast<int>(std::lround(std::max(v[0].x, v[2].x) * fs)),
                y + static_cast<int>(std::lround(std::max(v[0].y, v[2].y) * fs)), colour);
  }
}

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace vitrail::app::raster
