#pragma once
// The scene and place options shared by every command that works on a scene: the positional SCENE (a
// file or a bundled id such as "chartres"), the same as `--scene`, and `--site` to put the building at
// another place (a bundled site id, or LAT,LON[,ELEVATION],ZONE).
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/scene.h"

namespace vitrail::app {

struct SceneChoice {
  std::string scene;                ///< "" = the bundled default
  std::optional<std::string> site;  ///< replaces the scene's site
};

inline const std::string kSceneHelp = "Scene file or bundled id (default: st-vitus)";

/// Adds `[SCENE]`, `--scene` (either, not both) and `--site` to `cmd`.
void add_scene_options(CLI::App& cmd, std::string& scene, std::optional<std::string>& site,
                       const std::string& scene_help = kSceneHelp);
inline void add_scene_options(CLI::App& cmd, SceneChoice& choice, const std::string& scene_help = kSceneHelp) {
  add_scene_options(cmd, choice.scene, choice.site, scene_help);
}
/// The chosen scene, loaded, with its site replaced by --site when given.
Scene load_chosen_scene(const SceneChoice& choice);

}  // namespace vitrail::app
