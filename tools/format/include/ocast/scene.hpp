// SPDX-License-Identifier: MIT
// The scene manifest (kind "ocast-scene"): ocast-manifest's assembly of descriptors into one
// document the renderers read, and its decoding into arrays (every variable's layers as floats
// with a validity flag, the depth-identification table, the DEM and the proxy mesh). Written by
// ocast-manifest (scene_document), read by ocast-render, ocast-reference and ocast-bench
// (load_scene).
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "ocast/cf_time.hpp"
#include "ocast/dem_texture.hpp"
#include "ocast/depthid_texture.hpp"
#include "ocast/document.hpp"
#include "ocast/earth.hpp"
#include "ocast/proxy_mesh.hpp"
#include "ocast/region.hpp"

namespace ocast {

struct Variable {
  std::string name, units, long_name;
  double tex_min = 0, tex_max = 1;     // rgb24 range of the packed texture
  double range_min = 0, range_max = 1; // colour-mapping range: stats min/max when present
  std::optional<double> stats_L;       // nonlinear factor from ocast-stats
  // values[(k * lat.count + j) * lon.count + i]: layer k, latitude index j along grid.lat
  // (j = 0 at lat.first), longitude index i along grid.lon. Missing cells hold tex_min (what a
  // naive rgb24 decode of a no-data texel gives) and valid = 0.
  std::vector<float> values;
  std::vector<std::uint8_t> valid;
};

struct Scene {
  std::filesystem::path file;
  Region region;  // as the manifest gives it
  // The data's extent: the outer edges of its cells (may exceed the region by half a cell),
  // east continuous from west.
  Region data;
  RegularAxis lon, lat;
  std::vector<double> depths_m;
  double earth_radius_m = kEarthRadius;
  std::vector<Variable> variables;
  DepthIdTable depthid;
  std::optional<Dem> dem;
  std::optional<Mesh> proxy;
  // The variables' shared time axis (the packed steps) and the step whose values are loaded.
  std::optional<TimeAxis> time;
  std::size_t step = 0;
  json variables_doc;  // the manifest's variables, for load_time_step

  double depth_max() const { return depths_m.back(); }
  double min_interval() const;
  // Horizontal cell extent in metres at the surface (the smaller of the two directions) at latitude lat.
  double cell_extent_m(double lat_deg) const;
  // Longitudes of positions on the sphere are taken in [seam, seam + 360), so that the data's
  // longitudes are continuous: one degree west of the data, or the middle of a narrower gap
  // between its east and west edges; the data's west edge where it goes round the globe.
  double longitude_seam() const;
  // Whether the data's columns go round the globe (east edge within a thousandth of a cell of
  // west + 360): the first column follows the last.
  bool round_the_globe() const { return data.east - data.west >= 360.0 - 1e-3 * std::fabs(lon.step); }
};

// Reads and validates a manifest and everything it references, with the variables' values of
// time step `step` (a position in Scene::time). Errors name the file and JSON path.
Scene load_scene(const std::filesystem::path& manifest, std::size_t step = 0);
// Variable `variable` of the scene at time step `step`, the scene itself unchanged.
Variable load_step_variable(const Scene& scene, std::size_t variable, std::size_t step);
// Replaces every variable's values with those of time step `step`; Error(selection) outside the axis.
void load_time_step(Scene& scene, std::size_t step);
// The steps (positions in Scene::time) a --time selection names; without a time axis only 0 or
// "all" (the one step). Error(usage/selection) naming the manifest.
std::vector<std::size_t> select_scene_steps(const Scene& scene, const std::string& selection);
// The loaded step's date as a figure shows it (display_date), or "" without a time axis.
std::string scene_date(const Scene& scene);

// Index of the variable named `name` (or the first when empty); Error(usage) listing the names otherwise.
std::size_t find_variable(const Scene& scene, const std::string& name);

// A validated descriptor and the file it was read from.
struct DescriptorFile {
  std::string file;
  json doc;
};
// SHA-256 (lowercase hex) of a file's bytes.
using FileHasher = std::function<std::string(const std::filesystem::path&)>;
// The scene document of a set of descriptors (packs, at most one of each of depthid, dem, proxy;
// stats matched to packs by variable name), checked for agreement (grids, depths, coverage,
// source files) and with every data file verified against its descriptor (existence, PNG size,
// sha256) and referenced relative to manifest_dir. Error(descriptor) naming the file and path.
json scene_document(std::vector<DescriptorFile> descriptors, const std::filesystem::path& manifest_dir,
                    const FileHasher& sha256);

}  // namespace ocast
