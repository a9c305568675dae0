// SPDX-License-Identifier: MIT
// The scene manifest (ocast-scene) decoded into arrays the renderer uploads: every variable's
// layers as floats with a validity flag, the depth-identification table, the DEM and the
// proxy mesh. Shared by the GPU renderer and by anything that needs the same data on the CPU.
#pragma once
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geo.hpp"

namespace ocast::render {

struct Axis {
  double first = 0, step = 1;
  int count = 1;
  double at(double i) const { return first + i * step; }
};

struct Variable {
  std::string name, units, long_name;
  double tex_min = 0, tex_max = 1;    // rgb24 range of the packed texture
  double range_min = 0, range_max = 1; // colour-mapping range: stats min/max when present
  std::optional<double> stats_L;       // nonlinear factor from ocast-stats
  // values[(k * lat.count + j) * lon.count + i]: layer k, latitude index j along grid.lat
  // (j = 0 at lat.first), longitude index i along grid.lon. Missing cells hold tex_min (what a
  // naive rgb24 decode of a no-data texel gives) and valid = 0.
  std::vector<float> values;
  std::vector<std::uint8_t> valid;
};

struct Dem {
  Axis lon, lat;
  std::vector<float> elevation_m;  // [j * lon.count + i], j along lat; no data -> deep (-11000 m)
};

struct Mesh {
  std::vector<double> lon, lat, depth;      // per vertex; depth positive down (m)
  std::vector<std::uint32_t> indices;       // 3 per triangle
  std::vector<std::uint8_t> part;           // per triangle: 0 top, 1 bottom, 2 wall
  double lift_m = 0;
};

struct Scene {
  std::filesystem::path file;
  double west = 0, south = 0, east = 0, north = 0;  // region, east continuous from west
  // The data's extent: the outer edges of its cells (may exceed the region by half a cell).
  double data_west = 0, data_south = 0, data_east = 0, data_north = 0;
  Axis lon, lat;
  std::vector<double> depths_m;
  double earth_radius_m = 6371000.0;
  std::vector<Variable> variables;
  // Depth-identification texture, decoded: per texel (depth t * resolution) the layer index
  // and the interval to the next layer in metres.
  double depthid_resolution_m = 1;
  std::vector<float> depthid_layer, depthid_interval_m;
  std::optional<Dem> dem;
  std::optional<Mesh> proxy;

  double depth_max() const { return depths_m.back(); }
  double min_interval() const;
  // Horizontal cell extent in metres at the surface (the smaller of the two directions) at latitude lat.
  double cell_extent_m(double lat_deg) const;
};

// Reads and validates a manifest and everything it references. Errors name the file and JSON path.
Scene load_scene(const std::filesystem::path& manifest);

// Index of the variable named `name` (or the first when empty); Error(usage) listing the names otherwise.
std::size_t find_variable(const Scene& scene, const std::string& name);

// The whole region seen from above at 30 degrees from the vertical.
Camera default_camera(const Scene& scene);

// A closed double spherical shell over the data's rectangle (the paper's baseline proxy),
// from lift above the sea surface down to depth_max, tessellated so its chords stay above the sphere.
Mesh shell_mesh(const Scene& scene, int segments);

}  // namespace ocast::render
