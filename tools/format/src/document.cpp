// SPDX-License-Identifier: MIT
#include "ocast/document.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "ocast/error.hpp"
#include "ocast/version.hpp"

namespace ocast {

// Defined in the generated schemas.cpp: {kind, schema text} pairs from schemas/.
extern const std::vector<std::pair<std::string, std::string>>& embedded_schemas();

const char* version() { return OCAST_VERSION; }

json read_json_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(Exit::input, file.string() + ": cannot open file");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return json::parse(ss.str());
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    auto p = what.find("parse error");
    throw Error(Exit::descriptor, file.string() + ": malformed JSON: " + (p == std::string::npos ? what : what.substr(p)));
  } catch (const json::exception& e) {  // e.g. out_of_range 406, a number too large for a double (found by fuzz_scene)
    std::string what = e.what();
    auto p = what.find("] ");
    throw Error(Exit::descriptor, file.string() + ": malformed JSON: " + (p == std::string::npos ? what : what.substr(p + 2)));
  }
}

std::string dump_json(const json& doc) { return doc.dump(2) + "\n"; }

const std::string& schema_text(const std::string& kind) {
  for (const auto& [k, text] : embedded_schemas())
    if (k == kind) return text;
  throw Error(Exit::descriptor, "unknown document kind '" + kind + "'");
}

std::vector<std::string> schema_kinds() {
  std::vector<std::string> k;
  for (const auto& e : embedded_schemas()) k.push_back(e.first);
  return k;
}

namespace {
// The schemas reference each other by $id; resolve those from the embedded texts.
std::map<std::string, json>& schema_docs() {
  static std::map<std::string, json> docs = [] {
    std::map<std::string, json> m;
    for (const auto& [kind, text] : embedded_schemas()) {
      json s = json::parse(text);
      m[s.at("$id").get<std::string>()] = s;
    }
    return m;
  }();
  return docs;
}

const valijson::Schema& compiled_schema(const std::string& kind) {
  static std::map<std::string, std::unique_ptr<valijson::Schema>> cache;
  auto it = cache.find(kind);
  if (it != cache.end()) return *it->second;
  json s = json::parse(schema_text(kind));
  auto schema = std::make_unique<valijson::Schema>();
  valijson::SchemaParser parser;
  valijson::adapters::NlohmannJsonAdapter adapter(s);
  auto fetch = [](const std::string& uri) -> const json* {
    auto& docs = schema_docs();
    std::string key = uri;
    auto hash = key.find('#');
    if (hash != std::string::npos) key.resize(hash);
    auto f = docs.find(key);
    return f == docs.end() ? nullptr : new json(f->second);
  };
  auto release = [](const json* d) { delete d; };
  parser.populateSchema(adapter, *schema, fetch, release);
  return *cache.emplace(kind, std::move(schema)).first->second;
}

std::string json_path(const std::vector<std::string>& context) {
  std::string p;
  for (const auto& c : context) {
    if (c == "<root>") continue;
    std::string s = c;
    if (s.size() >= 2 && s.front() == '[' && s.back() == ']') s = s.substr(1, s.size() - 2);
    bool index = !s.empty() && std::all_of(s.begin(), s.end(), ::isdigit);
    if (!s.empty() && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
    if (index) p += "[" + s + "]";
    else p += (p.empty() ? "" : ".") + s;
  }
  return p.empty() ? "(document)" : p;
}
}  // namespace

void validate_document(const json& doc, const std::string& file) {
  if (!doc.is_object() || !doc.contains("kind") || !doc["kind"].is_string())
    throw Error(Exit::descriptor, file + ": kind: missing (not an OceanCast document)");
  validate_document(doc, file, doc["kind"].get<std::string>());
}

void validate_document(const json& doc, const std::string& file, const std::string& kind) {
  if (!doc.is_object()) throw Error(Exit::descriptor, file + ": (document): expected an object");
  if (!doc.contains("kind") || !doc["kind"].is_string() || doc["kind"] != kind)
    throw Error(Exit::descriptor, file + ": kind: expected \"" + kind + "\"");
  if (!doc.contains("format_version") || !doc["format_version"].is_string())
    throw Error(Exit::descriptor, file + ": format_version: missing");
  std::string v = doc["format_version"];
  int major = -1;
  try {
    std::size_t used = 0;
    major = std::stoi(v, &used);
    if (used == 0 || (used < v.size() && v[used] != '.')) major = -1;
  } catch (const std::exception&) {
  }
  if (major < 0) throw Error(Exit::descriptor, file + ": format_version: '" + v + "' is not MAJOR.MINOR.PATCH");
  if (major != kFormatMajor)
    throw Error(Exit::descriptor, file + ": format_version: unknown major version " + std::to_string(major) +
                                      " (this build reads " + std::to_string(kFormatMajor) + ".x)");
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  valijson::ValidationResults results;
  valijson::adapters::NlohmannJsonAdapter target(doc);
  if (!validator.validate(compiled_schema(kind), target, &results)) {
    // Report the deepest error: it names the offending value rather than its parents.
    valijson::ValidationResults::Error best;
    for (const auto& e : results)
      if (e.context.size() > best.context.size()) best = e;
    throw Error(Exit::descriptor, file + ": " + json_path(best.context) + ": " + best.description);
  }
}

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  auto name = target_.filename().string();
  temp_ = target_.parent_path() / ("." + name + ".tmp" + std::to_string(::getpid()));
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicFile::write(const std::string& bytes) {
  std::ofstream out(temp_, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(Exit::output, target_.string() + ": cannot create (temporary file " + temp_.string() + ")");
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  if (!out) throw Error(Exit::output, target_.string() + ": cannot write " + temp_.string());
}

void AtomicFile::commit() {
  int fd = ::open(temp_.c_str(), O_RDONLY);
  if (fd < 0) throw Error(Exit::output, target_.string() + ": temporary file " + temp_.string() + " vanished");
  ::fsync(fd);
  ::close(fd);
  std::error_code ec;
  std::filesystem::rename(temp_, target_, ec);
  if (ec) throw Error(Exit::output, target_.string() + ": cannot rename into place: " + ec.message());
  committed_ = true;
}

void write_text_atomic(const std::filesystem::path& file, const std::string& text) {
  AtomicFile f(file);
  f.write(text);
  f.commit();
}

json axis_json(const RegularAxis& a) { return {{"first", a.first}, {"step", a.step}, {"count", a.count}}; }

RegularAxis axis_from_json(const json& a) {
  return {a.at("first").get<double>(), a.at("step").get<double>(), a.at("count").get<std::size_t>()};
}

json region_json(const Region& r) {
  return {{"west", r.west}, {"south", r.south}, {"east", r.east}, {"north", r.north}};
}

Region region_from_json(const json& r) {
  return {r.at("west").get<double>(), r.at("south").get<double>(), r.at("east").get<double>(), r.at("north").get<double>()};
}

json tool_json(const char* name) { return {{"name", name}, {"version", version()}}; }

json document_head(const std::string& kind, const char* tool) {
  return {{"kind", kind}, {"format_version", kFormatVersion}, {"tool", tool_json(tool)}};
}

std::string relative_path(const std::filesystem::path& file, const std::filesystem::path& base) {
  auto abs_file = std::filesystem::weakly_canonical(std::filesystem::absolute(file));
  auto abs_base = std::filesystem::weakly_canonical(std::filesystem::absolute(base.empty() ? "." : base));
  return abs_file.lexically_relative(abs_base).generic_string();
}

}  // namespace ocast
