// SPDX-License-Identifier: MIT
// Geometry the renderers derive from a scene: the default camera and the double-shell proxy.
#pragma once
#include "geo.hpp"
#include "ocast/proxy_mesh.hpp"
#include "ocast/scene.hpp"

namespace ocast::render {

// The whole region seen from above at 30 degrees from the vertical.
Camera default_camera(const Scene& scene);

// A closed double spherical shell over the data's rectangle (the paper's baseline proxy),
// from lift above the sea surface down to depth_max, tessellated so its chords stay above the sphere.
Mesh shell_mesh(const Scene& scene, int segments);

}  // namespace ocast::render
