#include "core/civil_time.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include <fstream>

#include <date/julian.h>
// date/ptz.h names hh_mm_ss unqualified under both `using namespace date` and `std::chrono`,
// which is ambiguous in C++20; this alias is found first and makes it date's.
namespace Posix {
template <class D>
using hh_mm_ss = date::hh_mm_ss<D>;
}
#include <date/ptz.h>

#include "core/error.h"
#include "core/text.h"

namespace vitrail {

using std::chrono::seconds;

namespace {

// First day of the Gregorian calendar, 1582-10-15 (the day after Julian 1582-10-04).
const date::sys_days kGregorianStart = date::sys_days{date::year{1582} / 10 / 15};

std::string format_offset(seconds offset) {
  const long total = static_cast<long>(offset.count());
  const long a = std::labs(total) % 86400;
  char buf[24];
  if (a % 60 != 0)  // LMT offsets have seconds; ISO 8601 has no field for them, RFC 9557 does
    std::snprintf(buf, sizeof buf, "%c%02ld:%02ld:%02ld", total < 0 ? '-' : '+', a / 3600, a / 60 % 60, a % 60);
  else
    std::snprintf(buf, sizeof buf, "%c%02ld:%02ld", total < 0 ? '-' : '+', a / 3600, a / 60 % 60);
  return buf;
}

// "HH:MM:SS" of a time of day in [0, 24 h).
std::string format_clock(Microseconds time_of_day, bool with_seconds) {
  const long long s = date::floor<seconds>(time_of_day).count();
  char buf[24];
  if (with_seconds) std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld", s / 3600 % 24, s / 60 % 60, s % 60);
  else std::snprintf(buf, sizeof buf, "%02lld:%02lld", s / 3600 % 24, s / 60 % 60);
  return buf;
}

std::string format_local(LocalTime local) {
  const auto days = date::floor<date::days>(local);
  const CivilDate d = civil_from_days(date::sys_days{days.time_since_epoch()});
  return format_date(d) + "T" + format_clock(local - days, true);
}

// A cursor over ISO 8601 text that reports what it expected where.
class Cursor {
public:
  Cursor(std::string_view text, const char* what) : text_(text), what_(what) {}
  bool done() const { return pos_ >= text_.size(); }
  char peek() const { return done() ? '\0' : text_[pos_]; }
  bool accept(char c) {
    if (peek() != c) return false;
    ++pos_;
    return true;
  }
  void expect(char c, const char* expected) {
    if (!accept(c)) fail(expected);
  }
  // Exactly n digits (n > 0), or at least n digits when at_least.
  long long digits(int n, const char* expected, bool at_least = false) {
    long long value = 0;
    int count = 0;
    while (!done() && std::isdigit(static_cast<unsigned char>(peek())) && (at_least || count < n)) {
      value = value * 10 + (text_[pos_++] - '0');
      if (++count > 9) fail("a number of at most 9 digits");
    }
    if (count < n) fail(expected);
    return value;
  }
  [[noreturn]] void fail(const std::string& expected) const {
    throw InputError("malformed " + std::string(what_) + " '" + clip_for_message(text_) + "': expected " + expected +
                     " at character " + std::to_string(pos_ + 1) +
                     " (ISO 8601, e.g. 2026-06-21T12:00:00+02:00 or -2000-03-21T12:00:00Z)");
  }
  std::size_t pos() const { return pos_; }

private:
  std::string_view text_;
  const char* what_;
  std::size_t pos_ = 0;
};

CivilDate read_date(Cursor& c) {
  bool negative = false;
  bool signed_year = false;
  if (c.accept('-')) negative = signed_year = true;
  else if (c.accept('+')) signed_year = true;
  // An unsigned year has exactly four digits; a signed (expanded) year has four or more.
  const long long y = c.digits(4, "a four-digit year", signed_year);
  c.expect('-', "'-' after the year");
  const long long m = c.digits(2, "a two-digit month");
  c.expect('-', "'-' after the month");
  const long long d = c.digits(2, "a two-digit day");
  if (y > 32767) c.fail("a year within -32767..32767");
  return CivilDate{static_cast<int>(negative ? -y : y), static_cast<unsigned>(m), static_cast<unsigned>(d)};
}

}  // namespace

date::sys_days days_from_civil(CivilDate d) {
  const auto bad = [&](const std::string& why) {
    return InputError("date " + format_date(d) + " does not exist: " + why);
  };
  if (d.year < -32767 || d.year > 32767) throw bad("the year is outside -32767..32767");
  if (d.month < 1 || d.month > 12) throw bad("the month must be 01..12");
  const CivilDate first_gregorian{1582, 10, 15};
  const CivilDate last_julian{1582, 10, 4};
  if (d >= first_gregorian) {
    const date::year_month_day ymd{date::year{d.year}, date::month{d.month}, date::day{d.day}};
    if (!ymd.ok()) throw bad("no such day in the month");
    return date::sys_days{ymd};
  }
  if (d > last_julian) throw bad("the Gregorian reform went from 1582-10-04 (Julian) to 1582-10-15");
  const julian::year_month_day ymd{julian::year{d.year}, julian::month{d.month}, julian::day{d.day}};
  if (!ymd.ok()) throw bad("no such day in the month (Julian calendar)");
  return date::sys_days{ymd};
}

CivilDate civil_from_days(date::sys_days d) {
  // date's years are 16-bit: beyond -32767..32767 they would wrap (+32768 reads as -32768).
  static const date::sys_days last = date::sys_days{date::year{32767} / 12 / 31};
  static const date::sys_days first = date::sys_days{julian::year_month_day{julian::year{-32767}, julian::month{1}, julian::day{1}}};
  if (d > last || d < first)
    throw InputError("the day " + std::string(d > last ? "after +32767-12-31" : "before -32767-01-01") +
                     " is outside the calendar's years -32767..32767");
  if (d >= kGregorianStart) {
    const date::year_month_day ymd{d};
    return {static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day())};
  }
  const julian::year_month_day ymd{d};
  return {static_cast<int>(ymd.year()), static_cast<unsigned>(ymd.month()), static_cast<unsigned>(ymd.day())};
}

