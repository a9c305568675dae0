// SPDX-License-Identifier: MIT
// The constants of the spherical Earth every OceanCast computation uses: the tools' proxy
// geometry, the scene model, the GPU renderer and the CPU reference.
#pragma once

namespace ocast {

inline constexpr double kPi = 3.14159265358979323846;
// Mean Earth radius (m) of the sphere data, meshes and rays live on.
inline constexpr double kEarthRadius = 6371000.0;

inline constexpr double radians(double deg) { return deg * kPi / 180.0; }
inline constexpr double degrees(double rad) { return rad * 180.0 / kPi; }

}  // namespace ocast
