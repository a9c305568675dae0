// SPDX-License-Identifier: MIT
// CF time decoding (ocast/cf_time.hpp): each calendar against dates worked out by hand from its rules.
#include <gtest/gtest.h>

#include "exit_code.hpp"
#include "ocast/cf_time.hpp"
#include "ocast/error.hpp"

using namespace ocast;

namespace {
std::string decode(const std::string& units, const std::string& calendar, double v) {
  return decode_time_axis("time", units, calendar, false, {v}, "t.nc").steps.at(0).iso;
}
using test::code_of;
}  // namespace

TEST(CfTime, ProlepticGregorianDaysMatchTheUnixEpoch) {
  EXPECT_EQ(day_number({1970, 1, 1}, Calendar::proleptic_gregorian, "t"), 0);
  EXPECT_EQ(day_number({2000, 3, 1}, Calendar::proleptic_gregorian, "t"), 11017);  // date -d 2000-03-01 +%s / 86400
  EXPECT_EQ(decode("days since 1970-01-01", "proleptic_gregorian", -1), "1969-12-31T00:00:00");
  EXPECT_EQ(decode("days since 1900-02-28", "proleptic_gregorian", 1), "1900-03-01T00:00:00");  // 1900 is not leap
  EXPECT_EQ(decode("seconds since 2024-02-28 23:59:59", "gregorian", 2), "2024-02-29T00:00:01");
}

TEST(CfTime, StandardCalendarJumpsFromJulianToGregorianIn1582) {
  EXPECT_EQ(decode("days since 1582-10-04", "standard", 1), "1582-10-15T00:00:00");
  EXPECT_EQ(decode("days since 1582-10-15", "", -1), "1582-10-04T00:00:00");
  EXPECT_EQ(decode("days since 1500-02-28", "standard", 1), "1500-02-29T00:00:00");  // Julian leap rule
  EXPECT_EQ(code_of([] { decode("days since 1582-10-10", "standard", 0); }), Exit::variable);
}

TEST(CfTime, JulianNoleapAllLeapAnd360DayCalendars) {
  EXPECT_EQ(decode("days since 1900-02-28", "julian", 1), "1900-02-29T00:00:00");
  EXPECT_EQ(decode("days since 1850-01-01", "noleap", 365), "1851-01-01T00:00:00");
  EXPECT_EQ(decode("days since 2000-02-28", "365_day", 1), "2000-03-01T00:00:00");
  EXPECT_EQ(decode("days since 2001-01-01", "all_leap", 59), "2001-02-29T00:00:00");
  EXPECT_EQ(decode("days since 2001-01-01", "366_day", 366), "2002-01-01T00:00:00");
  EXPECT_EQ(decode("days since 2000-01-01", "360_day", 59), "2000-02-30T00:00:00");
  EXPECT_EQ(decode("days since 2000-01-01", "360_day", 360), "2001-01-01T00:00:00");
  EXPECT_EQ(code_of([] { decode("days since 2001-02-29", "noleap", 0); }), Exit::variable);
  for (Calendar c : {Calendar::standard, Calendar::proleptic_gregorian, Calendar::julian, Calendar::noleap,
                     Calendar::all_leap, Calendar::day360})
    for (std::int64_t z : {-800000LL, -1LL, 0LL, 1LL, 59LL, 365LL, 146097LL, 2299160LL, 730000LL}) {
      const DateTime t = from_day_number(z, c);
      EXPECT_EQ(day_number(t, c, "t"), z) << calendar_name(c) << " " << z;
    }
}

TEST(CfTime, FerretClimatologyWithAYearZeroReference) {
  // ocean_atlas_subset.nc (ferret-datasets): TIME:units = "hour since 0000-01-01 00:00:00", no calendar.
  const TimeAxis a = decode_time_axis("TIME", "hour since 0000-01-01 00:00:00", "", true, {366, 8401.335}, "atlas");
  EXPECT_EQ(a.steps[0].iso, "0000-01-16T06:00:00");
  EXPECT_EQ(a.steps[1].iso, "0000-12-16T01:20:06");  // year 0 is a Julian leap year: day 350 is Dec 16
  EXPECT_EQ(display_date(a.steps[0], a), "Jan 16");
}

TEST(CfTime, UnitsSpellingsZonesAndRefusals) {
  EXPECT_EQ(decode("hours since 2000-01-01 00:00:00 +06:00", "standard", 0), "1999-12-31T18:00:00");
  EXPECT_EQ(decode("hours since 2000-1-1T00:00:00Z", "standard", 36), "2000-01-02T12:00:00");
  EXPECT_EQ(decode("minutes since 2000-01-01", "standard", 90), "2000-01-01T01:30:00");
  EXPECT_EQ(decode("hrs since 2000-01-01 0:0:0", "standard", 3), "2000-01-01T03:00:00");
  EXPECT_EQ(code_of([] { decode("months since 2000-01-01", "standard", 1); }), Exit::variable);
  EXPECT_EQ(code_of([] { decode("furlongs since 2000-01-01", "standard", 1); }), Exit::variable);
  EXPECT_EQ(code_of([] { decode("days since the flood", "standard", 1); }), Exit::variable);
  try {
    decode("days since 2000-01-01", "lunar", 1);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("t.nc: calendar 'lunar' is not a CF calendar", 0), 0u) << e.what();
  }
}

TEST(CfTime, SelectionsByIndexRangeAllAndNearestInstant) {
  const TimeAxis a = decode_time_axis("time", "hours since 2024-01-01", "standard", false, {0, 3, 6, 9}, "h.nc");
  auto pick = [&](const std::string& s) { return select_steps(parse_time_selection(s), a, "h.nc"); };
  EXPECT_EQ(pick("2"), (std::vector<std::size_t>{2}));
  EXPECT_EQ(pick("1:3"), (std::vector<std::size_t>{1, 2, 3}));
  EXPECT_EQ(pick("all").size(), 4u);
  EXPECT_EQ(pick("2024-01-01T06:00"), (std::vector<std::size_t>{2}));
  EXPECT_EQ(pick("2024-01-01T07:00:00Z"), (std::vector<std::size_t>{2}));  // nearest, within half a step
  EXPECT_EQ(code_of([&] { pick("2024-01-02"); }), Exit::selection);          // 15 h after the last step
  EXPECT_EQ(code_of([&] { pick("4"); }), Exit::selection);
  EXPECT_EQ(code_of([&] { pick("2:9"); }), Exit::selection);
  EXPECT_EQ(code_of([&] { pick("2024-02-30"); }), Exit::selection);  // no such day
  EXPECT_EQ(code_of([] { parse_time_selection("3:1"); }), Exit::usage);
  EXPECT_EQ(code_of([] { parse_time_selection("yesterday"); }), Exit::usage);
  EXPECT_EQ(display_date(a.steps[1], a), "2024-01-01 03:00");
}

TEST(CfTime, RomsLegacyCalendarStringsMapToCfCalendars) {
  EXPECT_EQ(parse_calendar("360.0 days in every year"), Calendar::day360);
  EXPECT_EQ(parse_calendar("360 days in every year, 30 days in each month"), Calendar::day360);
  EXPECT_EQ(parse_calendar("365.0 days in every year"), Calendar::noleap);
  EXPECT_EQ(parse_calendar("365.25 days in every year"), Calendar::julian);
  EXPECT_FALSE(parse_calendar("365.2425 days in every year"));
}
