// SPDX-License-Identifier: MIT
// Pre-integrated transfer function (Engel, Kraus and Ertl, "High-Quality Pre-Integrated Volume
// Rendering Using Hardware-Accelerated Pixel Shading", 2001) through its integral functions: with
// the value running linearly from V_f to V_b along a segment of length d (in units of the
// reference length ds_ref), its optical depth is exactly d (T(V_b) - T(V_f)) / (V_b - V_f), with
// T(V) the integral of the extinction tau(V) = -ln(1 - alpha(V)) from 0 to V; its colour, taken
// without the segment's own attenuation (the paper's fast approximation), is
// (K(V_b) - K(V_f)) / (T(V_b) - T(V_f)), K the integral of tau(V) c(V). Two lookups in one 1-D
// table at the transfer table's resolution, where a 2-D table of (V_f, V_b) pairs at 256 x 256
// blurred the transfer function's edges: measured at 35.5 dB against point sampling's 53.9 with
// the warm pool's step at V = 0.9 (docs/bench/preintegration.md).
#pragma once
#include <vector>

namespace ocast::render {

// transfer: RGBA per texel for V = i / (size - 1) (colour, opacity per ds_ref, as
// Renderer::update_transfer_table builds it). Returns size x RGBA: K (3 channels) and T at each
// texel's V, integrated by the trapezoid rule from V = 0 (opacity clamped to 0.9999 as the
// point path clamps it).
std::vector<float> integral_table(const std::vector<float>& transfer);

}  // namespace ocast::render
