// `vitrail occlusion`: per pane, how much of it the building leaves in direct sun, and its sky view.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/scene_option.h"
#include "app/commands.h"
#include "app/sky_option.h"
#include "app/sun_option.h"
#include "core/civil_time.h"
#include "core/error.h"
#include "core/illuminance.h"
#include "core/occlusion.h"
#include "core/scene.h"
#include "core/sky.h"
#include "core/text.h"
#include "vitrail/version.h"

namespace vitrail::app {

namespace {

struct OcclusionOptions {
  SceneChoice scene;
  std::optional<std::string> time, sun;
  std::string format = "table";
  SkyOptions sky;
};

void run(const OcclusionOptions& o) {
  if (o.format != "table" && o.format != "csv" && o.format != "json")
    throw InputError("--format '" + o.format + "': expected table, csv or json");
  const Scene scene = load_chosen_scene(o.scene);
  const SunChoice chosen = choose_sun(scene, o.time, o.sun);
  const double azimuth = chosen.position.azimuth_deg, elevation = chosen.position.elevation_deg,
               distance_au = chosen.position.earth_sun_distance_au;
  const Enu sun = chosen.position.sun;
  const std::string when = chosen.when;
  const Occlusion occlusion(scene);
  const SkyChoice sky_choice = o.sky.choice();
  const SkyConditions conditions = sky_conditions(sky_choice, scene.fidelity, chosen.position, chosen.instant);
  (void)distance_au;
  const std::vector<PaneVisibility> vis = occlusion.evaluate(sun, conditions.sky ? &*conditions.sky : nullptr);
  std::uint64_t rays = 0;
  for (const PaneVisibility& v : vis) rays += v.rays;

  std::ostringstream out;
  if (o.format == "json") {
    nlohmann::ordered_json j;
    j["vitrail"] = kVersion;
    j["scene"] = scene.file.string();
    j["time"] = when;
    j["sun_azimuth"] = azimuth;
    j["sun_elevation"] = elevation;
    j["fidelity"] = scene.fidelity.to_string();
    j["sky"] = sky_choice.to_string();
    j["sky_model"] = conditions.model;
    j["diffuse_horizontal_lux"] = conditions.diffuse_horizontal_lux;
    j["occluders"] = occlusion.has_occluders();
    j["shadow_rays"] = rays;
    nlohmann::ordered_json panes = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < vis.size(); ++i)
      panes.push_back({{"pane", scene.panes[i].id}, {"glass", scene.panes[i].glass}, {"sunlit_fraction", vis[i].sunlit_fraction},
                       {"sky_view", vis[i].sky_view}, {"incidence_deg", vis[i].incidence_deg},
                       {"sky_illuminance_lux", vis[i].sky_illuminance_lux}, {"ground_view", vis[i].ground_view},
                       {"ground_sun", vis[i].ground_sun}, {"ground_sky", vis[i].ground_sky}});
    j["panes"] = panes;
    out << j.dump(2) << "\n";
  } else if (o.format == "csv") {
    out << "pane,glass,sunlit_fraction,sky_view,incidence_deg,sky_illuminance_lux,sun_azimuth,sun_elevation\n";
    for (std::size_t i = 0; i < vis.size(); ++i)
      out << scene.panes[i].id << "," << scene.panes[i].glass << "," << fixed(vis[i].sunlit_fraction, 4) << ","
          << fixed(vis[i].sky_view, 4) << "," << fixed(vis[i].incidence_deg, 3) << "," << fixed(vis[i].sky_illuminance_lux, 1) << ","
          << fixed(azimuth, 4) << "," << fixed(elevation, 4) << "\n";
  } else {
    out << scene.site.name << " — " << scene.file.filename().string() << "\n";
    out << "time " << when << "   sun azimuth " << fixed(azimuth, 3) << " deg, elevation " << fixed(elevation, 3) << " deg\n";
    out << "occlusion " << (occlusion.has_occluders() ? "on (" + std::to_string(scene.building->triangle_count()) + " triangles)" : std::string("off — no building mesh"))
        << "   shadow rays " << rays << "   " << scene.fidelity.to_string() << "\n\n";
    char line[256];
    std::snprintf(line, sizeof line, "%-28s %-20s %8s %8s %10s %10s\n", "pane", "glass", "sunlit", "sky_view", "incidence", "sky_lux");
    out << line;
    for (std::size_t i = 0; i < vis.size(); ++i) {
      std::snprintf(line, sizeof line, "%-28s %-20s %8.4f %8.4f %10.3f %10.1f\n", scene.panes[i].id.c_str(),
                    scene.panes[i].glass.c_str(), vis[i].sunlit_fraction, vis[i].sky_view, vis[i].incidence_deg,
                    vis[i].sky_illuminance_lux);
      out << line;
    }
  }
  std::cout << out.str();
}

}  // namespace

void add_occlusion_command(CLI::App& app) {
  auto o = std::make_shared<OcclusionOptions>();
  CLI::App* cmd = app.add_subcommand("occlusion", "Per pane: sunlit fraction, sky view and incidence at one instant");
  add_scene_options(*cmd, o->scene);
  cmd->add_option("--time", o->time, "Instant, ISO 8601 (local time of the scene's zone unless it has an offset)");
  cmd->add_option("--sun", o->sun, "What-if sun position AZ,EL in degrees (east of north, elevation)");
  cmd->add_option("--format", o->format, "table, csv or json")->capture_default_str();
  add_sky_options(*cmd, o->sky);
  cmd->callback([o] { run(*o); });
}

}  // namespace vitrail::app
