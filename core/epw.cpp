#include "core/epw.h"

#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/csv.h"
#include "core/error.h"
#include "core/text.h"

namespace vitrail {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kFields = 35;
constexpr std::size_t kHeaderLines = 8;
constexpr std::size_t kHours = 8760;
constexpr std::array<int, 12> kMonthDays{31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};

int day_of_year(int month, int day) {  // 0-based, non-leap year; 29 February → 28 February
  int d = 0;
  for (int m = 1; m < month; ++m) d += kMonthDays[static_cast<std::size_t>(m - 1)];
  return d + std::min(day, kMonthDays[static_cast<std::size_t>(month - 1)]) - 1;
}

// A numeric field: its index, its name in the EnergyPlus documentation, its missing-value marker
// (values at or above it are missing; NaN: none) and its valid range.
struct Field {
  std::size_t index;
  const char* name;
  double missing, lo, hi;
};
constexpr Field kDewPoint{7, "dew point temperature", 99.9, -70, 70};
constexpr Field kPressure{9, "atmospheric station pressure", 999999, 31000, 120000};
constexpr Field kExtraNormal{11, "extraterrestrial direct normal radiation", 9999, 0, 1600};
constexpr Field kGlobal{13, "global horizontal radiation", 9999, 0, 1600};
constexpr Field kDirect{14, "direct normal radiation", 9999, 0, 1600};
constexpr Field kDiffuse{15, "diffuse horizontal radiation", 9999, 0, 1600};
constexpr Field kGlobalLux{16, "global horizontal illuminance", 999900, 0, 250000};
constexpr Field kDirectLux{17, "direct normal illuminance", 999900, 0, 250000};
constexpr Field kDiffuseLux{18, "diffuse horizontal illuminance", 999900, 0, 250000};
constexpr Field kSkyCover{22, "total sky cover", 99, 0, 10};
constexpr Field kAerosol{29, "aerosol optical depth", 0.999, 0, 0.999};
constexpr Field kAlbedo{32, "albedo", 999, 0, 1};

struct Reader {
  const std::string& name;
  std::size_t line_no = 0;
  const std::vector<std::string>* fields = nullptr;

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name + ":" + std::to_string(line_no) + ": " + what);
  }
  std::string quoted(std::size_t i) const {
    std::string q = "'";
    q += clip_for_message((*fields)[i], 40);
    q += '\'';
    return q;
  }
  double number(std::size_t i, const char* field_name) const {
    const auto v = parse_double((*fields)[i]);
    if (!v)
      fail("field " + std::to_string(i + 1) + " (" + field_name + ") is not a number: " + quoted(i));
    return *v;
  }
  double value(const Field& f) const {
    const double v = number(f.index, f.name);
    if (v >= f.missing) return kNaN;
    if (v < f.lo || v > f.hi)
      fail("field " + std::to_string(f.index + 1) + " (" + f.name + ") " + quoted(f.index) + " is outside [" +
           round_trip(f.lo) + ", " + round_trip(f.hi) + "]");
    return v;
  }
  int integer(std::size_t i, const char* field_name, int lo, int hi) const {
    const auto v = parse_int((*fields)[i]);
    if (!v || *v < lo || *v > hi)
      fail("field " + std::to_string(i + 1) + " (" + field_name + ") must be an integer in [" + std::to_string(lo) +
           ", " + std::to_string(hi) + "], got " + quoted(i));
    return static_cast<int>(*v);
  }
};

constexpr std::array<const char*, kHeaderLines> kHeader{
    "LOCATION", "DESIGN CONDITIONS", "TYPICAL/EXTREME PERIODS", "GROUND TEMPERATURES",
    "HOLIDAYS/DAYLIGHT SAVINGS", "COMMENTS 1", "COMMENTS 2", "DATA PERIODS"};

}  // namespace


double precipitable_water_cm(double dew_point_c) { return std::exp(0.07 * dew_point_c - 0.075); }

