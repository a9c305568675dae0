// SPDX-License-Identifier: MIT
#include "ocast/cf_time.hpp"

#include <algorithm>
#include <cstdlib>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "ocast/error.hpp"

namespace ocast {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0))); }

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string trim(const std::string& s) {
  std::size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Day of the year from March 1 (the leap day last), as in H. Hinnant's days_from_civil.
std::int64_t march_day(int m, int d) { return (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1; }

// Days from 1970-01-01 in the proleptic Gregorian calendar (Hinnant, "chrono-compatible
// low-level date algorithms"), and back.
std::int64_t gregorian_days(std::int64_t y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = floor_div(y, 400), yoe = y - era * 400;
  return era * 146097 + yoe * 365 + yoe / 4 - yoe / 100 + march_day(m, d) - 719468;
}
DateTime civil_from_march(std::int64_t y, std::int64_t doy) {
  const std::int64_t mp = (5 * doy + 2) / 153;
  DateTime t;
  t.day = static_cast<int>(doy - (153 * mp + 2) / 5 + 1);
  t.month = static_cast<int>(mp < 10 ? mp + 3 : mp - 9);
  t.year = y + (t.month <= 2);
  return t;
}
DateTime gregorian_civil(std::int64_t z) {
  z += 719468;
  const std::int64_t era = floor_div(z, 146097), doe = z - era * 146097;
  const std::int64_t yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  return civil_from_march(yoe + era * 400, doe - (365 * yoe + yoe / 4 - yoe / 100));
}
// The Julian calendar on the same day count: Julian 1582-10-04 is the day before Gregorian 1582-10-15.
std::int64_t julian_raw(std::int64_t y, int m, int d) {
  y -= m <= 2;
  const std::int64_t era = floor_div(y, 4), yoe = y - era * 4;
  return era * 1461 + yoe * 365 + march_day(m, d);
}
const std::int64_t kJulianShift = gregorian_days(1582, 10, 14) - julian_raw(1582, 10, 4);
std::int64_t julian_days(std::int64_t y, int m, int d) { return julian_raw(y, m, d) + kJulianShift; }
DateTime julian_civil(std::int64_t z) {
  z -= kJulianShift;
  const std::int64_t era = floor_div(z, 1461), doe = z - era * 1461;
  const std::int64_t yoe = std::min<std::int64_t>(doe / 365, 3);
  return civil_from_march(yoe + era * 4, doe - 365 * yoe);
}
const std::int64_t kGregorianStart = gregorian_days(1582, 10, 15);

constexpr int kCum[2][13] = {{0, 31, 59, 90, 120, 151, 181, 212, 243, 273, 304, 334, 365},
                             {0, 31, 60, 91, 121, 152, 182, 213, 244, 274, 305, 335, 366}};

bool julian_leap(std::int64_t y) { return floor_div(y, 4) * 4 == y; }
bool gregorian_leap(std::int64_t y) { return julian_leap(y) && (y % 100 != 0 || y % 400 == 0); }

int days_in_month(std::int64_t y, int m, Calendar c) {
  if (c == Calendar::day360) return 30;
  bool leap = false;
  switch (c) {
    case Calendar::noleap: leap = false; break;
    case Calendar::all_leap: leap = true; break;
    case Calendar::julian: leap = julian_leap(y); break;
    case Calendar::proleptic_gregorian: leap = gregorian_leap(y); break;
    default: leap = y < 1582 ? julian_leap(y) : gregorian_leap(y); break;
  }
  return kCum[leap][m] - kCum[leap][m - 1];
}

DateTime fixed_year_civil(std::int64_t z, int year_days, bool leap) {
  DateTime t;
  t.year = floor_div(z, year_days);
  int doy = static_cast<int>(z - t.year * year_days);
  if (year_days == 360) {
    t.month = doy / 30 + 1;
    t.day = doy % 30 + 1;
    return t;
  }
  int m = 1;
  while (doy >= kCum[leap][m]) ++m;
  t.month = m;
  t.day = doy - kCum[leap][m - 1] + 1;
  return t;
}

// Reads an integer at s[i..]; returns false when there is none.
bool read_int(const std::string& s, std::size_t& i, std::int64_t& v, bool allow_sign = false) {
  std::size_t j = i;
  bool neg = false;
  if (allow_sign && j < s.size() && (s[j] == '-' || s[j] == '+')) neg = s[j++] == '-';
  std::size_t start = j;
  v = 0;
  while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j])) && j - start < 12) v = v * 10 + (s[j++] - '0');
  if (j == start) return false;
  if (neg) v = -v;
  i = j;
  return true;
}

