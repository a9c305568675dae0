// SPDX-License-Identifier: MIT
// The values of the feature defines the host injects (renderer/gl/renderer.cpp,
// Renderer::build_programs), each as NAME VALUE and tested with #if: SAMPLING and INTERP take
// the constants below (their C++ enums mirror them), OPACITY_CORRECTION, REFINE, HAS_DEM,
// TWEEN, SKIP, PREINT, TFEDGE, BRICKS and GLOBE are 0 or 1. Outside symbols: none.
#ifndef OCAST_DEFINES_GLSL
#define OCAST_DEFINES_GLSL

#define SAMPLING_UNIFORM 0   // render::Sampling::uniform
#define SAMPLING_PAPER 1     // render::Sampling::paper
#define SAMPLING_ADAPTIVE 2  // render::Sampling::adaptive
#define INTERP_SEABED 0      // render::Interp::seabed
#define INTERP_TRILINEAR 1   // render::Interp::trilinear

#endif
