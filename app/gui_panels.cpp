// The GUI's ImGui panels (left: site, quality, view, pane, export; bottom: sun compass, timeline, pinned
// plot, status line) and the viewport's mouse and keys (docs/gui.md "The window").
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "app/gui_app.h"  // before imgui_stdlib.h, which needs imgui.h

#include <imgui_stdlib.h>
#include "app/chart_common.h"
#include "core/error.h"
#include "core/false_color.h"
#include "core/sites.h"
#include "core/glass_colour.h"

namespace vitrail::app::gui {

namespace {
constexpr ImU32 kHoverOutline = IM_COL32(255, 214, 0, 255), kPinnedOutline = IM_COL32(0, 220, 255, 255);
}  // namespace

void GuiApp::handle_viewport_input() {
  ImGuiIO& io = ImGui::GetIO();
  const float top = 0, left = panel_width(), right = static_cast<float>(fb_width_) / fb_scale_,
              bottom = static_cast<float>(fb_height_) / fb_scale_ - bottom_height();
  const ImVec2 m = scripted_mouse_ ? *scripted_mouse_ : io.MousePos;
  const bool inside = m.x >= left && m.x < right && m.y >= top && m.y < bottom;
  const bool free_mouse = !io.WantCaptureMouse || scripted_mouse_.has_value();
  const int was = hovered_;
  hovered_ = inside && free_mouse ? pick(m) : -1;
  if (hovered_ != was && hovered_ >= 0) series_now_.reset();
  if (inside && !io.WantCaptureMouse) {
    // Each as the script's action (apply(), gui_script.cpp).
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 2.0f)) push(action::Orbit{-0.25 * io.MouseDelta.x, 0.25 * io.MouseDelta.y});
    if (io.MouseWheel != 0) push(action::Zoom{std::exp(-0.1 * io.MouseWheel)});
    // A click (released without a drag) pins the pane under the mouse.
    if (ImGui::IsMouseReleased(ImGuiMouseButton_Left) && io.MouseDragMaxDistanceSqr[0] < 4.0f) push(action::Click{});
  }
  // Ctrl + / Ctrl - / Ctrl 0: the font scale, also while a text field has the keyboard.
  if (io.KeyCtrl) {
    if (ImGui::IsKeyPressed(GLFW_KEY_EQUAL) || ImGui::IsKeyPressed(GLFW_KEY_KP_ADD)) push(action::FontScale{std::nullopt, 1});
    if (ImGui::IsKeyPressed(GLFW_KEY_MINUS) || ImGui::IsKeyPressed(GLFW_KEY_KP_SUBTRACT)) push(action::FontScale{std::nullopt, -1});
    if (ImGui::IsKeyPressed(GLFW_KEY_0) || ImGui::IsKeyPressed(GLFW_KEY_KP_0)) push(action::FontScale{1.0, 0});
  }
  if (!io.WantCaptureKeyboard) {
    const std::pair<ImGuiKey, GuiKey> keys[] = {
        {ImGuiKey_Space, GuiKey::space},   {ImGuiKey_LeftArrow, GuiKey::left}, {ImGuiKey_RightArrow, GuiKey::right},
        {ImGuiKey_UpArrow, GuiKey::up},    {ImGuiKey_DownArrow, GuiKey::down}, {ImGuiKey_PageUp, GuiKey::page_up},
        {ImGuiKey_PageDown, GuiKey::page_down}};
    for (const auto& [imgui_key, key] : keys)
      if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(imgui_key))) push(action::Key{key, io.KeyShift});
  }
}

void GuiApp::set_font_scale(double scale) {
  font_scale_ = static_cast<float>(std::clamp(std::isfinite(scale) ? scale : 1.0, kMinFontScale, kMaxFontScale));
}

