// `vitrail gui` (docs/gui.md). One thread owns the window, the GL context and the renderer; the day's
// per-pane series and "Export this day" run on worker threads with their own pipelines (the export with
// its own headless context), so dragging the timeline never waits for them.
//
// Per frame: events → script action → playback → the UI (which may move the time, the camera or the
// settings) → the lighting of the shown instant, recomputed only when the instant or the settings changed
// → the scene drawn into the renderer's float frame only when the lighting, camera or viewport changed →
// the display pass (the PNG exposure of `vitrail render`) → ImGui on top → screenshot → swap.
#include "app/gui.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <mutex>
#include <numbers>
#include <thread>

// epoxy (through gpu/) is the GL header; GLFW must not pull in another.
#include "gpu/context.h"
#include "gpu/display.h"
#include "gpu/renderer.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/gui_model.h"
#include "app/image_io.h"
#include "app/timelapse.h"
#include "core/error.h"
#include "core/series.h"
#include "core/sites.h"
#include "core/text.h"

namespace vitrail::app {

namespace {

using Clock = std::chrono::steady_clock;
using gui::DaySeries;
using gui::Timeline;

constexpr float kPanelWidth = 340;     // left panel, screen coordinates
constexpr float kBottomHeight = 210;   // timeline panel
constexpr double kFixedDt = 1.0 / 30;  // playback step per frame under --script / --quit-after-frames
const Microseconds kSeriesStep = std::chrono::minutes{5};

double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// ------------------------------------------------------------------------------------ worker threads

// The day's series on a worker with its own pipeline over a copy of the scene. start() cancels and joins
// the previous job first: a cancelled job stops within one instant (a few ms).
class SeriesWorker {
public:
  ~SeriesWorker() { stop(); }
  void start(const Scene& scene, const FrameOptions& options, CivilDate date) {
    stop();
    cancel_ = false;
    busy_ = true;
    auto copy = std::make_shared<const Scene>(scene);
    thread_ = std::thread([this, copy, options, date] {
      try {
        const FramePipeline pipeline(*copy, options);
        auto s = gui::compute_day_series(pipeline, date, Zone::parse(copy->site.zone), kSeriesStep, &cancel_);
        if (s) {
          std::lock_guard lock(mutex_);
          result_ = std::make_shared<const DaySeries>(std::move(*s));
        }
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        error_ = e.what();
      }
      busy_ = false;
    });
  }
  void stop() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool busy() const { return busy_; }
  /// The finished series, once (nullptr until then).
  std::shared_ptr<const DaySeries> take() {
    std::lock_guard lock(mutex_);
    return std::exchange(result_, nullptr);
  }
  std::string error() {
    std::lock_guard lock(mutex_);
    return error_;
  }

private:
  std::thread thread_;
  std::atomic<bool> cancel_{false}, busy_{false};
  std::mutex mutex_;
  std::shared_ptr<const DaySeries> result_;
  std::string error_;
};

// "Export this day": run_timelapse on a worker (it makes its own headless EGL context).
class ExportJob {
public:
  ~ExportJob() {
    cancel_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool running() const { return running_; }
  void start(TimelapseOptions options) {
    if (running_) return;
    if (thread_.joinable()) thread_.join();
    cancel_ = false;
    running_ = true;
    done_ = 0, total_ = 1;
    {
      std::lock_guard lock(mutex_);
      pass_ = "starting";
      message_.clear();
      failed_ = false;
    }
    options.cancel = &cancel_;
    options.progress = [this](const char* pass, std::size_t done, std::size_t total) {
      {
        std::lock_guard lock(mutex_);
        pass_ = pass;
      }
      done_ = done, total_ = std::max<std::size_t>(total, 1);
    };
    thread_ = std::thread([this, options] {
      std::string message = "exported to " + options.out;
      bool failed = false;
      try {
        run_timelapse(options);
      } catch (const std::exception& e) {
        message = std::string("export failed: ") + e.what();
        failed = true;
      }
      {
        std::lock_guard lock(mutex_);
        message_ = message;
        failed_ = failed;
      }
      running_ = false;
    });
  }
  void cancel() { cancel_ = true; }
  void wait() {
    if (thread_.joinable()) thread_.join();
  }
  /// (pass, fraction in [0, 1]) of a running export.
  std::pair<std::string, float> progress() {
    std::lock_guard lock(mutex_);
    return {pass_, static_cast<float>(done_.load()) / static_cast<float>(total_.load())};
  }
  std::pair<std::string, bool> result() {
    std::lock_guard lock(mutex_);
    return {message_, failed_};
  }

private:
  std::thread thread_;
  std::atomic<bool> cancel_{false}, running_{false};
  std::atomic<std::size_t> done_{0}, total_{1};
  std::mutex mutex_;
  std::string pass_, message_;
  bool failed_ = false;
};

// ------------------------------------------------------------------------------------------- the app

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
  std::optional<double> manual_ev;
  Instant start;
  std::vector<gui::ScriptLine> script;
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
  void pin(int pane) { pinned_ = pane; }
  // per frame
  void run_script();
  void handle_viewport_input();
  void draw_ui();
  void draw_left_panel();
  void draw_bottom_panel();
  void draw_timeline(float width);
  void draw_compass(float size);
  void draw_pane_plot(ImVec2 size);
  void pane_details(int pane);
  void render_frame();
  void capture(const std::string& path);
  void log_script(const gui::ScriptLine& line, const std::string& extra = {});
  double exposure_ev() const { return manual_ev_ ? *manual_ev_ : auto_ev_.value_or(0.0); }
  TimelapseOptions export_options(const std::string& dir) const;
  int pick(ImVec2 mouse) const;
  ImVec2 project_to_window(const glm::dvec3& world) const;

  GuiOptions options_;
  Scene base_;   // as loaded
  Scene scene_;  // with the chosen site and fidelity (stable address: the pipeline and renderer hold it)
  std::string site_label_;
  std::string fidelity_;  // "" = the scene's own
  OpticsModel optics_ = OpticsModel::full;
  std::optional<double> manual_ev_;
  std::optional<double> auto_ev_;
  Camera camera_;

