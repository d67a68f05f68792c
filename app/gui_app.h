#pragma once
// The GUI application behind `vitrail gui` (app/gui.h, docs/gui.md), split by idea over gui.cpp (set-up,
// state changes, the frame loop, screenshots), gui_script.cpp (--script actions) and gui_panels.cpp (the
// ImGui panels and viewport input). One thread owns the window, the GL context and the renderer; the
// day's per-pane series and "Export this day" run on worker threads (app/gui_workers.h), so dragging
// the timeline never waits for them.
//
// Per frame: events → script action → playback → the UI (which may move the time, the camera or the
// settings) → the lighting of the shown instant, recomputed only when the instant or the settings changed
// → the scene drawn into the renderer's float frame only when the lighting, camera or viewport changed →
// the display pass (the PNG exposure of `vitrail render`) → ImGui on top → screenshot → swap.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

// epoxy (through gpu/) is the GL header; GLFW must not pull in another.
#include "core/glare.h"
#include "core/sky_light.h"
#include "gpu/context.h"
#include "gpu/display.h"
#include "gpu/renderer.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include "app/gui.h"
#include "app/gui_model.h"
#include "app/gui_workers.h"
#include "app/timelapse.h"
#include "core/error.h"
#include "core/series.h"

namespace vitrail::app::gui {

using Clock = std::chrono::steady_clock;

inline constexpr float kPanelWidth = 340;     // left panel, screen coordinates
inline constexpr float kBottomHeight = 210;   // timeline panel
inline constexpr double kFixedDt = 1.0 / 30;  // playback step per frame under --script / --quit-after-frames
inline constexpr Microseconds kSeriesStep = std::chrono::minutes{5};

struct SunTrackPoint {
  double hours;
  double azimuth_deg, elevation_deg;
};

// Everything the options say, checked before any window opens (bad input is exit 2 without a window).
struct Startup {
  Scene scene;
  SceneSite site;
  std::string site_label, fidelity;
  OpticsModel optics = OpticsModel::full;
  ExposureSetting exposure;
  AdaptationMode adaptation = AdaptationMode::room;
  Instant start;
  std::vector<ScriptLine> script;
  Camera camera;  // --view's (the scene's own without it)
  Haze haze;      // --haze
  std::optional<double> glare;  // --glare: the observer's age, nullopt off
};
Startup prepare(const GuiOptions& o);

class GuiApp {
public:
  GuiApp(const GuiOptions& o, Startup s);
  ~GuiApp();
  void run();

private:
  // state changes
  void rebuild_pipeline();
  void refresh_frame();
  void start_day_work();
  void set_site(const SceneSite& site, const std::string& label);
  void set_exposure(const ExposureSetting& exposure);
  void adapt_exposure();
  const ExposureMeter& meter();
  void pin(int pane) { pinned_ = pane; }
  // The one action path: the panels, the viewport's mouse and keys push actions (gui_model.h's Action,
  // the script's own), apply_pushed() runs them once a frame, and the script runs its lines through the
  // same apply(), so the script tests cover the clicks.
  struct Applied {
    bool next = true;   // the action is done (a scrub or a screenshot may take several frames)
    std::string extra;  // for the script's log
  };
  Applied apply(const Action& request);
  void push(Action request) { pushed_.push_back(std::move(request)); }
  void apply_pushed();  // each guarded: a refused one lands on the status line
  std::vector<Action> pushed_;
  // per frame
  void run_script();
  void handle_viewport_input();
  void draw_ui();
  void draw_left_panel();
  void draw_bottom_panel();
  void draw_timeline(float width);
  void draw_compass(float size);
  void draw_pane_plot(ImVec2 size);
  void draw_pane_outline(int pane, ImU32 colour, float thickness);  // the hover/pin highlight over the viewport
  void set_font_scale(double scale);
  float panel_width() const { return kPanelWidth * font_scale_; }     // the panels grow with the font
  float bottom_height() const { return kBottomHeight * font_scale_; }
  void pane_details(int pane);
  void render_frame();
  void capture(const std::string& path);
  void log_script(const ScriptLine& line, const std::string& extra = {});
  double ev100() const { return exposure_.automatic() ? auto_ev_.value_or(0.0) : exposure_.ev100; }
  TimelapseSettings export_options(const std::string& dir) const;
  int pick(ImVec2 mouse) const;
  ImVec2 project_to_window(const glm::dvec3& world) const;

