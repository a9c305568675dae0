// SPDX-License-Identifier: MIT
// The depth-identification artifact (ocast-depthid's output, kind "ocast-depthid", the paper's
// Fig 5a): a width x 1 RGB8 texture whose texel t covers depth t * resolution_m and holds the
// layer at or above it (R) and the interval to the next layer in units of interval_unit_m
// (G * 256 + B). Written by ocast-depthid, read by the scene loader.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "ocast/document.hpp"

namespace ocast {

// The texels (RGB8, *width texels) for the given increasing layer depths.
std::vector<std::uint8_t> depthid_texels(const std::vector<double>& depths, double depth_max, double resolution,
                                         double interval_unit, std::size_t* width);
// The interval unit that holds every interval of depths in 16 bits: 0.1 m unless one exceeds 6553.5 m.
double depthid_interval_unit(const std::vector<double>& depths);
// The descriptor's "texture" object.
json depthid_texture_json(const std::string& file, const std::string& sha256, std::size_t width, double resolution_m,
                          double depth_max_m, double interval_unit_m);

// A depth-identification texture, decoded: per texel the layer index and the interval (m).
struct DepthIdTable {
  double resolution_m = 1;
  std::vector<float> layer, interval_m;
};
// Reads the texture of a validated depthid descriptor (paths relative to dir) for a grid of
// `layers` layers; Error(descriptor) when a texel names a layer past them.
DepthIdTable read_depthid(const json& depthid, const std::filesystem::path& dir, std::size_t layers,
                          const std::string& where);

}  // namespace ocast
