#include "app/charts.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#include <stb/stb_image_write.h>  // the implementation lives in image_io.cpp
#pragma GCC diagnostic pop

#include "app/chart_common.h"
#include "app/image_io.h"
#include "app/raster.h"

namespace vitrail::app {

using namespace chart;
using namespace raster;

// ---- heatmap.png ------------------------------------------------------------------------------

namespace {

constexpr int kHeatLeft = 96, kHeatRight = 112, kHeatTop = 40, kHeatBottom = 40, kHeatMinPlotW = 480,
              kHeatMinPlotH = 160;

// Fractional column index of an hour within increasing `hours` (linear between instants).
double column_of(const std::vector<double>& hours, double h) {
  if (hours.size() < 2) return 0.0;
  const auto it = std::upper_bound(hours.begin(), hours.end(), h);
  const std::size_t k = std::clamp<std::size_t>(static_cast<std::size_t>(it - hours.begin()), 1, hours.size() - 1);
  const double span = hours[k] - hours[k - 1];
  return static_cast<double>(k - 1) + (span > 0.0 ? (h - hours[k - 1]) / span : 0.0);
}

struct HeatLayout {
  int cw, ch, plot_w, plot_h, area_h;  // cell and plot sizes, px; area_h: the plot's height, at least kHeatMinPlotH
};

HeatLayout heat_layout(std::size_t panes, std::size_t instants) {
  HeatLayout l{};
  l.cw = instants ? std::clamp(960 / static_cast<int>(std::min<std::size_t>(instants, 961)), 1, 16) : 0;
  l.ch = panes ? std::clamp(480 / static_cast<int>(std::min<std::size_t>(panes, 481)), 1, 16) : 0;
  l.plot_w = instants ? static_cast<int>(instants) * l.cw : kHeatMinPlotW;
  l.plot_h = panes ? static_cast<int>(panes) * l.ch : kHeatMinPlotH;
  l.area_h = std::max(l.plot_h, kHeatMinPlotH);
  return l;
}

}  // namespace

ChartSize heatmap_size(std::size_t panes, std::size_t instants) {
  const HeatLayout l = heat_layout(panes, instants);
  return {kHeatLeft + std::max(l.plot_w, kHeatMinPlotW) + kHeatRight, kHeatTop + l.area_h + kHeatBottom};
}

void write_heatmap_png(const std::filesystem::path& path, const ChartContext& c, const std::vector<PaneCurve>& panes) {
  check_lengths(c, panes);
  const std::size_t np = panes.size(), nt = c.hours.size();
  const ChartSize size = heatmap_size(np, nt);
  Canvas canvas(size.width, size.height);
  const auto [cw, ch, plot_w, plot_h, area_h] = heat_layout(np, nt);
  const Rgb black{0, 0, 0}, grey{200, 200, 200}, white{255, 255, 255};

  double lo = INFINITY, hi = 0.0;
  for (const PaneCurve& p : panes) {
    for (double v : p.luminance_cd_m2) {
      if (light(v) > 0.0) lo = std::min(lo, light(v)), hi = std::max(hi, light(v));
    }
  }
  const bool any_light = hi > 0.0;
  double log_lo = any_light ? std::log10(lo) : 0.0, log_hi = any_light ? std::log10(hi) : 1.0;
  if (log_hi - log_lo < 1e-6) log_lo -= 0.5, log_hi += 0.5;
  auto colour = [&](double v) {
    return light(v) > 0.0 ? viridis((std::log10(light(v)) - log_lo) / (log_hi - log_lo)) : black;
  };

  draw_text(canvas, kHeatLeft, 6, "Pane luminance, log10 cd/m2", 2, black);
  std::string line = context_line(c) + (day_note(c).empty() ? "" : "; " + day_note(c));
  draw_text(canvas, kHeatLeft, 26, line, 1, black);

  canvas.fill(kHeatLeft, kHeatTop, kHeatLeft + plot_w, kHeatTop + plot_h, (np && nt) ? black : grey);
  for (std::size_t r = 0; r < np; ++r) {
    const int y0 = kHeatTop + static_cast<int>(r) * ch;
    for (std::size_t k = 0; k < nt; ++k) {
      const int x0 = kHeatLeft + static_cast<int>(k) * cw;
      canvas.fill(x0, y0, x0 + cw, y0 + ch, colour(panes[r].luminance_cd_m2[k]));
    }
    if (ch >= 9) {
      std::string id = panes[r].id.size() > 14 ? panes[r].id.substr(0, 13) + "~" : panes[r].id;
      draw_text(canvas, kHeatLeft - 4, y0 + (ch - 7) / 2, id, 1, black, 2);
    }
  }
  if (!any_light) {
    const int cx = kHeatLeft + plot_w / 2, cy = kHeatTop + plot_h / 2;
    const int tw = text_width("no light", 2);
    canvas.fill(cx - tw / 2 - 6, cy - 10, cx + tw / 2 + 6, cy + 12, black);
    draw_text(canvas, cx, cy - 6, "no light", 2, white, 1);
  }

  // Hour ticks at whole hours within the instants.
  const int ty = kHeatTop + plot_h;
  if (nt > 0 && std::isfinite(c.hours.front()) && std::isfinite(c.hours.back())) {
    const double span = std::max(c.hours.back() - c.hours.front(), 1e-9);
    for (const double h : hour_ticks(c.hours.front(), c.hours.back(), plot_w / span)) {
      const int x = kHeatLeft + static_cast<int>(std::lround((column_of(c.hours, h) + 0.5) * cw));
      canvas.fill(x, ty, x + 1, ty + 5, black);
      draw_text(canvas, x + 1, ty + 7, num(h, 0), 1, black, 1);
    }
  }
  draw_text(canvas, kHeatLeft + plot_w / 2, ty + 22, "local time (h, " + c.zone + ")", 1, black, 1);

  // Colour bar: top = brightest.
  const int bx = kHeatLeft + std::max(plot_w, kHeatMinPlotW) + 16, bw = 16;
  for (int y = 0; y < area_h; ++y) {
    const double t = 1.0 - (static_cast<double>(y) + 0.5) / area_h;
    canvas.fill(bx, kHeatTop + y, bx + bw, kHeatTop + y + 1, any_light ? viridis(t) : black);
  }
  auto bar_label = [&](double decade, const std::string& text) {
    const int y = kHeatTop + static_cast<int>(std::lround((1.0 - (decade - log_lo) / (log_hi - log_lo)) * area_h));
    canvas.fill(bx + bw, y, bx + bw + 4, y + 1, black);
    draw_text(canvas, bx + bw + 6, y - 3, text, 1, black);
  };
  if (any_light) {
    bar_label(log_hi, general(hi));
    bar_label(log_lo, general(lo));
    for (double d = std::ceil(log_lo); d <= log_hi; d += 1.0) {
      const double px_per_decade = area_h / (log_hi - log_lo);
      if ((log_hi - d) * px_per_decade > 10 && (d - log_lo) * px_per_decade > 10) bar_label(d, "1e" + num(d, 0));
    }
  } else {
    draw_text(canvas, bx + bw + 6, kHeatTop, "no light", 1, black);
  }
  draw_text(canvas, bx, kHeatTop + area_h + 7, "cd/m2", 1, black);

  std::string bytes;
  if (stbi_write_png_to_func(append_bytes, &bytes, canvas.width, canvas.height, 3, canvas.pixels.data(),
                             canvas.width * 3) == 0) {
    throw std::runtime_error("PNG encoding of " + path.string() + " failed");
  }
  write_file_atomically(path, bytes);
}


}  // namespace vitrail::app
