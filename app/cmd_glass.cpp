// `vitrail glass`: reflectance, transmittance and absorptance of one pane per wavelength, and the colour
// of the light it transmits.
#include <array>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/daylight.h"
#include "core/error.h"
#include "core/text.h"
#include "core/glass.h"
#include "core/optics.h"
#include "core/spectrum.h"
#include "vitrail/version.h"

namespace vitrail::app {

namespace {

struct GlassOptions {
  std::optional<std::string> name, csv;
  bool list = false;
  double angle = 0;
  std::optional<double> thickness, sun_elevation;
  double ior = 1.52;
  std::string optics = "full";
  std::string samples = "81";
  std::string format = "table";
};

// The incident light on the grid, and a description of it.
struct Illuminant {
  std::vector<double> values;
  std::string name;
};

Illuminant illuminant(const WavelengthGrid& grid, const std::optional<double>& sun_elevation) {
  if (!sun_elevation) {
    const SpectrumTable& d65 = cie_d65();
    return {grid.project([&](double nm) { return d65.at(nm); }), "CIE D65"};
  }
  const double e = *sun_elevation;
  if (!(e > 0 && e <= 90))
    throw InputError("--sun-elevation " + fixed(e, 3) + ": expected (0, 90] degrees (no direct sun at or below the horizon)");
  const SampledSpectrum sun = direct_normal_spectrum(90 - e, 1.0);
  const SpectrumTable table{sun.wavelength_nm, sun.value};
  std::vector<double> values = grid.project([&](double nm) { return table.at(nm); });
  // Just above the horizon the beam's air mass leaves no light to have a colour (xy would be 0/0).
  const double lux = kMaxLuminousEfficacy * grid.to_xyz(values).y;
  if (!(lux >= 1e-3))
    throw InputError("--sun-elevation " + clip_for_message(std::to_string(e)) + ": the direct beam there gives " + fixed(lux, 6) +
                     " lux, too little for a colour (it needs at least 0.001 lux)");
  return {std::move(values),
          "direct sun at elevation " + fixed(e, 2) + " deg (SPCTRAL2, 1 AU, W m-2 nm-1)"};
}

struct Colour {
  double luminous_transmittance = 0;
  std::array<double, 2> xy{};
  Rgb linear, display;
  double transmitted_lux = 0;
};

Colour transmitted_colour(const WavelengthGrid& grid, const std::vector<double>& light, const std::vector<double>& t) {
  std::vector<double> out(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) out[i] = light[i] * t[i];
  const Xyz white = grid.to_xyz(light), xyz = grid.to_xyz(out);
  Colour c;
  c.luminous_transmittance = xyz.y / white.y;
  c.xy = chromaticity(xyz);
  c.linear = xyz_to_linear_srgb({xyz.x / white.y, xyz.y / white.y, xyz.z / white.y});
  c.display = {srgb_encode(c.linear.r), srgb_encode(c.linear.g), srgb_encode(c.linear.b)};
  c.transmitted_lux = kMaxLuminousEfficacy * xyz.y;
  return c;
}

void list_glasses() {
  const WavelengthGrid grid = WavelengthGrid::sampled(81);
  const Illuminant d65 = illuminant(grid, std::nullopt);
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-22s %-42s %9s %8s\n", "id", "name", "thick_mm", "Tv_D65");
  out << line;
  for (const Glass& g : bundled_glasses()) {
    const PaneSpectra s = evaluate_pane(project_glass(g, grid), Incidence::from_degrees(0), OpticsModel::full);
    const Colour c = transmitted_colour(grid, d65.values, s.transmittance);
    std::snprintf(line, sizeof line, "%-22s %-42s %9.3f %8.4f\n", g.id.c_str(), g.name.c_str(), g.total_thickness_mm(),
                  c.luminous_transmittance);
    out << line;
  }
  std::cout << out.str();
}

void run(const GlassOptions& o) {
  if (o.list) {
    list_glasses();
    return;
  }
  if (o.format != "table" && o.format != "csv" && o.format != "json")
    throw InputError("--format '" + o.format + "': expected table, csv or json");
  if (o.name.has_value() == o.csv.has_value())
    throw InputError(o.name ? "give a glass NAME or --csv FILE, not both" : "give a glass NAME (see vitrail glass --list) or --csv FILE");
  if (!(o.angle >= 0 && o.angle <= 90)) throw InputError("--angle " + fixed(o.angle, 3) + ": expected [0, 90] degrees");
  if (o.thickness && !(*o.thickness >= 0)) throw InputError("--thickness " + fixed(*o.thickness, 3) + ": must be >= 0 mm");
  const OpticsModel model = parse_optics_model(o.optics);
  const WavelengthGrid grid = WavelengthGrid::parse(o.samples);

  Glass glass;
  if (o.csv) {
    glass = glass_from_transmittance_csv(*o.csv, o.thickness.value_or(3.0), o.ior);
  } else {
    glass = find_glass(*o.name);
    if (o.thickness) glass.thickness_mm = *o.thickness;
  }
  const PaneSpectra s = evaluate_pane(project_glass(glass, grid), Incidence::from_degrees(o.angle), model);
  const Illuminant light = illuminant(grid, o.sun_elevation);
  const Colour c = transmitted_colour(grid, light.values, s.transmittance);
  const auto nm = grid.wavelength_nm();

  std::ostringstream out;
  if (o.format == "json") {
    nlohmann::ordered_json j;
    j["vitrail"] = kVersion;
    j["glass"] = {{"id", glass.id}, {"name", glass.name}, {"provenance", glass.provenance},
                  {"thickness_mm", glass.thickness_mm}, {"ior_589nm", glass.ior},
                  {"flash_thickness_mm", glass.flash ? glass.flash->thickness_mm : 0.0}};
    j["optics"] = to_string(model);
    j["samples"] = grid.name();
    j["angle_deg"] = o.angle;
    j["illuminant"] = light.name;
    nlohmann::ordered_json rows = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < nm.size(); ++i)
      rows.push_back({{"wavelength_nm", nm[i]}, {"reflectance", s.reflectance[i]},
                      {"transmittance", s.transmittance[i]}, {"absorptance", s.absorptance[i]}});
    j["spectrum"] = rows;
    j["summary"] = {{"luminous_transmittance", c.luminous_transmittance},
                    {"x", c.xy[0]}, {"y", c.xy[1]},
                    {"linear_srgb", {c.linear.r, c.linear.g, c.linear.b}},
                    {"srgb", {c.display.r, c.display.g, c.display.b}}};
    if (o.sun_elevation) j["summary"]["transmitted_illuminance_lux"] = c.transmitted_lux;
    out << j.dump(2) << "\n";
  } else if (o.format == "csv") {
    out << "# glass " << glass.id << ", optics " << to_string(model) << ", samples " << grid.name() << ", angle "
        << fixed(o.angle, 3) << " deg, " << light.name << "\n";
    out << "# luminous_transmittance " << fixed(c.luminous_transmittance, 6) << ", x " << fixed(c.xy[0], 5) << ", y "
        << fixed(c.xy[1], 5) << ", linear_srgb " << fixed(c.linear.r, 5) << " " << fixed(c.linear.g, 5) << " "
        << fixed(c.linear.b, 5) << ", srgb " << fixed(c.display.r, 5) << " " << fixed(c.display.g, 5) << " "
        << fixed(c.display.b, 5) << "\n";
    out << "wavelength_nm,reflectance,transmittance,absorptance\n";
    for (std::size_t i = 0; i < nm.size(); ++i)
      out << fixed(nm[i], 2) << "," << fixed(s.reflectance[i], 8) << "," << fixed(s.transmittance[i], 8) << ","
          << fixed(s.absorptance[i], 8) << "\n";
  } else {
    out << glass.name << "  [" << glass.id << "]\n";
    if (!glass.provenance.empty()) out << "  " << glass.provenance << "\n";
    out << "thickness " << fixed(glass.thickness_mm, 3) << " mm"
        << (glass.flash ? " + flashed layer " + fixed(glass.flash->thickness_mm, 3) + " mm" : std::string()) << ", n(589 nm) "
        << fixed(glass.ior, 4) << "\n";
    out << "optics " << to_string(model) << "   samples " << grid.name() << "   angle " << fixed(o.angle, 3) << " deg\n";
    out << "light  " << light.name << "\n\n";
    out << (grid.kind() == WavelengthGrid::Kind::rgb ? "band_nm " : "  nm    ") << "  reflectance  transmittance  absorptance\n";
    for (std::size_t i = 0; i < nm.size(); ++i) {
      char line[128];
      std::snprintf(line, sizeof line, "%7.2f %13.6f %14.6f %12.6f\n", nm[i], s.reflectance[i], s.transmittance[i],
                    s.absorptance[i]);
      out << line;
    }
    out << "\nluminous transmittance (CIE Y)  " << fixed(c.luminous_transmittance, 5) << "\n";
    out << "chromaticity x, y               " << fixed(c.xy[0], 5) << ", " << fixed(c.xy[1], 5) << "\n";
    out << "linear sRGB (incident Y = 1)    " << fixed(c.linear.r, 5) << " " << fixed(c.linear.g, 5) << " " << fixed(c.linear.b, 5) << "\n";
    char hex[16];
    std::snprintf(hex, sizeof hex, "#%02X%02X%02X", static_cast<int>(c.display.r * 255 + 0.5),
                  static_cast<int>(c.display.g * 255 + 0.5), static_cast<int>(c.display.b * 255 + 0.5));
    out << "display sRGB                    " << fixed(c.display.r, 4) << " " << fixed(c.display.g, 4) << " "
        << fixed(c.display.b, 4) << "  " << hex << "\n";
    if (o.sun_elevation) out << "transmitted illuminance         " << fixed(c.transmitted_lux, 1) << " lux (normal to the beam)\n";
  }
  std::cout << out.str();
}

}  // namespace

