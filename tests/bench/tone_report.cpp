// The display transform's measurements (docs/accuracy.md "Display"): per bundled glass, the hue error of
// the old per-channel clamp and of core/tone_map.h over 1e-3 .. 1e3 × L_max; on the default scene, the
// share of glass pixels at 255 on 21 June 13:00 and the 99th-percentile glass pixel of each December
// frame, with the old exposures (before issue 12) against the new ones.
// Run: build/…/tests/bench/tone_report            # the hue table (CPU only)
//      build/…/tests/bench/tone_report --frames   # and the frame statistics (GPU, headless EGL)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>
#include <vector>

#include "app/image_io.h"
#include "core/civil_time.h"
#include "core/exposure.h"
#include "core/glass.h"
#include "core/series.h"
#include "core/spectrum.h"
#include "core/tone_map.h"
#include "gpu/context.h"
#include "gpu/renderer.h"
#include "tests/support/glass_colour.h"

using namespace vitrail;

namespace {

// ------------------------------------------------------------------------------------ the old rule

// Before issue 12: per channel round(255 · srgb(clamp(c · 2^ev))) on the photometric scale, so the
// saturation luminance was 2^−ev; here written with that luminance.
Rgb old_display(const Rgb& c, double l_sat) {
  const auto ch = [&](double v) { return std::clamp(v / l_sat, 0.0, 1.0); };
  return {ch(c.r), ch(c.g), ch(c.b)};
}

// The old `--exposure auto`: the EV putting the 99th percentile (nearest rank) of max(R, G, B) over the
// lit pixels at 0.9; returned as the saturation luminance.
double old_auto_saturation(const app::FrameImage& image) {
  std::vector<float> m;
  for (std::size_t i = 0; i < image.rgb.size() / 3; ++i) {
    const float v = std::max({image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]});
    if (v > 0 && std::isfinite(v)) m.push_back(v);
  }
  if (m.empty()) return 1.0;
  const auto nth = m.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(0.99 * m.size()))) - 1);
  std::nth_element(m.begin(), nth, m.end());
  return *nth / 0.9;
}

// The alternative docs/rendering.md weighs: the same curve on the luminance, the colour scaled alike, then
// desaturated toward that luminance where a channel exceeds 1 (the usual "path to white").
Rgb luminance_curve(const Rgb& photometric, double l_max) {
  const Rgb gamut = tone_map(photometric, 1e30);  // steps 1-2 only: at x ≈ 0 the curve is the identity
  Rgb c{gamut.r * 1e30 / l_max, gamut.g * 1e30 / l_max, gamut.b * 1e30 / l_max};
  const double y = kLuma[0] * c.r + kLuma[1] * c.g + kLuma[2] * c.b;
  if (!(y > 0)) return {};
  const double yd = tone_curve(y), k = yd / y;
  c = {c.r * k, c.g * k, c.b * k};
  const double m = std::max({c.r, c.g, c.b});
  if (m <= 1) return c;
  const double t = (1 - yd) / (m - yd);
  return {yd + t * (c.r - yd), yd + t * (c.g - yd), yd + t * (c.b - yd)};
}

// ------------------------------------------------------------------------------------ the hue table

struct HueError {
  double dh = 0, de = 0, dh_at = 0, de_at = 0;  // worst |Δh| (degrees) and ΔE00, and the k where each is
};

double hue_deg(const Lab& c) { return std::atan2(c.b, c.a) * 180.0 / std::numbers::pi; }

// The displayed colour against the glass's own chromaticity at the displayed luminance, Lab relative to
// the display's white (D65, Y = 1).
void compare(const Rgb& shown, const Xyz& glass, double k, HueError& e) {
  const Xyz d = linear_srgb_to_xyz(shown);
  if (!(d.y > 0)) return;
  const Xyz ref{glass.x * d.y / glass.y, d.y, glass.z * d.y / glass.y};
  const Xyz white = linear_srgb_to_xyz({1, 1, 1});
  const Lab a = xyz_to_lab(d, white), b = xyz_to_lab(ref, white);
  double dh = std::abs(hue_deg(a) - hue_deg(b));
  dh = std::min(dh, 360 - dh);
  if (std::hypot(b.a, b.b) < 5) dh = 0;  // a near-neutral has no hue to keep
  const double de = ciede2000(a, b);
  if (dh > e.dh) e.dh = dh, e.dh_at = k;
  if (de > e.de) e.de = de, e.de_at = k;
}

