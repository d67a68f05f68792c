#include "core/glass.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "core/data_path.h"
#include "core/csv.h"
#include "core/error.h"
#include "core/text.h"
#include "core/toml_guard.h"

namespace vitrail {

namespace {

constexpr double kTableLo = 300, kTableHi = 830;  // nm, 1 nm step
constexpr double kSodiumD = 0.5893;               // µm
constexpr double kHcEvNm = 1239.841984;           // h c in eV nm

std::string fmt(double v, int decimals) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(decimals);
  os << v;
  return os.str();
}

}  // namespace

double AbsorptionBand::alpha_at(double nm) const {
  const double dnu = 1e7 / nm - 1e7 / centre_nm;
  return peak_per_mm * std::exp(-4 * std::log(2.0) * dnu * dnu / (fwhm_cm1 * fwhm_cm1));
}

double UrbachEdge::alpha_at(double nm) const {
  if (alpha_per_mm == 0) return 0;
  const double exponent = (kHcEvNm / nm - kHcEvNm / wavelength_nm) / urbach_ev;
  // The cap keeps exp() finite far into the UV, where the glass is opaque anyway.
  const double cap_exponent = std::log(kEdgeCapPerMm / alpha_per_mm);
  return exponent >= cap_exponent ? kEdgeCapPerMm : alpha_per_mm * std::exp(exponent);
}

double AbsorptionModel::alpha_at(double nm) const {
  double a = background_per_mm;
  for (const UrbachEdge& e : edges) a += e.alpha_at(nm);
  for (const AbsorptionBand& b : bands) a += b.alpha_at(nm);
  return a;
}

SpectrumTable AbsorptionModel::tabulate() const {
  SpectrumTable t;
  for (double nm = kTableLo; nm <= kTableHi; nm += 1) {
    t.wavelength_nm.push_back(nm);
    t.value.push_back(alpha_at(nm));
  }
  return t;
}

double Glass::ior_at(double nm) const {
  const double inv2 = 1 / ((nm * 1e-3) * (nm * 1e-3)), inv2_d = 1 / (kSodiumD * kSodiumD);
  return ior + cauchy_b_um2 * (inv2 - inv2_d) + cauchy_c_um4 * (inv2 * inv2 - inv2_d * inv2_d);
}

double Glass::optical_depth_at(double nm) const {
  double depth = alpha_per_mm.at(nm) * thickness_mm;
  if (flash) depth += flash->alpha_per_mm.at(nm) * flash->thickness_mm;
  return depth;
}

double Glass::total_thickness_mm() const { return thickness_mm + (flash ? flash->thickness_mm : 0.0); }

void Glass::validate(const std::string& where) const {
  const auto fail = [&](const std::string& field, const std::string& why) {
    throw InputError(where + ": " + field + ": " + why);
  };
  if (!(thickness_mm >= 0)) fail("thickness_mm", fmt(thickness_mm, 4) + " mm is negative");
  if (!(ior > 1 && ior <= 3)) fail("ior", fmt(ior, 4) + " is outside (1, 3]");
  for (double nm : {kTableLo, 380.0, 780.0, kTableHi}) {
    const double n = ior_at(nm);
    if (!(n > 1 && n <= 3)) fail("cauchy_b_um2", "the dispersion gives n = " + fmt(n, 4) + " at " + fmt(nm, 0) + " nm");
  }
  if (!(scatter_exponent >= 0)) fail("scatter_exponent", "must be ≥ 0");
  if (!(diffuse_fraction >= 0 && diffuse_fraction <= 1)) fail("diffuse_fraction", "must be in [0, 1]");
  const auto check_alpha = [&](const SpectrumTable& t, const std::string& field) {
    for (double a : t.value)
      if (!(a >= 0) || !std::isfinite(a)) fail(field, "absorption must be finite and ≥ 0");
  };
  check_alpha(alpha_per_mm, "absorption");
  if (flash) {
    if (!(flash->thickness_mm >= 0)) fail("flash.thickness_mm", "must be ≥ 0");
    check_alpha(flash->alpha_per_mm, "flash.absorption");
  }
}

// ---------------------------------------------------------------------------------------------------
// TOML library

namespace {

class TomlReader {
public:
  explicit TomlReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::source_region& at, const std::string& field, const std::string& why) const {
    std::string where = source_;
    if (at.begin) where += ":" + std::to_string(at.begin.line) + ":" + std::to_string(at.begin.column);
    throw InputError(where + ": " + field + ": " + why);
  }
  [[noreturn]] void fail(const toml::node* node, const std::string& field, const std::string& why) const {
    fail(node ? node->source() : toml::source_region{}, field, why);
  }

