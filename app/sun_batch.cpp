#include "app/sun_batch.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>
#include <vector>

#include "core/csv.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail::app {

namespace {

// The input columns. `site_elevation_m` is also accepted under its former name `elevation`; the
// output writes the canonical name, so no two output columns share a name.
const std::vector<std::string> kKnownColumns = {"time",        "jd",      "latitude", "longitude", "site_elevation_m",
                                                "elevation",   "pressure", "temperature", "delta_t", "delta_ut1",
                                                "refraction"};

}  // namespace

std::string run_sun_batch(const std::string& path, SolarAlgorithm algorithm) {
  CsvReader reader = CsvReader::open(path, "batch file");
  std::vector<std::string> fields;
  std::optional<CsvHeader> header;
  std::map<std::string, std::size_t> column;  // canonical name → index
  std::ostringstream out;

  while (reader.next(fields)) {
    const std::string line_where = reader.where();
    const auto where = [&](const std::string& col) { return line_where + ": column '" + col + "': "; };
    if (!header) {
      header.emplace(fields, line_where);
      std::vector<std::string> names;
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string& name = fields[i];
        bool known = false;
        for (const auto& k : kKnownColumns) known = known || k == name;
        if (!known)
          throw InputError(where(clip_for_message(name)) + "unknown column" + did_you_mean(name, kKnownColumns) +
                           "; expected time or jd, latitude, longitude, and optionally site_elevation_m, pressure, "
                           "temperature, delta_t, delta_ut1, refraction");
        const std::string canonical = name == "elevation" ? "site_elevation_m" : name;
        if (column.count(canonical))
          throw InputError(where(name) + "the column appears twice (as 'elevation' and 'site_elevation_m')");
        column[canonical] = i;
        names.push_back(canonical);
      }
      if (column.count("time") == column.count("jd"))
        throw InputError(line_where + ": the header needs exactly one of the columns 'time' and 'jd'");
      for (const char* required : {"latitude", "longitude"})
        if (!column.count(required)) throw InputError(line_where + ": the header lacks the column '" + std::string(required) + "'");
      for (const char* added : {"sun_zenith_deg", "sun_azimuth_deg", "sun_elevation_deg", "sunrise", "transit", "sunset", "day"})
        names.emplace_back(added);
      out << csv_row(names);
      continue;
    }
    if (fields.size() != header->size())
      throw InputError(line_where + ": the row has " + std::to_string(fields.size()) + " fields, the header " +
                       std::to_string(header->size()));
    const auto text = [&](const char* col) -> std::optional<std::string> {
      const auto it = column.find(col);
      if (it == column.end() || fields[it->second].empty()) return std::nullopt;
      return fields[it->second];
    };
    const auto number = [&](const char* col) -> std::optional<double> {
      const auto t = text(col);
      if (!t) return std::nullopt;
      const auto v = parse_double(*t);
      if (!v) throw InputError(where(col) + "'" + clip_for_message(*t) + "' is not a finite number");
      return v;
    };
    const auto required_number = [&](const char* col) {
      const auto v = number(col);
      if (!v) throw InputError(where(col) + "the value is missing");
      return *v;
    };

    Observer obs;
    obs.latitude_deg = required_number("latitude");
    obs.longitude_deg = required_number("longitude");
    obs.elevation_m = number("site_elevation_m").value_or(0.0);
    obs.pressure_mbar = number("pressure");
    obs.temperature_c = number("temperature").value_or(12.0);
    obs.refraction_deg = number("refraction").value_or(0.5667);
    if (const auto problem = obs.problem())
      throw InputError(where(problem->field == "elevation" ? header->names()[column.at("site_elevation_m")] : problem->field) +
                       problem->message);

    TimeScales scales;
    scales.delta_t_s = number("delta_t");
    scales.delta_ut1_s = number("delta_ut1").value_or(0.0);
    if (!(std::abs(scales.delta_ut1_s) <= 1.0)) throw InputError(where("delta_ut1") + "|ΔUT1| must be at most 1 s");
    if (scales.delta_t_s && !(std::abs(*scales.delta_t_s) <= 8000.0))
      throw InputError(where("delta_t") + "ΔT must be within [-8000, 8000] s (SPA's range)");

    Instant t;
    Zone zone = Zone::utc();
    if (column.count("time")) {
      const auto value = text("time");
      if (!value) throw InputError(where("time") + "the value is missing");
      ParsedTime parsed;
      try {
        parsed = parse_iso8601_with_offset(*value, Zone::utc());
      } catch (const InputError& e) {
        throw InputError(where("time") + e.what());
      }
      if (!parsed.offset) throw InputError(where("time") + "'" + clip_for_message(*value) + "' needs an offset (Z or ±hh:mm)");
      t = parsed.instant;
      zone = Zone::fixed(*parsed.offset);
    } else {
      const double jd = required_number("jd");
      if (!(jd > 0 && jd < 5.6e6)) throw InputError(where("jd") + "the Julian Day must be in (0, 5.6e6)");
      // The jd column is UT1: the UTC instant is jd − ΔUT1.
      t = instant_from_julian_day(jd - scales.delta_ut1_s / 86400.0);
    }

    // Errors of the computation itself (a date beyond the calendar's range) name the row too.
    const auto row_context = [&](auto&& compute) {
      try {
        return compute();
      } catch (const InputError& e) {
        throw InputError(line_where + ": " + e.what());
      }
    };
    const SolarCalculator calc = row_context([&] { return SolarCalculator(obs, scales, algorithm); });
    const SolarPosition p = calc.position(t);
    const SunEvents ev = row_context([&] { return sun_events(local_day(local_date(t, zone), zone), calc); });
    const auto when = [&](const std::optional<Instant>& i) { return i ? format_iso8601(*i, zone) : std::string{}; };
    for (const std::string& f : fields) out << csv_field(f) << ",";
    out << fixed(p.zenith_deg, 6) << "," << fixed(p.azimuth_deg, 6) << "," << fixed(p.elevation_deg, 6) << ","
        << when(ev.sunrises.empty() ? std::nullopt : std::optional<Instant>(ev.sunrises.front())) << ","
        << when(ev.transit) << ","
        << when(ev.sunsets.empty() ? std::nullopt : std::optional<Instant>(ev.sunsets.front())) << ","
        << to_string(ev.state) << "\n";
  }
  if (!header) throw InputError(path + ": the batch file is empty (it needs a header row)");
  return out.str();
}

}  // namespace vitrail::app
