// Twilight, the ground's light, the Perez sky and the sky choices (issue 13, items 1-3).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "core/civil_time.h"
#include "core/epw.h"
#include "core/error.h"
#include "core/frame.h"
#include "core/illuminance.h"
#include "core/perez_sky.h"
#include "core/series.h"
#include "core/sky_light.h"
#include "core/spectrum.h"
#include "core/twilight.h"

namespace vitrail {
namespace {

const std::filesystem::path kScenes = std::filesystem::path(VITRAIL_TESTS_DIR) / "scenes";
const std::filesystem::path kWeather = std::filesystem::path(VITRAIL_TESTS_DIR) / ".." / "data" / "weather";

SolarPosition sun_at(double azimuth_deg, double elevation_deg) {
  SolarPosition p;
  p.azimuth_deg = azimuth_deg;
  p.elevation_deg = elevation_deg;
  p.elevation_unrefracted_deg = elevation_deg;
  p.zenith_deg = 90 - elevation_deg;
  p.sun = enu_from_az_el(azimuth_deg, elevation_deg);
  return p;
}

std::size_t pane_of(const Scene& s, const std::string& window) {
  for (std::size_t i = 0; i < s.panes.size(); ++i)
    if (s.windows[static_cast<std::size_t>(s.panes[i].window)].name == window) return i;
  ADD_FAILURE() << "no window " << window;
  return 0;
}

// ------------------------------------------------------------------------------------------ twilight

// Janiczek & DeYoung (1987), USNO Circular 171: 759 lux at sunset, 3.4 lux at the end of civil twilight,
// 0.008 lux at the end of nautical twilight, 6.5e-4 lux at −18° (their polynomial's values, which the
// code evaluates from the table; a transcription error of a coefficient moves them by orders of magnitude).
TEST(Twilight, JaniczekPublishedIlluminances) {
  EXPECT_NEAR(janiczek_horizontal_lux(0), 758.6, 1.0);
  EXPECT_NEAR(janiczek_horizontal_lux(-6), 3.41, 0.03);
  EXPECT_NEAR(janiczek_horizontal_lux(-12), 0.0081, 0.0002);
  EXPECT_NEAR(janiczek_horizontal_lux(-18), 6.5e-4, 0.2e-4);
  // Daylight: 10^(3.74 + 3.97 − 4.07 + 1.47) = 127 000 lux with the sun at the zenith.
  EXPECT_NEAR(janiczek_horizontal_lux(90), std::pow(10.0, 5.11), 1.0);
}

TEST(Twilight, ContinuousAcrossBandEdgesAndZeroAtNight) {
  for (double edge : {20.0, 5.0, -0.8, -5.0, -12.0}) {
    const double lo = janiczek_horizontal_lux(edge - 1e-9), hi = janiczek_horizontal_lux(edge + 1e-9);
    EXPECT_NEAR(std::log10(lo), std::log10(hi), 0.02) << edge;
  }
  EXPECT_GT(twilight_diffuse_lux(-17.99), 0.0);
  EXPECT_EQ(twilight_diffuse_lux(-18.01), 0.0);
  EXPECT_EQ(clear_diffuse_lux(sun_at(180, -18.5)), 0.0);
  EXPECT_EQ(clear_diffuse_lux(sun_at(180, -40)), 0.0);
}

// No jump at sunrise/sunset larger than the change of one step elsewhere near the horizon.
TEST(Twilight, ClearSkyContinuousAtTheHorizon) {
  const double step = 0.01;
  double max_step_change = 0, crossing = 0;
  double prev = clear_diffuse_lux(sun_at(180, -2));
  for (double h = -2 + step; h <= 2 + 1e-9; h += step) {
    const double d = clear_diffuse_lux(sun_at(180, h));
    const double change = std::abs(d - prev);
    if (h - step < 0 && h >= 0) crossing = change;
    else max_step_change = std::max(max_step_change, change);
    prev = d;
  }
  EXPECT_GT(max_step_change, 0.0);
  EXPECT_LE(crossing, max_step_change);
  EXPECT_NEAR(clear_diffuse_lux(sun_at(180, 1e-6)), clear_diffuse_lux(sun_at(180, -1e-6)), 0.1);
}

double blue_to_red(const SampledSpectrum& s) { return integrate_trapezoid(s, 400, 500) / integrate_trapezoid(s, 600, 700); }

TEST(Twilight, TheBlueHourIsBlue) {
  const SampledSpectrum tw = twilight_sky_spectrum();
  const SpectrumTable& d65 = cie_d65();
  const SampledSpectrum d{d65.wavelength_nm, d65.value};
  EXPECT_GT(blue_to_red(tw), 2.0 * blue_to_red(d));
  // Its chromaticity lies on the blue side of D65 (x = 0.3127, y = 0.3290).
  const WavelengthGrid g = WavelengthGrid::reference();
  const Xyz c = g.to_xyz(g.project([&](double nm) { return tw.at(nm); }));
  const double x = c.x / (c.x + c.y + c.z), y = c.y / (c.x + c.y + c.z);
  EXPECT_LT(x, 0.27);
  EXPECT_LT(y, 0.29);
  // Without the ozone path it would be Rayleigh light alone: the Chappuis band makes it bluer still.
  Atmosphere no_ozone;
  no_ozone.ozone_atm_cm = 0;
  EXPECT_GT(blue_to_red(tw), 1.1 * blue_to_red(twilight_sky_spectrum(no_ozone)));
}

TEST(Twilight, DuskPanesGlowAndNightIsBlack) {
  const Scene s = load_scene(kScenes / "facings.toml");
  const FramePipeline pipeline(s);
  const std::size_t west = pane_of(s, "west");
  const Frame dusk = pipeline.at(sun_at(270, -6));
  EXPECT_EQ(dusk.sky_model, "twilight");
  EXPECT_NEAR(dusk.diffuse_horizontal_lux, janiczek_horizontal_lux(-6), 1e-9);
  EXPECT_GT(dusk.visibility[west].sky_illuminance_lux, 0.5);
  EXPECT_GT(dusk.lighting.panes[west].sky[1], 0.f);
  EXPECT_EQ(dusk.lighting.panes[west].direct[1], 0.f);
  const Frame night = pipeline.at(sun_at(270, -19));
  EXPECT_EQ(night.diffuse_horizontal_lux, 0.0);
  for (const PaneShading& p : night.lighting.panes) EXPECT_EQ(p.sky[1], 0.f);
}

// --------------------------------------------------------------------------------------------- ground

double north_light(double albedo) {
  Scene s = load_scene(kScenes / "facings.toml");
  s.site.albedo = SampledSpectrum{{300, 4000}, {albedo, albedo}};
  const FramePipeline pipeline(s);
  const Frame f = pipeline.at(sun_at(180, 30));
  const std::size_t north = pane_of(s, "north");
  EXPECT_EQ(f.lighting.panes[north].direct[1], 0.f);  // it faces away from the sun: sky and ground only
  return series_frame(pipeline, f).panes[north].luminance_cd_m2;
}

TEST(Ground, NorthPaneLightRisesLinearlyWithAlbedo) {
  const double l0 = north_light(0), l2 = north_light(0.2), l4 = north_light(0.4), l8 = north_light(0.8);
  EXPECT_GT(l2, l0 * 1.2);
  // Linear: equal steps of albedo add equal light (to the float rounding of PaneShading).
  EXPECT_NEAR(l4 - l2, l2 - l0, 1e-6 * l8);
  EXPECT_NEAR(l8 - l4, 2 * (l2 - l0), 1e-6 * l8);
}

TEST(Ground, OpenGroundGivesHalfTheGlobalHorizontalTimesAlbedoToAVerticalPane) {
  Scene s = load_scene(kScenes / "facings.toml");
  s.site.albedo = SampledSpectrum{{300, 4000}, {0.3, 0.3}};
  const FramePipeline pipeline(s);
  const Frame f = pipeline.at(sun_at(180, 30));
  const std::size_t north = pane_of(s, "north");
  const PaneVisibility& v = f.visibility[north];
  EXPECT_NEAR(v.ground_view, 1 - v.sky_view, 1e-12);
  EXPECT_NEAR(v.ground_view, 0.5, 0.05);
  const double global = f.direct_normal_lux * 0.5 + f.diffuse_horizontal_lux;  // sin 30° = 0.5
  EXPECT_NEAR(v.ground_illuminance_lux, 0.3 * global * v.ground_view, 0.01 * v.ground_illuminance_lux);
}

TEST(Ground, AlbedoFromTheSiteTableAsANumberOrASpectrum) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "vitrail_test_albedo";
  std::filesystem::create_directories(dir);
  {
    std::ofstream csv(dir / "grass.csv");
    csv << "wavelength,reflectance\n400,0.05\n550,0.15\n700,0.45\n";
    std::ofstream toml(dir / "scene.toml");
    toml << "[site]\nlatitude = 50\nlongitude = 14\ntimezone = \"Europe/Prague\"\nalbedo = \"grass.csv\"\n"
            "[[window]]\nname = \"w\"\ncenter = [0.0, 0.0, 3.0]\nfacing_azimuth = 0\nlayout = \"grid\"\n"
            "width = 1\nheight = 2\nrows = 1\ncolumns = 1\nglass = \"cobalt-blue\"\n";
  }
  const Scene s = load_scene(dir / "scene.toml");
  EXPECT_DOUBLE_EQ(s.site.albedo.at(550), 0.15);
  EXPECT_DOUBLE_EQ(s.site.albedo.at(625), 0.30);
  EXPECT_DOUBLE_EQ(s.site.albedo.at(350), 0.05);   // held flat beyond the file's ends
  EXPECT_DOUBLE_EQ(s.site.albedo.at(2000), 0.45);
  EXPECT_EQ(s.site.albedo_source, "grass.csv");
  // The bundled site's default.
  EXPECT_DOUBLE_EQ(load_scene(kScenes / "facings.toml").site.albedo.at(550), 0.2);
}

// A courtyard: the same north-facing pane with walls around a 6 m square court, 12 m high.
TEST(Ground, ACourtyardSeesLessLitGroundThanAnOpenSquare) {
  Scene s = load_scene(kScenes / "facings.toml");
  const auto wall = [](Mesh& m, glm::vec3 a, glm::vec3 b, float h) {
    const auto base = static_cast<std::uint32_t>(m.vertices.size());
    m.vertices.insert(m.vertices.end(), {a, b, b + glm::vec3{0, 0, h}, a + glm::vec3{0, 0, h}});
    m.triangles.insert(m.triangles.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  };
  const FramePipeline open(s);
  const std::size_t north = pane_of(s, "north");  // at (0, 5, 3), facing north
  const Frame fo = open.at(sun_at(180, 30));
  Mesh m;
  // The court north of the pane: y 5.5 .. 11.5, x −3 .. 3; the pane's wall is 0.5 m south of it.
  wall(m, {-3, 11.5f, 0}, {3, 11.5f, 0}, 12);
  wall(m, {-3, 5.5f, 0}, {-3, 11.5f, 0}, 12);
  wall(m, {3, 5.5f, 0}, {3, 11.5f, 0}, 12);
  wall(m, {-3, 4.99f, 0}, {3, 4.99f, 0}, 12);  // the pane's own wall, just behind it
  s.building = m;
  const FramePipeline court(s);
  const Frame fc = court.at(sun_at(180, 30));
  const PaneVisibility &vo = fo.visibility[north], &vc = fc.visibility[north];
  EXPECT_LT(vc.ground_view, vo.ground_view);   // part of the downward view is wall
  EXPECT_LT(vc.ground_sky, 0.6 * vc.ground_view);  // the court's floor sees little sky
  EXPECT_LT(vc.ground_sun, 0.5 * vo.ground_sun);   // and is mostly in the walls' shadow
  EXPECT_LT(vc.ground_illuminance_lux, 0.5 * vo.ground_illuminance_lux);
}

// ---------------------------------------------------------------------------------------------- Perez

// The hemisphere integral of the normalised Perez sky is the diffuse horizontal illuminance: measured
// with 96 nodes per panel against the 32 of the normalisation.
TEST(PerezSky, HemisphereIntegralIsTheDiffuseIlluminance) {
  struct Case { double zenith, dhi, dni; };
  for (const Case c : {Case{30, 100, 800}, Case{60, 150, 500}, Case{80, 60, 200}, Case{45, 300, 0}, Case{20, 90, 900},
                       Case{70, 250, 50}, Case{88, 20, 100}}) {
    const PerezParameters p = perez_parameters(c.zenith, c.dhi, c.dni, 1367);
    const double dv = 120 * c.dhi;
    const CieSky sky = perez_sky(p, enu_from_az_el(150, 90 - c.zenith), dv);
    EXPECT_NEAR(sky.illuminance(Enu{0, 0, 1}, 96), dv, 1e-6 * dv) << "bin " << p.bin << " zenith " << c.zenith;
  }
}

TEST(PerezSky, ClearnessBinsAndCircumsolarPeak) {
  const PerezParameters overcast = perez_parameters(40, 200, 0, 1367);
  EXPECT_EQ(overcast.bin, 1);
  EXPECT_DOUBLE_EQ(overcast.epsilon, 1.0);
  const PerezParameters clear = perez_parameters(40, 80, 850, 1367);
  EXPECT_EQ(clear.bin, 8);
  // ε = ((D + I)/D + κZ³)/(1 + κZ³) by hand for Z = 40°.
  const double z = 40 * std::acos(-1.0) / 180, k = 1.041 * z * z * z;
  EXPECT_NEAR(clear.epsilon, std::min(11.9, (930.0 / 80 + k) / (1 + k)), 1e-12);
  EXPECT_NEAR(clear.delta, air_mass_kasten_young(40) * 80 / 1367, 1e-12);
  // Bin 8, Z and Δ from above: a = −1.05 + 0.0289 Z + Δ (0.426 + 0.359 Z) (Table 1).
  EXPECT_NEAR(clear.a, -1.05 + 0.0289 * z + clear.delta * (0.4260 + 0.3590 * z), 1e-12);
  const CieSky sky = perez_sky(clear, enu_from_az_el(180, 50), 10000);
  const double near_sun = sky.luminance(enu_from_az_el(180, 47)), away = sky.luminance(enu_from_az_el(0, 50));
  EXPECT_GT(near_sun, 5 * away);
  // The overcast bin is brighter at the zenith than at the horizon, as CIE's overcast skies are.
  const CieSky dull = perez_sky(overcast, enu_from_az_el(180, 50), 10000);
  EXPECT_GT(dull.luminance(enu_from_az_el(0, 89)), 1.5 * dull.luminance(enu_from_az_el(0, 3)));
}

TEST(PerezSky, RejectsImpossibleInputs) {
  EXPECT_THROW(perez_parameters(40, 0, 100, 1367), InputError);
  EXPECT_THROW(perez_parameters(40, 100, -1, 1367), InputError);
  EXPECT_THROW(perez_parameters(NAN, 100, 1, 1367), InputError);
}

// ---------------------------------------------------------------------------------------------- skies

TEST(SkyChoice, ParsesAndRefuses) {
  EXPECT_EQ(parse_sky_choice(std::nullopt, std::nullopt).kind, SkyKind::clear);
  EXPECT_EQ(parse_sky_choice(std::string("overcast"), std::nullopt).kind, SkyKind::overcast);
  const SkyChoice c = parse_sky_choice(std::string("cie:3"), std::nullopt);
  EXPECT_EQ(c.kind, SkyKind::cie);
  EXPECT_EQ(c.cie_type, 3);
  EXPECT_THROW(parse_sky_choice(std::string("cie:17"), std::nullopt), InputError);
  EXPECT_THROW(parse_sky_choice(std::string("cloudy"), std::nullopt), InputError);
  EXPECT_THROW(parse_sky_choice(std::string("epw"), std::nullopt), InputError);
  EXPECT_THROW(parse_sky_choice(std::string("clear"), (kWeather / "DEU_BW_Mannheim.107290_TRY2035.epw").string()), InputError);
}

TEST(SkyChoice, OvercastHasNoBeamAndKrochmannIlluminance) {
  const SkyConditions c = sky_conditions(parse_sky_choice(std::string("overcast"), std::nullopt), Fidelity{}, sun_at(180, 30), std::nullopt);
  EXPECT_TRUE(c.direct_normal.value.empty());
  EXPECT_NEAR(c.diffuse_horizontal_lux, 300 + 21000 * 0.5, 1e-6);
  ASSERT_TRUE(c.sky);
  EXPECT_EQ(c.sky->type().type, 16);
}

// Mannheim, 21 June of the bundled test reference year: hours 12-14 local standard time have DNI 0.
TEST(Weather, BeamIsZeroInHoursWithoutDirectNormalIrradiance) {
  const SkyChoice epw = parse_sky_choice(std::nullopt, (kWeather / "DEU_BW_Mannheim.107290_TRY2035.epw").string());
  const Zone utc1 = Zone::parse("+01:00");
  Scene s = load_scene(kScenes / "facings.toml");
  FrameOptions o;
  o.sky = epw;
  const FramePipeline pipeline(s, o);
  for (const char* t : {"2026-06-21T11:10", "2026-06-21T11:50", "2026-06-21T12:30", "2026-06-21T13:59"}) {
    const Instant i = parse_iso8601(t, utc1);
    const EpwRecord& r = epw.weather->records()[epw.weather->record_index(i)];
    ASSERT_EQ(r.direct_normal_wh_m2, 0.0) << t;
    const Frame f = pipeline.at(i);
    EXPECT_EQ(f.direct_normal_lux, 0.0) << t;
    for (const PaneShading& p : f.lighting.panes) EXPECT_EQ(p.direct[1], 0.f) << t;
    EXPECT_GT(f.diffuse_horizontal_lux, 1000.0) << t;
    EXPECT_EQ(f.sky_model.rfind("perez", 0), 0u) << f.sky_model;
  }
}

double south_direct_exposure(const SkyChoice& sky, CivilDate day) {
  Scene s = load_scene(kScenes / "facings.toml");
  FrameOptions o;
  o.sky = sky;
  const FramePipeline pipeline(s, o);
  const std::size_t south = pane_of(s, "south");
  const Interval d = local_day(day, Zone::parse(s.site.zone));
  double lxh = 0;
  for (Instant t = d.begin; t < d.end; t += std::chrono::minutes{10})
    lxh += series_frame(pipeline, pipeline.at(t)).panes[south].direct_illuminance_lux / 6;
  return lxh;
}

// 21 June 2005 in the Mannheim file is overcast (DNI under 20 W/m² in 9 of its daylight hours).
TEST(Weather, AnOvercastDayGivesLessDirectExposureThanTheClearSky) {
  const SkyChoice epw = parse_sky_choice(std::nullopt, (kWeather / "DEU_BW_Mannheim.107290_TRY2035.epw").string());
  const double clear = south_direct_exposure(SkyChoice{}, {2026, 6, 21});
  const double weather = south_direct_exposure(epw, {2026, 6, 21});
  EXPECT_GT(clear, 0.0);
  EXPECT_LT(weather, 0.25 * clear);
}

}  // namespace
}  // namespace vitrail
