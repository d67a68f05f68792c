#include "core/exposure.h"

#include "core/interior_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.h"
#include "core/text.h"

namespace vitrail {

double ev100_from_average_luminance(double l_avg) { return std::log2(l_avg * 100.0 / kMeterConstant); }
double average_luminance(double ev100) { return kMeterConstant * std::exp2(ev100) / 100.0; }
double saturation_luminance(double ev100) { return kSaturationFactor * std::exp2(ev100); }
double ev100_from_legacy_ev(double ev) { return -ev - std::log2(kSaturationFactor); }

namespace {
// Shortest text that reads back as the value for the numbers people type ("9.7", "600").
std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}
}  // namespace

std::string ExposureSetting::to_string() const {
  switch (mode) {
    case Mode::auto_fixed: return "auto-fixed";
    case Mode::adapt: return "adapt:" + number_text(adapt_seconds);
    case Mode::fixed: break;
  }
  return number_text(ev100);
}

ExposureSetting parse_exposure(std::string_view text, std::string_view what) {
  const auto fail = [&](const std::string& why) -> ExposureSetting {
    throw InputError(std::string(what) + " '" + std::string(text) + "': " + why);
  };
  ExposureSetting e;
  if (text == "auto" || text == "auto-fixed") return e;
  if (text == "adapt" || text.starts_with("adapt:")) {
    e.mode = ExposureSetting::Mode::adapt;
    if (text.size() > 5) {
      const auto s = parse_double(text.substr(6));
      if (!s || !std::isfinite(*s) || *s <= 0) return fail("adapt:SECONDS needs a positive number of seconds");
      e.adapt_seconds = *s;
    }
    return e;
  }
  const auto ev = parse_double(text);
  if (!ev) return fail("expected auto-fixed, adapt[:SECONDS] or an EV100 number");
  if (!(*ev >= -40 && *ev <= 40)) return fail("EV100 must be within -40..40");
  e.mode = ExposureSetting::Mode::fixed;
  e.ev100 = *ev;
  return e;
}

std::optional<double> frame_key(std::span<const float> luminance, std::span<const std::int32_t> surface) {
  VITRAIL_CHECK_OP(luminance.size(), ==, surface.size());
  double sum = 0;
  std::size_t n = 0;
  bool interior = false;
  for (std::size_t i = 0; i < luminance.size(); ++i) {
    const double y = luminance[i];
    const bool stone = surface[i] == kStoneSurface || surface[i] == kFloorSurface;
    if (!(surface[i] >= 0 || stone) || !(y > 0) || !std::isfinite(y)) continue;
    interior = interior || stone;
    sum += std::log(y);
    ++n;
  }
  if (n == 0) return std::nullopt;
  return std::exp(sum / static_cast<double>(n)) * (interior ? std::exp2(kInteriorCompensationEv) : 1.0);
}

namespace {
CameraModel meter_camera(const Scene& scene, const Camera& camera, int width, int height) {
  if (width < 1 || height < 1) throw InputError("the metered image needs a positive size");
  const double scale = static_cast<double>(kMeterLongSide) / std::max(width, height);
  const int w = scale < 1 ? std::max(1, static_cast<int>(std::lround(width * scale))) : width;
  const int h = scale < 1 ? std::max(1, static_cast<int>(std::lround(height * scale))) : height;
  return camera_for(camera, build_window_geometry(scene), w, h);
}
}  // namespace

ExposureMeter::ExposureMeter(const Scene& scene, const Camera& camera, const RenderFeatures& features, int width, int height)
    : scene_(scene), features_(features), camera_(meter_camera(scene, camera, width, height)) {}

std::optional<double> ExposureMeter::key(const FrameLighting& lighting) const {
  const RenderedFrame f = render_cpu(scene_, camera_, lighting, features_);
  const std::optional<double> glass = frame_key(f.luminance, f.surface);
  if (!lighting.interior) return glass;
  // The CPU renderer draws no interior: every pixel that shows no pane shows stone, metered at the
  // room's mean luminance (InteriorLighting::mean_luminance_cd_m2), in the log-average's proportion.
  std::size_t panes = 0;
  for (std::int32_t s : f.surface) panes += s >= 0 || s == kCameSurface;
  const double share = static_cast<double>(panes) / static_cast<double>(std::max<std::size_t>(1, f.surface.size()));
  const double room = lighting.interior->mean_luminance_cd_m2;
  if (!(room > 0)) return glass;
  const double compensation = std::exp2(kInteriorCompensationEv);
  if (!glass) return room * compensation;
  return std::exp(share * std::log(*glass) + (1 - share) * std::log(room)) * compensation;
}

std::optional<double> fixed_ev100(std::span<const std::optional<double>> keys, std::span<const double> sun_elevation_deg) {
  VITRAIL_CHECK_OP(keys.size(), ==, sun_elevation_deg.size());
  const auto log_mean = [&](bool day_only) -> std::optional<double> {
    double sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (!keys[i] || (day_only && !(sun_elevation_deg[i] > 0))) continue;
      sum += std::log(*keys[i]);
      ++n;
    }
    if (n == 0) return std::nullopt;
    return ev100_from_average_luminance(std::exp(sum / static_cast<double>(n)));
  };
  if (auto day = log_mean(true)) return day;
  return log_mean(false);
}

double adapt_ev100(double ev100, double key, double dt, double tau) {
  return ev100 + (ev100_from_average_luminance(key) - ev100) * -std::expm1(-std::max(0.0, dt) / tau);
}

std::vector<std::optional<double>> adapted_ev100(std::span<const std::optional<double>> keys,
                                                 std::span<const double> seconds, double tau) {
  VITRAIL_CHECK_OP(keys.size(), ==, seconds.size());
  VITRAIL_CHECK(tau > 0);
  std::vector<std::optional<double>> out(keys.size());
  const auto first = std::find_if(keys.begin(), keys.end(), [](const auto& k) { return k.has_value(); });
  if (first == keys.end()) return out;
  double ev = ev100_from_average_luminance(**first);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i] && i > 0) ev = adapt_ev100(ev, *keys[i], seconds[i] - seconds[i - 1], tau);
    out[i] = ev;
  }
  return out;
}

}  // namespace vitrail
