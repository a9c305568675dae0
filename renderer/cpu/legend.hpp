// SPDX-License-Identifier: MIT
// The colour legend drawn into the image: variable, units, value range and the colormap as
// the nonlinear mapping and the transfer function show it.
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

// The legend of variable v drawn with options o, nonlinear factor L and a method line.
LegendInfo legend_info(const Variable& v, const RenderOptions& o, double L, const std::string& subtitle);

// Draws the legend in the bottom-left corner. Colorbar position p shows the colour of
// V' = p; its ticks are labelled with the data value v whose V maps to p. Where the transfer
// function gives no opacity the bar is dimmed.
void draw_legend(Image& image, const LegendInfo& info);
// Writes text with the 8x13 bitmap font at (x, y) (top-left), in colour rgb.
void draw_text(Image& image, int x, int y, const std::string& text, const std::uint8_t rgb[3]);
int text_width(const std::string& text);

}  // namespace ocast::render