// Parses "Y-M-D[(T| )h[:m[:s[.f]]]]" and an optional zone ("Z", "UTC", "+hh:mm", "-hh", "+hhmm").
// `lenient` (a units reference) allows one-digit fields; a --time instant wants YYYY-MM-DD.
std::optional<DateTime> parse_datetime(const std::string& text, bool lenient) {
  const std::string s = trim(text);
  std::size_t i = 0;
  DateTime t;
  std::int64_t v;
  if (!read_int(s, i, t.year, true)) return std::nullopt;
  if (!lenient && i < 4) return std::nullopt;
  if (i >= s.size() || s[i++] != '-' || !read_int(s, i, v)) return std::nullopt;
  t.month = static_cast<int>(v);
  if (i >= s.size() || s[i++] != '-' || !read_int(s, i, v)) return std::nullopt;
  t.day = static_cast<int>(v);
  if (i < s.size() && (s[i] == 'T' || s[i] == 't' || s[i] == ' ')) {
    std::size_t j = i + 1;
    while (j < s.size() && s[j] == ' ') ++j;
    if (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) {
      i = j;
      read_int(s, i, v);
      t.hour = static_cast<int>(v);
      if (i < s.size() && s[i] == ':') {
        ++i;
        if (!read_int(s, i, v)) return std::nullopt;
        t.minute = static_cast<int>(v);
        if (i < s.size() && s[i] == ':') {
          ++i;
          std::size_t start = i;
          while (i < s.size() && (std::isdigit(static_cast<unsigned char>(s[i])) || s[i] == '.')) ++i;
          if (i == start) return std::nullopt;
          t.second = std::stod(s.substr(start, i - start));
        }
      }
    }
  }
  while (i < s.size() && s[i] == ' ') ++i;
  double zone_s = 0;
  std::string rest = lower(s.substr(i));
  if (rest == "z" || rest == "utc" || rest == "gmt") rest.clear();
  if (!rest.empty() && (rest[0] == '+' || rest[0] == '-')) {
    const int sign = rest[0] == '-' ? -1 : 1;
    std::size_t k = 1;
    std::int64_t hh = 0, mm = 0;
    std::size_t start = k;
    if (!read_int(rest, k, hh)) return std::nullopt;
    if (k - start == 4) {
      mm = hh % 100;
      hh /= 100;
    } else if (k < rest.size() && rest[k] == ':') {
      ++k;
      if (!read_int(rest, k, mm)) return std::nullopt;
    }
    if (k != rest.size() || hh > 14 || mm > 59) return std::nullopt;
    zone_s = sign * static_cast<double>(hh * 3600 + mm * 60);
    rest.clear();
  }
  if (!rest.empty()) return std::nullopt;
  if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > 31 || t.hour > 24 || t.minute > 59 || t.second >= 61)
    return std::nullopt;
  if (zone_s != 0) t.second -= zone_s;  // normalised to UTC by the caller's seconds_of
  return t;
}

}  // namespace

std::optional<Calendar> parse_calendar(const std::string& name) {
  const std::string n = lower(trim(name));
  if (n.empty() || n == "standard" || n == "gregorian") return Calendar::standard;
  if (n == "proleptic_gregorian") return Calendar::proleptic_gregorian;
  if (n == "julian") return Calendar::julian;
  if (n == "noleap" || n == "365_day") return Calendar::noleap;
  if (n == "all_leap" || n == "366_day") return Calendar::all_leap;
  if (n == "360_day") return Calendar::day360;
  // ROMS before CF calendars wrote the year's length: "360.0 days in every year" (its
  // time_ref -1, "360 days in every year, 30 days in each month"), "365.0 days in every year",
  // and "365.25 days in every year" (time_ref 0: the Julian year).
  if (n.find("days in every year") != std::string::npos) {
    const double days = std::atof(n.c_str());
    if (days == 360) return Calendar::day360;
    if (days == 365) return Calendar::noleap;
    if (days == 365.25) return Calendar::julian;
  }
  return std::nullopt;
}

const char* calendar_name(Calendar c) {
  switch (c) {
    case Calendar::standard: return "standard";
    case Calendar::proleptic_gregorian: return "proleptic_gregorian";
    case Calendar::julian: return "julian";
    case Calendar::noleap: return "noleap";
    case Calendar::all_leap: return "all_leap";
    case Calendar::day360: return "360_day";
  }
  return "standard";
}