void hue_table() {
  std::printf("| glass | linear sRGB of its colour | old clamp: worst Δh | at k | old: worst ΔE00 | at k | new: worst Δh | "
              "at k | new: worst ΔE00 | at k |\n|---|---|---|---|---|---|---|---|---|---|\n");
  for (const Glass& g : bundled_glasses()) {
    const Xyz c = testing::d65_through(g);
    const Rgb rgb = xyz_to_linear_srgb(c);
    HueError old_e, new_e;
    for (int i = -12; i <= 12; ++i) {  // k = 10^(i/4): 1e-3 .. 1e3 × L_max, in luminance
      const double k = std::pow(10.0, i / 4.0), s = k / c.y;  // L_max = 1
      const Rgb photometric{rgb.r * s, rgb.g * s, rgb.b * s};
      compare(old_display(photometric, 1.0), c, k, old_e);
      compare(tone_map(photometric, 1.0), c, k, new_e);
    }
    const Rgb n{rgb.r / c.y, rgb.g / c.y, rgb.b / c.y};
    std::printf("| %s | %.3f, %.3f, %.3f | %.1f° | %g | %.2f | %g | %.2f° | %g | %.2f | %g |\n", g.id.c_str(), n.r, n.g, n.b,
                old_e.dh, old_e.dh_at, old_e.de, old_e.de_at, new_e.dh, new_e.dh_at, new_e.de, new_e.de_at);
  }
}

// ------------------------------------------------------------------------------------ the frames

struct Codes {
  double at_255 = 0;  // share of glass pixels with any channel at 255
  int p99 = 0;        // 99th percentile (nearest rank) of the glass pixels' largest channel code
};

template <class Display>
Codes codes(const app::FrameImage& image, Display display) {
  std::size_t glass = 0, top = 0;
  std::vector<int> largest;
  for (std::size_t i = 0; i < image.pane.size(); ++i) {
    if (image.pane[i] < 0) continue;
    const Rgb c{image.rgb[3 * i], image.rgb[3 * i + 1], image.rgb[3 * i + 2]};
    const Rgb d = display(c);
    const int m = static_cast<int>(std::lround(255 * srgb_encode(std::max({d.r, d.g, d.b}))));
    const bool clipped = std::lround(255 * srgb_encode(d.r)) == 255 || std::lround(255 * srgb_encode(d.g)) == 255 ||
                         std::lround(255 * srgb_encode(d.b)) == 255;
    ++glass;
    top += clipped;
    largest.push_back(m);
  }
  Codes out;
  if (glass == 0) return out;
  out.at_255 = static_cast<double>(top) / static_cast<double>(glass);
  const auto nth = largest.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(std::ceil(0.99 * largest.size())) - 1);
  std::nth_element(largest.begin(), nth, largest.end());
  out.p99 = *nth;
  return out;
}

