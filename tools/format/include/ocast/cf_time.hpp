// SPDX-License-Identifier: MIT
// CF time coordinates (CF 1.11 section 4.4): "UNIT since REFERENCE" units in the calendars CF
// names, decoded to ISO 8601, and the --time selections the tools and the renderer share.
// Pure arithmetic (no netCDF): the tools read the attributes, the renderer the manifest.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ocast {

// standard (= gregorian): Julian before 1582-10-15, Gregorian from then on. Years are numbered
// astronomically (year 0 exists, = 1 BC), as netCDF-C, cftime with a year-0 reference and
// Ferret's climatologies ("hour since 0000-01-01") use them.
enum class Calendar { standard, proleptic_gregorian, julian, noleap, all_leap, day360 };

// A CF calendar attribute (case-insensitive; absent = standard; ROMS's legacy "360.0 days in
// every year" strings mapped); nullopt when CF has no such calendar.
std::optional<Calendar> parse_calendar(const std::string& name);
const char* calendar_name(Calendar c);  // the CF name: "standard", "noleap", "360_day", ...

struct DateTime {
  std::int64_t year = 0;
  int month = 1, day = 1, hour = 0, minute = 0;
  double second = 0;
};

// Whole days from the calendar's own origin (comparable within one calendar only). Error(usage)
// when the date does not exist in the calendar (Feb 30, Feb 29 in noleap, 1582-10-10 in standard).
std::int64_t day_number(const DateTime& d, Calendar c, const std::string& what);
DateTime from_day_number(std::int64_t days, Calendar c);
// Seconds from the calendar's origin.
double seconds_of(const DateTime& d, Calendar c, const std::string& what);
DateTime from_seconds(double seconds, Calendar c);  // rounded to the nearest second

struct TimeUnits {
  std::string text;
  double seconds_per_unit = 1;
  DateTime reference;  // in UTC (a time-zone suffix is applied)
};
// "UNIT since YYYY-M-D[ h:m:s[.f]][ Z|UTC|+hh:mm]" with UNIT second/minute/hour/day/week (UDUNITS
// spellings). months and years are refused (CF: their length is not a calendar month). Error(variable).
TimeUnits parse_time_units(const std::string& units, const std::string& what);

// "YYYY-MM-DD[THH:MM[:SS]][Z]" (also with a space for T); nullopt when not of that form.
std::optional<DateTime> parse_iso(const std::string& text);
std::string iso_string(const DateTime& d);  // YYYY-MM-DDTHH:MM:SS (a negative year as -YYYY)

// A decoded time axis: each step's stored value, its instant in seconds from the calendar's
// origin, and its ISO 8601 text.
struct TimeStep {
  std::size_t index = 0;
  double value = 0, seconds = 0;
  std::string iso;
};
struct TimeAxis {
  std::string name, units;
  Calendar calendar = Calendar::standard;
  bool climatology = false;  // a climatological axis (CF climatology or COARDS modulo attribute)
  std::vector<TimeStep> steps;
};
// Decodes stored values with the axis's units and calendar; Error(variable) naming `what`.
TimeAxis decode_time_axis(const std::string& name, const std::string& units, const std::string& calendar,
                          bool climatology, const std::vector<double>& values, const std::string& what);

// --time TEXT: an index I, an inclusive range I:J, "all", or an ISO 8601 instant (the step
// nearest to it, when within half the spacing of its neighbours). Error(usage) when malformed.
struct TimeSelection {
  enum class Kind { index, range, all, instant } kind = Kind::index;
  std::size_t first = 0, last = 0;
  DateTime instant;
  std::string text;
  bool single() const { return kind == Kind::index || kind == Kind::instant; }
};
TimeSelection parse_time_selection(const std::string& text);
// The steps (positions in axis.steps) a selection names; Error(selection) naming `what` when it
// names none or lies outside the axis.
std::vector<std::size_t> select_steps(const TimeSelection& s, const TimeAxis& axis, const std::string& what);

// A date as a figure shows it: "2024-01-15 06:00" (time of day only when not midnight), or
// "Jan 16" for a climatological axis (its year has no meaning).
std::string display_date(const TimeStep& step, const TimeAxis& axis);

}  // namespace ocast
