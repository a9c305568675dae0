// SPDX-License-Identifier: MIT
// The figure around a rendered scene: the colour legend (title, colour bar through the nonlinear
// mapping with round-valued ticks, the transfer function's opacity curve under it, method line),
// its placement (a corner over the data or a strip right of it), the title and the scale note.
// ocast-render (headless and window) and ocast-reference draw their figures with it.
#pragma once
#include <string>
#include <vector>

#include "colormap.hpp"
#include "options.hpp"
#include "ocast/png.hpp"
#include "ocast/scene.hpp"

namespace ocast::render {

struct LegendInfo {
  std::string title;     // "Water Temperature (degC)"
  std::string subtitle;  // method line
  double vmin = 0, vmax = 1, L = 1;
  Colormap colors{};
  std::vector<Interval> opacity;
};

// The colormap options.colormap names for variable v ("auto": by the variable's name).
Colormap variable_colormap(const Variable& v, const RenderOptions& o);
// The nonlinear factor in effect: --nonlinear's value, else the statistics' L, else 1.
double nonlinear_factor(const Variable& v, const RenderOptions& o);
// The colour range in effect: the options' range, else the variable's (statistics, else texture).
ColourRange colour_range(const Variable& v, const RenderOptions& o);
// "long name (units)": the name when there is no long name, no parentheses without units.
std::string legend_title(const Variable& v);

// The legend of variable v drawn with options o, nonlinear factor L and a method line.
LegendInfo legend_info(const Variable& v, const RenderOptions& o, double L, const std::string& subtitle);

// Round tick values in [vmin, vmax]: multiples of 1, 2, 2.5 or 5 x 10^k, three to eight of them,
// and the number of decimals that labels them exactly.
struct Ticks {
  std::vector<double> values;
  int decimals = 0;
};
Ticks round_ticks(double vmin, double vmax);

// Width of the strip right of the data that --legend outside-right takes in an image of
// image_width (0 for the other places), and the width left for the scene. Error(usage) when the
// image is too narrow for the strip; legend_strip_fits says whether it is.
int legend_strip_width(const RenderOptions& o, int image_width);
bool legend_strip_fits(int image_width);
inline int scene_width(const RenderOptions& o, int image_width) { return image_width - legend_strip_width(o, image_width); }

// "105E-125E, 0-25N | 0-5000 m | depth x100 | Jan 16": the scene's extent, the exaggeration and
// the date (when given); drawn in the bottom-right corner of the data (top-right when the legend
// is bottom-right).
std::string scale_note(const Scene& scene, const RenderOptions& o, const std::string& date = "");

// The figure of a rendered scene image: widened by the legend strip when the legend is outside,
// with the legend, the options' title and (when o.scale_note) the note drawn in.
Image compose_figure(Image scene_image, const RenderOptions& o, const LegendInfo& legend, const std::string& note);

// Writes text with the 8x13 bitmap font at (x, y) (top-left), in colour rgb.
void draw_text(Image& image, int x, int y, const std::string& text, const std::uint8_t rgb[3]);
int text_width(const std::string& text);

}  // namespace ocast::render
