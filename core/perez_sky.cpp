#include "core/perez_sky.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/data_path.h"
#include "core/daylight.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail {

namespace {

struct Bin {
  double eps_lo = 0, eps_hi = 0;
  std::array<std::array<double, 4>, 5> x{};  // a, b, c, d, e × (x1..x4)
};

std::vector<Bin> load_bins() {
  const std::string path = data_file("sky/perez1993_sky_luminance_coefficients.csv").string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::vector<Bin> bins;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (trim(line).empty() || line[0] == '#') continue;
    const std::vector<std::string_view> f = split_csv_line(line);
    const std::string where = path + ":" + std::to_string(line_no);
    if (f.size() != 23) throw InputError(where + ": expected 23 fields, found " + std::to_string(f.size()));
    if (!header) {
      if (f[0] != "bin" || f[3] != "a1" || f[22] != "e4") throw InputError(where + ": unexpected header");
      header = true;
      continue;
    }
    const auto number = [&](std::size_t i) {
      if (f[i] == "inf") return std::numeric_limits<double>::infinity();
      const auto v = parse_double(f[i]);
      if (!v) throw InputError(where + ": field " + std::to_string(i + 1) + " is not a number: '" + std::string(f[i]) + "'");
      return *v;
    };
    if (number(0) != static_cast<double>(bins.size() + 1)) throw InputError(where + ": bins out of order");
    Bin b;
    b.eps_lo = number(1);
    b.eps_hi = number(2);
    for (std::size_t p = 0; p < 5; ++p)
      for (std::size_t k = 0; k < 4; ++k) b.x[p][k] = number(3 + 4 * p + k);
    bins.push_back(b);
  }
  if (bins.size() != 8) throw InputError(path + ": expected 8 clearness bins, found " + std::to_string(bins.size()));
  return bins;
}

const std::vector<Bin>& bins() {
  static const std::vector<Bin> b = load_bins();
  return b;
}

}  // namespace

PerezParameters perez_parameters(double sun_zenith_deg, double diffuse, double direct, double extraterrestrial) {
  if (!std::isfinite(sun_zenith_deg)) throw InputError("Perez sky: the sun's zenith angle is not finite");
  if (!(std::isfinite(diffuse) && diffuse > 0))
    throw InputError("Perez sky: diffuse horizontal irradiance must be > 0 W/m2, got " + std::to_string(diffuse));
  if (!(std::isfinite(direct) && direct >= 0))
    throw InputError("Perez sky: direct normal irradiance must be >= 0 W/m2, got " + std::to_string(direct));
  if (!(std::isfinite(extraterrestrial) && extraterrestrial > 0))
    throw InputError("Perez sky: extraterrestrial irradiance must be > 0 W/m2");
  const double zdeg = std::clamp(sun_zenith_deg, 0.0, 90.0);
  const double z = zdeg * std::acos(-1.0) / 180;
  constexpr double kappa = 1.041;
  const double z3 = kappa * z * z * z;
  PerezParameters p;
  p.epsilon = std::clamp(((diffuse + direct) / diffuse + z3) / (1 + z3), 1.0, 11.9);
  p.delta = std::clamp(air_mass_kasten_young(zdeg) * diffuse / extraterrestrial, 0.01, 0.6);
  if (p.epsilon > 1.065 && p.epsilon < 2.8) p.delta = std::max(p.delta, 0.2);
  const std::vector<Bin>& table = bins();
  std::size_t k = 0;
  while (k + 1 < table.size() && p.epsilon >= table[k].eps_hi) ++k;
  p.bin = static_cast<int>(k + 1);
  const auto& x = table[k].x;
  const auto linear = [&](std::size_t i) { return x[i][0] + x[i][1] * z + p.delta * (x[i][2] + x[i][3] * z); };
  p.a = linear(0);
  p.b = linear(1);
  p.e = linear(4);
  if (k == 0) {
    p.c = std::exp(std::pow(p.delta * (x[2][0] + x[2][1] * z), x[2][2])) - x[2][3];
    p.d = -std::exp(p.delta * (x[3][0] + x[3][1] * z)) + x[3][2] + p.delta * x[3][3];
  } else {
    p.c = linear(2);
    p.d = linear(3);
  }
  return p;
}

CieSkyType perez_sky_type(const PerezParameters& p) {
  CieSkyType t;
  t.type = 0;
  t.perez = true;
  t.a = p.a, t.b = p.b, t.c = p.c, t.d = p.d, t.e = p.e;
  t.description = "Perez 1993 all-weather sky, clearness bin " + std::to_string(p.bin) + " (epsilon " +
                  fixed(p.epsilon, 3) + ", delta " + fixed(p.delta, 3) + ")";
  return t;
}

CieSky perez_sky(const PerezParameters& p, Enu sun, double diffuse_horizontal_lux) {
  return CieSky(perez_sky_type(p), sun, diffuse_horizontal_lux, kPerezNormalisationNodes);
}

}  // namespace vitrail
