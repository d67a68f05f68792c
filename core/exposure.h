#pragma once
// Exposure in photography's units, and how the automatic modes choose it (docs/rendering.md "Display").
//
// EV100 is the exposure value at ISO 100. A reflected-light meter (ISO 2720) that sees an average
// luminance L_avg (cd/m²) reads N²/t = L_avg S / K, so EV100 = log2(L_avg · 100 / K) with the meter
// calibration constant K = 12.5 cd s m⁻² (ISO 2720 allows 10.6-13.4; 12.5 is what camera makers use).
// A sensor saturates (ISO 12232, saturation-based speed S = 78 / H_sat, focal-plane exposure
// H = q L t / N², q = 0.65) at L_max = 78 / (q · 100) · 2^EV100 = 1.2 · 2^EV100 cd/m²; that is the
// luminance core/tone_map.h calls x = 1. So the metered average sits at L_max / 9.6. Sunny 16 (ISO 100,
// f/16, 1/100 s) is EV100 ≈ 15: L_avg = 12.5 · 2^15 / 100 = 4096 cd/m². (Lagarde & de Rousiers 2014,
// "Moving Frostbite to Physically Based Rendering", §5.1, uses the same two equations.)
//
// The automatic modes meter the glass in view: the key of a frame is the log-average luminance
// exp(mean ln Y) over the pixels that show a pane with Y > 0 (Reinhard et al. 2002's "log-average
// luminance"; cames, the dark enclosure and unlit glass are left out, so a frame half of whose panes face
// away from the sun is not metered darker for it). A frame with no lit glass (night) has no key.
//   auto-fixed: one EV100 for the whole sequence, from the mean of ln(key) over the frames with the sun
//               up that have one, so the day's brightness change stays visible: noon is brighter than
//               dawn. A night frame's key (the room in twilight and starlight, 10-25 stops below the
//               day's) would drag the log-mean down and put the day's noon stops past white; only a run
//               with no frame of the sun up (twilight, polar night) meters its night frames.
//   adapt[:S]:  each frame's EV100 follows the keys through an exponential filter in EV with time
//               constant S seconds of simulated time (eye adaptation); a frame without a key keeps the
//               last EV100, frames before the first key take the first.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/render_cpu.h"
#include "core/scene.h"
#include "core/window_geometry.h"

namespace vitrail {

/// ISO 2720 reflected-light meter calibration constant K, cd s m⁻².
inline constexpr double kMeterConstant = 12.5;
/// ISO 12232 saturation-based exposure: L_max = kSaturationFactor · 2^EV100 cd/m² (78 / (0.65 · 100)).
inline constexpr double kSaturationFactor = 1.2;
/// adapt's default time constant, s of simulated time: the order of the cones' dark adaptation, whose
/// threshold levels off after 5-10 minutes (Hecht, Haig & Chase 1937), so the exposure follows the day's
/// hours but not the few minutes in which the sun's lobe crosses a window.
inline constexpr double kDefaultAdaptSeconds = 600;
/// The automatic modes meter at most this many pixels on the image's long side (docs/rendering.md).
inline constexpr int kMeterLongSide = 160;

/// log2(L_avg · 100 / K); L_avg in cd/m², > 0.
double ev100_from_average_luminance(double l_avg);
/// K · 2^EV100 / 100 cd/m², the inverse.
double average_luminance(double ev100);
/// 1.2 · 2^EV100 cd/m².
double saturation_luminance(double ev100);
/// The EV100 of the old `--exposure` "EV" (before issue 12): display = clamp(683 · rgb · 2^EV), so its
/// saturation luminance was 2^−EV cd/m² and EV100 = −EV − log2 1.2 (EV −10 is EV100 9.74).
double ev100_from_legacy_ev(double ev);

/// `--exposure`: auto-fixed | adapt[:SECONDS] | EV100 ("auto" is auto-fixed).
struct ExposureSetting {
  enum class Mode { fixed, auto_fixed, adapt };
  Mode mode = Mode::auto_fixed;
  double ev100 = 0;                            ///< fixed only
  double adapt_seconds = kDefaultAdaptSeconds;  ///< adapt only
  bool automatic() const { return mode != Mode::fixed; }
  /// "auto-fixed", "adapt:600", "12.5": parse_exposure reads it back.
  std::string to_string() const;
};
/// InputError "WHAT 'TEXT': …" unless TEXT is one of the forms above, EV100 a finite number in
/// [-40, 40] and SECONDS a positive number.
ExposureSetting parse_exposure(std::string_view text, std::string_view what = "--exposure");

/// A frame that shows the interior is a low-key scene: the meter places the room two stops below
/// middle grey (the stone dim, the glass glowing, as a photographer exposes for the windows of a
/// church), i.e. the key of the metered pixels is raised by 2^kInteriorCompensationEv.
inline constexpr double kInteriorCompensationEv = 2.0;

/// The key (cd/m²) of a frame's pixels: luminance and surface one per pixel; the pixels metered are
/// the panes (surface ≥ 0) and the interior's stone and floor (window_geometry.h, interior_geometry.h).
/// nullopt when none of them has light. With interior pixels among them, the key includes
/// kInteriorCompensationEv.
std::optional<double> frame_key(std::span<const float> luminance, std::span<const std::int32_t> surface);

/// Meters frames of one view for the automatic modes: the CPU reference renderer (core/render_cpu.h)
/// at metering resolution (the long side kMeterLongSide, the aspect of width × height), so metering a
/// day costs a few ms a frame and the GUI and the time-lapse meter the same way.
class ExposureMeter {
public:
  /// The scene must outlive the meter.
  ExposureMeter(const Scene& scene, const Camera& camera, const RenderFeatures& features, int width, int height);
  std::optional<double> key(const FrameLighting& lighting) const;
  int width() const { return camera_.width; }
  int height() const { return camera_.height; }

private:
  const Scene& scene_;
  RenderFeatures features_;
  CameraModel camera_;
};

/// One step of adapt: the EV100 `dt` seconds later, with the key (cd/m²) held over the step; the exact
/// solution of dEV/dt = (EV100(key) − EV) / tau, so a constant key gives the same curve at any step and
/// a step ≫ tau lands on the key.
double adapt_ev100(double ev100, double key, double dt, double tau);
/// auto-fixed: EV100 of the log-mean of the keys present of the frames whose sun elevation (degrees, one
/// per key) is above 0, or of every key present when none of those has one; nullopt when no key is.
std::optional<double> fixed_ev100(std::span<const std::optional<double>> keys, std::span<const double> sun_elevation_deg);
/// adapt: one EV100 per frame; `seconds` the frames' times (non-decreasing), `tau` > 0 the time
/// constant. All nullopt when no frame has a key.
std::vector<std::optional<double>> adapted_ev100(std::span<const std::optional<double>> keys,
                                                 std::span<const double> seconds, double tau);

}  // namespace vitrail
