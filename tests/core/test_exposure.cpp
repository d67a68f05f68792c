// Exposure (core/exposure.h): EV100 against its ISO definitions, the --exposure forms, the metered key,
// and the auto-fixed and adapt rules.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>

#include "core/civil_time.h"
#include "core/error.h"
#include "core/exposure.h"
#include "core/frame.h"
#include "core/render_cpu.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";

// Sunny 16 (ISO 100, f/16, 1/100 s ≈ 1/125 s) is EV100 15; a meter with K = 12.5 reads it from
// L_avg = 12.5 · 2^15 / 100 = 4096 cd/m², and the sensor saturates at 1.2 · 2^15 = 39321.6 cd/m².
TEST(Exposure, Ev100IsTheIsoMeterAndSaturationRule) {
  EXPECT_DOUBLE_EQ(ev100_from_average_luminance(4096.0), 15.0);
  EXPECT_DOUBLE_EQ(average_luminance(15.0), 4096.0);
  EXPECT_DOUBLE_EQ(saturation_luminance(15.0), 39321.6);
  EXPECT_DOUBLE_EQ(saturation_luminance(0.0) / average_luminance(0.0), 9.6);  // the average sits at L_max / 9.6
  for (double ev : {-6.5, 0.0, 3.25, 11.0, 19.75}) EXPECT_NEAR(ev100_from_average_luminance(average_luminance(ev)), ev, 1e-12);
  EXPECT_DOUBLE_EQ(ev100_from_average_luminance(kMeterConstant / 100), 0.0);
  // The old scale: clamp(683 · rgb · 2^EV) saturated at 2^−EV cd/m².
  for (double old_ev : {-15.0, -10.0, 0.0, 4.0})
    EXPECT_NEAR(saturation_luminance(ev100_from_legacy_ev(old_ev)), std::exp2(-old_ev), 1e-9 * std::exp2(-old_ev)) << old_ev;
  EXPECT_NEAR(ev100_from_legacy_ev(-10.0), 9.737, 1e-3);
}

TEST(Exposure, ParsesTheThreeFormsAndReadsItsOwnText) {
  using Mode = ExposureSetting::Mode;
  EXPECT_EQ(parse_exposure("auto-fixed").mode, Mode::auto_fixed);
  EXPECT_EQ(parse_exposure("auto").mode, Mode::auto_fixed);
  const ExposureSetting a = parse_exposure("adapt");
  EXPECT_EQ(a.mode, Mode::adapt);
  EXPECT_EQ(a.adapt_seconds, kDefaultAdaptSeconds);
  EXPECT_EQ(parse_exposure("adapt:90").adapt_seconds, 90.0);
  const ExposureSetting f = parse_exposure("12.25");
  EXPECT_EQ(f.mode, Mode::fixed);
  EXPECT_EQ(f.ev100, 12.25);
  EXPECT_FALSE(f.automatic());
  EXPECT_EQ(parse_exposure("-3").ev100, -3.0);
  for (const char* text : {"auto-fixed", "adapt:600", "adapt:2.5", "12.25", "-3"}) EXPECT_EQ(parse_exposure(text).to_string(), text);
  const auto message = [](const char* text) {
    try {
      parse_exposure(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("bright"), "--exposure 'bright': expected auto-fixed, adapt[:SECONDS] or an EV100 number");
  EXPECT_EQ(message("adapt:0"), "--exposure 'adapt:0': adapt:SECONDS needs a positive number of seconds");
  EXPECT_EQ(message("adapt:soon"), "--exposure 'adapt:soon': adapt:SECONDS needs a positive number of seconds");
  EXPECT_EQ(message("41"), "--exposure '41': EV100 must be within -40..40");
  EXPECT_NE(message("nan"), "(no error)");
  try {
    parse_exposure("x", "exposure");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("exposure 'x': ", 0), 0u) << e.what();
  }
}

TEST(Exposure, KeyIsTheLogAverageOfTheLitGlass) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // Glass at 10 and 1000 cd/m² → 100; a came, the enclosure, unlit glass and NaN are left out.
  const std::vector<float> y = {10, 1000, 5e6f, 7e6f, 0, nan};
  const std::vector<std::int32_t> surface = {0, 3, kCameSurface, kEnclosureSurface, 1, 2};
  ASSERT_TRUE(frame_key(y, surface).has_value());
  EXPECT_NEAR(*frame_key(y, surface), 100.0, 1e-9);
  const std::vector<float> dark = {0, 0};
  const std::vector<std::int32_t> panes = {0, 1};
  EXPECT_FALSE(frame_key(dark, panes).has_value());
}

TEST(Exposure, AutoFixedIsTheLogMeanOfTheKeysThatExist) {
  const std::vector<std::optional<double>> keys = {std::nullopt, 40.0, 4000.0, std::nullopt};
  const std::vector<double> up = {10, 20, 30, 40};
  ASSERT_TRUE(fixed_ev100(keys, up).has_value());
  EXPECT_NEAR(*fixed_ev100(keys, up), ev100_from_average_luminance(400.0), 1e-12);
  EXPECT_FALSE(fixed_ev100(std::vector<std::optional<double>>(3), std::vector<double>(3, 10.0)).has_value());
}

