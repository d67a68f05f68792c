#include "app/gui_app.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include "app/image_io.h"
#include "core/error.h"
#include "core/false_color.h"
#include "core/haze.h"
#include "core/text.h"

namespace vitrail::app {
namespace gui {

namespace {
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }
}  // namespace

Startup prepare(const GuiOptions& o) {
  if (o.width < 200 || o.height < 200 || o.width > 8192 || o.height > 8192)
    throw InputError("--width/--height must be 200..8192 screen coordinates");
  if (o.screenshot && std::filesystem::path(*o.screenshot).extension() != ".png")
    throw InputError("--screenshot '" + *o.screenshot + "': the file must end in .png");
  Startup s;
  if (o.script) s.script = load_script(*o.script);
  s.scene = load_scene(resolve_scene(o.scene));
  s.camera = view_camera(s.scene, o.view);
  s.haze = parse_haze(o.haze);
  if (o.script) check_script_views(s.script, s.scene, *o.script);
  s.site = s.scene.site;
  s.site_label = "scene: " + s.scene.site.name;
  if (o.site) {
    s.site = parse_site_spec(*o.site);
    s.site_label = *o.site;
  }
  if (o.fidelity) {
    Fidelity::preset_named(*o.fidelity);
    s.fidelity = *o.fidelity;
  }
  s.optics = parse_optics_model(o.optics);
  s.exposure = parse_exposure(o.exposure);
  s.adaptation = parse_adaptation(o.adaptation);
  s.glare = parse_glare(o.glare);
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
      exposure_(s.exposure),
      adaptation_(s.adaptation),
      false_color_(o.false_color),
      glare_age_(s.glare),
      glare_(s.glare.has_value()),
      haze_(s.haze),
      camera_(s.camera),
      context_(gpu::GlContext::window(o.width, o.height, "vitrail", true)),
      script_(std::move(s.script)) {
  scene_.site = s.site;
  plan_camera_ = view_camera(scene_, "plan");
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
  fo.sky = sky_;
  const bool had = pipeline_ != nullptr;
  const RenderFeatures old = had ? pipeline_->features() : RenderFeatures{};
  pipeline_.reset();
  meter_.reset();  // it meters with the pipeline's features
  pipeline_ = std::make_unique<FramePipeline>(scene_, fo);
  const RenderFeatures& f = pipeline_->features();
  const bool same = had && f.sky == old.sky && f.cames == old.cames && f.lobe == old.lobe &&
                    f.thickness_noise == old.thickness_noise && f.ripple == old.ripple && f.streaks == old.streaks &&
                    f.seeds == old.seeds;
  if (!renderer_ || !same) {
    renderer_.reset();
    gpu::InteriorOptions interior;
    interior.haze = haze_;
    renderer_ = std::make_unique<gpu::Renderer>(scene_, f, std::max(1, viewport_.width), std::max(1, viewport_.height), interior);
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
  if (exposure_.mode == ExposureSetting::Mode::auto_fixed) auto_ev_.reset();
  FrameOptions fo;
  fo.optics = optics_;
  fo.sky = sky_;
  series_worker_.start(scene_, fo, date, kSeriesStep, camera_, viewport_.width, viewport_.height);
  day_dirty_ = false;
}

void GuiApp::refresh_frame() {
  if (pipeline_dirty_) rebuild_pipeline();
  if (day_dirty_ || track_date_ != timeline_->date()) start_day_work();
  if (auto s = series_worker_.take()) {
    day_ = s;
    // One exposure for the day, from the glass in view over its instants (`vitrail timelapse`'s
    // auto-fixed), metered for the camera and viewport the day's work started with.
    if (exposure_.mode == ExposureSetting::Mode::auto_fixed) {
      std::vector<double> elevation;
      for (const SolarPosition& sun : day_->sun) elevation.push_back(sun.elevation_deg);
      auto_ev_ = fixed_ev100(day_->key_cd_m2, elevation).value_or(0.0);
    }
  }
  if (!frame_ || frame_time_ != timeline_->now()) {
    frame_time_ = timeline_->now();
    frame_ = pipeline_->at(frame_time_);
    series_now_.reset();
    draw_dirty_ = true;
    relit_this_frame_ = true;
    if (exposure_.mode == ExposureSetting::Mode::adapt) adapt_exposure();
  }
  if (!series_now_ && (hovered_ >= 0 || pinned_ >= 0)) series_now_ = series_frame(*pipeline_, *frame_);
  if (exposure_.mode == ExposureSetting::Mode::auto_fixed && !auto_ev_) {
    // Until the day's series arrives: this frame's own key (a dark frame is black at any EV100).
    const auto key = meter().key(frame_->lighting);
    auto_ev_ = key ? ev100_from_average_luminance(*key) : 0.0;
  }
  if (exposure_.mode == ExposureSetting::Mode::adapt && !adapt_time_) adapt_exposure();  // just switched to adapt
}

void GuiApp::adapt_exposure() {
  const auto key = meter().key(frame_->lighting);
  // As adapted_ev100(): a frame without lit glass holds the exposure; the time between shown instants
  // (forward or back, a drag or playback) is the simulated time the eye had.
  if (key && auto_ev_ && adapt_time_) {
    const double dt = std::abs(std::chrono::duration<double>(frame_time_ - *adapt_time_).count());
    auto_ev_ = adapt_ev100(*auto_ev_, *key, dt, exposure_.adapt_seconds);
  } else if (key) {
    auto_ev_ = ev100_from_average_luminance(*key);
  }
  adapt_time_ = frame_time_;
}

void GuiApp::set_exposure(const ExposureSetting& exposure) {
  exposure_ = exposure;
  auto_ev_.reset();
  adapt_time_.reset();
  if (exposure_.mode == ExposureSetting::Mode::auto_fixed) day_dirty_ = true;  // meter the day from this view
}

const ExposureMeter& GuiApp::meter() {
  const bool same = meter_ && meter_camera_ == camera_ && meter_width_ == viewport_.width && meter_height_ == viewport_.height;
  if (!same) {
    meter_ = std::make_unique<ExposureMeter>(scene_, camera_, pipeline_->features(), viewport_.width, viewport_.height);
    meter_camera_ = camera_, meter_width_ = viewport_.width, meter_height_ = viewport_.height;
  }
  return *meter_;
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

void GuiApp::set_camera(const Camera& camera) {
  camera_ = camera;
  renderer_->set_camera(camera_);
  draw_dirty_ = true;
}

void GuiApp::set_plan(bool on) {
  if (on) {
    if (!plan_) plan_ = PlanSaved{camera_, false_color_};
    set_camera(view_camera(scene_, "plan"));
    false_color_ = true;
  } else if (plan_) {
    set_camera(plan_->camera);
    false_color_ = plan_->false_color;
    plan_.reset();
  }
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

TimelapseSettings GuiApp::export_options(const std::string& dir) const {
  // The engine's typed settings, built from the GUI's own values (nothing formatted to be parsed back).
  TimelapseSettings t;
  t.scene = base_.file;
  t.date = timeline_->date();
  t.step = {std::chrono::minutes{export_step_min_}, std::to_string(export_step_min_) + "min"};
  t.out = dir;
  if (!fidelity_.empty()) t.fidelity = Fidelity::preset_named(fidelity_);
  t.frames = FrameSet{};
  t.frames.set(FrameSet::exr, export_exr_);
  t.frames.set(FrameSet::png, export_png_);
  t.frames.set(FrameSet::mp4, export_mp4_);
  t.exposure = exposure_;
  t.adaptation = adaptation_;
  t.glare = glare_ ? glare_age_.value_or(kGlareDefaultAge) : std::optional<double>{};
  t.optics = optics_;
  t.sky = sky_;  // the sky panel's choice (an EPW sky holds its file)
  t.site = scene_.site;
  t.camera = camera_;
  t.jobs = 1;  // leave the other core to the GUI
  t.resume = true;  // an export stopped by Cancel (or by closing the window) continues into the same folder
  return t;
}


// ------------------------------------------------------------------------------------ render, capture

void GuiApp::render_frame() {
  if (draw_dirty_) {
    renderer_->draw(frame_->lighting);
    draw_dirty_ = false;
    // The eye's adaptation to the stone in view, as `vitrail render` takes it from its frame (the white's
    // scale does not matter: radiance here, cd/m² there): read back only when the frame was redrawn
    // (about 10 MB at 940×510).
    adapt_ = {};
    if (renderer_->interior() && adaptation_ != AdaptationMode::none && scene_.interior) {
      const std::vector<float> rgba = renderer_->framebuffer().read_rgba();
      const std::vector<std::int32_t> surface = renderer_->framebuffer().read_int();
      adapt_ = frame_adaptation(frame_->lighting.interior, in_view(rgba, surface, scene_.interior->mean_reflectance, 4),
                                adaptation_);
    }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb_width_, fb_height_);
  glClearColor(0.06f, 0.06f, 0.07f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (false_color_)
    display_->draw_false_color(renderer_->framebuffer(), viewport_, false_color_scale_for_ev100(ev100()));
  else if (glare_ && camera_ != plan_camera_) {
    // The eye's glare (core/glare.h) for the camera shown, as `vitrail render` gives its PNG; not on the
    // plan (a map from above) nor in false colour (a measurement).
    const GlareKernel kernel =
        view_glare_kernel(camera_.fov_deg, renderer_->framebuffer().height(), glare_age_.value_or(kGlareDefaultAge));
    display_->draw(renderer_->framebuffer(), viewport_, ev100(), adapt_, &kernel);
  } else {
    display_->draw(renderer_->framebuffer(), viewport_, ev100(), adapt_);
  }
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
  std::printf("screenshot %s: %dx%d, viewport %d %d %d %d (x y width height from the top left), EV100 %.6f, %s\n",
              path.c_str(), fb_width_, fb_height_, viewport_.x, fb_height_ - viewport_.y - viewport_.height, viewport_.width,
              viewport_.height, ev100(), format_iso8601(timeline_->now(), timeline_->zone()).c_str());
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
    const int left = static_cast<int>(panel_width() * fb_scale_), bottom = static_cast<int>(bottom_height() * fb_scale_);
    viewport_ = {left, bottom, std::max(1, fb_width_ - left), std::max(1, fb_height_ - bottom)};
    if (renderer_ && (renderer_->width() != viewport_.width || renderer_->height() != viewport_.height)) {
      renderer_->resize(viewport_.width, viewport_.height);
      draw_dirty_ = true;
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    if (scripted_mouse_) ImGui::GetIO().MousePos = *scripted_mouse_;
    ImGui::GetIO().FontGlobalScale = font_scale_;
    ImGui::NewFrame();
    refresh_frame();
    run_script();
    timeline_->advance(scripted_ ? kFixedDt : real_dt);
    refresh_frame();
    handle_viewport_input();
    draw_ui();
    apply_pushed();   // what the panels and the viewport pushed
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


}  // namespace gui

void run_gui(const GuiOptions& options) {
  gui::GuiApp app(options, gui::prepare(options));
  app.run();
}

}  // namespace vitrail::app
