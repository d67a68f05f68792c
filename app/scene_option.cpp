#include "app/scene_option.h"

#include "app/gui_model.h"

namespace vitrail::app {

void add_scene_options(CLI::App& cmd, std::string& scene, std::optional<std::string>& site,
                       const std::string& scene_help) {
  CLI::Option* positional = cmd.add_option("scene", scene, scene_help);
  cmd.add_option("--scene", scene, "The same as the SCENE argument")->excludes(positional);
  cmd.add_option("--site", site, "A bundled site id, or LAT,LON[,ELEVATION],ZONE, instead of the scene's site");
}

Scene load_chosen_scene(const SceneChoice& choice) {
  Scene scene = load_scene(resolve_scene(choice.scene));
  if (choice.site) scene.site = gui::parse_site_spec(*choice.site);
  return scene;
}

}  // namespace vitrail::app