// The pane's outline over the viewport: its polygon through the renderer's camera, clipped to the
// viewport; nothing when a corner lies behind the eye.
void GuiApp::draw_pane_outline(int pane, ImU32 colour, float thickness) {
  if (!renderer_ || pane < 0 || static_cast<std::size_t>(pane) >= scene_.panes.size()) return;
  const Pane& p = scene_.panes[static_cast<std::size_t>(pane)];
  const Window& w = scene_.windows[static_cast<std::size_t>(p.window)];
  const CameraModel& cam = renderer_->camera();
  std::vector<ImVec2> points;
  for (const glm::dvec2& q : p.polygon) {
    const glm::dvec3 world = w.frame.to_world(w.center, q);
    if (glm::dot(world - cam.position, cam.forward) <= cam.near_m) return;
    points.push_back(project_to_window(world));
  }
  if (points.size() < 2) return;
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  dl->PushClipRect(ImVec2(panel_width(), 0),
                   ImVec2(static_cast<float>(fb_width_) / fb_scale_, static_cast<float>(fb_height_) / fb_scale_ - bottom_height()));
  dl->AddPolyline(points.data(), static_cast<int>(points.size()), IM_COL32(0, 0, 0, 200), ImDrawFlags_Closed, thickness + 2.0f);
  dl->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_Closed, thickness);
  dl->PopClipRect();
}