  gpu::GlContext context_;
  std::vector<gui::ScriptLine> script_;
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
  std::string site_error_;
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

Startup prepare(const GuiOptions& o) {
  if (o.width < 200 || o.height < 200 || o.width > 8192 || o.height > 8192)
    throw InputError("--width/--height must be 200..8192 screen coordinates");
  if (o.screenshot && std::filesystem::path(*o.screenshot).extension() != ".png")
    throw InputError("--screenshot '" + *o.screenshot + "': the file must end in .png");
  Startup s;
  if (o.script) s.script = gui::load_script(*o.script);
  s.scene = load_scene(o.scene.empty() ? default_scene_path() : std::filesystem::path(o.scene));
  s.site = s.scene.site;
  s.site_label = "scene: " + s.scene.site.name;
  if (o.site) {
    s.site = gui::parse_site_spec(*o.site);
    s.site_label = *o.site;
  }
  if (o.fidelity) {
    Fidelity::preset_named(*o.fidelity);
    s.fidelity = *o.fidelity;
  }
  s.optics = parse_optics_model(o.optics);
  if (o.exposure != "auto") {
    s.manual_ev = parse_double(o.exposure);
    if (!s.manual_ev || !std::isfinite(*s.manual_ev)) throw InputError("--exposure '" + o.exposure + "': expected a number of EV or auto");
  }
  const Zone zone = Zone::parse(s.site.zone);
  s.start = o.time ? parse_iso8601(*o.time, zone) : date::floor<Microseconds>(std::chrono::system_clock::now());
  return s;
}

GuiApp::GuiApp(const GuiOptions& o, Startup s)
    : options_(o),
      base_(std::move(s.scene)),
      scene_(base_),
      site_label_(std::move(s.site_label)),
      fidelity_(std::move(s.fidelity)),
      optics_(s.optics),
      manual_ev_(s.manual_ev),
      camera_(base_.camera),
      context_(gpu::GlContext::window(o.width, o.height, "vitrail", true)),
      script_(std::move(s.script)) {
  scene_.site = s.site;
  scripted_ = o.script.has_value() || o.quit_after_frames > 0;
  timeline_ = std::make_unique<Timeline>(Zone::parse(scene_.site.zone), s.start);
  export_dir_ = "vitrail-export-" + format_date(timeline_->date());
  glfwSetWindowTitle(context_.glfw_window(), ("vitrail - " + base_.file.filename().string()).c_str());

  glfwSwapInterval(scripted_ ? 0 : 1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the working directory
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(context_.glfw_window(), true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  display_ = std::make_unique<gpu::Display>();
}

GuiApp::~GuiApp() {
  series_worker_.stop();
  renderer_.reset();
  display_.reset();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
}

void GuiApp::rebuild_pipeline() {
  scene_.fidelity = fidelity_.empty() ? base_.fidelity : Fidelity::preset_named(fidelity_);
  FrameOptions fo;
  fo.optics = optics_;
  const bool had = pipeline_ != nullptr;
  const RenderFeatures old = had ? pipeline_->features() : RenderFeatures{};
  pipeline_.reset();
  pipeline_ = std::make_unique<FramePipeline>(scene_, fo);
  const RenderFeatures& f = pipeline_->features();
  const bool same = had && f.sky == old.sky && f.cames == old.cames && f.lobe == old.lobe &&
                    f.thickness_noise == old.thickness_noise && f.ripple == old.ripple;
  if (!renderer_ || !same) {
    renderer_.reset();
    renderer_ = std::make_unique<gpu::Renderer>(scene_, f, std::max(1, viewport_.width), std::max(1, viewport_.height));
    renderer_->set_camera(camera_);
  }
  frame_.reset();
  day_dirty_ = true;
  pipeline_dirty_ = false;
}

void GuiApp::start_day_work() {
  // Sunrise/transit/sunset and the sun's track: cheap, here. The per-pane series: on the worker.
  const CivilDate date = timeline_->date();
  events_ = sun_events(date, timeline_->zone(), pipeline_->solar());
  track_.clear();
  const Interval& day = timeline_->day();
  for (Instant t = day.begin; t <= day.end; t += std::chrono::minutes{10}) {
    const SolarPosition p = pipeline_->solar().position(std::min(t, day.end - Microseconds{1}));
    track_.push_back({std::chrono::duration<double, std::ratio<3600>>(t - day.begin).count(), p.azimuth_deg, p.elevation_deg});
  }
  track_date_ = date;
  day_.reset();
  if (!manual_ev_) auto_ev_.reset();
  FrameOptions fo;
  fo.optics = optics_;
  series_worker_.start(scene_, fo, date);
  day_dirty_ = false;
}

void GuiApp::refresh_frame() {
  if (pipeline_dirty_) rebuild_pipeline();
  if (day_dirty_ || track_date_ != timeline_->date()) start_day_work();
  if (auto s = series_worker_.take()) {
    day_ = s;
    if (!manual_ev_) {
      // One exposure for the day, from its brightest instant (as `vitrail timelapse`'s auto-fixed).
      const Instant t = day_->day.begin + Microseconds{std::llround(day_->hours[day_->brightest] * 3.6e9)};
      auto_ev_ = auto_exposure(frame_image(renderer_->render(pipeline_->at(t).lighting)));
      draw_dirty_ = true;
    }
  }
  if (!frame_ || frame_time_ != timeline_->now()) {
    frame_time_ = timeline_->now();
    frame_ = pipeline_->at(frame_time_);
    series_now_.reset();
    draw_dirty_ = true;
    relit_this_frame_ = true;
  }
  if (!series_now_ && (hovered_ >= 0 || pinned_ >= 0)) series_now_ = series_frame(*pipeline_, *frame_);
  if (!manual_ev_ && !auto_ev_) {
    // Until the day's series arrives: this frame's own exposure.
    auto_ev_ = auto_exposure(frame_image(renderer_->render(frame_->lighting)));
    draw_dirty_ = true;
  }
}

void GuiApp::set_site(const SceneSite& site, const std::string& label) {
  // Keep the local date and clock reading at the new place.
  const Zone old_zone = timeline_->zone(), zone = Zone::parse(site.zone);
  const LocalTime local = old_zone.to_local(timeline_->now());
  const bool playing = timeline_->playing();
  const double speed = timeline_->speed_min_per_s();
  timeline_ = std::make_unique<Timeline>(zone, zone.to_utc(local, Choose::earliest));
  timeline_->set_playing(playing);
  timeline_->set_speed(speed);
  scene_.site = site;
  site_label_ = label;
  site_error_.clear();
  pipeline_dirty_ = true;
}

int GuiApp::pick(ImVec2 mouse) const {
  if (!renderer_) return -1;
  const int x = static_cast<int>(mouse.x * fb_scale_) - viewport_.x;
  const int y_top = static_cast<int>(mouse.y * fb_scale_) - (fb_height_ - viewport_.y - viewport_.height);
  const int id = renderer_->framebuffer().read_int_at(x, y_top);
  return id >= 0 && static_cast<std::size_t>(id) < scene_.panes.size() ? id : -1;
}

ImVec2 GuiApp::project_to_window(const glm::dvec3& world) const {
  const glm::dvec2 p = renderer_->camera().project(world);
  const double top = fb_height_ - viewport_.y - viewport_.height;
  return ImVec2(static_cast<float>((viewport_.x + p.x) / fb_scale_), static_cast<float>((top + p.y) / fb_scale_));
}

TimelapseOptions GuiApp::export_options(const std::string& dir) const {
  TimelapseOptions t;
  t.scene = base_.file.string();
  t.date = format_date(timeline_->date());
  t.step = std::to_string(export_step_min_) + "min";
  t.out = dir;
  if (!fidelity_.empty()) t.fidelity = fidelity_;
  std::string frames;
  for (auto [on, name] : {std::pair{export_exr_, "exr"}, std::pair{export_png_, "png"}, std::pair{export_mp4_, "mp4"}})
    if (on) frames += (frames.empty() ? "" : ",") + std::string(name);
  t.frames = frames.empty() ? "none" : frames;
  t.exposure = manual_ev_ ? fixed(*manual_ev_, 3) : "auto-fixed";
  t.optics = std::string(to_string(optics_));
  t.site = scene_.site;
  t.camera = camera_;
  t.jobs = 1;  // leave the other core to the GUI
  t.resume = true;  // an export stopped by Cancel (or by closing the window) continues into the same folder
  return t;
}

// ------------------------------------------------------------------------------------------- script

void GuiApp::log_script(const gui::ScriptLine& line, const std::string& extra) {
  std::printf("script:%d: %s | %s%s%s\n", line.line, line.text.c_str(), format_iso8601(timeline_->now(), timeline_->zone()).c_str(),
              extra.empty() ? "" : " | ", extra.c_str());
  std::fflush(stdout);
}

void GuiApp::run_script() {
  if (wait_export_) {
    if (export_.running()) return;
    wait_export_ = false;
    const auto [message, failed] = export_.result();
    std::printf("script: %s\n", message.c_str());
    if (failed) throw InputError("script: " + message);
  }
  if (wait_frames_ > 0) {
    --wait_frames_;
    return;
  }
  if (script_pos_ >= script_.size()) return;
  const gui::ScriptLine& line = script_[script_pos_];
  namespace a = gui::action;
  bool next = true;
  std::string extra;
  std::visit(
      [&](const auto& act) {
        using T = std::decay_t<decltype(act)>;
        if constexpr (std::is_same_v<T, a::SetTime>) {
          timeline_->set_instant(timeline_->zone().to_utc(timeline_->zone().to_local(timeline_->day().begin) + act.since_midnight,
                                                          Choose::earliest));
        } else if constexpr (std::is_same_v<T, a::SetDate>) {
          timeline_->set_date(act.date);
        } else if constexpr (std::is_same_v<T, a::SetDayOfYear>) {
          timeline_->set_date(gui::date_of_day_of_year(timeline_->date().year, act.day));
        } else if constexpr (std::is_same_v<T, a::Step>) {
          timeline_->step(act.by);
        } else if constexpr (std::is_same_v<T, a::Play>) {
          timeline_->set_playing(act.on.value_or(!timeline_->playing()));
        } else if constexpr (std::is_same_v<T, a::Key>) {
          gui::press(*timeline_, act.key, act.shift);
        } else if constexpr (std::is_same_v<T, a::Speed>) {
          timeline_->set_speed(act.minutes_per_second);
        } else if constexpr (std::is_same_v<T, a::Scrub>) {
          const double f = act.frames == 1 ? 1.0 : static_cast<double>(scrub_frame_) / (act.frames - 1);
          timeline_->scrub_to_hours(act.from_h + f * (act.to_h - act.from_h));
          extra = "frame " + std::to_string(scrub_frame_ + 1) + "/" + std::to_string(act.frames);
          next = ++scrub_frame_ >= act.frames;
          if (next) scrub_frame_ = 0;
        } else if constexpr (std::is_same_v<T, a::Hover>) {
          if (act.pane) {
            std::size_t i = 0;
            while (i < scene_.panes.size() && scene_.panes[i].id != *act.pane) ++i;
            if (i == scene_.panes.size()) throw InputError(*options_.script + ":" + std::to_string(line.line) + ": no pane '" + *act.pane + "' in the scene");
            scripted_mouse_ = project_to_window(gui::pane_inner_point(scene_, i));
          } else {
            const double top = fb_height_ - viewport_.y - viewport_.height;
            scripted_mouse_ = ImVec2(static_cast<float>((viewport_.x + act.x) / fb_scale_), static_cast<float>((top + act.y) / fb_scale_));
          }
          const int id = pick(*scripted_mouse_);
          char where[64];
          std::snprintf(where, sizeof where, " at %.0f %.0f", scripted_mouse_->x, scripted_mouse_->y);
          extra = (id >= 0 ? "pane " + scene_.panes[static_cast<std::size_t>(id)].id : std::string("no pane")) + where;
        } else if constexpr (std::is_same_v<T, a::Click>) {
          int id = hovered_;
          if (act.pane) {
            id = -1;
            for (std::size_t i = 0; i < scene_.panes.size(); ++i)
              if (scene_.panes[i].id == *act.pane) id = static_cast<int>(i);
            if (id < 0) throw InputError(*options_.script + ":" + std::to_string(line.line) + ": no pane '" + *act.pane + "' in the scene");
          } else if (scripted_mouse_) {
            id = pick(*scripted_mouse_);
          }
          pin(id);
          extra = id >= 0 ? "pinned " + scene_.panes[static_cast<std::size_t>(id)].id : "nothing to pin";
        } else if constexpr (std::is_same_v<T, a::Unpin>) {
          pin(-1);
        } else if constexpr (std::is_same_v<T, a::Site>) {
          set_site(gui::parse_site_spec(act.spec), act.spec);
        } else if constexpr (std::is_same_v<T, a::FidelityPreset>) {
          fidelity_ = act.name;
          pipeline_dirty_ = true;
        } else if constexpr (std::is_same_v<T, a::Optics>) {
          optics_ = act.model;
          pipeline_dirty_ = true;
        } else if constexpr (std::is_same_v<T, a::Exposure>) {
          manual_ev_ = act.ev;
          if (!act.ev) day_dirty_ = true;  // recompute the day's exposure
          draw_dirty_ = true;
        } else if constexpr (std::is_same_v<T, a::Orbit>) {
          camera_ = gui::orbit(camera_, act.yaw_deg, act.pitch_deg);
          renderer_->set_camera(camera_);
          draw_dirty_ = true;
        } else if constexpr (std::is_same_v<T, a::Zoom>) {
          camera_ = gui::zoom(camera_, act.factor);
          renderer_->set_camera(camera_);
          draw_dirty_ = true;
        } else if constexpr (std::is_same_v<T, a::ResetView>) {
          camera_ = base_.camera;
          renderer_->set_camera(camera_);
          draw_dirty_ = true;
        } else if constexpr (std::is_same_v<T, a::Wait>) {
          wait_frames_ = act.frames;
        } else if constexpr (std::is_same_v<T, a::Screenshot>) {
          // Taken at the end of this frame, once the day's series (exposure, plot) is in.
          next = !series_worker_.busy() && day_ != nullptr;
          if (next) pending_shot_ = act.path;
        } else if constexpr (std::is_same_v<T, a::Export>) {
          if (act.step_min) export_step_min_ = *act.step_min;
          export_.start(export_options(act.dir));
        } else if constexpr (std::is_same_v<T, a::WaitExport>) {
          wait_export_ = true;
        } else if constexpr (std::is_same_v<T, a::Quit>) {
          quit_ = true;
        }
      },
      line.action);
  if (next) {
    if (!std::holds_alternative<a::Screenshot>(line.action)) log_script(line, extra);
    ++script_pos_;
  } else if (std::holds_alternative<a::Scrub>(line.action)) {
    log_script(line, extra);
  }
}

// -------------------------------------------------------------------------------------- input, layout

void GuiApp::handle_viewport_input() {
  ImGuiIO& io = ImGui::GetIO();
  const float top = 0, left = kPanelWidth, right = static_cast<float>(fb_width_) / fb_scale_,
              bottom = static_cast<float>(fb_height_) / fb_scale_ - kBottomHeight;
  const ImVec2 m = scripted_mouse_ ? *scripted_mouse_ : io.MousePos;
  const bool inside = m.x >= left && m.x < right && m.y >= top && m.y < bottom;
  const bool free_mouse = !io.WantCaptureMouse || scripted_mouse_.has_value();
  const int was = hovered_;
  hovered_ = inside && free_mouse ? pick(m) : -1;
  if (hovered_ != was && hovered_ >= 0) series_now_.reset();
  if (inside && !io.WantCaptureMouse) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) {
      camera_ = gui::orbit(camera_, -0.25 * io.MouseDelta.x, 0.25 * io.MouseDelta.y);
      renderer_->set_camera(camera_);
      draw_dirty_ = true;
    }
    if (io.MouseWheel != 0) {
      camera_ = gui::zoom(camera_, std::exp(-0.1 * io.MouseWheel));
      renderer_->set_camera(camera_);
      draw_dirty_ = true;
    }
    // A click (released without a drag) pins the pane under the mouse.
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 4.0f) pin(hovered_);
  }
  if (!io.WantCaptureKeyboard) {
    const std::pair<ImGuiKey, gui::GuiKey> keys[] = {
        {ImGuiKey_Space, gui::GuiKey::space},   {ImGuiKey_LeftArrow, gui::GuiKey::left}, {ImGuiKey_RightArrow, gui::GuiKey::right},
        {ImGuiKey_UpArrow, gui::GuiKey::up},    {ImGuiKey_DownArrow, gui::GuiKey::down}, {ImGuiKey_PageUp, gui::GuiKey::page_up},
        {ImGuiKey_PageDown, gui::GuiKey::page_down}};
    for (const auto& [imgui_key, key] : keys)
      if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(imgui_key))) gui::press(*timeline_, key, io.KeyShift);
  }
}

