// SPDX-License-Identifier: MIT
// The pack artifact (ocast-pack's output, kind "ocast-pack"): a variable's depth layers as
// rgb24 tiles of one RGBA8 PNG atlas, plus its descriptor. Layer k's tile starts at column
// (k % columns) * tile_width and row (k / columns) * tile_height; tile row 0 is the grid's first
// latitude (the northernmost), tile column 0 its first longitude. Written by ocast-pack, read by
// the scene loader and ocast-proxy.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ocast/cf_time.hpp"
#include "ocast/document.hpp"
#include "ocast/png.hpp"
#include "ocast/region.hpp"
#include "ocast/rgb24.hpp"

namespace ocast {

struct AtlasLayout {
  std::size_t columns = 1, rows = 1, tile_width = 0, tile_height = 0, layers = 0;

  // Tiles of nx x ny for nz layers, arranged to make the atlas about square.
  static AtlasLayout for_grid(std::size_t nx, std::size_t ny, std::size_t nz);
  std::size_t width() const { return columns * tile_width; }
  std::size_t height() const { return rows * tile_height; }
  std::size_t tile_x(std::size_t k) const { return (k % columns) * tile_width; }
  std::size_t tile_y(std::size_t k) const { return (k / columns) * tile_height; }
};

// rgb24-encodes values[(k * ny + j) * nx + i] (NaN = missing: alpha 0) into the atlas's RGBA8
// pixels, accumulating the quantization error in q.
std::vector<std::uint8_t> encode_atlas(const AtlasLayout& layout, const std::vector<double>& values, Quantizer& q);

// The descriptor's "texture" object, and the layout it describes.
json atlas_texture_json(const AtlasLayout& layout, const std::string& file, const std::string& sha256, double min,
                        double max);
AtlasLayout atlas_layout_from_json(const json& texture);

// A pack descriptor's volume, decoded: values[(k * lat.count + j) * lon.count + i] along the
// grid's axes; missing cells hold `fill` and valid 0.
struct PackVolume {
  std::string name, units, long_name;
  RegularAxis lon, lat;
  std::vector<double> depths_m;
  double min = 0, max = 1;  // the rgb24 range
  std::vector<float> values;
  std::vector<std::uint8_t> valid;
};
// Reads the atlas PNG a validated pack descriptor names (relative to `dir`) and decodes it.
// `where` names the descriptor (and JSON path) in errors: a missing PNG is Error(input), a
// size that disagrees with the descriptor Error(descriptor).
// `step` is a position in the descriptor's time.steps (0 when it has none).
PackVolume read_pack_volume(const json& pack, const std::filesystem::path& dir, const std::string& where, float fill,
                            std::size_t step = 0);

// The texture object of time step `step` (a position in time.steps): texture with that step's
// path and sha256. Error(descriptor) naming `where` when there is no such step.
json pack_step_texture(const json& pack, std::size_t step, const std::string& where);
// The descriptor's time axis (ocast/cf_time.hpp) over the packed steps, or nullopt without one.
std::optional<TimeAxis> pack_time_axis(const json& pack, const std::string& where);

}  // namespace ocast