TEST(Exposure, AutoFixedMetersTheDayNotTheNight) {
  // A day from midnight: night and twilight frames keep keys of starlight and dusk, 10-25 stops below
  // the day's. In the log-mean they would give 7.3e-3 cd/m2 (EV100 -4.1), the noon frame's key 19 stops over.
  const std::vector<std::optional<double>> keys = {1e-6, 1e-3, 40.0, 4000.0, 1e-3, 1e-6};
  const std::vector<double> elevation = {-40, -10, 5, 30, -8, -40};
  ASSERT_TRUE(fixed_ev100(keys, elevation).has_value());
  EXPECT_NEAR(*fixed_ev100(keys, elevation), ev100_from_average_luminance(400.0), 1e-12);
  // A run with the sun never up (a dusk, a polar night) meters what it has.
  const std::vector<std::optional<double>> dusk = {1e-1, 1e-3};
  const std::vector<double> below = {-2, -10};
  ASSERT_TRUE(fixed_ev100(dusk, below).has_value());
  EXPECT_NEAR(*fixed_ev100(dusk, below), ev100_from_average_luminance(1e-2), 1e-12);
  // The sun up but no key among those frames (the panes in view unlit): the others are metered.
  const std::vector<std::optional<double>> unlit = {std::nullopt, 1e-2};
  EXPECT_NEAR(*fixed_ev100(unlit, std::vector<double>{10, -5}), ev100_from_average_luminance(1e-2), 1e-12);
}

TEST(Exposure, AdaptFollowsTheKeyWithTheTimeConstantAtAnyStep) {
  // A night, then a step in the key from 100 to 6400 cd/m² (6 stops) at t = 0.
  const double tau = 600;
  const double ev_lo = ev100_from_average_luminance(100), ev_hi = ev100_from_average_luminance(6400);
  for (double step : {60.0, 300.0, 1800.0}) {
    std::vector<std::optional<double>> keys;
    std::vector<double> t;
    for (double s = -3 * step; s <= 3600; s += step) {
      t.push_back(s);
      keys.push_back(s < -step ? std::nullopt : std::optional<double>(s <= 0 ? 100.0 : 6400.0));
    }
    const auto ev = adapted_ev100(keys, t, tau);
    for (std::size_t i = 0; i < t.size(); ++i) {
      ASSERT_TRUE(ev[i].has_value());
      // Before the first key: the first key's EV100; after the step: 1 − e^(−t/τ) of the way.
      const double expected = t[i] <= 0 ? ev_lo : ev_hi + (ev_lo - ev_hi) * std::exp(-t[i] / tau);
      EXPECT_NEAR(*ev[i], expected, 1e-9) << "step " << step << " s, t " << t[i];
    }
  }
  // A frame without light holds the exposure.
  const std::vector<std::optional<double>> gap = {100.0, std::nullopt, std::nullopt};
  const auto held = adapted_ev100(gap, std::vector<double>{0, 600, 1200}, tau);
  EXPECT_EQ(held[2], held[0]);
  EXPECT_FALSE(adapted_ev100(std::vector<std::optional<double>>(2), std::vector<double>{0, 1}, tau)[1].has_value());
  EXPECT_NEAR(adapt_ev100(ev_lo, 6400, 1e9, tau), ev_hi, 1e-12);
  EXPECT_EQ(adapt_ev100(ev_lo, 6400, 0, tau), ev_lo);
}

TEST(Exposure, MeterAtLowResolutionReadsTheFullFramesKey) {
  const Scene scene = load_scene(kScenes / "facings.toml");
  const FramePipeline pipeline(scene);
  const Frame f = pipeline.at(parse_iso8601("2026-06-21T12:00:00", Zone::parse(scene.site.zone)));
  const ExposureMeter meter(scene, scene.camera, pipeline.features(), 1280, 720);
  EXPECT_EQ(meter.width(), kMeterLongSide);
  EXPECT_EQ(meter.height(), 90);
  const auto key = meter.key(f.lighting);
  ASSERT_TRUE(key.has_value());
  const RenderedFrame full = render_cpu(scene, camera_for(scene, build_window_geometry(scene), 640, 360), f.lighting, pipeline.features());
  const auto full_key = frame_key(full.luminance, full.surface);
  ASSERT_TRUE(full_key.has_value());
  EXPECT_NEAR(*key / *full_key, 1.0, 0.05);  // the pane edges differ a little at 1/4 of the resolution
  EXPECT_EQ(ExposureMeter(scene, scene.camera, pipeline.features(), 100, 50).width(), 100);  // never enlarged
  // Looking away from every window: nothing to meter.
  Camera away = scene.camera;
  away.look_at = {0.0, 5.0, -20.0};
  EXPECT_FALSE(ExposureMeter(scene, away, pipeline.features(), 64, 48).key(f.lighting).has_value());
  // Night (the sun more than 18° down: no twilight): no key. A June night in Prague is never that dark
  // (the sun stays above −17°), so the night is December's.
  EXPECT_FALSE(meter.key(pipeline.at(parse_iso8601("2026-12-21T01:00:00", Zone::parse(scene.site.zone))).lighting).has_value());
  EXPECT_TRUE(meter.key(pipeline.at(parse_iso8601("2026-06-21T01:00:00", Zone::parse(scene.site.zone))).lighting).has_value());
}

}  // namespace
}  // namespace vitrail