void GuiApp::draw_ui() {
  draw_left_panel();
  draw_bottom_panel();
  if (hovered_ >= 0) {
    ImGui::BeginTooltip();
    pane_details(hovered_);
    ImGui::TextDisabled("click to pin its day");
    ImGui::EndTooltip();
  }
}

void GuiApp::pane_details(int pane) {
  const auto i = static_cast<std::size_t>(pane);
  const Pane& p = scene_.panes[i];
  const Window& w = scene_.windows[static_cast<std::size_t>(p.window)];
  ImGui::Text("%s", p.id.c_str());
  ImGui::Text("glass %s", p.glass.c_str());
  ImGui::Text("window %s, faces %.0f deg", w.name.c_str(), w.facing_azimuth_deg);
  if (frame_) {
    const PaneVisibility& v = frame_->visibility[i];
    ImGui::Text("sunlit fraction %.3f", v.sunlit_fraction);
    ImGui::Text("sky view %.3f", v.sky_view);
    ImGui::Text("sun incidence %.1f deg%s", v.incidence_deg, v.incidence_deg > 90 ? " (behind)" : "");
  }
  if (series_now_) {
    const PaneSample& s = series_now_->panes[i];
    ImGui::Text("luminance %.4g cd/m2", s.luminance_cd_m2);
    ImGui::Text("illuminance %.4g lux (direct %.4g)", s.illuminance_lux, s.direct_illuminance_lux);
  }
}

