#pragma once
// Small raster drawing for the PNG charts (heatmap.png, the illuminance plan): an 8-bit RGB canvas,
// filled rectangles, lines, stb_easy_font text and matplotlib's viridis map. Internal to app/.
#include <string>
#include <vector>

namespace vitrail::app::raster {

struct Rgb {
  unsigned char r, g, b;
};

/// matplotlib's viridis at t in [0, 1] (clamped; NaN → 0).
Rgb viridis(double t);

struct Canvas {
  int width, height;
  std::vector<unsigned char> pixels;  ///< row-major RGB, top row first
  Canvas(int w, int h);
  /// The rectangle [x0, x1) × [y0, y1), clipped to the canvas.
  void fill(int x0, int y0, int x1, int y1, Rgb c);
  /// A line of `width` pixels from (x0, y0) to (x1, y1) (square brush, clipped).
  void line(double x0, double y0, double x1, double y1, Rgb c, int width = 1);
};

/// stb_easy_font has ASCII 32..126 only: "°" becomes "deg", "²" "2", other non-ASCII '?'.
std::string ascii(const std::string& text);
int text_width(const std::string& text, int scale);
/// Text with its top left at (x, y), glyph pixels scaled by an integer factor. anchor: 0 left, 1 centre, 2 right.
void draw_text(Canvas& canvas, int x, int y, const std::string& label, int scale, Rgb colour, int anchor = 0);
/// stbi_write_png_to_func's callback: appends to the std::string at `context`.
void append_bytes(void* context, void* data, int size);

}  // namespace vitrail::app::raster
