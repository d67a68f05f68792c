// Loading SVG window designs (core/svg_design.h): a synthetic rose of about 5 000 pieces (docs/issue 12:
// "a 5 000-piece rose loads in ≤ 1 s"), and load time against piece count. Reported in
// docs/performance.md ("SVG designs"); `--accuracy` is not used here. And an SVG paint layer
// (core/svg_paint.h): 1 000 trace lines and 40 matt washes over a 2 m × 6 m light at 1 mm texels
// (docs/performance.md "Appearance: painted detail").
//
// The rose: `rings` rings of `sectors` annular sectors drawn as paths with arcs (a 10 m rose), and in
// every fourth sector a circle painted over the ring's middle, so that the import clips (painter's
// order) and cuts holes as a real design makes it do. Pieces = rings · sectors · 5/4.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <benchmark/benchmark.h>

#include "core/paint.h"
#include "core/svg_design.h"
#include "core/svg_paint.h"
#include "tests/bench/bench_main.h"

namespace {

std::string rose_svg(int rings, int sectors) {
  const double R = 5000, r0 = 600;  // mm
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10000mm\" height=\"10000mm\" viewBox=\"-5000 -5000 10000 10000\">\n";
  const char* glasses[] = {"cobalt-blue", "copper-ruby", "pot-metal-amber", "silver-stain-yellow"};
  char buf[512];
  const auto pt = [](double r, double a) { return std::pair{r * std::cos(a), r * std::sin(a)}; };
  for (int k = 0; k < rings; ++k) {
    const double ra = r0 + (R - r0) * k / rings, rb = r0 + (R - r0) * (k + 1) / rings;
    for (int j = 0; j < sectors; ++j) {
      const double a0 = 2 * std::numbers::pi * j / sectors, a1 = 2 * std::numbers::pi * (j + 1) / sectors;
      const auto [x0, y0] = pt(ra, a0);
      const auto [x1, y1] = pt(rb, a0);
      const auto [x2, y2] = pt(rb, a1);
      const auto [x3, y3] = pt(ra, a1);
      std::snprintf(buf, sizeof buf, "<path data-glass=\"%s\" d=\"M%.3f %.3f L%.3f %.3f A%.3f %.3f 0 0 1 %.3f %.3f L%.3f %.3f A%.3f %.3f 0 0 0 %.3f %.3f Z\"/>\n",
                    glasses[(k + j) % 2], x0, y0, x1, y1, rb, rb, x2, y2, x3, y3, ra, ra, x0, y0);
      s += buf;
      if (j % 4 == 0) {
        const auto [cx, cy] = pt((ra + rb) / 2, (a0 + a1) / 2);
        std::snprintf(buf, sizeof buf, "<circle data-glass=\"%s\" cx=\"%.3f\" cy=\"%.3f\" r=\"%.3f\"/>\n", glasses[2 + k % 2], cx, cy,
                      0.3 * std::min(rb - ra, (ra + rb) / 2 * (a1 - a0)));
        s += buf;
      }
    }
  }
  return s + "</svg>\n";
}

// Arg: rings (sectors = 4 · rings + 20).
void BM_LoadRose(benchmark::State& state) {
  const int rings = static_cast<int>(state.range(0)), sectors = 4 * rings + 20;
  const std::string text = rose_svg(rings, sectors);
  std::size_t panes = 0;
  for (auto _ : state) {
    const vitrail::SvgDesign d = vitrail::parse_svg_design(text, "rose.svg", {});
    panes = d.panes.size();
    benchmark::DoNotOptimize(panes);
  }
  state.counters["shapes"] = rings * sectors * 5.0 / 4;
  state.counters["panes"] = static_cast<double>(panes);
}
// 5, 15 and 30 rings: ~190, ~1 200, ~5 000 pieces.
BENCHMARK(BM_LoadRose)->Arg(5)->Arg(15)->Arg(30)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// A grisaille drawing in mm over 2000 × 6000: `strokes` trace lines (cubic curves, 1-4 mm wide, round
// caps and joins, black) and 40 grey matt washes (ellipses), from a fixed linear congruential sequence.
std::string paint_svg(int strokes) {
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 2000 6000\">\n";
  unsigned state = 12345;
  const auto next = [&](double lo, double hi) {
    state = state * 1664525u + 1013904223u;
    return lo + (hi - lo) * (state >> 8) / double(1u << 24);
  };
  char buf[512];
  for (int k = 0; k < 40; ++k) {
    std::snprintf(buf, sizeof buf, "<ellipse cx=\"%.1f\" cy=\"%.1f\" rx=\"%.1f\" ry=\"%.1f\" fill=\"#b0b0b0\" fill-opacity=\"0.6\"/>\n",
                  next(0, 2000), next(0, 6000), next(50, 300), next(50, 300));
    s += buf;
  }
  for (int k = 0; k < strokes; ++k) {
    const double x = next(0, 2000), y = next(0, 6000);
    std::snprintf(buf, sizeof buf, "<path d=\"M%.1f %.1f c%.1f %.1f %.1f %.1f %.1f %.1f\" fill=\"none\" stroke=\"black\" stroke-width=\"%.2f\" "
                  "stroke-linecap=\"round\" stroke-linejoin=\"round\"/>\n",
                  x, y, next(-80, 80), next(-80, 80), next(-80, 80), next(-80, 80), next(-150, 150), next(-150, 150), next(1, 4));
    s += buf;
  }
  return s + "</svg>\n";
}

// Arg 0: read and flatten only (the scene's load); 1: read and rasterise with the pyramid (the first
// frame that draws the window); 2: the pyramid alone (make_paint_layer of the same size).
void BM_SvgPaint(benchmark::State& state) {
  const std::string text = paint_svg(1000);
  const glm::dvec2 lo{-1, -3}, hi{1, 3};
  const int what = static_cast<int>(state.range(0));
  const std::vector<double> zeros(what == 2 ? 2000u * 6000u : 0u, 0.0);
  double mean = 0;
  for (auto _ : state) {
    if (what == 2) {
      mean = vitrail::make_paint_layer(2000, 6000, zeros, zeros, lo, hi).mean_coverage;
    } else {
      const vitrail::SvgPaintDrawing d = vitrail::parse_svg_paint(text, "paint.svg", lo, hi, 0.001);
      if (what == 1) mean = vitrail::rasterise_svg_paint(d).mean_coverage;
    }
    benchmark::DoNotOptimize(mean);
  }
  state.counters["mean_c"] = mean;
}
BENCHMARK(BM_SvgPaint)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  return vitrail::bench::main(argc, argv, [] {
    std::puts("bench_svg has no accuracy table");
    return 0;
  });
}