std::int64_t day_number(const DateTime& t, Calendar c, const std::string& what) {
  if (t.month < 1 || t.month > 12 || t.day < 1 || t.day > days_in_month(t.year, t.month, c))
    throw Error(Exit::usage, what + ": " + iso_string(t).substr(0, 10) + " is not a date of the " + calendar_name(c) + " calendar");
  switch (c) {
    case Calendar::proleptic_gregorian: return gregorian_days(t.year, t.month, t.day);
    case Calendar::julian: return julian_days(t.year, t.month, t.day);
    case Calendar::noleap: return t.year * 365 + kCum[0][t.month - 1] + t.day - 1;
    case Calendar::all_leap: return t.year * 366 + kCum[1][t.month - 1] + t.day - 1;
    case Calendar::day360: return t.year * 360 + (t.month - 1) * 30 + t.day - 1;
    case Calendar::standard: break;
  }
  const std::int64_t g = gregorian_days(t.year, t.month, t.day);
  if (g >= kGregorianStart) return g;
  const std::int64_t j = julian_days(t.year, t.month, t.day);
  if (j >= kGregorianStart)  // 1582-10-05 .. 1582-10-14
    throw Error(Exit::usage, what + ": " + iso_string(t).substr(0, 10) + " does not exist in the standard calendar (Julian until 1582-10-04, Gregorian from 1582-10-15)");
  return j;
}

DateTime from_day_number(std::int64_t z, Calendar c) {
  switch (c) {
    case Calendar::proleptic_gregorian: return gregorian_civil(z);
    case Calendar::julian: return julian_civil(z);
    case Calendar::noleap: return fixed_year_civil(z, 365, false);
    case Calendar::all_leap: return fixed_year_civil(z, 366, true);
    case Calendar::day360: return fixed_year_civil(z, 360, false);
    case Calendar::standard: break;
  }
  return z >= kGregorianStart ? gregorian_civil(z) : julian_civil(z);
}

double seconds_of(const DateTime& t, Calendar c, const std::string& what) {
  DateTime d = t;
  d.hour = d.minute = 0;
  d.second = 0;
  return static_cast<double>(day_number(d, c, what)) * 86400.0 + t.hour * 3600.0 + t.minute * 60.0 + t.second;
}

DateTime from_seconds(double seconds, Calendar c) {
  const auto total = static_cast<std::int64_t>(std::llround(seconds));
  const std::int64_t days = floor_div(total, 86400), rem = total - days * 86400;
  DateTime t = from_day_number(days, c);
  t.hour = static_cast<int>(rem / 3600);
  t.minute = static_cast<int>(rem % 3600 / 60);
  t.second = static_cast<double>(rem % 60);
  return t;
}

TimeUnits parse_time_units(const std::string& units, const std::string& what) {
  TimeUnits u;
  u.text = units;
  const std::string l = lower(units);
  const auto at = l.find(" since ");
  if (at == std::string::npos)
    throw Error(Exit::variable, what + ": units '" + units + "' are not of the form 'UNIT since DATE'");
  const std::string unit = trim(l.substr(0, at));
  if (unit == "s" || unit == "sec" || unit == "secs" || unit == "second" || unit == "seconds") u.seconds_per_unit = 1;
  else if (unit == "min" || unit == "mins" || unit == "minute" || unit == "minutes") u.seconds_per_unit = 60;
  else if (unit == "h" || unit == "hr" || unit == "hrs" || unit == "hour" || unit == "hours") u.seconds_per_unit = 3600;
  else if (unit == "d" || unit == "day" || unit == "days") u.seconds_per_unit = 86400;
  else if (unit == "week" || unit == "weeks") u.seconds_per_unit = 7 * 86400;
  else if (unit == "month" || unit == "months" || unit == "year" || unit == "years" || unit == "common_year" || unit == "common_years")
    throw Error(Exit::variable, what + ": units '" + units + "': '" + unit +
                                    "' is not a fixed length of time (CF 4.4 advises against it); days or hours are required");
  else
    throw Error(Exit::variable, what + ": units '" + units + "': '" + unit + "' is not a unit of time");
  auto ref = parse_datetime(units.substr(at + 7), true);
  if (!ref) throw Error(Exit::variable, what + ": units '" + units + "': the reference date is not of the form YYYY-MM-DD [hh:mm:ss]");
  u.reference = *ref;
  return u;
}

std::optional<DateTime> parse_iso(const std::string& text) { return parse_datetime(text, false); }

std::string iso_string(const DateTime& t) {
  char buf[64];
  const std::int64_t y = t.year;
  std::snprintf(buf, sizeof buf, "%s%04lld-%02d-%02dT%02d:%02d:%02d", y < 0 ? "-" : "", static_cast<long long>(y < 0 ? -y : y),
                t.month, t.day, t.hour, t.minute, static_cast<int>(std::lround(t.second)));
  return buf;
}

