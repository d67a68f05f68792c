// gpu/shader_defines.h: the feature #defines of a glass variant, the constants the shaders take from C++
// (read back and compared with core's), and no shader holding its own copy of them. No GL context.
#include <gtest/gtest.h>

#include <cstdlib>
// GCC 12's libstdc++ <regex> trips -Wmaybe-uninitialized inside std::function at -O1 with the
// sanitizers (the asan preset), a known false positive in the library's own code, not in this file.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <regex>
#pragma GCC diagnostic pop
#include <string>

#include "core/pane_lighting.h"
#include "core/spectrum.h"
#include "gpu/shader_defines.h"
#include "vitrail/shaders.h"

namespace vitrail::gpu {
namespace {

// The text after "#define NAME " up to the end of its line; "" when NAME is not defined.
std::string value_of(const std::string& defines, const std::string& name) {
  const std::string key = "#define " + name + " ";
  const std::size_t at = defines.find(key);
  if (at == std::string::npos) return "";
  const std::size_t begin = at + key.size();
  return defines.substr(begin, defines.find('\n', begin) - begin);
}

TEST(ShaderDefines, OneLinePerFeatureThatIsOn) {
  RenderFeatures f;
  f.sky = false;
  f.cames = false;
  EXPECT_EQ(shader_defines(f), "#define VITRAIL_LOBE 1\n");
  f = RenderFeatures{};
  f.thickness_noise = f.ripple = true;
  EXPECT_EQ(shader_defines(f), "#define VITRAIL_SKY 1\n#define VITRAIL_CAMES 1\n#define VITRAIL_LOBE 1\n"
                               "#define VITRAIL_THICKNESS_NOISE 1\n#define VITRAIL_RIPPLE 1\n");
  f.streaks = f.seeds = f.paint = true;
  EXPECT_EQ(shader_defines(f), "#define VITRAIL_SKY 1\n#define VITRAIL_CAMES 1\n#define VITRAIL_LOBE 1\n"
                               "#define VITRAIL_THICKNESS_NOISE 1\n#define VITRAIL_RIPPLE 1\n#define VITRAIL_STREAKS 1\n"
                               "#define VITRAIL_SEEDS 1\n#define VITRAIL_PAINT 1\n");
  f.interior = true;  // a separate pass, not a glass variant
  EXPECT_EQ(shader_defines(f).find("INTERIOR"), std::string::npos);
}

TEST(ShaderDefines, ConstantsReadBackAsCoresInFloat) {
  const std::string d = shader_constants();
  const auto number = [&](const char* name) { return std::strtof(value_of(d, name).c_str(), nullptr); };
  EXPECT_EQ(value_of(d, "VITRAIL_EFFICACY"), "683.0");
  EXPECT_EQ(number("VITRAIL_EFFICACY"), static_cast<float>(kMaxLuminousEfficacy));
  EXPECT_EQ(number("VITRAIL_LOBE_SERIES_LIMIT"), static_cast<float>(kLobeSeriesLimit));
  EXPECT_EQ(number("VITRAIL_RIPPLE_OCTAVE"), static_cast<float>(kRippleOctave));
  EXPECT_EQ(value_of(d, "VITRAIL_RIPPLE_OCTAVE"), "4.0");  // a float literal, not the int 4
  EXPECT_EQ(number("VITRAIL_LEAD_PROFILE_DEPTH"), static_cast<float>(kLeadProfileDepth));
  EXPECT_EQ(value_of(d, "VITRAIL_STREAK_STREAM"), std::to_string(kStreakStream) + "u");
  EXPECT_EQ(value_of(d, "VITRAIL_SEED_STREAM"), std::to_string(kSeedStream) + "u");
  // mat3(...) is column-major: its k-th argument is row k % 3 of column k / 3.
  const std::string m = value_of(d, "VITRAIL_XYZ_TO_LINEAR_SRGB");
  ASSERT_EQ(m.rfind("mat3(", 0), 0u) << m;
  const char* p = m.c_str() + 5;
  for (int k = 0; k < 9; ++k) {
    char* end = nullptr;
    EXPECT_EQ(std::strtof(p, &end), static_cast<float>(kXyzToLinearSrgb[k % 3][k / 3])) << k << " in " << m;
    ASSERT_NE(end, p);
    p = end + 1;  // past ',' or ')'
  }
  EXPECT_EQ(*(p - 1), ')');
  EXPECT_EQ(value_of(d, "VITRAIL_LOC_GLASS_VIEW_PROJECTION"), std::to_string(glass_uniform::kViewProjection));
  EXPECT_EQ(value_of(d, "VITRAIL_LOC_GLASS_FORWARD"), std::to_string(glass_uniform::kForward));
  EXPECT_EQ(value_of(d, "VITRAIL_LOC_DISPLAY_FC_TABLE"), std::to_string(display_uniform::kFcTable));
}

TEST(ShaderDefines, ShadersHoldNoCopyOfTheInjectedConstants) {
  // 683, the XYZ → sRGB matrix, the lobe series limit and the ripple octave come from shader_constants();
  // every program's uniform locations are named, never numbers.
  const std::regex numbered_uniform(R"(layout\s*\(\s*location\s*=\s*[0-9]+\s*\)\s*uniform)");
  for (const char* file : {"glass.vert", "glass.frag", "noise.glsl", "display.frag", "haze.frag", "interior.frag"}) {
    const std::string text(shaders::shader_source(file));
    EXPECT_EQ(text.find("683.0"), std::string::npos) << file;
    EXPECT_EQ(text.find("3.2406"), std::string::npos) << file;
    EXPECT_EQ(text.find("< 0.05"), std::string::npos) << file;
    EXPECT_EQ(text.find("RIPPLE_OCTAVE = "), std::string::npos) << file;
  }
  const auto programs = {"glass.vert",  "glass.frag",   "display.frag",     "interior.vert", "interior.frag", "haze.frag",
                         "beammap.vert", "beammap.frag", "passthrough.frag", "baseline.vert", "sunmap.vert"};
  for (const char* file : programs)
    EXPECT_FALSE(std::regex_search(std::string(shaders::shader_source(file)), numbered_uniform)) << file;
  const std::string d = shader_constants();
  for (const char* file : programs) {
    // Every location a file names is defined.
    const std::string text(shaders::shader_source(file));
    const std::regex named(R"(location\s*=\s*(VITRAIL_LOC_[A-Z_]+))");
    int count = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), named); it != std::sregex_iterator(); ++it, ++count)
      EXPECT_NE(value_of(d, (*it)[1].str()), "") << file << ": " << (*it)[1].str();
    EXPECT_GT(count, 0) << file;
  }
}

}  // namespace
}  // namespace vitrail::gpu