void GuiApp::draw_left_panel() {
  const float height = static_cast<float>(fb_height_) / fb_scale_;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(kPanelWidth, height - kBottomHeight));
  ImGui::Begin("vitrail", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::TextWrapped("%s", base_.file.filename().string().c_str());
  ImGui::TextWrapped("%s (%s)", scene_.site.name.c_str(), scene_.site.zone.c_str());

  if (ImGui::CollapsingHeader("Site")) {
    const std::string scene_label = "scene: " + base_.site.name;
    if (ImGui::BeginCombo("site", site_label_.c_str())) {
      if (ImGui::Selectable(scene_label.c_str(), site_label_ == scene_label)) set_site(base_.site, scene_label);
      for (const BundledSite& s : bundled_sites()) {
        const std::string id(s.id);
        if (ImGui::Selectable((id + " - " + std::string(s.name)).c_str(), site_label_ == id)) set_site(gui::bundled_scene_site(id), id);
      }
      ImGui::EndCombo();
    }
    ImGui::InputDouble("latitude", &custom_lat_, 0, 0, "%.4f");
    ImGui::InputDouble("longitude", &custom_lon_, 0, 0, "%.4f");
    ImGui::InputDouble("elevation m", &custom_elev_, 0, 0, "%.0f");
    ImGui::InputText("zone", &custom_zone_);
    if (ImGui::Button("Use this place")) {
      try {
        const SceneSite s = gui::custom_scene_site(custom_lat_, custom_lon_, custom_elev_, custom_zone_);
        set_site(s, s.name);
      } catch (const InputError& e) {
        site_error_ = e.what();
      }
    }
    if (!site_error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", site_error_.c_str());
  }

  if (ImGui::CollapsingHeader("Quality and exposure", ImGuiTreeNodeFlags_DefaultOpen)) {
    const std::string scene_preset = "scene (" + base_.fidelity.preset + ")";
    if (ImGui::BeginCombo("fidelity", fidelity_.empty() ? scene_preset.c_str() : fidelity_.c_str())) {
      if (ImGui::Selectable(scene_preset.c_str(), fidelity_.empty())) fidelity_.clear(), pipeline_dirty_ = true;
      for (const char* p : {"draft", "balanced", "reference"})
        if (ImGui::Selectable(p, fidelity_ == p)) fidelity_ = p, pipeline_dirty_ = true;
      ImGui::EndCombo();
    }
    int optics = optics_ == OpticsModel::paper ? 0 : 1;
    ImGui::Text("optics");
    ImGui::SameLine();
    bool changed = ImGui::RadioButton("paper (eq. 7)", &optics, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("full", &optics, 1);
    if (changed) optics_ = optics == 0 ? OpticsModel::paper : OpticsModel::full, pipeline_dirty_ = true;
    bool automatic = !manual_ev_;
    if (ImGui::Checkbox("auto exposure (the day's brightest)", &automatic)) {
      if (automatic) manual_ev_.reset(), day_dirty_ = true;
      else manual_ev_ = auto_ev_.value_or(0.0);
    }
    float ev = static_cast<float>(exposure_ev());
    ImGui::BeginDisabled(automatic);
    if (ImGui::SliderFloat("EV", &ev, -10.0f, 25.0f, "%.2f")) manual_ev_ = ev;
    ImGui::EndDisabled();
  }

  if (ImGui::CollapsingHeader("View")) {
    float fov = static_cast<float>(camera_.fov_deg);
    if (ImGui::SliderFloat("field of view", &fov, 5.0f, 120.0f, "%.1f deg")) {
      camera_.fov_deg = fov;
      renderer_->set_camera(camera_);
      draw_dirty_ = true;
    }
    if (ImGui::Button("Reset view")) {
      camera_ = base_.camera;
      renderer_->set_camera(camera_);
      draw_dirty_ = true;
    }
    ImGui::TextDisabled("drag: orbit about the look-at point; wheel: zoom");
  }

  if (ImGui::CollapsingHeader("Pane", ImGuiTreeNodeFlags_DefaultOpen)) {
    const int shown = hovered_ >= 0 ? hovered_ : pinned_;
    if (shown >= 0) {
      if (hovered_ < 0) ImGui::TextDisabled("pinned");
      pane_details(shown);
      if (pinned_ >= 0 && ImGui::SmallButton("unpin")) pin(-1);
    } else {
      ImGui::TextDisabled("hover a pane to inspect it, click to pin it");
    }
  }

  if (ImGui::CollapsingHeader("Export this day")) {
    ImGui::InputText("folder", &export_dir_);
    ImGui::Checkbox("EXR", &export_exr_);
    ImGui::SameLine();
    ImGui::Checkbox("PNG", &export_png_);
    ImGui::SameLine();
    ImGui::Checkbox("MP4", &export_mp4_);
    ImGui::SliderInt("step min", &export_step_min_, 1, 60);
    if (export_.running()) {
      const auto [pass, fraction] = export_.progress();
      ImGui::ProgressBar(fraction, ImVec2(-1, 0), pass.c_str());
      if (ImGui::Button("Cancel")) export_.cancel();
    } else {
      if (ImGui::Button("Export this day")) export_.start(export_options(export_dir_));
      const auto [message, failed] = export_.result();
      if (!message.empty()) ImGui::TextColored(failed ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.6f, 1, 0.6f, 1), "%s", message.c_str());
    }
  }
  ImGui::End();
}

void GuiApp::draw_bottom_panel() {
  const float width = static_cast<float>(fb_width_) / fb_scale_, height = static_cast<float>(fb_height_) / fb_scale_;
  ImGui::SetNextWindowPos(ImVec2(0, height - kBottomHeight));
  ImGui::SetNextWindowSize(ImVec2(width, kBottomHeight));
  ImGui::Begin("timeline", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  const float plot_width = std::min(400.0f, 0.33f * width), sun_width = 230;
  const float child_height = kBottomHeight - 42;
  ImGui::BeginChild("sun", ImVec2(sun_width, child_height));
  draw_compass(child_height - 2 * ImGui::GetTextLineHeightWithSpacing() - 4);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("time", ImVec2(width - plot_width - sun_width - 32, child_height));
  draw_timeline(ImGui::GetContentRegionAvail().x);
  const Microseconds minute = std::chrono::minutes{1}, hour = std::chrono::hours{1};
  if (ImGui::Button("-1 h")) timeline_->step(-hour);
  ImGui::SameLine();
  if (ImGui::Button("-1 min")) timeline_->step(-minute);
  ImGui::SameLine();
  if (ImGui::Button(timeline_->playing() ? "Pause" : "Play", ImVec2(60, 0))) timeline_->set_playing(!timeline_->playing());
  ImGui::SameLine();
  if (ImGui::Button("+1 min")) timeline_->step(minute);
  ImGui::SameLine();
  if (ImGui::Button("+1 h")) timeline_->step(hour);
  ImGui::SameLine();
  float speed = static_cast<float>(timeline_->speed_min_per_s());
  ImGui::SetNextItemWidth(180);
  if (ImGui::SliderFloat("min/s", &speed, 0.1f, 240.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) timeline_->set_speed(speed);

  std::string date_text = format_date(timeline_->date());
  ImGui::SetNextItemWidth(110);
  if (ImGui::InputText("date", &date_text, ImGuiInputTextFlags_EnterReturnsTrue)) {
    try {
      timeline_->set_date(parse_date(date_text));
    } catch (const InputError&) {  // the field shows the shown date again
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("-1 day")) timeline_->set_date(civil_from_days(days_from_civil(timeline_->date()) - date::days{1}));
  ImGui::SameLine();
  if (ImGui::Button("+1 day")) timeline_->set_date(next_day(timeline_->date()));
  ImGui::SameLine();
  int doy = gui::day_of_year(timeline_->date());
  ImGui::SetNextItemWidth(-80);
  if (ImGui::SliderInt("day of year", &doy, 1, gui::days_in_year(timeline_->date().year)))
    timeline_->set_date(gui::date_of_day_of_year(timeline_->date().year, doy));
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("plot", ImVec2(plot_width, child_height));
  draw_pane_plot(ImGui::GetContentRegionAvail());
  ImGui::EndChild();

  // Status line.
  ImGui::Separator();
  const Instant t = timeline_->now();
  const SolarPosition& sun = frame_ ? frame_->sun : SolarPosition{};
  ImGui::Text("%s  |  UTC %s  |  %s  |  sun azimuth %.2f deg, elevation %.2f deg  |  %.1f ms/frame%s",
              format_iso8601(t, timeline_->zone()).c_str(), format_iso8601(t, Zone::utc()).c_str(), timeline_->zone().name().c_str(),
              sun.azimuth_deg, sun.elevation_deg, shown_ms_, series_worker_.busy() ? "  |  computing the day..." : "");
  ImGui::End();
}

void GuiApp::draw_timeline(float width) {
  ImGuiIO& io = ImGui::GetIO();
  const float h = 54, band = 26;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##timeline", ImVec2(width, h));
  const double day_h = timeline_->day_hours();
  const auto x_of = [&](double hours) { return p0.x + static_cast<float>(hours / day_h) * width; };
  const auto hours_at = [&](float x) { return static_cast<double>((x - p0.x) / width) * day_h; };
  if (ImGui::IsItemActive()) timeline_->scrub_to_hours(hours_at(io.MousePos.x));  // scrubbing pauses
  if (ImGui::IsItemHovered()) {
    const Instant t = timeline_->day().begin + Microseconds{std::llround(std::clamp(hours_at(io.MousePos.x), 0.0, day_h) * 3.6e9)};
    ImGui::SetTooltip("%s", format_local_clock(t, timeline_->zone(), false).c_str());
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  // The sky over the day: night, twilight, low sun, day, from the sun's track.
  for (std::size_t i = 0; i + 1 < track_.size(); ++i) {
    const double el = 0.5 * (track_[i].elevation_deg + track_[i + 1].elevation_deg);
    const ImU32 c = el < -6 ? IM_COL32(18, 22, 44, 255) : el < 0 ? IM_COL32(70, 55, 100, 255)
                    : el < 10 ? IM_COL32(190, 120, 60, 255) : IM_COL32(80, 135, 200, 255);
    dl->AddRectFilled(ImVec2(x_of(track_[i].hours), p0.y), ImVec2(x_of(track_[i + 1].hours) + 1, p0.y + band), c);
  }
  // Local clock hours (a DST day has 23 or 25).
  const LocalTime midnight = timeline_->zone().to_local(timeline_->day().begin);
  for (int k = 0; k <= 25; ++k) {
    const Instant t = timeline_->zone().to_utc(midnight + std::chrono::hours{k}, Choose::earliest);
    if (t < timeline_->day().begin || t > timeline_->day().end) continue;
    const float x = x_of(std::chrono::duration<double, std::ratio<3600>>(t - timeline_->day().begin).count());
    dl->AddLine(ImVec2(x, p0.y + band), ImVec2(x, p0.y + band + (k % 3 == 0 ? 7.0f : 4.0f)), IM_COL32(200, 200, 200, 255));
    if (k % 3 == 0 && k < 24) {
      char label[8];
      std::snprintf(label, sizeof label, "%02d", k);
      dl->AddText(ImVec2(x + 2, p0.y + band + 6), IM_COL32(200, 200, 200, 255), label);
    }
  }
  const auto marker = [&](Instant t, ImU32 colour, const char* label) {
    const float x = x_of(std::chrono::duration<double, std::ratio<3600>>(t - timeline_->day().begin).count());
    dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p0.y + band), colour, 2.0f);
    dl->AddText(ImVec2(x + 3, p0.y + 1), colour, label);
  };
  for (Instant t : events_.sunrises) marker(t, IM_COL32(255, 170, 60, 255), "sunrise");
  if (events_.transit) marker(*events_.transit, IM_COL32(255, 240, 120, 255), "transit");
  for (Instant t : events_.sunsets) marker(t, IM_COL32(255, 90, 70, 255), "sunset");
  const float xn = x_of(timeline_->hours());
  dl->AddLine(ImVec2(xn, p0.y - 2), ImVec2(xn, p0.y + h - 4), IM_COL32(255, 255, 255, 255), 2.0f);
  dl->AddTriangleFilled(ImVec2(xn - 6, p0.y + h - 2), ImVec2(xn + 6, p0.y + h - 2), ImVec2(xn, p0.y + h - 10), IM_COL32(255, 255, 255, 255));
}

void GuiApp::draw_compass(float size) {
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("##compass", ImVec2(size, size));
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 c(p0.x + size / 2, p0.y + size / 2);
  const float r = size / 2 - 14;
  constexpr double deg = std::numbers::pi / 180;
  const auto at = [&](double az, double el) {
    const float rr = r * static_cast<float>(std::clamp(90.0 - el, 0.0, 100.0) / 90.0);
    return ImVec2(c.x + rr * static_cast<float>(std::sin(az * deg)), c.y - rr * static_cast<float>(std::cos(az * deg)));
  };
  dl->AddCircleFilled(c, r, IM_COL32(30, 34, 48, 255), 48);
  for (double el : {0.0, 30.0, 60.0}) dl->AddCircle(c, r * static_cast<float>((90 - el) / 90), IM_COL32(90, 90, 110, 255), 48);
  const std::pair<double, const char*> cardinal[] = {{0, "N"}, {90, "E"}, {180, "S"}, {270, "W"}};
  for (const auto& [az, label] : cardinal) {
    const ImVec2 q = at(az, -10);
    dl->AddText(ImVec2(q.x - 3, q.y - 7), IM_COL32(220, 220, 220, 255), label);
  }
  if (scene_.windows.empty()) return;
  // Window facings (outward normals): the sun shines in when it is on that side.
  const int focus_pane = hovered_ >= 0 ? hovered_ : pinned_;
  const int focus = focus_pane >= 0 ? scene_.panes[static_cast<std::size_t>(focus_pane)].window : 0;
  for (std::size_t w = 0; w < scene_.windows.size(); ++w) {
    const bool on = static_cast<int>(w) == focus;
    dl->AddLine(c, at(scene_.windows[w].facing_azimuth_deg, 0), on ? IM_COL32(120, 220, 255, 255) : IM_COL32(80, 110, 130, 255),
                on ? 2.5f : 1.0f);
  }
  // The sun's track above the horizon, and the sun now.
  for (std::size_t i = 0; i + 1 < track_.size(); ++i) {
    if (track_[i].elevation_deg < 0 || track_[i + 1].elevation_deg < 0) continue;
    dl->AddLine(at(track_[i].azimuth_deg, track_[i].elevation_deg), at(track_[i + 1].azimuth_deg, track_[i + 1].elevation_deg),
                IM_COL32(230, 200, 80, 200), 1.5f);
  }
  if (frame_) {
    const SolarPosition& s = frame_->sun;
    if (s.elevation_deg >= 0) dl->AddCircleFilled(at(s.azimuth_deg, s.elevation_deg), 6, IM_COL32(255, 220, 60, 255));
    else dl->AddCircle(at(s.azimuth_deg, -5), 6, IM_COL32(160, 160, 160, 255));
    const Window& w = scene_.windows[static_cast<std::size_t>(focus)];
    const double inc = incidence_angle_deg(s, w.tilt_deg, w.facing_azimuth_deg);
    ImGui::Text("%s faces %.0f deg", w.name.c_str(), w.facing_azimuth_deg);
    ImGui::Text("sun incidence %.1f deg%s", inc, s.elevation_deg < 0 ? " (down)" : inc > 90 ? " (behind)" : "");
  }
}

void GuiApp::draw_pane_plot(ImVec2 size) {
  if (pinned_ < 0) {
    ImGui::TextDisabled("Click a pane to pin its luminance over the day.");
    return;
  }
  const auto i = static_cast<std::size_t>(pinned_);
  const Pane& p = scene_.panes[i];
  if (!day_) {
    ImGui::Text("%s (%s)", p.id.c_str(), p.glass.c_str());
    ImGui::TextDisabled("computing the day's series...");
    return;
  }
  const std::vector<double>& v = day_->luminance_cd_m2[i];
  const double peak = std::max(day_->peak(i), 1e-9);
  const std::size_t at_peak = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  const Instant t_peak = day_->day.begin + Microseconds{std::llround(day_->hours[at_peak] * 3.6e9)};
  ImGui::Text("%s (%s) peak %.3g cd/m2 %s", p.id.c_str(), p.glass.c_str(), peak,
              format_local_clock(t_peak, timeline_->zone(), false).c_str());
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 s(size.x, size.y - ImGui::GetTextLineHeightWithSpacing() - 4);
  ImGui::InvisibleButton("##plot", s);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(p0, ImVec2(p0.x + s.x, p0.y + s.y), IM_COL32(24, 26, 32, 255));
  const double day_h = std::chrono::duration<double, std::ratio<3600>>(day_->day.end - day_->day.begin).count();
  const auto pt = [&](double h, double y) {
    return ImVec2(p0.x + static_cast<float>(h / day_h) * s.x, p0.y + s.y - 2 - static_cast<float>(y / peak) * (s.y - 6));
  };
  for (std::size_t k = 0; k + 1 < v.size(); ++k)
    dl->AddLine(pt(day_->hours[k], v[k]), pt(day_->hours[k + 1], v[k + 1]), IM_COL32(120, 200, 255, 255), 1.5f);
  const float xn = pt(timeline_->hours(), 0).x;
  dl->AddLine(ImVec2(xn, p0.y), ImVec2(xn, p0.y + s.y), IM_COL32(255, 255, 255, 200), 1.0f);
  if (series_now_) dl->AddCircleFilled(pt(timeline_->hours(), series_now_->panes[i].luminance_cd_m2), 4, IM_COL32(255, 255, 255, 255));
  if (ImGui::IsItemHovered()) {
    const double h = std::clamp((ImGui::GetIO().MousePos.x - p0.x) / s.x * day_h, 0.0, day_h);
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::lround(h / (kSeriesStep.count() / 3.6e9))));
    const Instant t = day_->day.begin + Microseconds{std::llround(day_->hours[k] * 3.6e9)};
    ImGui::SetTooltip("%s  %.4g cd/m2", format_local_clock(t, timeline_->zone(), false).c_str(), v[k]);
  }
}

// ------------------------------------------------------------------------------------ render, capture

void GuiApp::render_frame() {
  if (draw_dirty_) {
    renderer_->draw(frame_->lighting);
    draw_dirty_ = false;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_width_, fb_height_);
  glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  display_->draw(renderer_->framebuffer(), viewport_, exposure_ev());
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

void GuiApp::capture(const std::string& path) {
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(fb_width_) * static_cast<std::size_t>(fb_height_));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, fb_width_, fb_height_, GL_RGB, GL_UNSIGNED_BYTE, rgb.data());
  gpu::check_gl("screenshot");
  const std::size_t row = 3 * static_cast<std::size_t>(fb_width_);
  for (int y = 0; y < fb_height_ / 2; ++y)
    std::swap_ranges(rgb.begin() + static_cast<std::ptrdiff_t>(y * row), rgb.begin() + static_cast<std::ptrdiff_t>((y + 1) * row),
                     rgb.begin() + static_cast<std::ptrdiff_t>((fb_height_ - 1 - y) * row));
  write_png_rgb8(path, fb_width_, fb_height_, rgb);
  std::printf("screenshot %s: %dx%d, viewport %d %d %d %d (x y width height from the top left), exposure %.6f EV, %s\n",
              path.c_str(), fb_width_, fb_height_, viewport_.x, fb_height_ - viewport_.y - viewport_.height, viewport_.width,
              viewport_.height, exposure_ev(), format_iso8601(timeline_->now(), timeline_->zone()).c_str());
  std::fflush(stdout);
}

