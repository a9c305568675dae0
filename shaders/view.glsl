// SPDX-License-Identifier: MIT
// The camera, shared by the mesh passes. Outside symbols: none. Uniforms set by
// Renderer::draw_surfaces and Renderer::draw_proxy (renderer/gl/renderer.cpp).
#ifndef OCAST_VIEW_GLSL
#define OCAST_VIEW_GLSL

uniform mat4 u_originToEye;   // positions relative to the scene origin -> eye space (built in double)
uniform mat4 u_eyeToClip;

#endif