void GuiApp::draw_ui() {
  draw_left_panel();
  draw_bottom_panel();
  // The pinned pane outlined in cyan, the hovered one in yellow (drawn last: on top).
  if (pinned_ >= 0 && pinned_ != hovered_) draw_pane_outline(pinned_, kPinnedOutline, 2.0f);
  if (hovered_ >= 0) draw_pane_outline(hovered_, kHoverOutline, 2.5f);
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
  ImGui::SetNextWindowSize(ImVec2(panel_width(), height - bottom_height()));
  ImGui::Begin("vitrail", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::TextWrapped("%s", base_.file.filename().string().c_str());
  ImGui::TextWrapped("%s (%s)", scene_.site.name.c_str(), scene_.site.zone.c_str());

  if (ImGui::CollapsingHeader("Site")) {
    const std::string scene_label = "scene: " + base_.site.name;
    if (ImGui::BeginCombo("site", site_label_.c_str())) {
      if (ImGui::Selectable(scene_label.c_str(), site_label_ == scene_label)) set_site(base_.site, scene_label);
      for (const BundledSite& s : bundled_sites()) {
        const std::string id(s.id);
        if (ImGui::Selectable((id + " - " + std::string(s.name)).c_str(), site_label_ == id)) push(action::Site{id});
      }
      ImGui::EndCombo();
    }
    ImGui::InputDouble("latitude", &custom_lat_, 0, 0, "%.4f");
    ImGui::InputDouble("longitude", &custom_lon_, 0, 0, "%.4f");
    ImGui::InputDouble("elevation m", &custom_elev_, 0, 0, "%.0f");
    ImGui::InputText("zone", &custom_zone_);
    if (ImGui::Button("Use this place")) {
      try {
        const SceneSite s = custom_scene_site(custom_lat_, custom_lon_, custom_elev_, custom_zone_);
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
      if (ImGui::Selectable(scene_preset.c_str(), fidelity_.empty())) push(action::FidelityPreset{""});  // the scene's
      for (const char* p : {"draft", "balanced", "reference"})
        if (ImGui::Selectable(p, fidelity_ == p)) push(action::FidelityPreset{p});
      ImGui::EndCombo();
    }
    int optics = optics_ == OpticsModel::paper ? 0 : 1;
    ImGui::Text("optics");
    ImGui::SameLine();
    bool changed = ImGui::RadioButton("paper (eq. 7)", &optics, 0);
    ImGui::SameLine();
    changed |= ImGui::RadioButton("full", &optics, 1);
    if (changed) push(action::Optics{optics == 0 ? OpticsModel::paper : OpticsModel::full});
    // The sky: clear | overcast | cie:N | epw, and a weather file's path (`--sky`, `--weather`).
    ImGui::InputText("sky", &sky_text_);
    ImGui::InputText("weather .epw", &weather_path_);
    if (ImGui::Button("Use this sky")) {
      try {
        const auto given = [](const std::string& t) { return t.empty() ? std::nullopt : std::optional<std::string>(t); };
        sky_ = parse_sky_choice(given(weather_path_.empty() || sky_text_ != "clear" ? sky_text_ : std::string()), given(weather_path_));
        sky_error_.clear();
        pipeline_dirty_ = true;
      } catch (const InputError& e) {
        sky_error_ = e.what();
      }
    }
    if (!sky_error_.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", sky_error_.c_str());
    using Mode = ExposureSetting::Mode;
    int mode = exposure_.mode == Mode::auto_fixed ? 0 : exposure_.mode == Mode::adapt ? 1 : 2;
    ImGui::Text("exposure");
    ImGui::SameLine();
    bool picked = ImGui::RadioButton("the day", &mode, 0);
    ImGui::SameLine();
    picked |= ImGui::RadioButton("adapt", &mode, 1);
    ImGui::SameLine();
    picked |= ImGui::RadioButton("fixed", &mode, 2);
    if (picked) {
      ExposureSetting e;
      e.mode = mode == 0 ? Mode::auto_fixed : mode == 1 ? Mode::adapt : Mode::fixed;
      e.ev100 = ev100();  // fixed starts from what is shown
      push(action::Exposure{e});
    }
    float ev = static_cast<float>(ev100());
    ImGui::BeginDisabled(exposure_.automatic());
    if (ImGui::SliderFloat("EV100", &ev, 0.0f, 22.0f, "%.2f")) {
      ExposureSetting e = exposure_;
      e.ev100 = ev;
      push(action::Exposure{e});
    }
    ImGui::EndDisabled();
    ImGui::Checkbox("glare", &glare_);
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("The eye's disability glare around bright glass (CIE 146:2002, a %.0f-year-old's eye)",
                        glare_age_.value_or(kGlareDefaultAge));
    ImGui::Checkbox("false colour (log cd/m2)", &false_color_);
    if (false_color_) {
      // The legend: the scale of the exposure shown, top band first, a label at each decade.
      const FalseColorScale scale = false_color_scale_for_ev100(ev100());
      for (int b = scale.bands() - 1; b >= 0; --b) {
        const auto c = false_color_band_rgb8(b, scale);
        ImGui::ColorButton(("##band" + std::to_string(b)).c_str(), ImVec4(c[0] / 255.0f, c[1] / 255.0f, c[2] / 255.0f, 1.0f),
                           ImGuiColorEditFlags_NoTooltip | ImGuiColorEditFlags_NoDragDrop, ImVec2(28, 12));
        ImGui::SameLine();
        ImGui::Text("%s%.3g cd/m2", b % scale.bands_per_decade == 0 ? "" : "  ", scale.band_floor(b));
      }
      ImGui::TextDisabled("white above %.3g, black below %.3g cd/m2", scale.max_cd_m2, scale.min_cd_m2());
    }
  }

  if (ImGui::CollapsingHeader("View", ImGuiTreeNodeFlags_DefaultOpen)) {
    // One button per named view (the scene's [[view]]s, then the plan), as `--view NAME` renders it.
    bool first = true;
    for (const std::string& name : view_names(scene_)) {
      if (name == "default") continue;  // "Reset view" below
      if (!first) ImGui::SameLine();
      first = false;
      if (ImGui::Button(name.c_str())) push(action::View{name});
    }
    bool plan = plan_.has_value();
    if (ImGui::Checkbox("plan in false colour", &plan)) push(action::Plan{plan});
    if (scene_.interior) {
      // The haze's scattering per metre over --haze's range (0 = off: no shaft pass at all).
      float sigma = static_cast<float>(haze_.scattering_per_m);
      if (ImGui::SliderFloat("haze (1/m)", &sigma, 0.0f, 1.0f, sigma > 0 ? "%.4f" : "off", ImGuiSliderFlags_Logarithmic)) {
        Haze h = haze_;
        h.scattering_per_m = sigma;
        push(action::SetHaze{h});
      }
    } else {
      ImGui::TextDisabled("haze: the scene has no interior");
    }
    float fov = static_cast<float>(camera_.fov_deg);
    if (ImGui::SliderFloat("field of view", &fov, std::min(5.0f, fov), 120.0f, "%.1f deg")) {
      camera_.fov_deg = fov;
      renderer_->set_camera(camera_);
      draw_dirty_ = true;
    }
    if (ImGui::Button("Reset view")) push(action::ResetView{});
    ImGui::TextDisabled("drag: orbit about the look-at point; wheel: zoom");
    float font = font_scale_;
    if (ImGui::SliderFloat("font scale", &font, static_cast<float>(kMinFontScale), static_cast<float>(kMaxFontScale), "%.2f"))
      push(action::FontScale{font, 0});
    ImGui::TextDisabled("Ctrl +/- steps the font scale, Ctrl 0 resets it");
  }

  if (ImGui::CollapsingHeader("Pane", ImGuiTreeNodeFlags_DefaultOpen)) {
    const int shown = hovered_ >= 0 ? hovered_ : pinned_;
    if (shown >= 0) {
      if (hovered_ < 0) ImGui::TextDisabled("pinned");
      pane_details(shown);
      if (pinned_ >= 0 && ImGui::SmallButton("unpin")) push(action::Unpin{});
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
      if (ImGui::Button("Export this day")) push(action::Export{export_dir_, std::nullopt});
      const auto [message, failed] = export_.result();
      if (!message.empty()) ImGui::TextColored(failed ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.6f, 1, 0.6f, 1), "%s", message.c_str());
    }
  }
  ImGui::End();
}

void GuiApp::draw_bottom_panel() {
  const float width = static_cast<float>(fb_width_) / fb_scale_, height = static_cast<float>(fb_height_) / fb_scale_;
  ImGui::SetNextWindowPos(ImVec2(0, height - bottom_height()));
  ImGui::SetNextWindowSize(ImVec2(width, bottom_height()));
  ImGui::Begin("timeline", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoTitleBar);
  const float plot_width = std::min(440.0f * font_scale_, 0.36f * width), sun_width = 230 * font_scale_;
  const float child_height = bottom_height() - 42 * font_scale_;
  ImGui::BeginChild("sun", ImVec2(sun_width, child_height));
  draw_compass(child_height - 2 * ImGui::GetTextLineHeightWithSpacing() - 4);
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("time", ImVec2(width - plot_width - sun_width - 32, child_height));
  draw_timeline(ImGui::GetContentRegionAvail().x);
  const Microseconds minute = std::chrono::minutes{1}, hour = std::chrono::hours{1};
  if (ImGui::Button("-1 h")) push(action::Step{-hour});
  ImGui::SameLine();
  if (ImGui::Button("-1 min")) push(action::Step{-minute});
  ImGui::SameLine();
  if (ImGui::Button(timeline_->playing() ? "Pause" : "Play", ImVec2(60 * font_scale_, 0))) push(action::Play{});  // toggles
  ImGui::SameLine();
  if (ImGui::Button("+1 min")) push(action::Step{minute});
  ImGui::SameLine();
  if (ImGui::Button("+1 h")) push(action::Step{hour});
  ImGui::SameLine();
  float speed = static_cast<float>(timeline_->speed_min_per_s());
  ImGui::SetNextItemWidth(180 * font_scale_);
  if (ImGui::SliderFloat("min/s", &speed, 0.1f, 240.0f, "%.1f", ImGuiSliderFlags_Logarithmic)) push(action::Speed{speed});

  std::string date_text = format_date(timeline_->date());
  ImGui::SetNextItemWidth(110 * font_scale_);
  if (ImGui::InputText("date", &date_text, ImGuiInputTextFlags_EnterReturnsTrue)) {
    guarded([&] { push(action::SetDate{parse_date(date_text)}); });  // on an error the field shows the date again
  }
  ImGui::SameLine();
  if (ImGui::Button("-1 day")) push(action::Key{GuiKey::page_down, false});
  ImGui::SameLine();
  if (ImGui::Button("+1 day")) push(action::Key{GuiKey::page_up, false});
  ImGui::SameLine();
  int doy = day_of_year(timeline_->date());
  ImGui::SetNextItemWidth(-80 * font_scale_);
  if (ImGui::SliderInt("day of year", &doy, 1, days_in_year(timeline_->date().year)))
    push(action::SetDayOfYear{doy});
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("plot", ImVec2(plot_width, child_height));
  draw_pane_plot(ImGui::GetContentRegionAvail());
  ImGui::EndChild();

  // Status line.
  ImGui::Separator();
  const Instant t = timeline_->now();
  const SolarPosition& sun = frame_ ? frame_->sun : SolarPosition{};
  if (!ui_error_.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", ui_error_.c_str());
    ImGui::SameLine();
  }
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
  if (ImGui::IsItemActive()) {  // scrubbing pauses: the script's scrub of one frame
    const double at = hours_at(io.MousePos.x);
    push(action::Scrub{at, at, 1});
  }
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
  const Window& w = scene_.windows[static_cast<std::size_t>(p.window)];
  const float start_y = ImGui::GetCursorScreenPos().y;
  // The title: the pane, its glass, its window and the day.
  ImGui::TextWrapped("%s, %s, window %s, %s", p.id.c_str(), p.glass.c_str(), w.name.c_str(),
                     format_date(day_ ? day_->date : timeline_->date()).c_str());
  if (!day_) {
    ImGui::TextDisabled("computing the day's series...");
    return;
  }
  const std::vector<double>& v = day_->luminance_cd_m2[i];
  const double peak = std::max(day_->peak(i), 1e-9);
  const std::size_t at_peak = static_cast<std::size_t>(std::max_element(v.begin(), v.end()) - v.begin());
  const Instant t_peak = day_->day.begin + Microseconds{std::llround(day_->hours[at_peak] * 3.6e9)};
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 s(size.x, std::max(40.0f, size.y - (p0.y - start_y)));
  ImGui::InvisibleButton("##plot", s);
  const bool hovered = ImGui::IsItemHovered();
  ImDrawList* dl = ImGui::GetWindowDrawList();

  // Axes: y linear from 0 to a 1-2-5 step above the peak (cd/m², labelled at the left), x the local
  // clock over the day (labelled below); the units above the plot.
  const double step = chart::nice_step(peak / 4.0), y_max = std::ceil(peak / step) * step;
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(-std::floor(std::log10(step)));
  const auto label = [&](double value) {
    char buf[32];
    if (y_max >= 1e5) std::snprintf(buf, sizeof buf, "%.3g", value);
    else std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    return std::string(buf);
  };
  const float line_h = ImGui::GetTextLineHeight();
  const float left = p0.x + ImGui::CalcTextSize(label(y_max).c_str()).x + 8, right = p0.x + s.x - 8;
  const float top = p0.y + line_h + 4, bottom = p0.y + s.y - line_h - 4;
  const ImU32 axis = IM_COL32(170, 170, 180, 255), grid = IM_COL32(60, 62, 72, 255), text = IM_COL32(200, 200, 200, 255);
  dl->AddRectFilled(ImVec2(left, top), ImVec2(right, bottom), IM_COL32(24, 26, 32, 255));
  const double day_h = std::chrono::duration<double, std::ratio<3600>>(day_->day.end - day_->day.begin).count();
  const auto pt = [&](double h, double y) {
    return ImVec2(left + static_cast<float>(h / day_h) * (right - left),
                  bottom - static_cast<float>(std::clamp(y / y_max, 0.0, 1.0)) * (bottom - top));
  };
  for (int k = 0; k <= 20 && k * step <= y_max * (1 + 1e-9); ++k) {
    const double value = k * step;
    const float y = pt(0, value).y;
    dl->AddLine(ImVec2(left, y), ImVec2(right, y), grid);
    dl->AddLine(ImVec2(left - 4, y), ImVec2(left, y), axis);
    const std::string t = label(value);
    dl->AddText(ImVec2(left - 6 - ImGui::CalcTextSize(t.c_str()).x, y - line_h / 2), text, t.c_str());
  }
  const LocalTime midnight = timeline_->zone().to_local(day_->day.begin);
  const int every = (right - left) / static_cast<float>(day_h) * 3 >= 3.2f * ImGui::CalcTextSize("00").x ? 3 : 6;
  for (int k = 0; k <= 24; k += every) {
    const Instant t = timeline_->zone().to_utc(midnight + std::chrono::hours{k}, Choose::earliest);
    if (t < day_->day.begin || t > day_->day.end) continue;
    const float x = pt(std::chrono::duration<double, std::ratio<3600>>(t - day_->day.begin).count(), 0).x;
    dl->AddLine(ImVec2(x, top), ImVec2(x, bottom), grid);
    dl->AddLine(ImVec2(x, bottom), ImVec2(x, bottom + 4), axis);
    char hh[8];
    std::snprintf(hh, sizeof hh, "%02d", k);
    dl->AddText(ImVec2(x - ImGui::CalcTextSize(hh).x / 2, bottom + 4), text, hh);
  }
  dl->AddLine(ImVec2(left, top), ImVec2(left, bottom), axis);
  dl->AddLine(ImVec2(left, bottom), ImVec2(right, bottom), axis);
  char units[160];
  std::snprintf(units, sizeof units, "peak %.3g cd/m2 at %s", peak, format_local_clock(t_peak, timeline_->zone(), false).c_str());
  dl->AddText(ImVec2(p0.x, p0.y), text, "luminance (cd/m2)");
  const std::string x_unit = "local time (h, " + timeline_->zone().name() + ")";
  dl->AddText(ImVec2(right - ImGui::CalcTextSize(units).x, p0.y), IM_COL32(150, 150, 160, 255), units);
  dl->AddText(ImVec2(right - ImGui::CalcTextSize(x_unit.c_str()).x, top + 2), IM_COL32(150, 150, 160, 255), x_unit.c_str());

  // The day's curve in the glass's colour (lightened as on the charts), the time now.
  const Rgb c = chart::chart_line_colour(glass_srgb_d65(p.glass));
  const ImU32 curve = IM_COL32(static_cast<int>(std::lround(c.r * 255)), static_cast<int>(std::lround(c.g * 255)),
                               static_cast<int>(std::lround(c.b * 255)), 255);
  for (std::size_t k = 0; k + 1 < v.size(); ++k) dl->AddLine(pt(day_->hours[k], v[k]), pt(day_->hours[k + 1], v[k + 1]), curve, 1.5f);
  const float xn = pt(timeline_->hours(), 0).x;
  dl->AddLine(ImVec2(xn, top), ImVec2(xn, bottom), IM_COL32(255, 255, 255, 200), 1.0f);
  if (series_now_) dl->AddCircleFilled(pt(timeline_->hours(), series_now_->panes[i].luminance_cd_m2), 4, IM_COL32(255, 255, 255, 255));
  if (hovered) {
    const double h = std::clamp((ImGui::GetIO().MousePos.x - left) / (right - left) * day_h, 0.0, day_h);
    const std::size_t k = std::min(v.size() - 1, static_cast<std::size_t>(std::lround(h / (kSeriesStep.count() / 3.6e9))));
    const Instant t = day_->day.begin + Microseconds{std::llround(day_->hours[k] * 3.6e9)};
    ImGui::SetTooltip("%s  %.4g cd/m2", format_local_clock(t, timeline_->zone(), false).c_str(), v[k]);
  }
}


}  // namespace vitrail::app::gui
