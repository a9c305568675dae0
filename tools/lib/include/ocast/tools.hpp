// SPDX-License-Identifier: MIT
// The work behind each command-line tool. Each tool's main.cpp parses its options into
// one of these structs and calls the matching run_* function, which writes the outputs
// atomically and returns the descriptor it wrote.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ocast/cf.hpp"
#include "ocast/format.hpp"
#include "ocast/region.hpp"

namespace ocast {

extern const char* const kToolVersion;

// Lowercase hex SHA-256 of a file's bytes; Error(input) if unreadable.
std::string sha256_file(const std::string& file);
// Writes 8-bit interleaved pixels (channels 3 or 4) as PNG through OpenImageIO into the
// atomic file's temporary path.
void write_png(const AtomicFile& out, int width, int height, int channels, const std::vector<std::uint8_t>& pixels);

// Descriptor pieces shared by the tools.
json axis_json(const RegularAxis& a);
json region_json(const Region& r);
json tool_json(const char* name);
json source_json(const std::string& input);  // {file: basename, sha256}

// rgb24-encodes values into RGBA8 pixels (A = 255) and accumulates the quantization error.
class Quantizer {
 public:
  Quantizer(double min, double max) : min_(min), max_(max) {}
  void put(double v, std::uint8_t* rgba);
  json report(std::size_t missing) const;  // {max_abs_error, rms_error, valid_cells, missing_cells}
  double max_error() const { return max_err_; }

 private:
  double min_, max_, max_err_ = 0, sum_sq_ = 0;
  std::size_t n_ = 0;
};

// Validates the descriptor `d` of kind, writes it to OUT.json under a temporary name, then
// renames the data file and the descriptor into place (the descriptor last).
void commit_with_descriptor(AtomicFile& data, const json& d, const std::string& kind);

struct PackOptions {
  std::string input, out;
  ReadRequest read;
};
json run_pack(const PackOptions& o);

struct DepthIdOptions {
  std::string input, out, variable;
  std::optional<double> depth_max;
  double resolution = 1.0;
};
json run_depthid(const DepthIdOptions& o);
// The texels of a depth-identification texture (RGB8, width texels) for the given layers.
std::vector<std::uint8_t> depthid_texels(const std::vector<double>& depths, double depth_max, double resolution,
                                         double interval_unit, std::size_t* width);

struct DemOptions {
  std::string input, out, variable;
  Region region;
  int max_size = 2048;
  std::size_t memory_limit = 0;
};
json run_dem(const DemOptions& o);

struct StatsOptions {
  std::string input, out;
  ReadRequest read;
  int bins = 64;
};
json run_stats(const StatsOptions& o);

// Moments and order statistics of a sample, in double.
struct Summary {
  std::size_t count = 0;
  double min = 0, max = 0, mean = 0, variance = 0, std = 0, skewness = 0, median = 0;
};
// One streaming pass with Terriberry's updates of the central moments (never raw moments).
Summary summarize(const std::vector<double>& values);
// Linear-interpolated percentile (p in [0, 100]) of sorted values.
double percentile_sorted(const std::vector<double>& sorted, double p);
// The nonlinear factor L of V' = (L^V - 1)/(L - 1) for a sample's skewness s:
// min(32, 1 + 1.7|s|) for s < 0 (L > 1, the paper's sign rule), its reciprocal for s > 0,
// exactly 1 for s = 0.
double choose_nonlinear_factor(double skewness);
// V' = (L^V - 1)/(L - 1), exactly V for L == 1.
double nonlinear_map(double v, double L);

struct ManifestOptions {
  std::vector<std::string> descriptors;
  std::string out;
};
json run_manifest(const ManifestOptions& o);

// Mean Earth radius used for every spherical computation (the renderer uses the same).
inline constexpr double kEarthRadius = 6371000.0;

struct ProxyOptions {
  std::string land, out, pack, dem;
  Region region;
  std::optional<double> depth_max;
  double tolerance = 100.0;  // metres
};
json run_proxy(const ProxyOptions& o);

struct CompareOptions {
  std::string a, b, json_out;
  double threshold = 1.0 / 255.0;  // share of pixels whose largest RGB difference exceeds this
};
// RMSE, PSNR, maximum error and share over threshold from OpenImageIO's ImageBufAlgo::compare
// (RGB channels), SSIM from ocast_metrics. Returns the JSON it prints or writes.
json run_compare(const CompareOptions& o);

struct SynthOptions {
  std::string kind, out;
  std::optional<Region> region;  // gebco and land only
  std::uint64_t seed = 1;
};
void run_synth(const SynthOptions& o);

}  // namespace ocast
