// Issue 12 item 4, "each scene's default view shows every window whole": for every bundled scene the
// default camera ([camera], what `vitrail render`, `timelapse` and the GUI open on) is checked against
// its windows, with Embree rays through the interior mesh (docs/scenes.md "The default view").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "core/data_path.h"
#include "core/polygon.h"
#include "core/ray_scene.h"
#include "core/scene.h"
#include "core/window_geometry.h"

namespace vitrail {
namespace {

// Every default output is 16:9: `vitrail render` 960x540, the time-lapse and the GUI 1280x720.
constexpr int kWidth = 960, kHeight = 540;
// A window is "in sight" when at least this fraction of its pane sample points can be seen from the
// camera: not hidden by a pier, an arcade, a wall or the vault (its own tracery does not count: it is
// the window). From no point inside St. Vitus or Chartres are all windows in sight at once: the aisle
// windows stand behind the arcades (docs/interior.md "The default view" has the numbers), so the
// default view must have at least kMinInSight windows in sight, the most a search found with every
// window whole (St. Vitus 3, Chartres 4, Sainte-Chapelle 7).
constexpr double kMinVisible = 0.50;
constexpr int kMinInSight = 3;
// Windows wholly behind the camera (no field of view shows them from here): at most this many.
constexpr int kMaxBehind = 1;

struct WindowInView {
  std::string name;
  bool behind = false;     ///< every pane vertex behind the camera
  bool whole = false;      ///< every pane vertex in front and inside the frame
  double visible = 0;      ///< fraction of pane sample points in sight
};

Mesh without_tracery(const Mesh& m) {
  Mesh out;
  out.vertices = m.vertices;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    if (m.object_names[m.triangle_object[t]] == "tracery") continue;
    out.triangles.insert(out.triangles.end(), m.triangles.begin() + 3 * t, m.triangles.begin() + 3 * t + 3);
    out.triangle_object.push_back(0);
  }
  out.object_names = {"stone"};
  return out;
}

std::vector<WindowInView> frame_windows(const Scene& s, const Camera& c, const RayScene& stone) {
  const CameraModel cam = CameraModel::from(c, kWidth, kHeight);
  std::vector<WindowInView> out;
  for (const Window& w : s.windows) {
    WindowInView r{w.name};
    int front = 0, back = 0, inside = 0, seen = 0, samples = 0;
    for (int pi : w.panes) {
      const Pane& p = s.panes[static_cast<std::size_t>(pi)];
      for (glm::dvec2 uv : p.polygon) {
        const glm::dvec3 q = w.frame.to_world(w.center, uv);
        if (glm::dot(q - cam.position, cam.forward) <= cam.near_m) {
          ++back;
          continue;
        }
        ++front;
        const glm::dvec2 px = cam.project(q);
        inside += px.x >= 0 && px.x <= kWidth && px.y >= 0 && px.y <= kHeight;
      }
      for (glm::dvec2 uv : stratified_points(p.polygon, 6, 0.02, 12)) {
        const glm::dvec3 q = w.frame.to_world(w.center, uv) - 0.01 * w.frame.n;  // just inside the glass
        const glm::dvec3 d = q - cam.position;
        const double len = glm::length(d);
        ++samples;
        seen += !stone.occluded(cam.position, d / len, 0.0, len - 0.002);
      }
    }
    r.behind = front == 0;
    r.whole = back == 0 && inside == front;
    r.visible = samples ? static_cast<double>(seen) / samples : 0;
    out.push_back(r);
  }
  return out;
}

// The scene and the view that frames every window: the default view, except at Chartres, whose default
// is the west front (docs/interior.md "The default view") and whose "all-windows" view frames them all.
struct FramingCase {
  const char* scene;
  const char* view;
};
class DefaultView : public ::testing::TestWithParam<FramingCase> {};

TEST_P(DefaultView, ShowsEveryWindowInFrontWholeAndInSight) {
  const char* scene = GetParam().scene;
  const Scene s = load_scene(data_dir() / "scenes" / (std::string(scene) + ".toml"));
  const Camera camera = view_camera(s, GetParam().view);
  ASSERT_TRUE(s.interior.has_value());
  const RayScene stone(without_tracery(s.interior->mesh));
  // The camera stands in the air: no stone within 0.3 m in any of 26 directions.
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        if (!i && !j && !k) continue;
        const glm::dvec3 d = glm::normalize(glm::dvec3(i, j, k));
        EXPECT_FALSE(stone.occluded(camera.position, d, 0.0, 0.3)) << "stone next to the camera along " << i << j << k;
      }
  int behind = 0, in_sight = 0;
  for (const WindowInView& r : frame_windows(s, camera, stone)) {
    std::printf("  %-22s %-7s %3.0f %% in sight\n", r.name.c_str(), r.behind ? "behind" : r.whole ? "whole" : "CUT",
                100 * r.visible);
    if (r.behind) {
      ++behind;
      continue;
    }
    EXPECT_TRUE(r.whole) << scene << ": window " << r.name << " is cut by the 16:9 frame";
    in_sight += r.visible >= kMinVisible;
  }
  EXPECT_LE(behind, kMaxBehind) << scene << ": windows behind the camera";
  EXPECT_GE(in_sight, kMinInSight) << scene << ": windows in sight past the stone";
}

