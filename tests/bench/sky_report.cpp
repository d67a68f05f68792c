// The sky's measurements (docs/accuracy.md "Twilight", "Ground light", "Perez sky"): the twilight
// illuminance against Janiczek & DeYoung's published values, the clear sky's D_v across the horizon, the
// twilight colour, the Perez normalisation error against the quadrature's node count, the Perez sky
// against the CIE clear sky on the clear hours of the bundled weather file, and the ground light of the
// default scene with the building's blocking against the open-ground formula.
// Run: build/…/tests/bench/sky_report
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/data_path.h"
#include "core/epw.h"
#include "core/frame.h"
#include "core/illuminance.h"
#include "core/perez_sky.h"
#include "core/sky_light.h"
#include "core/spectrum.h"
#include "core/twilight.h"

using namespace vitrail;

namespace {

SolarPosition sun_at(double azimuth_deg, double elevation_deg) {
  SolarPosition p;
  p.azimuth_deg = azimuth_deg;
  p.elevation_deg = elevation_deg;
  p.zenith_deg = 90 - elevation_deg;
  p.sun = enu_from_az_el(azimuth_deg, elevation_deg);
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void twilight_table() {
  std::printf("## Twilight: horizontal illuminance (lux), Janiczek & DeYoung 1987\n\n");
  std::printf("| sun elevation | vitrail D_v | SPCTRAL2 diffuse alone |\n|---|---|---|\n");
  for (double h : {5.0, 2.0, 1.0, 0.5, 0.0, -0.8, -3.0, -6.0, -9.0, -12.0, -15.0, -18.0, -18.1}) {
    const SolarPosition s = sun_at(180, h);
    std::printf("| %.1f° | %.4g | %.4g |\n", h, clear_diffuse_lux(s), h > 0 ? clear_sky_diffuse_lux(s.zenith_deg, 1.0) : 0.0);
  }
  const WavelengthGrid g = WavelengthGrid::reference();
  const auto xy = [&](const SampledSpectrum& s) {
    const Xyz c = g.to_xyz(g.project([&](double nm) { return s.at(nm); }));
    std::printf("x %.4f y %.4f, 400-500/600-700 nm %.3f\n", c.x / (c.x + c.y + c.z), c.y / (c.x + c.y + c.z),
                integrate_trapezoid(s, 400, 500) / integrate_trapezoid(s, 600, 700));
  };
  std::printf("\ntwilight sky: ");
  xy(twilight_sky_spectrum());
  Atmosphere no_ozone;
  no_ozone.ozone_atm_cm = 0;
  std::printf("without ozone: ");
  xy(twilight_sky_spectrum(no_ozone));
  std::printf("SPCTRAL2 sky, sun 30°: ");
  xy(diffuse_horizontal_spectrum(60, 1.0));
  const SpectrumTable& d65 = cie_d65();
  std::printf("D65: ");
  xy(SampledSpectrum{d65.wavelength_nm, d65.value});
}

void perez_normalisation() {
  std::printf("\n## Perez: horizontal integral of the normalised sky against 160 nodes, worst relative error\n\n");
  struct Case { double zenith, dhi, dni; };
  std::vector<Case> cases;
  for (double z : {5.0, 30.0, 60.0, 80.0, 89.0})
    for (double dhi : {30.0, 100.0, 300.0})
      for (double dni : {0.0, 50.0, 200.0, 500.0, 900.0}) cases.push_back({z, dhi, dni});
  std::printf("| nodes | worst, sun zenith <= 80° | worst | median | worst case |\n|---|---|---|---|---|\n");
  for (int n : {8, 12, 16, 24, 32, 48}) {
    std::vector<double> err;
    for (const Case& c : cases) {
      const PerezParameters p = perez_parameters(c.zenith, c.dhi, c.dni, 1367);
      const CieSky sky(perez_sky_type(p), enu_from_az_el(120, 90 - c.zenith), 1000.0, n);
      err.push_back(std::abs(sky.illuminance(Enu{0, 0, 1}, 160) / 1000.0 - 1));
    }
    double worst80 = 0;
    for (std::size_t i = 0; i < cases.size(); ++i)
      if (cases[i].zenith <= 80) worst80 = std::max(worst80, err[i]);
    const std::size_t w = static_cast<std::size_t>(std::max_element(err.begin(), err.end()) - err.begin());
    const PerezParameters p = perez_parameters(cases[w].zenith, cases[w].dhi, cases[w].dni, 1367);
    std::printf("| %d | %.2e | %.2e | %.2e | zenith %.0f° DHI %.0f DNI %.0f: bin %d, a %.3f b %.3f c %.3f d %.3f e %.3f |\n", n,
                worst80, err[w], median(err), cases[w].zenith, cases[w].dhi, cases[w].dni, p.bin, p.a, p.b, p.c, p.d, p.e);
  }
}

void perez_against_cie() {
  const EpwFile f = EpwFile::read(data_dir() / "weather" / "DEU_BW_Mannheim.107290_TRY2035.epw");
  Observer ob;
  ob.latitude_deg = f.location().latitude_deg;
  ob.longitude_deg = f.location().longitude_deg;
  ob.elevation_m = f.location().elevation_m;
  const SolarCalculator solar(ob);
  const Instant jan1 = parse_iso8601("2026-01-01T00:30", Zone::parse("+01:00"));
  std::printf("\n## Perez (weather file) against the CIE clear sky 12 with the same D_v, clear hours (bin 7-8), Mannheim\n\n");
  std::printf("| facing | median Perez/CIE | 5th percentile | 95th percentile | hours |\n|---|---|---|---|---|\n");
  std::vector<std::vector<double>> ratio(5);
  const char* names[5] = {"north", "east", "south", "west", "horizontal"};
  for (std::size_t k = 0; k < 8760; ++k) {
    const Instant t = jan1 + std::chrono::hours{static_cast<int>(k)};
    const EpwRecord& r = f.records()[k];
    const SolarPosition s = solar.position(t);
    if (s.elevation_deg < 5 || !(r.diffuse_horizontal_wh_m2 > 0) || !(r.direct_normal_wh_m2 >= 0)) continue;
    const PerezParameters p = perez_parameters(s.zenith_deg, r.diffuse_horizontal_wh_m2, r.direct_normal_wh_m2, 1367);
    if (p.bin < 7) continue;
    const CieSky perez = perez_sky(p, s.sun, 10000), cie(cie_sky_type(12), s.sun, 10000);
    for (int w = 0; w < 4; ++w) {
      const Enu n = enu_from_az_el(90.0 * w, 0);
      ratio[static_cast<std::size_t>(w)].push_back(perez.illuminance(n) / cie.illuminance(n));
    }
    ratio[4].push_back(perez.illuminance(Enu{0, 0, 1}) / cie.illuminance(Enu{0, 0, 1}));
  }
  for (std::size_t w = 0; w < 5; ++w) {
    std::vector<double> v = ratio[w];
    std::sort(v.begin(), v.end());
    std::printf("| %s | %.3f | %.3f | %.3f | %zu |\n", names[w], median(v), v[v.size() / 20], v[v.size() * 19 / 20], v.size());
  }
}

void ground() {
  std::printf("\n## Ground light on the default scene (St. Vitus), albedo 0.2: with the building's blocking vs open ground\n\n");
  const Scene scene = load_scene(default_scene_path());
  const FramePipeline pipeline(scene);
  std::printf("| instant | panes | mean ground_view | min | mean blocked/open ground lux | min | max |\n|---|---|---|---|---|---|---|\n");
  for (const char* when : {"2026-06-21T12:00", "2026-12-21T12:00", "2026-03-20T09:00", "2026-03-20T17:00"}) {
    const Frame f = pipeline.at(parse_iso8601(when, Zone::parse(scene.site.zone)));
    std::vector<double> view, ratio;
    const double sin_h = std::max(0.0, f.sun.sun.up);
    for (std::size_t i = 0; i < f.visibility.size(); ++i) {
      const PaneVisibility& v = f.visibility[i];
      const double open = 0.2 * (f.direct_normal_lux * sin_h + f.diffuse_horizontal_lux) * 0.5;  // vertical pane
      view.push_back(v.ground_view);
      if (open > 0) ratio.push_back(v.ground_illuminance_lux / open);
    }
    const double mv = [&] { double s = 0; for (double x : view) s += x; return s / view.size(); }();
    const double mr = [&] { double s = 0; for (double x : ratio) s += x; return s / ratio.size(); }();
    std::printf("| %s | %zu | %.3f | %.3f | %.3f | %.3f | %.3f |\n", when, view.size(), mv,
                *std::min_element(view.begin(), view.end()), mr, *std::min_element(ratio.begin(), ratio.end()),
                *std::max_element(ratio.begin(), ratio.end()));
  }
  std::printf("\nground rays at set-up: %llu (sky-view rays %llu)\n", static_cast<unsigned long long>(pipeline.occlusion().ground_rays()),
              static_cast<unsigned long long>(pipeline.occlusion().sky_rays()));
}

}  // namespace

int main() {
  twilight_table();
  perez_normalisation();
  perez_against_cie();
  ground();
  return 0;
}
