// Scene files: the format of docs/scenes.md, mesh transforms, and errors with file:line:column.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/mesh.h"
#include "core/scene.h"

namespace vitrail {
namespace {

namespace fs = std::filesystem;

class SceneFiles : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vitrail_scene_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
                                        "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  std::string error_of(const std::string& text) {
    try {
      load_scene(write("s.toml", text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

const char* kBox =
    "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nv 0 0 3\nv 1 0 3\nv 1 2 3\nv 0 2 3\n"
    "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\nf 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";

TEST_F(SceneFiles, LoadsSiteWindowsPanesCameraAndFidelity) {
  write("box.obj", kBox);
  const Scene s = load_scene(write("s.toml", R"(
[site]
name = "Test"
latitude = 48.0
longitude = 2.0
elevation = 35
timezone = "Europe/Paris"

[building]
mesh = "box.obj"

[[window]]
name = "rose"
center = [0, -1, 10]
facing_azimuth = 270
layout = "rose"
radius = 2
petals = 8
rings = 1
glasses = ["cobalt-blue", "copper-ruby"]

[[window]]
name = "single"
center = [5, 0, 3]
facing_azimuth = 180
came_width = 0
[[window.pane]]
id = "a"
glass = "pot-metal-amber"
polygon = [[-0.5, -1], [0.5, -1], [0.5, 1], [-0.5, 1]]

[camera]
position = [0, 0, 1.7]
look_at = [0, -1, 10]
fov = 50

[fidelity]
preset = "draft"
spectral = "rgb"
sky_type = 1
)"));
  EXPECT_EQ(s.site.name, "Test");
  EXPECT_EQ(s.site.zone, "Europe/Paris");
  EXPECT_DOUBLE_EQ(s.site.observer.elevation_m, 35);
  ASSERT_TRUE(s.building);
  EXPECT_EQ(s.building->triangle_count(), 12u);
  ASSERT_EQ(s.windows.size(), 2u);
  ASSERT_EQ(s.panes.size(), 1u + 8u + 1u);
  EXPECT_EQ(s.panes[0].id, "rose/center");
  EXPECT_EQ(s.panes[0].glass, "cobalt-blue");
  EXPECT_EQ(s.panes[1].glass, "copper-ruby");  // the palette cycles in pane order
  EXPECT_EQ(s.panes[2].glass, "cobalt-blue");
  EXPECT_EQ(s.panes.back().id, "single/a");
  EXPECT_EQ(s.panes.back().window, 1);
  EXPECT_DOUBLE_EQ(s.windows[0].came_width_mm, 8);  // default
  EXPECT_NEAR(s.windows[0].frame.n.x, -1, 1e-15);   // facing west
  EXPECT_DOUBLE_EQ(s.camera.fov_deg, 50);
  EXPECT_EQ(s.fidelity.preset, "draft");
  EXPECT_EQ(s.fidelity.spectral_samples, 0);
  EXPECT_EQ(s.fidelity.sky_type, 1);
  EXPECT_EQ(s.fidelity.solar, SolarAlgorithm::fast);  // from the draft preset
}

TEST_F(SceneFiles, BundledSiteAndNoBuilding) {
  const Scene s = load_scene(write("s.toml", R"(
site = "chartres"
[[window]]
name = "w"
center = [0, 0, 5]
facing_azimuth = 180
layout = "grid"
width = 1
height = 1
glass = "clear-float"
)"));
  EXPECT_EQ(s.site.zone, "Europe/Paris");
  EXPECT_NEAR(s.site.observer.latitude_deg, 48.4477, 1e-9);
  EXPECT_FALSE(s.building);
  EXPECT_EQ(s.panes.size(), 16u);
}

TEST_F(SceneFiles, MeshTransformsUnitsUpAndRotation) {
  MeshTransform t;
  t.rotation_deg = 90;  // the mesh's +y axis ends up pointing east
  const glm::dvec3 p = t.apply({0, 1, 0});
  EXPECT_NEAR(p.x, 1, 1e-15);
  EXPECT_NEAR(p.y, 0, 1e-15);
  const glm::dvec3 q = t.apply({1, 0, 0});  // +x turns to the south
  EXPECT_NEAR(q.y, -1, 1e-15);
  MeshTransform y;
  y.y_up = true;
  y.scale = 0.01;  // cm
  y.offset = {10, 0, 0};
  const glm::dvec3 r = y.apply({0, 200, -100});  // OBJ y-up: (x, y, z) → ENU (x, −z, y)
  EXPECT_NEAR(r.x, 10, 1e-12);
  EXPECT_NEAR(r.y, 1, 1e-12);
  EXPECT_NEAR(r.z, 2, 1e-12);
  write("box.obj", kBox);
  const Mesh m = load_obj(dir_ / "box.obj", y);
  EXPECT_NEAR(m.vertices[6].z, 0.02, 1e-7);  // vertex 7 (1, 2, 3) cm → up = 2 cm
}

TEST_F(SceneFiles, DegenerateTrianglesAreDroppedNotFatal) {
  write("d.obj", std::string(kBox) + "v 5 5 5\nf 1 1 2\nf 1 2 9\nv 2 0 0\nf 1 2 10\n");
  const Mesh m = load_obj(dir_ / "d.obj", {});
  EXPECT_EQ(m.triangle_count(), 13u);  // the box's 12 and the real triangle (1, 2, 9)
  EXPECT_EQ(m.degenerate_dropped, 2u);  // a repeated vertex and three collinear ones
}

TEST_F(SceneFiles, MalformedObjNamesFileAndLine) {
  write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99\n");
  try {
    load_obj(dir_ / "bad.obj", {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:4: face references vertex 99, but 3 are defined"), std::string::npos) << e.what();
  }
  write("junk.obj", "v 0 0 0\nv 1 zero 0\n");
  EXPECT_THROW(load_obj(dir_ / "junk.obj", {}), InputError);
}

TEST_F(SceneFiles, ObjLinesSplitAsTinyobjloaderSplitsThem) {
  // CI's fuzz_obj finding: a lone carriage return ends a line for tinyobjloader, so a face hidden
  // after "g name\r" was read by it but never checked here. Old-Mac line ends now work and are
  // checked line by line; a NUL byte, which tinyobjloader would cut the line at, is refused.
  write("mac.obj", "v 0 0 0\rv 1 0 0\r\nv 0 1 0\rg roof\rf 1 2 3\r");
  EXPECT_EQ(load_obj(dir_ / "mac.obj", {}).triangle_count(), 1u);
  const auto message = [&](const char* name, const std::string& text) {
    write(name, text);
    try {
      load_obj(dir_ / name, {});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("hidden.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\ng roof\rf -1 1 9\n").find("hidden.obj:5: face references vertex 9, but 3 are defined"),
            std::string::npos);
  constexpr char kNul[] = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\0 f 7 8 9\n";
  EXPECT_NE(message("nul.obj", std::string(kNul, sizeof kNul - 1)).find("nul.obj:4: the line holds a NUL byte"),
            std::string::npos);
  // A form feed is not a separator for tinyobjloader ("v\f1" is no vertex to it), so not here either.
  EXPECT_NE(message("ff.obj", "v\f0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").find("ff.obj:1: unknown OBJ statement"), std::string::npos);
}

TEST_F(SceneFiles, MisspeltKeysAndGlassesGetTheNearestName) {
  // Issue 15 item 3: one line naming file:line:column, the user's text and the nearest valid name.
  // Unknown keys are errors (never ignored), in every table.
  const std::string file = (dir_ / "s.toml").string();
  const std::string window = "site = \"st-vitus\"\n[[window]]\nname = \"w\"\ncenter = [0, 0, 5]\nfacing_azimuth = 180\n"
                             "layout = \"grid\"\nwidth = 1\nheight = 1\n";
  EXPECT_EQ(error_of(window + "glass = \"clear-float\"\n[fidelity]\nshadow_sampels = 64\n"),
            file + ":11:1: unknown key 'shadow_sampels' in [fidelity] (did you mean 'shadow_samples'?)");
  EXPECT_EQ(error_of("[sitee]\nlatitude = 50\n"), file + ":1:2: unknown key 'sitee' in the scene (did you mean 'site'?)");
  EXPECT_EQ(error_of(window + "glass = \"cobalt-blu\"\n"),
            file + ":9:9: unknown glass 'cobalt-blu' (did you mean 'cobalt-blue'?) (vitrail glass --list)");
  // Nothing near: no suggestion, still the user's text.
  EXPECT_EQ(error_of(window + "glass = \"zzzzzzzz\"\n"), file + ":9:9: unknown glass 'zzzzzzzz' (vitrail glass --list)");
}

TEST_F(SceneFiles, ErrorsNameLineColumnAndField) {
  const std::string window = "[[window]]\nname = \"w\"\ncenter = [0, 0, 5]\nfacing_azimuth = 180\nlayout = \"grid\"\nwidth = 1\nheight = 1\n";
  EXPECT_NE(error_of("site = \"st-vitus\"\n" + window + "glas = \"clear-float\"\n").find("s.toml:9:1: unknown key 'glas' in [[window]] (did you mean 'glass'?)"),
            std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitus\"\n" + window + "glass = \"cobalt-bleu\"\n").find("s.toml:9:9: unknown glass 'cobalt-bleu' (did you mean 'cobalt-blue'?)"),
            std::string::npos);
  EXPECT_NE(error_of("[site]\nlatitude = \"fifty\"\n").find("s.toml:2:12: 'latitude' must be a number"), std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitis\"\n").find("s.toml:1:8: unknown site 'st-vitis' (did you mean 'st-vitus'?)"), std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitus\"\n[[window]]\nname = \"w\"\nfacing_azimuth = 180\n").find("[[window]] 'w' lacks the required key 'center'"),
            std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitus\"\n[camra]\n").find("s.toml:2:2: unknown key 'camra' in the scene (did you mean 'camera'?)"),
            std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitus\"\n[[window]]\nname = \"w\"\ncenter = [0, 0, 5]\nfacing_azimuth = 180\nlayout = \"lancett\"\n")
                .find("s.toml:6:10: unknown layout 'lancett' (did you mean 'lancet'?)"),
            std::string::npos);
  const std::string bowtie = error_of(
      "site = \"st-vitus\"\n[[window]]\nname = \"w\"\ncenter = [0, 0, 5]\nfacing_azimuth = 180\n[[window.pane]]\nid = \"p\"\n"
      "glass = \"clear-float\"\npolygon = [[0, 0], [1, 1], [1, 0], [0, 1]]\n");
  EXPECT_NE(bowtie.find("s.toml:9:11: pane 'w/p': polygon is self-intersecting"), std::string::npos) << bowtie;
  EXPECT_NE(error_of("site = \"st-vitus\"\n[building]\nmesh = \"nowhere.obj\"\n").find("s.toml:3:8: mesh file"), std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitus\"\n" + window + "glass = \"clear-float\"\n" + window + "glass = \"clear-float\"\n")
                .find("duplicate window name 'w'"),
            std::string::npos);
  EXPECT_NE(error_of("site = \"st-vitus\"\nlatitude = = 3\n").find("s.toml:2:"), std::string::npos);  // toml++ syntax error
  EXPECT_NE(error_of("site = \"st-vitus\"\n" + window + "glass = \"clear-float\"\n[fidelity]\nspectral = 99\n").find("spectral: 99 samples is outside 4..81"),
            std::string::npos);
  // The interior's boolean knobs name the file, line and column of the user's value.
  for (const char* knob : {"masonry", "lobe_spread"})
    EXPECT_NE(error_of("site = \"st-vitus\"\n" + window + "glass = \"clear-float\"\n[fidelity]\n" + knob + " = \"yes\"\n")
                  .find(":11:" + std::string(knob == std::string("masonry") ? "11" : "15") + ": '" + knob + "' must be true or false"),
              std::string::npos)
        << knob;
}

TEST(Scene, BundledDefaultSceneLoads) {
  const Scene s = load_scene(default_scene_path());
  EXPECT_EQ(s.site.zone, "Europe/Prague");
  EXPECT_TRUE(s.building);
  EXPECT_GT(s.panes.size(), 20u);
}

}  // namespace
}  // namespace vitrail
