// SPDX-License-Identifier: MIT
// The colour and opacity mathematics every side shares: the paper's nonlinear colour mapping
// V' = (L^V - 1)/(L - 1) (formula 5), its inverse (the legend's ticks), the skewness rule that
// chooses L (ocast-stats), the interval opacity transfer function and its JSON document
// (kind "ocast-tf"), and the reference length opacities are given for. shaders/transfer.glsl
// mirrors nonlinear_map and opacity_at on the GPU; tests compare the two.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "ocast/document.hpp"

namespace ocast {

// V' = (L^V - 1)/(L - 1); exactly V when ln L is within 1e-12 of 0.
double nonlinear_map(double v, double L);
// The V whose V' is p: ln(1 + p (L - 1)) / ln L; exactly p when ln L is within 1e-6 of 0.
double inverse_nonlinear_map(double p, double L);
// The nonlinear factor L for a sample's skewness s: min(32, 1 + 1.7|s|) for s < 0 (L > 1, the
// paper's sign rule), its reciprocal for s > 0, exactly 1 for s = 0.
double choose_nonlinear_factor(double skewness);

// One interval of the opacity transfer function on the normalized value V in [0, 1].
struct Interval { double from, to, alpha; };
// The transfer function when none is given: 0-1:0.02, a faint, uniform opacity.
std::vector<Interval> default_transfer_function();
// The opacity of V: the alpha of the last interval holding V (the later wins), else 0.
double opacity_at(const std::vector<Interval>& intervals, double v);
// The least and largest opacity_at over V in [a, b]: {least, largest}.
std::array<double, 2> opacity_bounds(const std::vector<Interval>& intervals, double a, double b);

// The data values (variable's units) that V = 0 and V = 1 stand for; min < max. Values outside clamp.
struct ColourRange { double min = 0, max = 1; };
// Error(usage) naming `what` unless min < max and both are finite.
ColourRange checked_range(double min, double max, const std::string& what);

// An ocast-tf document: the intervals and, optionally, the colour range they are given on.
struct TransferFunction {
  std::vector<Interval> intervals;
  std::optional<ColourRange> range;
};
// Reads an ocast-tf JSON document (schemas/tf.schema.json). Error(descriptor) naming the JSON path.
TransferFunction read_transfer_function(const std::string& file);
// The "intervals" (none when absent) and "range" members of a validated document (ocast-tf, or
// ocast-view, which has the same two members); Error(descriptor) naming `file` and the path.
TransferFunction transfer_function_from_json(const json& doc, const std::string& file);

// The length (render metres) the transfer function's opacities are given for: 1/100 of the
// exaggerated thickness of the volume. Opacity correction scales alpha to a step ds by
// 1 - (1 - alpha)^(ds / ds_ref).
double opacity_reference_length(double exaggeration, double depth_max_m);

}  // namespace ocast