CivilDate next_day(CivilDate d) { return civil_from_days(days_from_civil(d) + date::days{1}); }

// ---------------------------------------------------------------------------------------------- Zone

Zone Zone::utc() {
  Zone z;
  z.name_ = "UTC";
  return z;
}

Zone Zone::fixed(seconds offset_east) {
  Zone z;
  z.fixed_ = offset_east;
  z.name_ = offset_east.count() == 0 ? "UTC" : format_offset(offset_east);
  return z;
}

Zone Zone::parse(std::string_view name) {
  const std::string_view text = trim(name);
  if (text == "UTC" || text == "Z" || text == "Etc/UTC" || text == "GMT") return utc();
  // Fixed offsets: [UTC|GMT]±hh[[:]mm]
  std::string_view rest = text;
  if (rest.starts_with("UTC") || rest.starts_with("GMT")) rest.remove_prefix(3);
  if (!rest.empty() && (rest[0] == '+' || rest[0] == '-')) {
    const int sign = rest[0] == '-' ? -1 : 1;
    rest.remove_prefix(1);
    int hours = 0, minutes = 0;
    std::size_t i = 0;
    auto digit = [&](std::size_t k) { return k < rest.size() && std::isdigit(static_cast<unsigned char>(rest[k])); };
    while (digit(i) && i < 2) hours = hours * 10 + (rest[i++] - '0');
    bool ok = i > 0;
    if (ok && i < rest.size()) {
      if (rest[i] == ':') ++i;
      if (digit(i) && digit(i + 1) && i + 2 == rest.size()) minutes = (rest[i] - '0') * 10 + (rest[i + 1] - '0');
      else ok = false;
    }
    if (ok && hours <= 14 && minutes < 60) return fixed(seconds{sign * (hours * 3600 + minutes * 60)});
    throw InputError("malformed UTC offset '" + std::string(text) + "': expected ±hh:mm within ±14:00");
  }
  try {
    Zone z;
    z.tz_ = date::locate_zone(text);
    z.name_ = std::string(text);
    // TZif version 2+ files end with "\n<POSIX TZ rule>\n".
    std::ifstream file("/usr/share/zoneinfo/" + z.name_, std::ios::binary);
    std::string content((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    if (content.size() > 2 && content.back() == '\n') {
      const std::size_t start = content.rfind('\n', content.size() - 2);
      const std::string rule = content.substr(start + 1, content.size() - start - 2);
      if (start != std::string::npos && !rule.empty()) {
        try {
          z.rule_ = std::make_shared<const Posix::time_zone>(rule);
        } catch (const std::exception&) {
          // A rule date's parser does not know: keep the last listed offset, as date-tz does.
        }
      }
    }
    return z;
  } catch (const std::exception&) {
    std::vector<std::string> names;
    for (const auto& zone : date::get_tzdb().zones) names.push_back(std::string(zone.name()));
    throw InputError("unknown time zone '" + clip_for_message(text) + "'" + did_you_mean(text, names) +
                     ": give an IANA name such as Europe/Prague, or an offset such as +01:00");
  }
}

bool Zone::beyond_table(date::sys_seconds info_end) const {
  // date-tz ends the last listed period at the end of its year range; tzdata lists none that far.
  return rule_ && info_end > date::sys_days{date::year{9999} / 1 / 1};
}

seconds Zone::offset_at(Instant t) const {
  if (!tz_) return fixed_;
  const date::sys_info info = tz_->get_info(date::floor<seconds>(t));
  if (beyond_table(info.end)) return rule_->get_info(date::floor<seconds>(t)).offset;
  return info.offset;
}

Instant Zone::to_utc(LocalTime local, Choose choose) const {
  if (!tz_) return Instant{local.time_since_epoch() - fixed_};
  date::local_info info = tz_->get_info(date::floor<seconds>(local));
  // The rule describes the last listed transition too, so it can take over the whole last period.
  if (info.result == date::local_info::unique && beyond_table(info.first.end))
    info = rule_->get_info(date::floor<seconds>(local));
  switch (info.result) {
    case date::local_info::unique:
      return Instant{local.time_since_epoch() - info.first.offset};
    case date::local_info::nonexistent: {
      if (choose != Choose::error) return Instant{info.first.end};
      const auto at = info.first.end;
      throw InputError("local time " + format_local(local) + " does not exist in " + name_ +
                       ": clocks jump from " + format_local(LocalTime{at.time_since_epoch() + info.first.offset}) +
                       " to " + format_local(LocalTime{at.time_since_epoch() + info.second.offset}) +
                       " (choose earliest/latest, or give a UTC offset)");
    }
    case date::local_info::ambiguous:
      if (choose == Choose::earliest) return Instant{local.time_since_epoch() - info.first.offset};
      if (choose == Choose::latest) return Instant{local.time_since_epoch() - info.second.offset};
      throw InputError("local time " + format_local(local) + " is ambiguous in " + name_ + ": it occurs at UTC" +
                       format_offset(info.first.offset) + " and at UTC" + format_offset(info.second.offset) +
                       " (choose earliest/latest, or give a UTC offset)");
  }
  VITRAIL_CHECK(false);
  return {};
}

// ---------------------------------------------------------------------------------------- ISO 8601

CivilDate parse_date(std::string_view text) {
  Cursor c(trim(text), "date");
  const CivilDate d = read_date(c);
  if (!c.done()) c.fail("the end of the date (YYYY-MM-DD)");
  days_from_civil(d);  // throws for a date that does not exist
  return d;
}

Instant parse_iso8601(std::string_view text, const Zone& zone, Choose choose) {
  return parse_iso8601_with_offset(text, zone, choose).instant;
}

ParsedTime parse_iso8601_with_offset(std::string_view text, const Zone& zone, Choose choose) {
  Cursor c(trim(text), "time");
  const CivilDate d = read_date(c);
  if (!c.accept('T') && !c.accept(' ')) c.fail("'T' between the date and the time");
  const long long hh = c.digits(2, "two-digit hours");
  c.expect(':', "':' after the hours");
  const long long mm = c.digits(2, "two-digit minutes");
  long long ss = 0;
  long long micro = 0;
  if (c.accept(':')) {
    ss = c.digits(2, "two-digit seconds");
    if (c.accept('.') || c.accept(',')) {
      long long scale = 100000;
      int count = 0;
      bool round_up = false;
      while (std::isdigit(static_cast<unsigned char>(c.peek()))) {
        const int digit = c.peek() - '0';
        if (count < 6) micro += digit * scale;
        else if (count == 6) round_up = digit >= 5;
        scale /= 10;
        ++count;
        c.accept(c.peek());
      }
      if (count == 0) c.fail("digits after the decimal point");
      if (round_up) ++micro;
    }
  }
  if (hh > 23) c.fail("hours 00..23");
  if (mm > 59) c.fail("minutes 00..59");
  if (ss == 60)
    throw InputError("leap second in '" + std::string(text) +
                     "': vitrail counts UTC without leap seconds; give 23:59:59.999999 or the next "
                     "second with its DUT1 (see docs/solar.md)");
  if (ss > 59) c.fail("seconds 00..59");

  bool has_offset = false;
  seconds offset{0};
  if (c.accept('Z') || c.accept('z')) {
    has_offset = true;
  } else if (c.peek() == '+' || c.peek() == '-') {
    const int sign = c.peek() == '-' ? -1 : 1;
    c.accept(c.peek());
    const long long oh = c.digits(2, "two-digit offset hours");
    long long om = 0, os = 0;
    if (c.accept(':')) {
      om = c.digits(2, "two-digit offset minutes");
      if (c.accept(':')) os = c.digits(2, "two-digit offset seconds");
    } else if (!c.done()) {
      om = c.digits(2, "two-digit offset minutes");
    }
    if (oh > 14 || om > 59 || os > 59) c.fail("an offset within ±14:00");
    has_offset = true;
    offset = seconds{sign * (oh * 3600 + om * 60 + os)};
  }
  if (!c.done()) c.fail("the end of the time, or an offset (Z, ±hh:mm)");

  const Microseconds tod = std::chrono::hours{hh} + std::chrono::minutes{mm} + seconds{ss} + Microseconds{micro};
  const LocalTime local{days_from_civil(d).time_since_epoch() + tod};
  if (has_offset) return {Instant{local.time_since_epoch() - offset}, offset};
  return {zone.to_utc(local, choose), std::nullopt};
}

std::string format_date(CivilDate d) {
  char buf[32];
  if (d.year >= 0 && d.year <= 9999) std::snprintf(buf, sizeof buf, "%04d-%02u-%02u", d.year, d.month, d.day);
  else std::snprintf(buf, sizeof buf, "%c%04d-%02u-%02u", d.year < 0 ? '-' : '+', std::abs(d.year), d.month, d.day);
  return buf;
}

std::string format_iso8601(Instant t, const Zone& zone, int fraction_digits) {
  VITRAIL_CHECK(fraction_digits >= 0 && fraction_digits <= 6);
  // Round to the requested digits first (integer arithmetic: a double cannot hold every microsecond).
  long long unit = 1;
  for (int i = fraction_digits; i < 6; ++i) unit *= 10;
  const long long us = t.time_since_epoch().count();
  long long q = (us + unit / 2) / unit;
  if ((us + unit / 2) % unit < 0) --q;  // floor division for instants before 1970
  const Instant r{Microseconds{q * unit}};
  const seconds offset = zone.offset_at(r);
  const LocalTime local{r.time_since_epoch() + offset};
  std::string s = format_local(local);
  if (fraction_digits > 0) {
    const auto micro = (local - date::floor<seconds>(local)).count();
    char buf[16];
    std::snprintf(buf, sizeof buf, ".%06lld", static_cast<long long>(micro));
    s += std::string(buf, static_cast<std::size_t>(fraction_digits) + 1);
  }
  return s + (zone.is_utc() ? std::string("Z") : format_offset(offset));
}

std::string format_local_clock(Instant t, const Zone& zone, bool with_seconds) {
  const LocalTime local = zone.to_local(date::round<seconds>(t));
  return format_clock(local - date::floor<date::days>(local), with_seconds);
}

CivilDate local_date(Instant t, const Zone& zone) {
  const auto days = date::floor<date::days>(zone.to_local(t));
  return civil_from_days(date::sys_days{days.time_since_epoch()});
}

Interval local_day(CivilDate d, const Zone& zone) {
  const LocalTime midnight{days_from_civil(d).time_since_epoch()};
  const LocalTime next_midnight{days_from_civil(next_day(d)).time_since_epoch()};
  const Interval day{zone.to_utc(midnight, Choose::earliest), zone.to_utc(next_midnight, Choose::earliest)};
  if (day.end <= day.begin || local_date(day.begin, zone) != d)
    throw InputError("date " + format_date(d) + " does not exist in " + zone.name() + " (the zone skips it)");
  return day;
}

Microseconds parse_duration(std::string_view text) {
  const std::string_view t = trim(text);
  const auto bad = [&] {
    return InputError("malformed duration '" + clip_for_message(t) + "': expected e.g. 30s, 10min, 1h or 00:10");
  };
  double value_s = 0;
  if (t.find(':') != std::string_view::npos) {
    // hh:mm or hh:mm:ss
    double parts[3] = {0, 0, 0};
    int n = 0;
    std::size_t start = 0;
    while (start <= t.size() && n < 3) {
      const std::size_t colon = t.find(':', start);
      const auto field = t.substr(start, colon == std::string_view::npos ? std::string_view::npos : colon - start);
      const auto v = parse_double(field);
      if (!v || *v < 0 || field.empty()) throw bad();
      parts[n++] = *v;
      if (colon == std::string_view::npos) break;
      start = colon + 1;
      if (n == 3) throw bad();
    }
    if (n < 2) throw bad();
    value_s = n == 2 ? parts[0] * 3600 + parts[1] * 60 : parts[0] * 3600 + parts[1] * 60 + parts[2];
  } else {
    std::size_t split = t.size();
    while (split > 0 && std::isalpha(static_cast<unsigned char>(t[split - 1]))) --split;
    const auto number = parse_double(t.substr(0, split));
    const std::string_view unit = t.substr(split);
    if (!number) throw bad();
    double scale = 0;
    if (unit == "s" || unit == "sec") scale = 1;
    else if (unit == "m" || unit == "min") scale = 60;
    else if (unit == "h") scale = 3600;
    else if (unit == "d") scale = 86400;
    else throw bad();
    value_s = *number * scale;
  }
  // At most 100 years (3.15576e9 s): beyond that the microseconds leave the instants' range.
  if (!(value_s <= 3.15576e9)) throw InputError("duration '" + clip_for_message(t) + "' is longer than the limit of 100 years");
  const auto us = static_cast<long long>(std::llround(value_s * 1e6));
  if (!(us > 0)) throw InputError("duration '" + clip_for_message(t) + "' must be longer than zero");
  return Microseconds{us};
}

// ------------------------------------------------------------------------------------- Julian Day

namespace {
constexpr double kJdUnixEpoch = 2440587.5;  // 1970-01-01T00:00:00Z
constexpr long long kMicrosPerDay = 86'400'000'000LL;
}  // namespace

double julian_day(Instant t) {
  // Split into whole days and a fraction so that the sum loses no more than the final rounding.
  const long long us = t.time_since_epoch().count();
  long long days = us / kMicrosPerDay;
  long long rest = us % kMicrosPerDay;
  if (rest < 0) {
    rest += kMicrosPerDay;
    --days;
  }
  return (kJdUnixEpoch + static_cast<double>(days)) + static_cast<double>(rest) / static_cast<double>(kMicrosPerDay);
}

Instant instant_from_julian_day(double jd) {
  const double whole = std::floor(jd);
  const double fraction = jd - whole;  // exact
  const long long days = static_cast<long long>(whole) - 2440588LL;  // 2440588.0 = 1970-01-01T12:00
  const long long us = days * kMicrosPerDay + std::llround((fraction + 0.5) * static_cast<double>(kMicrosPerDay));
  return Instant{Microseconds{us}};
}

}  // namespace vitrail
