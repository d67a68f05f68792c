// False colour (core/false_color.h): the bands, the default scale, the range option, the palette.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>

#include "core/error.h"
#include "core/exposure.h"
#include "core/false_color.h"
#include "core/tone_map.h"

namespace vitrail {
namespace {

TEST(FalseColor, BandsAreLogarithmicWithBlackBelowAndWhiteAbove) {
  FalseColorScale s;  // 1e4 cd/m2, 5 decades, 2 a decade: 10 bands from 0.1 cd/m2
  EXPECT_EQ(s.bands(), 10);
  EXPECT_DOUBLE_EQ(s.min_cd_m2(), 0.1);
  EXPECT_EQ(s.band(0.0), -1);
  EXPECT_EQ(s.band(-3.0), -1);
  EXPECT_EQ(s.band(std::numeric_limits<double>::quiet_NaN()), -1);
  EXPECT_EQ(s.band(0.099), -1);
  EXPECT_EQ(s.band(0.1000001), 0);
  EXPECT_EQ(s.band(0.3), 0);    // log10 0.3 = −0.52: the first half decade
  EXPECT_EQ(s.band(0.32), 1);   // above 10^−0.5 = 0.316
  EXPECT_EQ(s.band(5000.0), 9);
  EXPECT_EQ(s.band(1e4), 10);
  EXPECT_EQ(s.band(std::numeric_limits<double>::infinity()), 10);
  // A band's floor maps back to the band, and each band spans half a decade.
  for (int b = 0; b < s.bands(); ++b) {
    EXPECT_EQ(s.band(s.band_floor(b) * 1.0001), b);
    EXPECT_NEAR(std::log10(s.band_floor(b + 1) / s.band_floor(b)), 0.5, 1e-12);
  }
  EXPECT_EQ(false_color_rgb8(0.0, s), (std::array<std::uint8_t, 3>{0, 0, 0}));
  EXPECT_EQ(false_color_rgb8(1e6, s), (std::array<std::uint8_t, 3>{255, 255, 255}));
}

TEST(FalseColor, EveryBandHasItsOwnColourFromBlueToRed) {
  FalseColorScale s;
  s.decades = 12, s.bands_per_decade = 4;
  ASSERT_EQ(s.bands(), kMaxFalseColorBands);
  std::set<std::array<std::uint8_t, 3>> colours;
  for (int b = 0; b < s.bands(); ++b) colours.insert(false_color_band_rgb8(b, s));
  EXPECT_EQ(colours.size(), static_cast<std::size_t>(s.bands()));
  // Turbo runs from dark blue-violet through green to dark red (Mikhailov 2019).
  const auto low = turbo_rgb8(0.15), mid = turbo_rgb8(0.5), high = turbo_rgb8(1.0);
  EXPECT_GT(low[2], low[0]);
  EXPECT_GT(mid[1], mid[0]);
  EXPECT_GT(mid[1], mid[2]);
  EXPECT_GT(high[0], high[2]);
  EXPECT_NEAR(turbo_rgb8(0.0)[0], 0.13572138 * 255, 1.0);  // the fit's constant term
}

TEST(FalseColor, DefaultScaleTopsAtTheDecadeAboveWhatTheDisplayShows) {
  for (double ev : {0.0, 5.5, 9.0, 12.3, 16.0}) {
    const FalseColorScale s = false_color_scale_for_ev100(ev);
    const double white = saturation_luminance(ev) * kToneWhite;
    EXPECT_GE(s.max_cd_m2, white * (1 - 1e-12));
    EXPECT_LT(s.max_cd_m2, 10 * white);
    EXPECT_NEAR(std::log10(s.max_cd_m2), std::round(std::log10(s.max_cd_m2)), 1e-12);
    EXPECT_EQ(s.decades, 5);
  }
}

TEST(FalseColor, RangeOptionTakesWholeDecadesAndNamesTheText) {
  const FalseColorScale s = parse_false_color_range("1,100000");
  EXPECT_DOUBLE_EQ(s.max_cd_m2, 1e5);
  EXPECT_EQ(s.decades, 5);
  EXPECT_EQ(parse_false_color_range("10,1000").bands_per_decade, 4);
  for (const char* bad : {"", "1", "a,b", "0,10", "10,1", "1,50", "1,1e13", "-1,10"}) {
    try {
      parse_false_color_range(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--false-color-range '" + std::string(bad) + "'"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace vitrail