  void check_keys(const toml::table& t, const std::string& prefix, const std::vector<std::string>& allowed) const {
    for (auto&& [key, node] : t) {
      const std::string k(key.str());
      if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
        fail(key.source(), prefix + k, "unknown key" + did_you_mean(k, allowed));
    }
  }

  std::optional<double> number(const toml::table& t, const std::string& prefix, const std::string& key,
                               double lo, double hi) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const auto v = n->value<double>();
    if (!v || !(n->is_floating_point() || n->is_integer())) fail(n, prefix + key, "expected a number");
    if (!(*v >= lo && *v <= hi)) fail(n, prefix + key, fmt(*v, 6) + " is outside [" + fmt(lo, 4) + ", " + fmt(hi, 4) + "]");
    return v;
  }

  double required(const toml::table& t, const std::string& prefix, const std::string& key, double lo, double hi,
                  const toml::node* owner) const {
    const auto v = number(t, prefix, key, lo, hi);
    if (!v) fail(owner, prefix + key, "missing");
    return *v;
  }

  std::string text(const toml::table& t, const std::string& key) const {
    const toml::node* n = t.get(key);
    if (!n) return {};
    const auto v = n->value<std::string>();
    if (!v || !n->is_string()) fail(n, key, "expected a string");
    return *v;
  }

  std::vector<const toml::table*> tables(const toml::table& t, const std::string& prefix, const std::string& key) const {
    std::vector<const toml::table*> out;
    const toml::node* n = t.get(key);
    if (!n) return out;
    const toml::array* a = n->as_array();
    if (!a) fail(n, prefix + key, "expected an array of tables ([[" + prefix + key + "]])");
    for (const toml::node& e : *a) {
      if (!e.as_table()) fail(&e, prefix + key, "expected a table");
      out.push_back(e.as_table());
    }
    return out;
  }

  AbsorptionModel absorption(const toml::table& t, const std::string& prefix) const {
    check_keys(t, prefix, {"background_per_mm", "edge", "band"});
    AbsorptionModel m;
    m.background_per_mm = number(t, prefix, "background_per_mm", 0, 1e4).value_or(0);
    for (const toml::table* e : tables(t, prefix, "edge")) {
      const std::string p = prefix + "edge.";
      check_keys(*e, p, {"wavelength_nm", "alpha_per_mm", "urbach_ev"});
      UrbachEdge edge;
      edge.wavelength_nm = required(*e, p, "wavelength_nm", 200, 2000, e);
      edge.alpha_per_mm = required(*e, p, "alpha_per_mm", 0, 1e4, e);
      edge.urbach_ev = required(*e, p, "urbach_ev", 1e-3, 5, e);
      m.edges.push_back(edge);
    }
    for (const toml::table* b : tables(t, prefix, "band")) {
      const std::string p = prefix + "band.";
      check_keys(*b, p, {"species", "centre_nm", "fwhm_cm1", "peak_per_mm"});
      AbsorptionBand band;
      band.species = text(*b, "species");
      band.centre_nm = required(*b, p, "centre_nm", 200, 5000, b);
      band.fwhm_cm1 = required(*b, p, "fwhm_cm1", 10, 50000, b);
      band.peak_per_mm = required(*b, p, "peak_per_mm", 0, 1e4, b);
      m.bands.push_back(band);
    }
    return m;
  }

  const toml::table& sub_table(const toml::table& t, const std::string& key, const toml::node* owner) const {
    const toml::node* n = t.get(key);
    if (!n) fail(owner, key, "missing (a [" + key + "] table)");
    if (!n->as_table()) fail(n, key, "expected a table");
    return *n->as_table();
  }

private:
  std::string source_;
};

}  // namespace

