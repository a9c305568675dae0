// SPDX-License-Identifier: MIT
// What one rendering is asked to do: the command line's options as values.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "geo.hpp"
#include "ocast/colour_mapping.hpp"

namespace ocast::render {

enum class Sampling { uniform, paper, adaptive };
enum class ProxyKind { minimal, shell };
enum class Interp { seabed, trilinear };
// The layer interval D_n in adaptive sampling's step D_n / (cos a sf): the interval itself (the
// paper's), or its square root times the mean of the intervals' square roots (root: the same
// samples down a whole column, fewer in thin layers and more in thick ones); automatic: root
// where the transfer function's opacity is one constant on [0, 1] (a pixel then weighs each
// layer by its thickness), else the paper's.
enum class LayerStep { automatic, paper, root };
// Where the legend goes: a corner over the image, a strip right of the data, or nowhere.
enum class LegendPlace { bottom_left, bottom_right, top_left, top_right, outside_right, off };

struct RenderOptions {
  std::string scene, out, var, stats_json, colormap = "auto", tf_file, save_view;
  int width = 1280, height = 720, frames = 1, exit_after = 0;
  std::optional<Camera> camera;  // default: the region seen from above at 30 degrees
  Sampling sampling = Sampling::adaptive;
  double sf = 4.0;
  std::optional<double> step_m;  // uniform step along the ray (metres of the exaggerated scene)
  ProxyKind proxy = ProxyKind::minimal;
  Interp interp = Interp::seabed;
  std::optional<double> nonlinear_L;  // unset: auto (from the statistics, else 1); 1: off
  std::vector<Interval> opacity;      // empty: default_transfer_function()
  std::optional<ColourRange> range;   // unset: the variable's statistics (else its texture) min..max
  double exaggeration = 100.0;
  bool opacity_correction = true, refine = true, terrain = true, globe = true, window = false;
  bool preintegrate = false;  // pre-integrated transfer function per segment (Engel et al. 2001)
  LegendPlace legend = LegendPlace::bottom_left;
  std::string title;        // drawn top-left when set
  bool scale_note = false;  // region, depth range and exaggeration in the top-right corner
  double rate_threshold = 0.02;
  // Adaptive sampling: the most the step is shortened in a macrocell where the
  // transfer function's opacity changes over its values (1: never).
  double tf_refine = 4.0;
  LayerStep layer_step = LayerStep::automatic;
  std::string time;  // --time selection (ocast/cf_time.hpp); empty: the first packed step
  int fps = 4;       // frames per second of an animation
  std::string camera_path;  // keyframed camera of an animation (camera_path.hpp)
  int tween = 0;            // frames interpolated in time (on the GPU) between consecutive steps
  int max_texture = 0;      // largest 3D texture side the volume may take (0: the GL's own limit)
  bool bricks = true;       // where the volume is drawn as blocks, the view's cells as bricks at the level each needs (bricks.hpp)
  double brick_memory_mib = 256;  // the most GPU memory the brick pool grows to
  int brick_uploads = 64;         // the window only: the most bricks uploaded per frame (the rest follow)
};

// The transfer function in effect: the options' intervals, else the default one.
inline std::vector<Interval> effective_opacity(const RenderOptions& o) {
  return o.opacity.empty() ? default_transfer_function() : o.opacity;
}

// Colour behind everything (the GPU renderer's and the reference's).
inline constexpr dvec3 kBackground{0.02, 0.025, 0.05};

// "LON,LAT,RANGE_KM,HEADING,PITCH"; Error(usage) naming the option on a bad value.
Camera parse_camera(const std::string& s);
// "A-B:ALPHA,..." with 0 <= A <= B <= 1 and 0 <= ALPHA <= 1.
std::vector<Interval> parse_opacity(const std::string& s);
// "auto" (unset), "off" (1) or a number 0 < L <= 1e6 (--nonlinear); Error(usage).
std::optional<double> parse_nonlinear(const std::string& s);
// "MIN,MAX" with MIN < MAX (--range); Error(usage).
ColourRange parse_range(const std::string& s);
// bottom-left, bottom-right, top-left, top-right, outside-right, off; and back.
LegendPlace parse_legend_place(const std::string& s);
const char* legend_place_name(LegendPlace p);
const char* sampling_name(Sampling s);
const char* layer_step_name(LayerStep s);  // auto, paper, root
LayerStep layer_step_from(const std::string& name);  // layer_step_name's inverse (anything else: auto)

}  // namespace ocast::render
