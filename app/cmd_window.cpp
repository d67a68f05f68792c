// `vitrail window export SCENE WINDOW --out design.svg`: any window (generated, explicit or drawn) as an
// SVG design that `svg = "design.svg"` reads back to the same panes (core/svg_design.h).
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/image_io.h"
#include "core/error.h"
#include "core/scene.h"
#include "core/svg_export.h"
#include "core/text.h"

namespace vitrail::app {

namespace {

struct ExportArgs {
  std::string scene, window, out;
};

void run_export(const ExportArgs& a) {
  const Scene s = load_scene(resolve_scene(a.scene));
  const Window* w = nullptr;
  std::vector<std::string> names;
  for (const Window& x : s.windows) {
    names.push_back(x.name);
    if (x.name == a.window) w = &x;
  }
  if (!w) {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    throw InputError("window '" + clip_for_message(a.window) + "': the scene has " + list + did_you_mean(a.window, names));
  }
  std::vector<ExportPane> panes;
  for (int k : w->panes) {
    const Pane& p = s.panes[static_cast<std::size_t>(k)];
    panes.push_back({p.id.substr(w->name.size() + 1), p.glass, &p.polygon});
  }
  const std::string text = design_svg(panes, w->came_width_mm, s.site.name + ": " + w->name);
  write_file_atomically(a.out, text);
  std::cout << a.out << ": " << panes.size() << " panes of " << w->name << ", " << fixed(w->came_width_mm, 1) << " mm cames\n";
}

}  // namespace

void add_window_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("window", "Window designs: export a window as an SVG design");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ExportArgs>();
  CLI::App* ex = cmd->add_subcommand("export", "Write a window as an SVG that svg = \"...\" reads back to the same panes");
  ex->add_option("scene", args->scene, "Scene file or bundled id")->required();
  ex->add_option("window", args->window, "Window name")->required();
  ex->add_option("--out", args->out, "The SVG file to write")->required();
  ex->callback([args] { run_export(*args); });
}

}  // namespace vitrail::app