Glass parse_glass_toml(std::string_view toml_text, const std::string& source_name) {
  const toml::table doc = parse_toml(toml_text, source_name);  // core/toml_guard.h
  const TomlReader r(source_name);
  r.check_keys(doc, "", {"name", "provenance", "thickness_mm", "ior", "cauchy_b_um2", "cauchy_c_um4",
                         "scatter_exponent", "diffuse_fraction", "absorption", "flash", "texture"});
  Glass g;
  g.id = std::filesystem::path(source_name).stem().string();
  g.name = r.text(doc, "name");
  if (g.name.empty()) r.fail(nullptr, "name", "missing");
  g.provenance = r.text(doc, "provenance");
  g.thickness_mm = r.number(doc, "", "thickness_mm", 0, 100).value_or(g.thickness_mm);
  g.ior = r.number(doc, "", "ior", 1.0001, 3).value_or(g.ior);
  g.cauchy_b_um2 = r.number(doc, "", "cauchy_b_um2", -1, 1).value_or(0);
  g.cauchy_c_um4 = r.number(doc, "", "cauchy_c_um4", -1, 1).value_or(0);
  g.scatter_exponent = r.number(doc, "", "scatter_exponent", 0, 1e6).value_or(g.scatter_exponent);
  g.diffuse_fraction = r.number(doc, "", "diffuse_fraction", 0, 1).value_or(g.diffuse_fraction);
  g.alpha_per_mm = r.absorption(r.sub_table(doc, "absorption", nullptr), "absorption.").tabulate();
  if (const toml::node* tx = doc.get("texture")) {
    if (!tx->as_table()) r.fail(tx, "texture", "expected a table");
    const toml::table& tt = *tx->as_table();
    r.check_keys(tt, "texture.", {"thickness_variation", "cell_mm", "hammer_rad", "streak_amplitude", "streak_length_mm",
                                  "streak_width_mm", "seeds_per_dm2", "seed_radius_mm", "seed_contrast"});
    GlassTexture& x = g.texture;
    x.thickness_variation = r.number(tt, "texture.", "thickness_variation", 0, 0.5).value_or(x.thickness_variation);
    x.cell_mm = r.number(tt, "texture.", "cell_mm", 1, 10000).value_or(x.cell_mm);
    x.hammer_rad = r.number(tt, "texture.", "hammer_rad", 0, 0.2).value_or(x.hammer_rad);
    x.streak_amplitude = r.number(tt, "texture.", "streak_amplitude", 0, 0.5).value_or(x.streak_amplitude);
    x.streak_length_mm = r.number(tt, "texture.", "streak_length_mm", 1, 10000).value_or(x.streak_length_mm);
    x.streak_width_mm = r.number(tt, "texture.", "streak_width_mm", 0.5, 10000).value_or(x.streak_width_mm);
    x.seeds_per_dm2 = r.number(tt, "texture.", "seeds_per_dm2", 0, 400).value_or(x.seeds_per_dm2);
    x.seed_radius_mm = r.number(tt, "texture.", "seed_radius_mm", 0.05, 5).value_or(x.seed_radius_mm);
    x.seed_contrast = r.number(tt, "texture.", "seed_contrast", 0, 1).value_or(x.seed_contrast);
    // A seed must fit in its lattice cell (docs/rendering.md): r ≤ cell / 4, cell = 100 mm / √(2 density).
    if (x.seeds_per_dm2 > 0 && x.seed_radius_mm > 25.0 / std::sqrt(2 * x.seeds_per_dm2))
      r.fail(tt.get("seed_radius_mm") ? tt.get("seed_radius_mm") : tt.get("seeds_per_dm2"), "texture.seed_radius_mm",
             fmt(x.seed_radius_mm, 3) + " mm does not fit " + fmt(x.seeds_per_dm2, 3) +
                 " seeds per dm² (at most 25 mm / √(2 · seeds_per_dm2))");
  }
  if (const toml::node* f = doc.get("flash")) {
    if (!f->as_table()) r.fail(f, "flash", "expected a table");
    const toml::table& ft = *f->as_table();
    r.check_keys(ft, "flash.", {"thickness_mm", "absorption"});
    FlashedLayer layer;
    layer.thickness_mm = r.required(ft, "flash.", "thickness_mm", 0, 100, f);
    const toml::node* fa = ft.get("absorption");
    if (!fa || !fa->as_table()) r.fail(f, "flash.absorption", "missing (a [flash.absorption] table)");
    layer.alpha_per_mm = r.absorption(*fa->as_table(), "flash.absorption.").tabulate();
    g.flash = layer;
  }
  g.validate(source_name);
  return g;
}

Glass load_glass_toml(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_glass_toml(ss.str(), path);
}

const std::vector<Glass>& bundled_glasses() {
  static const std::vector<Glass> glasses = [] {
    std::vector<std::string> paths;
    for (const auto& entry : std::filesystem::directory_iterator(data_file("glass")))
      if (entry.path().extension() == ".toml") paths.push_back(entry.path().string());
    std::sort(paths.begin(), paths.end());
    std::vector<Glass> out;
    for (const std::string& p : paths) out.push_back(load_glass_toml(p));
    return out;
  }();
  return glasses;
}

const Glass& find_glass(std::string_view id) {
  const auto& all = bundled_glasses();
  std::vector<std::string> ids;
  for (const Glass& g : all) {
    if (g.id == id) return g;
    ids.push_back(g.id);
  }
  std::string list;
  for (const std::string& s : ids) list += (list.empty() ? "" : ", ") + s;
  throw InputError("unknown glass '" + std::string(id) + "'" + did_you_mean(id, ids) + "; bundled glasses: " + list);
}

// ---------------------------------------------------------------------------------------------------
// Normal-incidence slab relations (glass-chromophores.md §3)

double normal_reflectance(double n) {
  const double q = (n - 1) / (n + 1);
  return q * q;
}