// ----------------------------------------------------------------------------------------- the loop

void GuiApp::run() {
  GLFWwindow* window = context_.glfw_window();
  auto last = Clock::now();
  const auto started = last;
  bool finishing = false;
  while (!glfwWindowShouldClose(window)) {
    const auto t0 = Clock::now();
    const double real_dt = seconds(t0 - last);
    last = t0;
    relit_this_frame_ = false;
    glfwPollEvents();

    int w = 0, h = 0, ww = 0, wh = 0;
    glfwGetFramebufferSize(window, &w, &h);
    glfwGetWindowSize(window, &ww, &wh);
    fb_width_ = std::max(1, w), fb_height_ = std::max(1, h);
    fb_scale_ = ww > 0 ? static_cast<float>(fb_width_) / static_cast<float>(ww) : 1.0f;
    const int left = static_cast<int>(kPanelWidth * fb_scale_), bottom = static_cast<int>(kBottomHeight * fb_scale_);
    viewport_ = {left, bottom, std::max(1, fb_width_ - left), std::max(1, fb_height_ - bottom)};
    if (renderer_ && (renderer_->width() != viewport_.width || renderer_->height() != viewport_.height)) {
      renderer_->resize(viewport_.width, viewport_.height);
      draw_dirty_ = true;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (scripted_mouse_) ImGui::GetIO().MousePos = *scripted_mouse_;
    ImGui::NewFrame();
    refresh_frame();
    run_script();
    timeline_->advance(scripted_ ? kFixedDt : real_dt);
    refresh_frame();
    handle_viewport_input();
    draw_ui();
    refresh_frame();  // what the UI changed shows in this frame
    render_frame();

    for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
      ++gl_errors_;
      std::fprintf(stderr, "vitrail: GL error 0x%04x in frame %ld\n", e, frame_number_);
    }
    for (const std::string& m : gpu::take_gl_debug_errors()) {
      ++gl_errors_;
      std::fprintf(stderr, "vitrail: GL error in frame %ld: %s\n", frame_number_, m.c_str());
    }
    if (pending_shot_) {
      capture(*pending_shot_);
      pending_shot_.reset();
    }
    ++frame_number_;
    const bool script_done = script_pos_ >= script_.size() && wait_frames_ == 0 && !wait_export_;
    if (quit_ || (options_.quit_after_frames > 0 && frame_number_ >= options_.quit_after_frames && script_done)) finishing = true;
    if (finishing) {
      // The final screenshot waits for the day's series (the exposure and the pinned plot come from it).
      const bool ready = day_ != nullptr && !series_worker_.busy();
      if (options_.screenshot && !ready && seconds(Clock::now() - started) < 120) {
        glfwSwapBuffers(window);
        continue;
      }
      if (options_.screenshot) capture(*options_.screenshot);
      break;
    }
    glfwSwapBuffers(window);
    const double ms = 1e3 * seconds(Clock::now() - t0);
    frame_ms_.push_back(ms);
    if (relit_this_frame_) relit_ms_.push_back(ms);
    // The status line: the median of the last 30 frames (one slow frame, a rebuild, does not stick).
    std::vector<double> recent(frame_ms_.end() - static_cast<std::ptrdiff_t>(std::min<std::size_t>(30, frame_ms_.size())), frame_ms_.end());
    std::nth_element(recent.begin(), recent.begin() + static_cast<std::ptrdiff_t>(recent.size() / 2), recent.end());
    shown_ms_ = recent[recent.size() / 2];
  }
  if (export_.running()) {
    std::fprintf(stderr, "vitrail: note: the export was cancelled; export into the same folder again to continue it\n");
    export_.cancel();
  }
  export_.wait();

  const auto stats = [](std::vector<double> v, const char* what) {
    if (v.empty()) return;
    std::sort(v.begin(), v.end());
    double sum = 0;
    for (double x : v) sum += x;
    const double mean = sum / static_cast<double>(v.size());
    std::printf("%s: %zu frames, mean %.2f ms (%.1f fps), median %.2f ms, p95 %.2f ms\n", what, v.size(), mean, 1e3 / mean,
                v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 95 / 100)]);
  };
  stats(frame_ms_, "frame time");
  stats(relit_ms_, "frame time, frames that re-lit the scene");
  std::printf("gl errors: %d\n", gl_errors_);
  if (gl_errors_ > 0) throw std::runtime_error(std::to_string(gl_errors_) + " GL errors during the run (see above)");
}

}  // namespace

void run_gui(const GuiOptions& options) {
  GuiApp app(options, prepare(options));
  app.run();
}

}  // namespace vitrail::app