void frames() {
  const Scene scene = load_scene(default_scene_path());
  const FramePipeline pipeline(scene);
  const Zone zone = Zone::parse(scene.site.zone);
  constexpr int W = 1280, H = 720;  // the time-lapse's default size
  const ExposureMeter meter(scene, scene.camera, pipeline.features(), W, H);
  const gpu::GlContext context = gpu::GlContext::headless();
  gpu::Renderer renderer(scene, pipeline.features(), W, H);
  const auto image_at = [&](Instant t) { return app::frame_image(renderer.render(pipeline.at(t).lighting)); };

  // The day's instants every 5 min from local midnight: auto-fixed meters only the frames with the sun
  // up and night frames are never the brightest, so this is the default time-lapse's instant set up to
  // its phase.
  struct Day {
    std::vector<Instant> t;
    std::vector<std::optional<double>> keys;
    std::vector<double> elevation;
    std::size_t brightest = 0;
  };
  const auto day_of = [&](CivilDate date) {
    Day d;
    const Interval day = local_day(date, zone);
    double best = -1;
    for (Instant t = day.begin; t < day.end; t += std::chrono::minutes{5}) {
      const Frame f = pipeline.at(t);
      const SeriesFrame s = series_frame(pipeline, f);
      double total = 0;
      for (const PaneSample& p : s.panes) total += p.luminance_cd_m2;
      if (total > best) best = total, d.brightest = d.t.size();
      d.t.push_back(t);
      d.keys.push_back(meter.key(f.lighting));
      d.elevation.push_back(f.sun.elevation_deg);
    }
    return d;
  };

  std::printf("\nMetered at %dx%d (core/exposure.h ExposureMeter) for a %dx%d frame.\n\n", meter.width(), meter.height(), W, H);
  for (CivilDate date : {CivilDate{2026, 6, 21}, CivilDate{2026, 12, 16}}) {
    const auto t0 = std::chrono::steady_clock::now();
    const Day d = day_of(date);
    const double day_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double old_sat = old_auto_saturation(image_at(d.t[d.brightest]));
    const double ev_new = fixed_ev100(d.keys, d.elevation).value_or(0.0);
    const double new_sat = saturation_luminance(ev_new);
    std::printf("%s: %zu instants metered in %.1f s (series and meter); old auto-fixed: brightest instant %s, saturation "
                "%.0f cd/m² (EV100 %.2f); new auto-fixed EV100 %.2f (L_max %.0f cd/m²)\n\n",
                format_date(date).c_str(), d.t.size(), day_s, format_local_clock(d.t[d.brightest], zone, false).c_str(), old_sat,
                std::log2(old_sat / kSaturationFactor), ev_new, new_sat);
    std::printf("| local time | sun elevation | old timelapse: at 255 | p99 | old render auto: at 255 | p99 | new timelapse "
                "(auto-fixed): at 255 | p99 | new render (auto): at 255 | p99 | luminance curve, auto-fixed: at 255 |\n"
                "|---|---|---|---|---|---|---|---|---|---|---|\n");
    int worst_old = 256, worst_new = 256;
    std::string worst_old_at, worst_new_at;
    for (std::size_t i = 0; i < d.t.size(); ++i) {
      const std::string clock = format_local_clock(d.t[i], zone, false);
      const bool row = i % 6 == 0 && (date.month == 6 ? clock == "13:00" : d.elevation[i] > 2);  // every 30 min
      const bool dawn = date.month == 12 && d.elevation[i] > 2;  // every frame, for the worst p99
      if (!row && !dawn) continue;
      const app::FrameImage image = image_at(d.t[i]);
      const Codes a = codes(image, [&](const Rgb& c) { return old_display(c, old_sat); });
      const Codes n = codes(image, [&](const Rgb& c) { return tone_map(c, new_sat); });
      if (dawn && a.p99 < worst_old) worst_old = a.p99, worst_old_at = clock;
      if (dawn && n.p99 < worst_new) worst_new = n.p99, worst_new_at = clock;
      if (!row) continue;
      const double own_sat = old_auto_saturation(image);
      const auto key = app::image_key(image);
      const double own_lmax = saturation_luminance(key ? ev100_from_average_luminance(*key) : 0.0);
      const Codes b = codes(image, [&](const Rgb& c) { return old_display(c, own_sat); });
      const Codes r = codes(image, [&](const Rgb& c) { return tone_map(c, own_lmax); });
      const Codes l = codes(image, [&](const Rgb& c) { return luminance_curve(c, new_sat); });
      std::printf("| %s | %.1f° | %.1f %% | %d | %.1f %% | %d | %.1f %% | %d | %.1f %% | %d | %.1f %% |\n", clock.c_str(),
                  d.elevation[i], 100 * a.at_255, a.p99, 100 * b.at_255, b.p99, 100 * n.at_255, n.p99, 100 * r.at_255, r.p99,
                  100 * l.at_255);
    }
    if (date.month == 12)
      std::printf("\nEvery 5-min frame with the sun above 2°: lowest p99 old %d (%s), new %d (%s)\n", worst_old,
                  worst_old_at.c_str(), worst_new, worst_new_at.c_str());
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  hue_table();
  if (argc > 1 && std::strcmp(argv[1], "--frames") == 0) frames();
}
