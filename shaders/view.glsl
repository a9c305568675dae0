// SPDX-License-Identifier: MIT
// The camera, shared by the mesh passes. Uniforms set by renderer.cpp (Renderer::set_camera).
#ifndef OCAST_VIEW_GLSL
#define OCAST_VIEW_GLSL

uniform mat4 u_originToEye;   // positions relative to the scene origin -> eye space (built in double)
uniform mat4 u_eyeToClip;

#endif
