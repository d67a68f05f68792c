#pragma once
// The time-lapse charts (issue 6): pane luminance over the day (SVG), panes × time heat map (PNG) and
// the sun's path (SVG). Pure functions of plain data: the time-lapse loop fills the structs below, no
// physics here. Output is deterministic (same data, same bytes): numbers are printed with
// std::to_chars, fixed decimals, no locale. Every label is XML-escaped. Files go through a temporary
// name and a rename (app/image_io.h), so a reader never sees half a chart. docs/timelapse-charts.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/spectrum.h"

namespace vitrail::app {

/// What every chart says about its day, and the time axis.
struct ChartContext {
  std::string site;           ///< "St. Vitus Cathedral, Prague"
  std::string date;           ///< local civil date, "2026-06-21"
  std::string zone;           ///< "Europe/Prague"
  /// Local clock hours of each instant, increasing; may pass 24 (a 25 h day, or a span beyond the day).
  std::vector<double> hours;
  std::optional<double> sunrise_h, transit_h, sunset_h;  ///< local hours; absent in polar day/night
  std::string day_state;      ///< "normal" | "polar-day" | "polar-night"
  /// `hours` are real hours elapsed since local midnight of `date`. Where the zone's offset differs
  /// from midnight's (a DST change in the run), the local clock reads `shift_h` more than the elapsed
  /// hours from `at_h` on (+1 after the spring-forward, −1 after the fall-back); the axes' labels read
  /// the clock (clock_hour). In increasing at_h; empty: the clock is the hours.
  struct ClockShift {
    double at_h;
    double shift_h;
  };
  std::vector<ClockShift> clock_shifts;
};
/// The local clock hour (not wrapped at 24) of elapsed hour `h`: h plus the clock shift in force at h.
double clock_hour(const ChartContext& c, double h);

/// One pane's luminance at each instant of ChartContext::hours (same length), cd/m².
/// Values below 1e-9 cd/m² (negatives too), NaN and infinities count as 0 (no light); values above
/// 1e15 cd/m² (a million suns) are drawn at 1e15. That keeps every axis finite.
struct PaneCurve {
  std::string id;
  std::string glass;
  std::string window;
  std::vector<double> luminance_cd_m2;
  /// The glass's colour: encoded sRGB (0..1) of the light it transmits at normal incidence under D65
  /// (core/glass_colour.h glass_srgb_d65). Derived from the glass id alone, so a merge of shards, which
  /// has the scene, fills the same. Absent: drawn in neutral grey.
  std::optional<Rgb> glass_srgb = std::nullopt;
};

/// A window of at most this many panes gets one line per pane in panes.svg; a larger one one line
/// per glass (the median of its panes) over the band its middle 80 % span.
inline constexpr std::size_t kMaxPaneCurves = 24;

/// SVG 1.1 small multiples (docs/timelapse-charts.md): one panel per window (order of first
/// appearance; `<g class="panel" data-window="…">`), in a grid of 1-4 columns, all with the same time
/// axis and the same luminance axis (log, said on the axis, when the positive data span more than 3
/// decades), tick labels once per row (left) and per column (bottom). In each panel: one
/// `<polyline class="curve">` per pane when the window has ≤ kMaxPaneCurves panes, else per glass the
/// median of its panes and a `<polygon class="band">` from the 10th to the 90th percentile; each
/// drawn in its glass's colour (chart_line_colour of PaneCurve::glass_srgb) on a dark panel; dashed
/// sunrise/transit/sunset lines. Beneath, a legend of every glass (swatch, name, pane count), wrapped
/// onto as many rows as it needs. The page grows with the panels and the legend: nothing is cut.
/// No instants or no positive luminance: the axes and "no light".
/// Throws std::invalid_argument when a pane's luminance does not match hours in length.
std::string panes_svg(const ChartContext& c, const std::vector<PaneCurve>& panes);

struct ChartSize {
  int width = 0;
  int height = 0;
};
/// One window's band of rows in the heat map.
struct HeatmapBand {
  std::string window;
  std::size_t first_row = 0, rows = 0;  ///< rows [first_row, first_row + rows) of HeatmapLayout::order
  int y0 = 0, y1 = 0;                   ///< its pixel rows [y0, y1): at least kHeatmapMinBand tall
};
/// A tick on the left edge of the plot for one pane row, with its label when there is room.
struct HeatmapTick {
  int y = 0;          ///< pixel row of the pane row's centre
  std::string label;  ///< the pane id (less its "window/" prefix), its 1-based number in the window, or ""
};
inline constexpr int kHeatmapMinBand = 12;  ///< px: a window label (7 px) always fits its band
inline constexpr int kHeatmapGap = 3;       ///< px of grey between two windows' bands
/// Where everything of the heat map goes (docs/timelapse-charts.md). Rows are the panes grouped by
/// window: windows in order of first appearance, the panes of each in the given order (`order`: the
/// pane index of each row). Cells are clamp(960 / instants, 1, 16) px wide and clamp(480 / panes, 1,
/// 16) px tall (integer division); bands are separated by kHeatmapGap px. The left margin holds the
/// window labels and the pane ticks and is as wide as they need; the plot is at least 480 × 160 px.
struct HeatmapLayout {
  int width = 0, height = 0;
  int left = 0, top = 0;              ///< the plot's top-left corner
  int cell_w = 0, cell_h = 0, plot_w = 0, plot_h = 0;
  int window_label_x = 0;             ///< right edge of the window labels
  std::vector<std::size_t> order;
  std::vector<HeatmapBand> bands;
  std::vector<HeatmapTick> ticks;
};
HeatmapLayout heatmap_layout(const std::vector<PaneCurve>& panes, std::size_t instants);
/// heatmap_layout's size.
ChartSize heatmap_size(const std::vector<PaneCurve>& panes, std::size_t instants);

/// Heat map PNG (8-bit RGB, heatmap_layout): one row per pane, grouped by window with the window's
/// name beside its band, one column per instant; colour = log10 luminance through viridis
/// (matplotlib's table sampled every 16 entries) over the data's positive range; 0 cd/m² is black.
/// Colour bar with decade labels, hour ticks along the top and bottom, pane ticks on the left, title
/// with site, date and zone. Throws InputError when the file cannot be written, std::invalid_argument
/// as panes_svg.
void write_heatmap_png(const std::filesystem::path& path, const ChartContext& c,
                       const std::vector<PaneCurve>& panes);

/// The sun at one instant: azimuth east of north, refracted elevation, degrees (core/solar.h).
struct SunSample {
  double hour;
  double azimuth_deg;
  double elevation_deg;
};
/// A window's outward facing: the azimuth of its normal, degrees east of north.
struct WindowFacing {
  std::string name;
  double azimuth_deg;
};

/// A window-facing label of the sun-path chart: the windows of one facing (rounded to the degree
/// printed) share one label, one line per window name; `box` is its extent in SVG px (y down), from
/// text_width_px estimates on the wide side. Placed by sunpath_labels.
struct FacingLabel {
  double azimuth_deg = 0;          ///< [0, 360)
  std::vector<std::string> lines;  ///< unescaped text, top to bottom
  double anchor_x = 0, anchor_y = 0;  ///< the first line's baseline point
  std::string text_anchor;         ///< "start", "middle" or "end"
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;  ///< the box
  bool moved = false;              ///< pushed outward from its ray to clear another label
};
/// The facing labels, placed by a deterministic pass: in order of azimuth, each label starts just
/// past its ray's end and moves outward along the ray in 4 px steps until its box overlaps neither an
/// earlier label nor the compass labels (N, E, 30°, …) nor the title. Rays and rim at CX = CY = 380,
/// R = 260. Windows with a non-finite azimuth get no label.
std::vector<FacingLabel> sunpath_labels(const std::vector<WindowFacing>& windows);

/// SVG 1.1 polar sun-path chart, 760 × 700 px or more (the page grows to hold moved labels) (rim radius 260 px around (380, 380)): azimuth around (N up, E right), elevation radial (90°
/// at the centre, 0° at the rim, rings every 15°); the day's path (cut at the horizon, points below it
/// omitted) with a dot and label at each whole hour above the horizon; each window's facing as a
/// labelled ray from the centre past the rim. A sun that never rises: the grid and "no light".
std::string sunpath_svg(const ChartContext& c, const std::vector<SunSample>& sun,
                        const std::vector<WindowFacing>& windows);

/// Writes text to path through a temp name + rename. Throws InputError when it cannot.
void write_text_file(const std::filesystem::path& path, const std::string& text);

}  // namespace vitrail::app
