#pragma once
// EnergyPlus weather (EPW) files: the header's location and the 8760 hourly records, and the weather
// at any instant interpolated from them. docs/daylight.md "Weather files".
//
// Conventions of the format (EnergyPlus "Auxiliary Programs", Weather Converter, EPW CSV format):
//  - 8 header lines (LOCATION ... DATA PERIODS), then one record per hour, 35 comma-separated fields;
//  - a record's hour H (1..24) holds the values for the hour *ending* at H:00 local standard time, the
//    file's fixed UTC offset (LOCATION field 9), never daylight saving time;
//  - missing values are written as a marker (9999, 999999, 99.9, ...), read here as NaN.
// The records are a typical year made of months from several years: a record's year is ignored and an
// instant of any year takes the record of its month, day and hour (29 February takes 28 February's).
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/civil_time.h"

namespace vitrail {

struct EpwLocation {
  std::string city, region, country, source, wmo;
  double latitude_deg = 0, longitude_deg = 0;  ///< north, east positive
  double utc_offset_hours = 0;                 ///< local standard time − UTC
  double elevation_m = 0;
};

/// One hourly record; NaN where the file writes the field's missing-value marker.
struct EpwRecord {
  int month = 1, day = 1, hour = 1;           ///< hour 1..24: the hour ending then
  double dew_point_c = 0;                     ///< field 7
  double pressure_pa = 0;                     ///< field 9, station pressure
  double extraterrestrial_normal_wh_m2 = 0;   ///< field 11
  double global_horizontal_wh_m2 = 0;         ///< field 13
  double direct_normal_wh_m2 = 0;             ///< field 14
  double diffuse_horizontal_wh_m2 = 0;        ///< field 15
  double global_horizontal_lux = 0;           ///< field 16
  double direct_normal_lux = 0;               ///< field 17
  double diffuse_horizontal_lux = 0;          ///< field 18
  double total_sky_cover_tenths = 0;          ///< field 22
  double aerosol_optical_depth = 0;           ///< field 29 (broadband; files write the depth itself)
  double albedo = 0;                          ///< field 32
};

/// The weather at one instant: the hourly values interpolated linearly between the hours' midpoints
/// (an hour's record is its mean, best placed at H − 0.5 h). An irradiance or illuminance that is 0 over
/// the hour containing the instant stays 0 there (so the beam is zero in every hour with DNI 0). Where a
/// neighbour is missing, the other hour's value is used; NaN where both are.
struct Weather {
  double direct_normal_w_m2 = 0, diffuse_horizontal_w_m2 = 0;  ///< mean irradiance over the hour, W/m²
  double direct_normal_lux = 0, diffuse_horizontal_lux = 0;
  double extraterrestrial_normal_w_m2 = 0;
  double dew_point_c = 0, pressure_pa = 0, aerosol_optical_depth = 0, total_sky_cover_tenths = 0;
  std::size_t record = 0;  ///< index of the record of the hour containing the instant
};

class EpwFile {
public:
  /// Reads and validates a file; InputError "FILE:LINE: field N (name): ..." on the first problem.
  static EpwFile read(const std::filesystem::path& path);
  /// The same for text already in memory; `name` stands for the file in messages.
  static EpwFile parse(std::string_view text, const std::string& name);

  const std::string& name() const { return name_; }
  const EpwLocation& location() const { return location_; }
  /// 8760 records, 1 January hour 1 to 31 December hour 24 (leap-day records of a leap file dropped).
  const std::vector<EpwRecord>& records() const { return records_; }
  /// The record index of the hour containing `t` (local standard time of the file).
  std::size_t record_index(Instant t) const;
  Weather at(Instant t) const;

private:
  std::string name_;
  EpwLocation location_;
  std::vector<EpwRecord> records_;
};

/// Precipitable water (cm) from the dew point (°C): W = exp(0.07 T_d − 0.075), Wright, Perez &
/// Michalsky (1989), Solar Energy 42, 387, as used by Perez et al. (1990).
double precipitable_water_cm(double dew_point_c);

}  // namespace vitrail
