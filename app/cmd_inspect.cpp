// `vitrail inspect`: what a scene holds, which models it requires and why, and what a frame costs.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/scene_option.h"
#include "core/requirements.h"
#include "core/scene.h"

namespace vitrail::app {

namespace {

// An SVG window: its file, what the import did, and each fill colour's glass with the CIEDE2000
// between the fill and the glass's transmitted colour under D65.
void print_design(std::ostream& out, const WindowDesign& d) {
  char line[512];
  std::snprintf(line, sizeof line, "    design %s: %d shapes, %d painted over, %d with holes cut, %d slivers dropped", d.file.filename().string().c_str(),
                d.shapes, d.covered, d.holes_split, d.slivers);
  out << line;
  if (d.came_max_mm > 0) {
    std::snprintf(line, sizeof line, "; strokes %.1f-%.1f mm", d.came_min_mm, d.came_max_mm);
    out << line;
  }
  out << "\n";
  for (const DesignColour& c : d.colours) {
    std::snprintf(line, sizeof line, "      fill %-9s -> %-20s %-10s dE00 %5.1f  (%d panes)\n", c.fill.c_str(), c.glass.c_str(), c.source.c_str(),
                  c.delta_e, c.panes);
    out << line;
  }
}

void run(const SceneChoice& choice) {
  const Scene s = load_chosen_scene(choice);
  const SceneRequirements req = requirements(s);
  std::ostringstream out;
  char line[512];
  out << "scene     " << s.file.string() << "\n";
  std::snprintf(line, sizeof line, "site      %s  %.4f, %.4f, %.0f m, %s\n", s.site.name.c_str(), s.site.observer.latitude_deg,
                s.site.observer.longitude_deg, s.site.observer.elevation_m, s.site.zone.c_str());
  out << line;
  out << "fidelity  " << s.fidelity.to_string() << "\n\n";
  out << "windows   " << s.windows.size() << "\n";
  for (const Window& w : s.windows) {
    std::snprintf(line, sizeof line, "  %-24s %-7s facing %6.1f deg, tilt %5.1f deg, %3zu panes, cames %.0f mm\n", w.name.c_str(),
                  w.layout.c_str(), w.facing_azimuth_deg, w.tilt_deg, w.panes.size(), w.came_width_mm);
    out << line;
    if (w.design) print_design(out, *w.design);
    if (w.paint) out << "    paint " << w.paint->file().filename().string() << ": " << w.paint->summary() << "\n";
  }
  std::map<std::string, int> glasses;
  for (const Pane& p : s.panes) ++glasses[p.glass];
  out << "panes     " << s.panes.size() << "\nglasses  ";
  for (const auto& [g, n] : glasses) out << " " << g << " (" << n << ")";
  out << "\noccluders " << (s.building ? s.building->file.filename().string() + ", " + std::to_string(s.building->triangle_count()) +
                                             " triangles" +
                                             (s.building->degenerate_dropped ? " (" + std::to_string(s.building->degenerate_dropped) +
                                                                                   " degenerate dropped)"
                                                                             : std::string())
                                       : std::string("none"))
      << "\n\nmodels\n";
  for (const Requirement& r : req.list) {
    std::snprintf(line, sizeof line, "  %-10s %-4s %s\n", (r.model + ":").c_str(), r.on ? "on" : "off", r.why.c_str());
    out << line;
  }
  out << "\ncost\n";
  out << "  shadow rays per frame   " << req.shadow_rays_per_frame << " at most (panes facing away cost none)\n";
  out << "  sky-view rays           " << req.sky_rays_per_scene << " once per scene\n";
  out << "  spectral work           " << s.panes.size() << " pane evaluations per frame on the "
      << (req.spectral_samples == 0 ? std::string("rgb") : std::to_string(req.spectral_samples) + "-sample") << " grid\n";
  out << "  measured speeds         docs/performance.md\n";
  std::cout << out.str();
}

}  // namespace

void add_inspect_command(CLI::App& app) {
  auto choice = std::make_shared<SceneChoice>();
  CLI::App* cmd = app.add_subcommand("inspect", "What a scene holds, which models it requires and why, and their cost");
  add_scene_options(*cmd, *choice);
  cmd->callback([choice] { run(*choice); });
}

}  // namespace vitrail::app
