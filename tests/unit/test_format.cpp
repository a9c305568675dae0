// SPDX-License-Identifier: MIT
#include <gtest/gtest.h>

#include <fstream>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validator.hpp>

#include "nc_fixture.hpp"
#include "ocast/error.hpp"
#include "ocast/document.hpp"
#include "ocast/rgb24.hpp"

using namespace ocast;

TEST(Rgb24, RoundTripWithinHalfALevel) {
  const double lo = -1.7, hi = 31.3, half = (hi - lo) / kRgb24Levels / 2;
  double worst = 0;
  for (int i = 0; i <= 100000; ++i) {
    double v = lo + (hi - lo) * i / 100000.0;
    double back = decode_rgb24(encode_rgb24(v, lo, hi), lo, hi);
    worst = std::max(worst, std::fabs(back - v));
  }
  EXPECT_LE(worst, half * (1 + 1e-6));
  EXPECT_GT(worst, half * 0.5);  // really quantized, not exact
  EXPECT_EQ(decode_rgb24(encode_rgb24(lo, lo, hi), lo, hi), lo);
  EXPECT_EQ(decode_rgb24(encode_rgb24(hi, lo, hi), lo, hi), hi);
  Rgb top = encode_rgb24(hi, lo, hi);
  EXPECT_EQ(top.r, 255);
  EXPECT_EQ(top.g, 255);
  EXPECT_EQ(top.b, 255);
  Rgb c = encode_rgb24(lo + (hi - lo) * 65536.0 / kRgb24Levels, lo, hi);  // level 65536 = R 1
  EXPECT_EQ(c.r, 1);
  EXPECT_EQ(c.g, 0);
  EXPECT_EQ(c.b, 0);
  EXPECT_EQ(decode_rgb24(encode_rgb24(5, 5, 5), 5, 5), 5);  // constant field
}

namespace {
json valid_depthid() {
  return json::parse(R"({"kind":"ocast-depthid","format_version":"1.0.0",
    "tool":{"name":"ocast-depthid","version":"0.1.0"},
    "source":{"file":"a.nc","sha256":"0000000000000000000000000000000000000000000000000000000000000000"},
    "depths_m":[0,10,20],
    "texture":{"path":"d.png","sha256":"0000000000000000000000000000000000000000000000000000000000000000",
      "width":21,"height":1,"encoding":"layer-interval","resolution_m":1,"depth_max_m":20,"interval_unit_m":0.1}})");
}
std::string message_of(const json& d) {
  try {
    validate_document(d, "d.png.json");
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), Exit::descriptor);
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Schema, ValidDocumentPasses) { EXPECT_EQ(message_of(valid_depthid()), ""); }

TEST(Schema, ErrorsNameTheJsonPath) {
  json d = valid_depthid();
  d["texture"]["width"] = "wide";
  EXPECT_EQ(message_of(d).rfind("d.png.json: texture.width: ", 0), 0u) << message_of(d);
  d = valid_depthid();
  d["texture"]["colour"] = 1;  // additionalProperties: false
  EXPECT_NE(message_of(d).find("texture"), std::string::npos) << message_of(d);
  d = valid_depthid();
  d["depths_m"][1] = -3;
  EXPECT_NE(message_of(d).find("depths_m[1]"), std::string::npos) << message_of(d);
  d = valid_depthid();
  d.erase("source");
  EXPECT_NE(message_of(d), "");
}

TEST(Schema, UnknownMajorVersionRefused) {
  json d = valid_depthid();
  d["format_version"] = "2.0.0";
  EXPECT_NE(message_of(d).find("unknown major version 2"), std::string::npos) << message_of(d);
  d["format_version"] = "1.7.3";  // a newer minor version of our major is read
  EXPECT_EQ(message_of(d), "");
  d["format_version"] = "one";
  EXPECT_NE(message_of(d).find("format_version"), std::string::npos);
}

TEST(Schema, EverySchemaIsValidDraft07WithVersionedIdAndClosedObjects) {
  std::ifstream in(OCAST_TEST_DATA "/json-schema-draft-07.json");
  ASSERT_TRUE(in) << "meta-schema missing";
  json meta = json::parse(in);
  valijson::Schema meta_schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter meta_adapter(meta);
  parser.populateSchema(meta_adapter, meta_schema);
  ASSERT_GE(schema_kinds().size(), 6u);
  for (const std::string& kind : schema_kinds()) {
    json s = json::parse(schema_text(kind));
    valijson::Validator v;
    valijson::ValidationResults results;
    valijson::adapters::NlohmannJsonAdapter target(s);
    EXPECT_TRUE(v.validate(meta_schema, target, &results)) << kind << ": " << (results.numErrors() ? results.begin()->description : "");
    ASSERT_TRUE(s.contains("$id")) << kind;
    EXPECT_NE(s["$id"].get<std::string>().find("/1.0.0"), std::string::npos) << kind;
    if (kind != "common") EXPECT_EQ(s.value("additionalProperties", true), false) << kind;
    // Every object schema anywhere in it is closed.
    std::function<void(const json&, const std::string&)> walk = [&](const json& n, const std::string& at) {
      if (n.is_object()) {
        if (n.value("type", json()) == "object")
          EXPECT_EQ(n.value("additionalProperties", true), false) << kind << " at " << at;
        for (auto& [k, c] : n.items()) walk(c, at + "/" + k);
      } else if (n.is_array()) {
        for (std::size_t i = 0; i < n.size(); ++i) walk(n[i], at + "/" + std::to_string(i));
      }
    };
    walk(s, "");
  }
}

TEST(Schema, MetaSchemaCatchesATypoedKeyword) {
  // The check above can fail: a schema with a wrong type name is rejected by the meta-schema.
  std::ifstream in(OCAST_TEST_DATA "/json-schema-draft-07.json");
  json meta = json::parse(in);
  valijson::Schema meta_schema;
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter meta_adapter(meta);
  parser.populateSchema(meta_adapter, meta_schema);
  json bad = {{"type", "objekt"}};
  valijson::Validator v;
  valijson::adapters::NlohmannJsonAdapter target(bad);
  EXPECT_FALSE(v.validate(meta_schema, target, nullptr));
}

TEST(AtomicFile, LeavesNothingUnlessCommitted) {
  auto dir = test::temp_dir();
  auto target = dir / "out.json";
  std::filesystem::remove(target);
  {
    AtomicFile f(target);
    f.write("partial");
    EXPECT_TRUE(std::filesystem::exists(f.temp_path()));
    EXPECT_FALSE(std::filesystem::exists(target));
  }
  EXPECT_FALSE(std::filesystem::exists(target));
  for (const auto& e : std::filesystem::directory_iterator(dir))  // the temporary is .out.json.tmpPID
    EXPECT_EQ(e.path().filename().string().rfind(".out.json.tmp", 0), std::string::npos) << e.path();
  {
    AtomicFile f(target);
    f.write("whole");
    f.commit();
  }
  std::ifstream in(target);
  std::string s;
  in >> s;
  EXPECT_EQ(s, "whole");
  std::filesystem::remove(target);
}

TEST(Json, DumpIsDeterministicAndSorted) {
  json a = {{"b", 1}, {"a", 0.1}};
  json b = {{"a", 0.1}, {"b", 1}};
  EXPECT_EQ(dump_json(a), dump_json(b));
  EXPECT_EQ(dump_json(a), "{\n  \"a\": 0.1,\n  \"b\": 1\n}\n");
}