EpwFile EpwFile::read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the weather file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path.string());
}

EpwFile EpwFile::parse(std::string_view text, const std::string& name) {
  EpwFile f;
  f.name_ = name;
  f.records_.resize(kHours);
  std::vector<bool> seen(kHours, false);
  std::size_t filled = 0;
  Reader r{name};
  std::vector<std::string> fields;
  r.fields = &fields;
  std::size_t pos = 0;
  int expected_slot = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++r.line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    fields = csv_split_line(line, name + ":" + std::to_string(r.line_no));
    if (r.line_no <= kHeaderLines) {
      const char* want = kHeader[r.line_no - 1];
      if (trim(fields[0]) != want)
        r.fail("expected the EPW header line '" + std::string(want) + ",...', found " + r.quoted(0) +
               " (a missing or damaged header)");
      if (r.line_no == 1) {
        if (fields.size() < 10) r.fail("LOCATION needs 10 fields, found " + std::to_string(fields.size()));
        EpwLocation& l = f.location_;
        l.city = fields[1], l.region = fields[2], l.country = fields[3], l.source = fields[4], l.wmo = fields[5];
        const auto header_number = [&](std::size_t i, const char* what, double lo, double hi) {
          const double v = r.number(i, what);
          if (v < lo || v > hi)
            r.fail("field " + std::to_string(i + 1) + " (" + what + ") " + r.quoted(i) + " is outside [" +
                   round_trip(lo) + ", " + round_trip(hi) + "]");
          return v;
        };
        l.latitude_deg = header_number(6, "latitude", -90, 90);
        l.longitude_deg = header_number(7, "longitude", -180, 180);
        l.utc_offset_hours = header_number(8, "time zone", -12, 14);
        l.elevation_m = header_number(9, "elevation", -1000, 9999.9);
      }
      if (r.line_no == kHeaderLines) {
        if (fields.size() < 2 || r.integer(1, "number of data periods", 1, 1) != 1 ||
            fields.size() < 3 || r.integer(2, "records per hour", 1, 1) != 1)
          r.fail("only one data period of hourly records is supported");
      }
      continue;
    }
    if (trim(line).empty()) {
      if (pos >= text.size()) break;  // a final blank line
      r.fail("blank line among the hourly records");
    }
    if (fields.size() != kFields)
      r.fail("expected " + std::to_string(kFields) + " fields in an hourly record, found " + std::to_string(fields.size()));
    EpwRecord rec;
    rec.month = r.integer(1, "month", 1, 12);
    rec.day = r.integer(2, "day", 1, kMonthDays[static_cast<std::size_t>(rec.month - 1)] + (rec.month == 2 ? 1 : 0));
    rec.hour = r.integer(3, "hour", 1, 24);
    if (rec.month == 2 && rec.day == 29) continue;  // a leap year's extra day
    const int slot = day_of_year(rec.month, rec.day) * 24 + rec.hour - 1;
    if (slot != expected_slot)
      r.fail("record for " + std::to_string(rec.month) + "/" + std::to_string(rec.day) + " hour " +
             std::to_string(rec.hour) + " is out of order (expected hour " + std::to_string(expected_slot % 24 + 1) +
             " of day " + std::to_string(expected_slot / 24 + 1) + ")");
    ++expected_slot;
    rec.dew_point_c = r.value(kDewPoint);
    rec.pressure_pa = r.value(kPressure);
    rec.extraterrestrial_normal_wh_m2 = r.value(kExtraNormal);
    rec.global_horizontal_wh_m2 = r.value(kGlobal);
    rec.direct_normal_wh_m2 = r.value(kDirect);
    rec.diffuse_horizontal_wh_m2 = r.value(kDiffuse);
    rec.global_horizontal_lux = r.value(kGlobalLux);
    rec.direct_normal_lux = r.value(kDirectLux);
    rec.diffuse_horizontal_lux = r.value(kDiffuseLux);
    rec.total_sky_cover_tenths = r.value(kSkyCover);
    rec.aerosol_optical_depth = r.value(kAerosol);
    rec.albedo = r.value(kAlbedo);
    const auto s = static_cast<std::size_t>(slot);
    f.records_[s] = rec;
    seen[s] = true;
    ++filled;
    if (filled == kHours) {
      // Anything after the last hour must be blank.
      if (!trim(text.substr(std::min(pos, text.size()))).empty())
        throw InputError(name + ":" + std::to_string(r.line_no + 1) + ": text after the last hourly record (31 December hour 24)");
      break;
    }
  }
  if (r.line_no < kHeaderLines)
    throw InputError(name + ":" + std::to_string(r.line_no + 1) + ": the EPW header ends early (expected " +
                     std::to_string(kHeaderLines) + " lines, LOCATION to DATA PERIODS)");
  if (filled != kHours)
    throw InputError(name + ":" + std::to_string(r.line_no + 1) + ": truncated: " + std::to_string(filled) +
                     " hourly records, expected " + std::to_string(kHours) + " (1 January hour 1 to 31 December hour 24)");
  return f;
}

