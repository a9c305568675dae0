// SPDX-License-Identifier: MIT
#include "uniforms.hpp"

#include <epoxy/gl.h>

namespace ocast::render {

CameraUniforms::CameraUniforms(unsigned p)
    : originToEye(glGetUniformLocation(p, "u_originToEye")), eyeToClip(glGetUniformLocation(p, "u_eyeToClip")) {}

SurfaceUniforms::SurfaceUniforms(unsigned p)
    : camera(p), lightEarth(glGetUniformLocation(p, "u_lightEarth")) {}

RaycastUniforms::RaycastUniforms(unsigned p) {
  auto at = [p](const char* name) { return glGetUniformLocation(p, name); };
  eyeEarth = at("u_eyeEarth");
  right = at("u_right");
  up = at("u_up");
  back = at("u_back");
  tanHalfFov = at("u_tanHalfFov");
  viewport = at("u_viewport");
  earthRadius = at("u_earthRadius");
  originEarthD = at("u_originEarthD");
  originEarth = at("u_originEarth");
  exaggeration = at("u_exaggeration");
  west = at("u_west");
  valueRange = at("u_valueRange");
  sf = at("u_sf");
  step = at("u_step");
  dsRef = at("u_dsRef");
  layerRoot = at("u_layerRoot");
  minStep = at("u_minStep");
  maxSamples = at("u_maxSamples");
  rateThreshold = at("u_rateThreshold");
  cellAngle = at("u_cellAngle");
  background = at("u_background");
  lightEarth = at("u_lightEarth");
  region = at("u_region");
  depthidResolution = at("u_depthidResolution");
  demAxes = at("u_demAxes");
  gridAxes = at("u_gridAxes");
  gridSize = at("u_gridSize");
  depths = at("u_depths");
  tween = at("u_tween");
  volumeScale = at("u_volumeScale");
  macro = at("u_macro");
  sceneAxes = at("u_sceneAxes");
  sceneSize = at("u_sceneSize");
  gridBlock = at("u_gridBlock");
  poolSize = at("u_poolSize");
  poolColumns = at("u_poolColumns");
}

}  // namespace ocast::render