void add_glass_command(CLI::App& app) {
  auto o = std::make_shared<GlassOptions>();
  CLI::App* cmd = app.add_subcommand("glass", "Reflectance, transmittance and colour of one pane per wavelength");
  cmd->add_option("name", o->name, "Bundled glass id (see --list)");
  cmd->add_option("--csv", o->csv, "Measured normal-incidence transmittance: CSV wavelength_nm,transmittance (0-1)");
  cmd->add_flag("--list", o->list, "List the bundled glasses");
  cmd->add_option("--angle", o->angle, "Angle of incidence, degrees [0, 90]")->capture_default_str();
  cmd->add_option("--thickness", o->thickness,
                  "Substrate thickness, mm (default: the glass's own; with --csv the measured sample's, default 3)");
  cmd->add_option("--ior", o->ior, "With --csv: refractive index used to remove the surface reflections")->capture_default_str();
  cmd->add_option("--optics", o->optics, "paper (the seed's eq. 7) or full (two faces, s and p)")->capture_default_str();
  cmd->add_option("--samples", o->samples, "Spectral grid: rgb, 4..81 samples over 380-780 nm, or reference (1 nm)")
      ->capture_default_str();
  cmd->add_option("--format", o->format, "table, csv or json")->capture_default_str();
  cmd->add_option("--sun-elevation", o->sun_elevation,
                  "Light the pane with the direct sun at this elevation (deg) instead of D65");
  cmd->callback([o] { run(*o); });
}

}  // namespace vitrail::app
