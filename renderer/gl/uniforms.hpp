// SPDX-License-Identifier: MIT
// The uniforms of each shader program, by location: one struct per program mirroring the GLSL
// declarations (shaders/view.glsl, surface.frag, raycast.frag, volume.glsl, transfer.glsl),
// filled once after the program is linked. Samplers have fixed bindings in the shaders.
#pragma once

namespace ocast::render {

// view.glsl: the mesh passes' camera.
struct CameraUniforms {
  int originToEye = -1, eyeToClip = -1;
  CameraUniforms() = default;
  explicit CameraUniforms(unsigned program);
};

// surface.frag (terrain).
struct SurfaceUniforms {
  CameraUniforms camera;
  int lightEarth = -1;
  SurfaceUniforms() = default;
  explicit SurfaceUniforms(unsigned program);
};

// raycast.frag with volume.glsl and transfer.glsl.
struct RaycastUniforms {
  // raycast.frag: the camera in double, the march.
  int eyeEarth = -1, right = -1, up = -1, back = -1, tanHalfFov = -1, viewport = -1, earthRadius = -1,
      originEarthD = -1, originEarth = -1, exaggeration = -1, west = -1, valueRange = -1, sf = -1, step = -1,
      dsRef = -1, layerRoot = -1, minStep = -1, maxSamples = -1, rateThreshold = -1, cellAngle = -1, background = -1,
      lightEarth = -1, region = -1;
  // volume.glsl: the grid, depth identification and DEM.
  int depthidResolution = -1, demAxes = -1, gridAxes = -1, gridSize = -1, depths = -1, tween = -1, volumeScale = -1, macro = -1,
      sceneAxes = -1, sceneSize = -1, gridBlock = -1, poolSize = -1, poolColumns = -1;
  // transfer.glsl: colour mapping and transfer function.
  RaycastUniforms() = default;
  explicit RaycastUniforms(unsigned program);
};

}  // namespace ocast::render