INSTANTIATE_TEST_SUITE_P(Bundled, DefaultView,
                         ::testing::Values(FramingCase{"st-vitus", "default"}, FramingCase{"chartres", "all-windows"},
                                           FramingCase{"sainte-chapelle", "default"}),
                         [](const auto& info) {
                           std::string n = info.param.scene;
                           std::replace(n.begin(), n.end(), '-', '_');
                           return n;
                         });

// The check itself fails for today's camera before this change (in the north aisle looking south-west:
// the choir and the north windows cut or behind, a pier across the middle), for a narrow field, and
// for a camera that stands right behind a pier.
TEST(DefaultViewCheck, FailsForTheOldCameraANarrowFieldAndAPier) {
  const Scene s = load_scene(data_dir() / "scenes" / "st-vitus.toml");
  const RayScene stone(without_tracery(s.interior->mesh));
  const Camera old{{-24.0, 4.0, 1.7}, {-44.0, -18.0, 13.0}, 75};
  int cut = 0, behind = 0;
  for (const WindowInView& r : frame_windows(s, old, stone)) {
    cut += !r.behind && !r.whole;
    behind += r.behind;
  }
  EXPECT_TRUE(cut > 0 || behind > kMaxBehind) << cut << " cut, " << behind << " behind";

  Camera narrow = view_camera(s, "default");
  narrow.fov_deg = 20;
  cut = 0;
  for (const WindowInView& r : frame_windows(s, narrow, stone)) cut += !r.behind && !r.whole;
  EXPECT_GT(cut, 0);

  // From a window's inner side toward the old camera, the first stone crossed and where it ends: a
  // camera 0.2 m past it, looking back at the window, has that stone in front of its lens.
  bool placed = false;
  for (std::size_t wi = 0; wi < s.windows.size() && !placed; ++wi) {
    const Window& w = s.windows[wi];
    const glm::dvec3 q = w.center - 0.01 * w.frame.n;
    const glm::dvec3 d = glm::normalize(old.position - q);
    const double len = glm::length(old.position - q);
    const auto in = stone.intersect(q, d, 0.05, len);
    if (!in) continue;
    const auto out = stone.intersect(q, d, in->t + 1e-3, len);
    if (!out || out->t + 0.5 > len || out->t - in->t < 0.3) continue;
    Camera hidden{q + (out->t + 0.2) * d, q, 90};
    std::vector<WindowInView> r = frame_windows(s, hidden, stone);
    EXPECT_LT(r[wi].visible, kMinVisible) << w.name << " from behind the stone";
    placed = true;
  }
  EXPECT_TRUE(placed) << "no window of st-vitus has stone between it and the old camera";
}

}  // namespace
}  // namespace vitrail