  GuiOptions options_;
  Scene base_;   // as loaded
  Scene scene_;  // with the chosen site and fidelity (stable address: the pipeline and renderer hold it)
  std::string site_label_;
  std::string fidelity_;  // "" = the scene's own
  OpticsModel optics_ = OpticsModel::full;
  SkyChoice sky_;                    // the sky panel's --sky / --weather (core/sky_light.h)
  std::string sky_text_ = "clear", weather_path_, sky_error_;
  ExposureSetting exposure_;
  AdaptationMode adaptation_ = AdaptationMode::room;
  Adaptation adapt_;  // the shown frame's (render_frame: from its stone in view)
  bool false_color_ = false;             // the viewport in false colour, with a legend (core/false_color.h)
  std::optional<double> glare_age_;      // --glare's observer (core/glare.h); nullopt: never
  bool glare_ = true;                    // the "glare" checkbox: the eye's glare around bright glass
  Haze haze_;                            // the light shafts (the haze slider, `haze`); off: no shaft pass
  // `plan on` (the plan/false-colour toggle): the camera and false-colour setting it replaced, restored by `plan off`.
  struct PlanSaved {
    Camera camera;
    bool false_color;
  };
  std::optional<PlanSaved> plan_;
  Camera plan_camera_;  // view_camera(scene_, "plan"): no glare while it is shown (a map, no one's eye)
  void set_camera(const Camera& camera);
  void set_plan(bool on);
  std::optional<double> auto_ev_;        // the automatic modes' EV100 now
  std::optional<Instant> adapt_time_;    // adapt: the instant auto_ev_ was adapted to
  // The CPU meter of the automatic modes (core/exposure.h), for this camera and viewport size.
  std::unique_ptr<ExposureMeter> meter_;
  Camera meter_camera_;
  int meter_width_ = 0, meter_height_ = 0;
  Camera camera_;

  gpu::GlContext context_;
  std::vector<ScriptLine> script_;
  std::unique_ptr<FramePipeline> pipeline_;
  std::unique_ptr<gpu::Renderer> renderer_;
  std::unique_ptr<gpu::Display> display_;
  std::unique_ptr<Timeline> timeline_;

  // What is shown, and what it was made for.
  std::optional<Frame> frame_;
  Instant frame_time_{};
  std::optional<SeriesFrame> series_now_;  // only when a pane is hovered or pinned
  SunEvents events_;
  std::vector<SunTrackPoint> track_;
  CivilDate track_date_{};
  std::shared_ptr<const DaySeries> day_;
  bool pipeline_dirty_ = true, draw_dirty_ = true, day_dirty_ = true;
  SeriesWorker series_worker_;
  ExportJob export_;
  std::string export_dir_ = "vitrail-export";
  bool export_exr_ = false, export_png_ = true, export_mp4_ = true;
  int export_step_min_ = 5;

  // Viewport in window pixels from the top-left (ImGui coordinates × framebuffer scale).
  gpu::PixelRect viewport_;  // GL convention (lower-left origin)
  int fb_width_ = 0, fb_height_ = 0;
  float fb_scale_ = 1;
  int hovered_ = -1, pinned_ = -1;
  float font_scale_ = 1;  // ImGui's FontGlobalScale (step_font_scale, gui_model.h)
  std::string site_error_;
  std::string ui_error_;  // the last refused action (a date the zone skips), on the status line
  /// Runs a UI action; an InputError it throws (bad input typed or clicked) lands on the status line.
  template <class F>
  void guarded(F&& action) {
    try {
      action();
      ui_error_.clear();
    } catch (const InputError& e) {
      ui_error_ = e.what();
    }
  }
  // Custom site entry.
  double custom_lat_ = 0, custom_lon_ = 0, custom_elev_ = 0;
  std::string custom_zone_ = "UTC";

  // Script.
  std::size_t script_pos_ = 0;
  int wait_frames_ = 0;
  int scrub_frame_ = 0;  // progress through a scrub action
  bool wait_export_ = false;
  std::optional<ImVec2> scripted_mouse_;
  std::optional<std::string> pending_shot_;  // captured at the end of this frame
  bool scripted_ = false;  // fixed time step, no vsync
  bool quit_ = false;

  // Measurements.
  std::vector<double> frame_ms_, relit_ms_;
  bool relit_this_frame_ = false;
  double shown_ms_ = 0;
  long frame_number_ = 0;
  int gl_errors_ = 0;
};


}  // namespace vitrail::app::gui
