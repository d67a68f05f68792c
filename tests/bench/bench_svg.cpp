// Loading SVG window designs (core/svg_design.h): a synthetic rose of about 5 000 pieces (docs/issue 12:
// "a 5 000-piece rose loads in ≤ 1 s"), and load time against piece count. Reported in
// docs/performance.md ("SVG designs"); `--accuracy` is not used here.
//
// The rose: `rings` rings of `sectors` annular sectors drawn as paths with arcs (a 10 m rose), and in
// every fourth sector a circle painted over the ring's middle, so that the import clips (painter's
// order) and cuts holes as a real design makes it do. Pieces = rings · sectors · 5/4.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include <benchmark/benchmark.h>

#include "core/svg_design.h"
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

}  // namespace

int main(int argc, char** argv) {
  return vitrail::bench::main(argc, argv, [] {
    std::puts("bench_svg has no accuracy table");
    return 0;
  });
}
