#pragma once
// A test scene whose single window's one pane is cut at uneven u and v into 5 columns × 4 rows of
// panes (areas 0.05 .. 0.49 m² for the 2 × 2 m pane of box_room.toml and box_pier.toml), so that a
// sky term weighted by pane area differs from an unweighted one (test_sensor_grid.cpp,
// test_sky_visibility.cpp).
#include <filesystem>
#include <string>

#include "core/scene.h"

namespace vitrail::test {

inline Scene with_cut_pane(const std::filesystem::path& scene_file) {
  Scene scene = load_scene(scene_file);
  const Pane base = scene.panes.at(0);
  scene.panes.clear();
  scene.windows.at(0).panes.clear();
  const double us[] = {-1, -0.9, -0.7, -0.3, 0.4, 1}, vs[] = {-1, -0.5, 0, 0.3, 1};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 5; ++i) {
      Pane p = base;
      p.id = "south/" + std::to_string(j * 5 + i);
      p.polygon = {{us[i], vs[j]}, {us[i + 1], vs[j]}, {us[i + 1], vs[j + 1]}, {us[i], vs[j + 1]}};
      scene.windows[0].panes.push_back(static_cast<int>(scene.panes.size()));
      scene.panes.push_back(p);
    }
  return scene;
}

}  // namespace vitrail::test
