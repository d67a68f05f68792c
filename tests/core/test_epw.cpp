// The EPW reader (core/epw.h): the bundled file, its conventions, and a corpus of bad files made by
// damaging it one way each (wrong field count, bad numbers, missing header, truncated, ...).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "core/epw.h"
#include "core/error.h"

namespace vitrail {
namespace {

const std::filesystem::path kFile =
    std::filesystem::path(VITRAIL_TESTS_DIR) / ".." / "data" / "weather" / "DEU_BW_Mannheim.107290_TRY2035.epw";

std::string text() {
  std::ifstream in(kFile, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> lines_of(const std::string& t) {
  std::vector<std::string> out;
  std::istringstream in(t);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

std::string join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// The message of parsing `t`, which must fail.
std::string error_of(const std::string& t) {
  try {
    EpwFile::parse(t, "bad.epw");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error";
  return "";
}

TEST(Epw, ReadsTheBundledFile) {
  const EpwFile f = EpwFile::read(kFile);
  EXPECT_EQ(f.location().city, "Mannheim");
  EXPECT_DOUBLE_EQ(f.location().latitude_deg, 49.52);
  EXPECT_DOUBLE_EQ(f.location().longitude_deg, 8.55);
  EXPECT_DOUBLE_EQ(f.location().utc_offset_hours, 1.0);
  ASSERT_EQ(f.records().size(), 8760u);
  // 21 June hour 6 (line 8 + 171·24 + 6): 2005,6,21,6,0,...,206,1322,295,106,90,92,11204,2892,9768,...
  const EpwRecord& r = f.records()[171 * 24 + 5];
  EXPECT_EQ(r.month, 6);
  EXPECT_EQ(r.day, 21);
  EXPECT_EQ(r.hour, 6);
  EXPECT_DOUBLE_EQ(r.direct_normal_wh_m2, 90);
  EXPECT_DOUBLE_EQ(r.diffuse_horizontal_wh_m2, 92);
  EXPECT_DOUBLE_EQ(r.direct_normal_lux, 2892);
  EXPECT_DOUBLE_EQ(r.diffuse_horizontal_lux, 9768);
  EXPECT_DOUBLE_EQ(r.dew_point_c, 8.0);
  EXPECT_DOUBLE_EQ(r.pressure_pa, 99740);
  EXPECT_DOUBLE_EQ(r.aerosol_optical_depth, 0.217);
  // Missing markers: the file writes 999 for liquid precipitation (not read) and 9999 for visibility;
  // its albedo is 0.2.
  EXPECT_DOUBLE_EQ(r.albedo, 0.2);
}

TEST(Epw, HourEndingLocalStandardTimeAndInterpolation) {
  const EpwFile f = EpwFile::read(kFile);
  const Zone utc1 = Zone::parse("+01:00");
  // 05:30 local standard time is inside the hour ending at 06:00: record hour 6 (index 171·24 + 5).
  EXPECT_EQ(f.record_index(parse_iso8601("2026-06-21T05:30", utc1)), 171u * 24 + 5);
  EXPECT_EQ(f.record_index(parse_iso8601("2026-06-21T06:00", utc1)), 171u * 24 + 6);
  // In summer Germany's clocks say 06:30 CEST at 05:30 standard time: the same record, no DST in the file.
  EXPECT_EQ(f.record_index(parse_iso8601("2026-06-21T06:30", Zone::parse("Europe/Berlin"))), 171u * 24 + 5);
  // At the hour's midpoint the value is the record's own; half-way between midpoints the mean.
  const Weather mid = f.at(parse_iso8601("2026-06-21T05:30", utc1));
  EXPECT_DOUBLE_EQ(mid.diffuse_horizontal_lux, 9768);
  const Weather edge = f.at(parse_iso8601("2026-06-21T06:00", utc1));
  EXPECT_DOUBLE_EQ(edge.diffuse_horizontal_lux, 0.5 * (9768 + 18339));
  // Any year: 2031 reads the same record; 29 February reads 28 February.
  EXPECT_EQ(f.record_index(parse_iso8601("2031-06-21T05:30", utc1)), 171u * 24 + 5);
  EXPECT_EQ(f.record_index(parse_iso8601("2028-02-29T12:30", utc1)), 58u * 24 + 12);
  // The year wraps: 31 December 23:45 interpolates toward 1 January hour 1.
  const Weather wrap = f.at(parse_iso8601("2026-12-31T23:59", utc1));
  EXPECT_TRUE(std::isfinite(wrap.pressure_pa));
}

TEST(Epw, PrecipitableWaterFromDewPoint) {
  // Wright, Perez & Michalsky (1989): W = exp(0.07 Td − 0.075) cm; 1.0 cm near Td = 1.07 °C.
  EXPECT_NEAR(precipitable_water_cm(0), std::exp(-0.075), 1e-15);
  EXPECT_NEAR(precipitable_water_cm(20), std::exp(1.325), 1e-12);
}

TEST(EpwCorpus, MissingHeader) {
  std::vector<std::string> l = lines_of(text());
  l.erase(l.begin(), l.begin() + 8);
  const std::string e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:1: "), std::string::npos) << e;
  EXPECT_NE(e.find("LOCATION"), std::string::npos) << e;
}

TEST(EpwCorpus, DamagedHeaderLine) {
  std::vector<std::string> l = lines_of(text());
  l[4] = "HOLIDAYS,No";
  EXPECT_NE(error_of(join(l)).find("bad.epw:5: expected the EPW header line 'HOLIDAYS/DAYLIGHT SAVINGS"), std::string::npos);
  l = lines_of(text());
  l[0] = "LOCATION,Mannheim,BW,DEU,BBSR,107290,north,8.55000,1.0,96.0";
  EXPECT_NE(error_of(join(l)).find("bad.epw:1: field 7 (latitude) is not a number: 'north'"), std::string::npos);
}

TEST(EpwCorpus, WrongFieldCount) {
  std::vector<std::string> l = lines_of(text());
  l[8 + 100] += ",1";
  const std::string e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:109: expected 35 fields in an hourly record, found 36"), std::string::npos) << e;
}

TEST(EpwCorpus, BadNumbers) {
  std::vector<std::string> l = lines_of(text());
  // Line 9 + 4000: replace field 15 (diffuse horizontal radiation).
  auto set_field = [](std::string& line, std::size_t index, const std::string& value) {
    std::size_t start = 0;
    for (std::size_t i = 0; i < index; ++i) start = line.find(',', start) + 1;
    const std::size_t end = line.find(',', start);
    line = line.substr(0, start) + value + line.substr(end);
  };
  set_field(l[8 + 4000], 15, "12x");
  std::string e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:4009: field 16 (diffuse horizontal radiation) is not a number: '12x'"), std::string::npos) << e;
  l = lines_of(text());
  set_field(l[8 + 10], 14, "-5");
  e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:19: field 15 (direct normal radiation) '-5' is outside [0, 1600]"), std::string::npos) << e;
  l = lines_of(text());
  set_field(l[8 + 10], 3, "25");
  e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:19: field 4 (hour) must be an integer in [1, 24], got '25'"), std::string::npos) << e;
  // The missing-value markers are not errors: 9999 reads as NaN.
  l = lines_of(text());
  set_field(l[8 + 10], 14, "9999");
  const EpwFile f = EpwFile::parse(join(l), "ok.epw");
  EXPECT_TRUE(std::isnan(f.records()[10].direct_normal_wh_m2));
}

TEST(EpwCorpus, Truncated) {
  std::vector<std::string> l = lines_of(text());
  l.resize(8 + 5000);
  std::string e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:5009: truncated: 5000 hourly records, expected 8760"), std::string::npos) << e;
  // Cut in the middle of a record.
  l = lines_of(text());
  l.resize(8 + 11);
  l.back() = l.back().substr(0, 40);
  e = error_of(join(l));
  EXPECT_NE(e.find("bad.epw:19: expected 35 fields"), std::string::npos) << e;
  // Only the header.
  l = lines_of(text());
  l.resize(5);
  e = error_of(join(l));
  EXPECT_NE(e.find("the EPW header ends early"), std::string::npos) << e;
}

TEST(EpwCorpus, OutOfOrderAndQuotes) {
  std::vector<std::string> l = lines_of(text());
  std::swap(l[8 + 30], l[8 + 31]);
  EXPECT_NE(error_of(join(l)).find("bad.epw:39: record for 1/2 hour 8 is out of order"), std::string::npos);
  l = lines_of(text());
  l[5] = "COMMENTS 1,\"unterminated";
  EXPECT_NE(error_of(join(l)).find("bad.epw:6: unterminated quote"), std::string::npos);
}

}  // namespace
}  // namespace vitrail