namespace {
// Hours since 1 January 00:00 local standard time of the file, in [0, 8760).
double year_hours(Instant t, double utc_offset_hours) {
  const auto local = t + std::chrono::duration_cast<Microseconds>(std::chrono::duration<double, std::ratio<3600>>(utc_offset_hours));
  const auto days = date::floor<date::days>(local);
  const CivilDate d = civil_from_days(days);
  const double hour = std::chrono::duration<double, std::ratio<3600>>(local - days).count();
  return day_of_year(static_cast<int>(d.month), static_cast<int>(d.day)) * 24.0 + hour;
}
}  // namespace

std::size_t EpwFile::record_index(Instant t) const {
  const double h = year_hours(t, location_.utc_offset_hours);
  return std::min<std::size_t>(kHours - 1, static_cast<std::size_t>(std::floor(h)));
}

Weather EpwFile::at(Instant t) const {
  const double h = year_hours(t, location_.utc_offset_hours);
  Weather w;
  w.record = std::min<std::size_t>(kHours - 1, static_cast<std::size_t>(std::floor(h)));
  // Midpoints: record k at k + 0.5 h.
  const double u = h - 0.5;
  const double k0f = std::floor(u);
  const double frac = u - k0f;
  const auto wrap = [](double k) { return static_cast<std::size_t>((static_cast<long long>(k) % 8760 + 8760) % 8760); };
  const EpwRecord& a = records_[wrap(k0f)];
  const EpwRecord& b = records_[wrap(k0f + 1)];
  const EpwRecord& own = records_[w.record];
  const auto lerp = [&](double EpwRecord::*field, bool zero_sticks) {
    if (zero_sticks && own.*field == 0) return 0.0;
    const double va = a.*field, vb = b.*field;
    if (std::isnan(va)) return vb;
    if (std::isnan(vb)) return va;
    return (1 - frac) * va + frac * vb;
  };
  w.direct_normal_w_m2 = lerp(&EpwRecord::direct_normal_wh_m2, true);
  w.diffuse_horizontal_w_m2 = lerp(&EpwRecord::diffuse_horizontal_wh_m2, true);
  w.direct_normal_lux = lerp(&EpwRecord::direct_normal_lux, true);
  w.diffuse_horizontal_lux = lerp(&EpwRecord::diffuse_horizontal_lux, true);
  w.extraterrestrial_normal_w_m2 = lerp(&EpwRecord::extraterrestrial_normal_wh_m2, false);
  w.dew_point_c = lerp(&EpwRecord::dew_point_c, false);
  w.pressure_pa = lerp(&EpwRecord::pressure_pa, false);
  w.aerosol_optical_depth = lerp(&EpwRecord::aerosol_optical_depth, false);
  w.total_sky_cover_tenths = lerp(&EpwRecord::total_sky_cover_tenths, false);
  return w;
}

}  // namespace vitrail