TimeAxis decode_time_axis(const std::string& name, const std::string& units, const std::string& calendar,
                          bool climatology, const std::vector<double>& values, const std::string& what) {
  TimeAxis a;
  a.name = name;
  a.units = units;
  a.climatology = climatology;
  auto c = parse_calendar(calendar);
  if (!c)
    throw Error(Exit::variable, what + ": calendar '" + calendar +
                                    "' is not a CF calendar (standard, gregorian, proleptic_gregorian, julian, noleap, 365_day, all_leap, 366_day, 360_day)");
  a.calendar = *c;
  const TimeUnits u = parse_time_units(units, what);
  double origin;
  try {
    origin = seconds_of(u.reference, a.calendar, what + ": units '" + units + "'");
  } catch (const Error& e) {
    throw Error(Exit::variable, e.what());
  }
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!std::isfinite(values[i]) || std::fabs(values[i] * u.seconds_per_unit) > 1e15)
      throw Error(Exit::variable, what + ": value " + num(values[i]) + " at index " + std::to_string(i) + " is not a time");
    TimeStep s;
    s.index = i;
    s.value = values[i];
    s.seconds = origin + values[i] * u.seconds_per_unit;
    s.iso = iso_string(from_seconds(s.seconds, a.calendar));
    a.steps.push_back(s);
  }
  return a;
}

TimeSelection parse_time_selection(const std::string& text) {
  TimeSelection s;
  s.text = text;
  const std::string t = trim(text);
  auto digits = [](const std::string& x) {
    return !x.empty() && x.size() < 12 && std::all_of(x.begin(), x.end(), [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)); });
  };
  if (t == "all") {
    s.kind = TimeSelection::Kind::all;
    return s;
  }
  if (digits(t)) {
    s.first = s.last = std::stoull(t);
    return s;
  }
  const auto colon = t.find(':');
  if (colon != std::string::npos && digits(t.substr(0, colon)) && digits(t.substr(colon + 1))) {
    s.kind = TimeSelection::Kind::range;
    s.first = std::stoull(t.substr(0, colon));
    s.last = std::stoull(t.substr(colon + 1));
    if (s.last < s.first) throw Error(Exit::usage, "--time " + text + ": the range's end comes before its start");
    return s;
  }
  if (auto d = parse_iso(t)) {
    s.kind = TimeSelection::Kind::instant;
    s.instant = *d;
    return s;
  }
  throw Error(Exit::usage, "--time " + text + ": expected an index (3), an inclusive range (0:11), 'all' or an ISO 8601 date (2024-01-15T06:00)");
}

std::vector<std::size_t> select_steps(const TimeSelection& s, const TimeAxis& axis, const std::string& what) {
  const std::size_t n = axis.steps.size();
  auto extent = [&] {
    return " (axis '" + axis.name + "' has " + std::to_string(n) + " step" + (n == 1 ? "" : "s") +
           (n ? ", " + axis.steps.front().iso + " .. " + axis.steps.back().iso : "") + ")";
  };
  std::vector<std::size_t> out;
  switch (s.kind) {
    case TimeSelection::Kind::all:
      for (std::size_t i = 0; i < n; ++i) out.push_back(i);
      break;
    case TimeSelection::Kind::index:
    case TimeSelection::Kind::range:
      if (s.last >= n) throw Error(Exit::selection, what + ": --time " + s.text + " is out of range" + extent());
      for (std::size_t i = s.first; i <= s.last; ++i) out.push_back(i);
      break;
    case TimeSelection::Kind::instant: {
      if (axis.units.empty())
        throw Error(Exit::selection, what + ": --time " + s.text + ": axis '" + axis.name + "' has no units to date its steps; give an index");
      double t;
      try {
        t = seconds_of(s.instant, axis.calendar, what + ": --time " + s.text);
      } catch (const Error& e) {
        throw Error(Exit::selection, e.what());
      }
      std::size_t best = 0;
      for (std::size_t i = 1; i < n; ++i)
        if (std::fabs(axis.steps[i].seconds - t) < std::fabs(axis.steps[best].seconds - t)) best = i;
      double spacing = 0;
      if (best > 0) spacing = std::max(spacing, axis.steps[best].seconds - axis.steps[best - 1].seconds);
      if (best + 1 < n) spacing = std::max(spacing, axis.steps[best + 1].seconds - axis.steps[best].seconds);
      const double tol = std::max(0.5, std::fabs(spacing) / 2);
      if (n == 0 || std::fabs(axis.steps[best].seconds - t) > tol)
        throw Error(Exit::selection, what + ": --time " + s.text + " is not near any step" + extent());
      out.push_back(best);
      break;
    }
  }
  return out;
}

std::string display_date(const TimeStep& step, const TimeAxis& axis) {
  if (axis.units.empty()) return "step " + std::to_string(step.index);
  static const char* months[] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun", "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};
  const DateTime t = from_seconds(step.seconds, axis.calendar);
  char buf[64];
  if (axis.climatology) {
    std::snprintf(buf, sizeof buf, "%s %d", months[t.month - 1], t.day);
    return buf;
  }
  std::string s = iso_string(t);
  s[10] = ' ';
  return t.hour == 0 && t.minute == 0 && t.second == 0 ? s.substr(0, 10) : s.substr(0, 16);
}

}  // namespace ocast
