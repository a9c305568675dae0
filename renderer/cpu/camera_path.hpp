// SPDX-License-Identifier: MIT
// Camera paths for animations (schemas/camera-path.schema.json, kind "ocast-camera-path"):
// keyframes at times in the animation, interpolated by Catmull-Rom cubics.
#pragma once
#include <filesystem>
#include <vector>

#include "geo.hpp"

namespace ocast::render {

class CameraPath {
 public:
  // Keyframes at strictly increasing times t (seconds). Longitudes and headings are unwrapped
  // the short way round from each keyframe to the next.
  CameraPath(std::vector<double> t, std::vector<Camera> keys);
  // The camera at time `seconds` (held before the first keyframe and after the last); its
  // longitude in [-180, 180) and heading in [0, 360).
  Camera at(double seconds) const;
  double duration() const { return t_.back(); }

 private:
  std::vector<double> t_;
  std::vector<double> lon_, lat_, log_range_, heading_, pitch_;
  double fov_y_deg_;
};

// Reads and validates a camera path file: Error(input) when unreadable, Error(descriptor)
// naming the file and JSON path when it fails its schema or its times do not increase.
CameraPath read_camera_path(const std::filesystem::path& file);

}  // namespace ocast::render