double slab_transmittance(double tau, double r) {
  return tau * (1 - r) * (1 - r) / (1 - r * r * tau * tau);
}

double internal_transmittance(double t, double r) {
  const double u = (1 - r) * (1 - r);
  return 2 * t / (u + std::sqrt(u * u + 4 * r * r * t * t));
}

Glass glass_from_transmittance_csv(const std::string& path, double thickness_mm, double ior) {
  if (!(thickness_mm > 0)) throw InputError(path + ": the thickness must be > 0 mm to recover α = −ln τ / d");
  if (!(ior > 1 && ior <= 3)) throw InputError(path + ": ior " + fmt(ior, 4) + " is outside (1, 3]");
  CsvOptions options;
  options.comment = '#';
  CsvReader reader = CsvReader::open(path, "transmittance CSV", options);
  const std::vector<std::string> expected{"wavelength_nm", "transmittance"};
  int col_nm = -1, col_t = -1;
  std::size_t columns = 0;
  Glass g;
  g.id = std::filesystem::path(path).stem().string();
  g.name = g.id;
  g.thickness_mm = thickness_mm;
  g.ior = ior;
  g.scatter_exponent = 200;
  std::vector<std::string> fields;
  while (reader.next(fields)) {
    const std::string where = reader.where();
    if (columns == 0) {
      columns = fields.size();
      for (std::size_t c = 0; c < fields.size(); ++c)
        if (fields[c] != expected[0] && fields[c] != expected[1])
          throw InputError(where + ": column " + std::to_string(c + 1) + " '" + clip_for_message(fields[c]) + "': unknown column" +
                           did_you_mean(fields[c], expected) + "; expected wavelength_nm,transmittance");
      const CsvHeader header(fields, where);  // a duplicated column is an error
      col_nm = static_cast<int>(header.require(expected[0]));
      col_t = static_cast<int>(header.require(expected[1]));
      continue;
    }
    if (fields.size() != columns)
      throw InputError(where + ": expected " + std::to_string(columns) + " fields, found " + std::to_string(fields.size()));
    const auto nm = parse_double(fields[static_cast<std::size_t>(col_nm)]);
    const auto t = parse_double(fields[static_cast<std::size_t>(col_t)]);
    if (!nm || *nm <= 0 || *nm > 1e5)
      throw InputError(where + ": column 'wavelength_nm': '" + clip_for_message(fields[static_cast<std::size_t>(col_nm)]) +
                       "' is not a positive number of nm (at most 1e5)");
    if (!t) throw InputError(where + ": column 'transmittance': '" + clip_for_message(fields[static_cast<std::size_t>(col_t)]) + "' is not a number");
    if (!g.alpha_per_mm.wavelength_nm.empty() && *nm <= g.alpha_per_mm.wavelength_nm.back())
      throw InputError(where + ": column 'wavelength_nm': wavelengths must increase");
    const std::string at = " at " + fmt(*nm, 1) + " nm";
    if (*t > 1 && *t <= 100)
      throw InputError(where + ": column 'transmittance': " + fmt(*t, 4) + at + " is above 1; write fractions in (0, 1), not percent");
    if (!(*t > 0 && *t < 1))
      throw InputError(where + ": column 'transmittance': " + fmt(*t, 6) + at + " is outside (0, 1) (0 would be an infinite α)");
    const double r = normal_reflectance(g.ior_at(*nm));
    const double t_max = (1 - r) / (1 + r);
    double tau = internal_transmittance(*t, r);
    if (tau > 1 + 1e-9)
      throw InputError(where + ": column 'transmittance': " + fmt(*t, 6) + at + " is above " + fmt(t_max, 6) +
                       ", the most a non-absorbing slab of n = " + fmt(g.ior_at(*nm), 4) +
                       " can transmit (each face reflects r = " + fmt(r, 5) +
                       ", so T_max = (1 - r)/(1 + r)); the index is too high or the data are not a plain slab's");
    tau = std::min(tau, 1.0);
    g.alpha_per_mm.wavelength_nm.push_back(*nm);
    g.alpha_per_mm.value.push_back(-std::log1p(tau - 1) / thickness_mm);
  }
  const auto& w = g.alpha_per_mm.wavelength_nm;
  if (w.size() < 2) throw InputError(path + ": needs a header and at least two rows");
  if (w.front() > 380 || w.back() < 780)
    throw InputError(path + ": the spectrum covers " + fmt(w.front(), 1) + "-" + fmt(w.back(), 1) +
                     " nm; colour needs at least 380-780 nm");
  g.provenance = "measured normal-incidence transmittance " + path + " (d = " + fmt(thickness_mm, 3) +
                 " mm, n = " + fmt(ior, 4) + "; α by inverting T = τ(1-r)²/(1-r²τ²))";
  g.validate(path);
  return g;
}

}  // namespace vitrail
