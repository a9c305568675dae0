// SPDX-License-Identifier: MIT
#include "legend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ocast::render {
namespace {
#include "font_fixed13.inc"

void blend(Image& img, int x, int y, const std::uint8_t rgb[3], double a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
  for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::lround(p[c] * (1 - a) + rgb[c] * a));
}

std::string label(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

}  // namespace

Colormap variable_colormap(const Variable& v, const RenderOptions& o) {
  return colormap(o.colormap == "auto" ? default_colormap(v.name, v.long_name) : o.colormap);
}

double nonlinear_factor(const Variable& v, const RenderOptions& o) {
  return o.nonlinear_L ? *o.nonlinear_L : v.stats_L.value_or(1.0);
}

LegendInfo legend_info(const Variable& v, const RenderOptions& o, double L, const std::string& subtitle) {
  LegendInfo info;
  info.title = (v.long_name.empty() ? v.name : v.long_name) + " (" + v.units + ")";
  info.subtitle = subtitle;
  info.vmin = v.range_min;
  info.vmax = v.range_max;
  info.L = L;
  info.colors = variable_colormap(v, o);
  info.opacity = effective_opacity(o);
  return info;
}

int text_width(const std::string& text) { return static_cast<int>(text.size()) * kFontWidth; }

void draw_text(Image& img, int x, int y, const std::string& text, const std::uint8_t rgb[3]) {
  for (std::size_t n = 0; n < text.size(); ++n) {
    int c = static_cast<unsigned char>(text[n]);
    if (c < kFontFirst || c > kFontLast) c = '?';
    const unsigned char* g = &kFont[(c - kFontFirst) * kFontHeight];
    for (int row = 0; row < kFontHeight; ++row)
      for (int col = 0; col < kFontWidth; ++col)
        if (g[row] >> (7 - col) & 1) blend(img, x + static_cast<int>(n) * kFontWidth + col, y + row, rgb, 1.0);
  }
}

void draw_legend(Image& img, const LegendInfo& info) {
  const int bar_w = 256, bar_h = 14, pad = 8, margin = 12;
  const int ticks = 5;
  const int width = std::max({bar_w + 2 * pad + 24, text_width(info.title) + 2 * pad, text_width(info.subtitle) + 2 * pad});
  const int height = pad + kFontHeight + 4 + bar_h + 4 + kFontHeight + 4 + kFontHeight + pad;
  const int x0 = margin, y0 = img.height - margin - height;
  const std::uint8_t panel[3] = {10, 14, 24}, white[3] = {235, 235, 235}, grey[3] = {170, 175, 185};
  for (int y = y0; y < y0 + height; ++y)
    for (int x = x0; x < x0 + width; ++x) blend(img, x, y, panel, 0.78);
  int y = y0 + pad;
  draw_text(img, x0 + pad, y, info.title, white);
  y += kFontHeight + 4;
  const int bx = x0 + pad + 12;
  for (int i = 0; i < bar_w; ++i) {
    const double p = (i + 0.5) / bar_w;
    const double v = inverse_nonlinear_map(p, info.L);
    const double a = opacity_at(info.opacity, v);
    const auto& c = info.colors[std::clamp(static_cast<int>(p * 255.0 + 0.5), 0, 255)];
    const double shade = a > 0 ? 1.0 : 0.3;
    const std::uint8_t rgb[3] = {static_cast<std::uint8_t>(c[0] * shade), static_cast<std::uint8_t>(c[1] * shade),
                                 static_cast<std::uint8_t>(c[2] * shade)};
    for (int k = 0; k < bar_h; ++k) blend(img, bx + i, y + k, rgb, 1.0);
  }
  for (int t = 0; t < ticks; ++t) {
    const double p = static_cast<double>(t) / (ticks - 1);
    const int tx = bx + static_cast<int>(std::lround(p * (bar_w - 1)));
    for (int k = 0; k < 4; ++k) blend(img, tx, y + bar_h + k, white, 1.0);
    const std::string s = label(info.vmin + inverse_nonlinear_map(p, info.L) * (info.vmax - info.vmin));
    draw_text(img, std::clamp(tx - text_width(s) / 2, x0 + 2, x0 + width - text_width(s) - 2), y + bar_h + 4, s, white);
  }
  y += bar_h + 4 + kFontHeight + 4;
  draw_text(img, x0 + pad, y, info.subtitle, grey);
}

}  // namespace ocast::render
