// SPDX-License-Identifier: MIT
#include "legend.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "ocast/error.hpp"

namespace ocast::render {
namespace {
#include "font_fixed13.inc"

constexpr int kPad = 8, kMargin = 12, kBarThickness = 14, kCurveThickness = 14, kLine = kFontHeight + 2;
constexpr int kStripWidth = 184, kMinSceneWidth = 160;
const std::uint8_t kPanel[3] = {10, 14, 24}, kWhite[3] = {235, 235, 235}, kGrey[3] = {170, 175, 185}, kCurve[3] = {205, 210, 220};

void blend(Image& img, int x, int y, const std::uint8_t rgb[3], double a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = &img.rgba[(static_cast<std::size_t>(y) * img.width + x) * 4];
  for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::lround(p[c] * (1 - a) + rgb[c] * a));
}

void fill(Image& img, int x0, int y0, int w, int h, const std::uint8_t rgb[3], double a) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) blend(img, x, y, rgb, a);
}

std::string fixed(double v, int decimals) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string compact(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// Words of `text` in lines of at most `chars` characters (longer words are cut).
std::vector<std::string> wrap(const std::string& text, int chars) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t j = text.find(' ', i);
    if (j == std::string::npos) j = text.size();
    std::string word = text.substr(i, j - i);
    i = j + 1;
    while (static_cast<int>(word.size()) > chars) {
      if (!line.empty()) lines.push_back(line), line.clear();
      lines.push_back(word.substr(0, chars));
      word = word.substr(chars);
    }
    if (word.empty()) continue;
    if (!line.empty() && static_cast<int>(line.size() + 1 + word.size()) > chars) lines.push_back(line), line.clear();
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// What the legend shows at colour-bar position p (V' = p): the colour, dimmed where the
// transfer function hides the value, and the opacity of that value.
struct BarSample {
  std::uint8_t rgb[3];
  double alpha;
};
BarSample bar_sample(const LegendInfo& info, double p) {
  const double a = opacity_at(info.opacity, inverse_nonlinear_map(p, info.L));
  const auto& c = info.colors[std::clamp(static_cast<int>(p * 255.0 + 0.5), 0, 255)];
  const double shade = a > 0 ? 1.0 : 0.3;
  return {{static_cast<std::uint8_t>(c[0] * shade), static_cast<std::uint8_t>(c[1] * shade), static_cast<std::uint8_t>(c[2] * shade)}, a};
}

double max_alpha(const LegendInfo& info) {
  double m = 0;
  for (const Interval& iv : info.opacity) m = std::max(m, iv.alpha);
  return m;
}

std::string curve_label(const LegendInfo& info) { return "grey: opacity 0-" + compact(max_alpha(info)); }

// Tick positions along the bar (V' of each round value) and their labels.
struct TickMark {
  double p;
  std::string label;
};
std::vector<TickMark> tick_marks(const LegendInfo& info) {
  const Ticks t = round_ticks(info.vmin, info.vmax);
  std::vector<TickMark> out;
  for (double v : t.values)
    out.push_back({std::clamp(nonlinear_map((v - info.vmin) / (info.vmax - info.vmin), info.L), 0.0, 1.0), fixed(v, t.decimals)});
  return out;
}

// The items of a method line ("a | b | c") packed into lines of at most `chars` characters.
std::vector<std::string> method_lines(const std::string& subtitle, int chars) {
  std::vector<std::string> lines;
  std::string line;
  for (std::size_t i = 0, j = 0; i <= subtitle.size(); i = j + 3) {
    j = std::min(subtitle.find(" | ", i), subtitle.size());
    for (const std::string& item : wrap(subtitle.substr(i, j - i), chars)) {
      if (!line.empty() && static_cast<int>(line.size() + 3 + item.size()) > chars) lines.push_back(line), line.clear();
      line += (line.empty() ? "" : " | ") + item;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// A corner legend: a panel of width x height holding title, horizontal bar, opacity curve,
// ticks, curve label and the method line (wrapped to the panel).
struct Panel {
  int width = 0, height = 0;
  std::vector<std::string> method;
};
Panel corner_panel(const LegendInfo& info, int image_width) {
  Panel p;
  const int bar_panel = 256 + 2 * kPad + 16;  // the bar sets the width; a long title widens it, the method line wraps
  p.width = std::max(bar_panel, std::min(text_width(info.title) + 2 * kPad, image_width - 2 * kMargin));
  p.method = method_lines(info.subtitle, (p.width - 2 * kPad) / kFontWidth);
  p.height = kPad + kFontHeight + 4 + kBarThickness + kCurveThickness + 4 + kFontHeight + 4 + static_cast<int>(1 + p.method.size()) * kLine + kPad;
  return p;
}

void draw_horizontal(Image& img, const LegendInfo& info, const Panel& panel, int x0, int y0) {
  const int width = panel.width, bar_w = 256, bx = x0 + kPad + 8;
  fill(img, x0, y0, width, panel.height, kPanel, 0.78);
  int y = y0 + kPad;
  draw_text(img, x0 + kPad, y, info.title, kWhite);
  y += kFontHeight + 4;
  const double amax = max_alpha(info);
  for (int i = 0; i < bar_w; ++i) {
    const BarSample s = bar_sample(info, (i + 0.5) / bar_w);
    fill(img, bx + i, y, 1, kBarThickness, s.rgb, 1.0);
    const int h = amax > 0 ? static_cast<int>(std::lround(s.alpha / amax * (kCurveThickness - 2))) : 0;
    fill(img, bx + i, y + kBarThickness + kCurveThickness - 1 - h, 1, h, kCurve, 0.9);
  }
  fill(img, bx, y + kBarThickness + kCurveThickness - 1, bar_w, 1, kGrey, 1.0);
  const int ty = y + kBarThickness + kCurveThickness;
  int last_right = -1 << 30;
  for (const TickMark& t : tick_marks(info)) {
    const int tx = bx + static_cast<int>(std::lround(t.p * (bar_w - 1)));
    fill(img, tx, ty, 1, 4, kWhite, 1.0);
    const int lx = std::clamp(tx - text_width(t.label) / 2, x0 + 2, x0 + width - text_width(t.label) - 2);
    if (lx < last_right + 6) continue;  // would overlap the previous label: tick without a label
    draw_text(img, lx, ty + 4, t.label, kWhite);
    last_right = lx + text_width(t.label);
  }
  y = ty + 4 + kFontHeight + 4;
  draw_text(img, x0 + kPad, y, curve_label(info), kGrey);
  for (const std::string& l : panel.method) draw_text(img, x0 + kPad, y += kLine, l, kGrey);
}

// The legend in the strip [x0, image width): title, vertical bar (V' = 1 at the top) with the
// opacity curve right of it and ticks right of that, then the curve label and method line.
void draw_vertical(Image& img, const LegendInfo& info, int x0) {
  const int chars = (kStripWidth - 2 * kPad) / kFontWidth, x = x0 + kPad;
  const auto title = wrap(info.title, chars);
  auto note = wrap(curve_label(info), chars), method = method_lines(info.subtitle, chars);
  const int top = kPad + static_cast<int>(title.size()) * kLine + 8;
  auto bottom = [&] { return static_cast<int>(note.size() + method.size()) * kLine + kPad + 8; };
  if (img.height - top - bottom() < 64) method.clear();
  const int len = std::max(16, img.height - top - bottom());
  for (std::size_t i = 0; i < title.size(); ++i) draw_text(img, x, kPad + static_cast<int>(i) * kLine, title[i], kWhite);
  const double amax = max_alpha(info);
  for (int k = 0; k < len; ++k) {
    const BarSample s = bar_sample(info, 1.0 - (k + 0.5) / len);
    fill(img, x, top + k, kBarThickness, 1, s.rgb, 1.0);
    const int w = amax > 0 ? static_cast<int>(std::lround(s.alpha / amax * (kCurveThickness - 2))) : 0;
    fill(img, x + kBarThickness + 1, top + k, w, 1, kCurve, 0.9);
  }
  fill(img, x + kBarThickness + 1, top, 1, len, kGrey, 1.0);
  const int tx = x + kBarThickness + kCurveThickness + 2;
  int last_top = 1 << 30;
  for (const TickMark& t : tick_marks(info)) {
    const int ty = top + static_cast<int>(std::lround((1.0 - t.p) * (len - 1)));
    fill(img, x + kBarThickness, ty, tx + 4 - x - kBarThickness, 1, kWhite, 1.0);  // across the curve
    const int ly = std::clamp(ty - kFontHeight / 2, 0, img.height - kFontHeight);
    if (ly + kFontHeight + 1 > last_top) continue;  // ticks run upwards from the bottom value
    draw_text(img, tx + 10, ly, t.label, kWhite);
    last_top = ly;
  }
  int y = top + len + 8;
  for (const auto* lines : {&note, &method})
    for (const std::string& l : *lines) draw_text(img, x, y, l, kGrey), y += kLine;
}

// Text on a translucent panel with its top-left corner at (x, y).
void draw_label(Image& img, int x, int y, const std::string& text, const std::uint8_t rgb[3]) {
  fill(img, x - 4, y - 3, text_width(text) + 8, kFontHeight + 6, kPanel, 0.78);
  draw_text(img, x, y, text, rgb);
}

// Up to two decimals, without trailing zeros.
std::string short_number(double v) {
  std::string s = fixed(v, 2);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string degrees_label(double v, char positive, char negative) {
  double w = std::fmod(v, 360.0);
  if (positive == 'E') w = w > 180 ? w - 360 : w <= -180 ? w + 360 : w;
  return short_number(std::fabs(w)) + (w > 0 ? std::string(1, positive) : w < 0 ? std::string(1, negative) : "");
}

}  // namespace

Colormap variable_colormap(const Variable& v, const RenderOptions& o) {
  return colormap(o.colormap == "auto" ? default_colormap(v.name, v.long_name) : o.colormap);
}

double nonlinear_factor(const Variable& v, const RenderOptions& o) {
  return o.nonlinear_L ? *o.nonlinear_L : v.stats_L.value_or(1.0);
}

ColourRange colour_range(const Variable& v, const RenderOptions& o) {
  return o.range.value_or(ColourRange{v.range_min, v.range_max});
}

std::string legend_title(const Variable& v) {
  const std::string name = v.long_name.empty() ? v.name : v.long_name;
  return v.units.empty() ? name : name + " (" + v.units + ")";
}

LegendInfo legend_info(const Variable& v, const RenderOptions& o, double L, const std::string& subtitle) {
  LegendInfo info;
  info.title = legend_title(v);
  info.subtitle = subtitle;
  const ColourRange r = colour_range(v, o);
  info.vmin = r.min;
  info.vmax = r.max;
  info.L = L;
  info.colors = variable_colormap(v, o);
  info.opacity = effective_opacity(o);
  return info;
}

Ticks round_ticks(double vmin, double vmax) {
  Ticks t;
  const double span = vmax - vmin;
  if (!(span > 0) || !std::isfinite(span)) return t;
  const double raw = span / 7.0, mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * mag;
  for (double m : {1.0, 2.0, 2.5, 5.0})
    if (m * mag >= raw * (1 - 1e-9)) {
      step = m * mag;
      break;
    }
  const int k = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  t.decimals = std::max(0, -k);
  if (k <= 0 && std::fabs(step / std::pow(10.0, k) - 2.5) < 1e-6) ++t.decimals;  // 0.25, 2.5: one decimal more
  const double eps = step * 1e-9;
  for (double k = std::ceil((vmin - eps) / step); k * step <= vmax + eps; k += 1) {
    const double v = k * step;
    t.values.push_back(std::fabs(v) < eps ? 0.0 : v);
  }
  return t;
}

bool legend_strip_fits(int image_width) { return image_width >= kStripWidth + kMinSceneWidth; }

int legend_strip_width(const RenderOptions& o, int image_width) {
  if (o.legend != LegendPlace::outside_right) return 0;
  if (!legend_strip_fits(image_width))
    throw Error(Exit::usage, "--legend outside-right: the image needs --width >= " + std::to_string(kStripWidth + kMinSceneWidth) +
                                 " (the legend strip is " + std::to_string(kStripWidth) + " px)");
  return kStripWidth;
}

std::string scale_note(const Scene& scene, const RenderOptions& o, const std::string& date) {
  const Region& r = scene.region;
  return degrees_label(r.west, 'E', 'W') + "-" + degrees_label(r.east, 'E', 'W') + ", " + degrees_label(r.south, 'N', 'S') + "-" +
         degrees_label(r.north, 'N', 'S') + " | " + short_number(scene.depths_m.front()) + "-" + short_number(scene.depth_max()) +
         " m | depth x" + short_number(o.exaggeration) + (date.empty() ? "" : " | " + date);
}

Image compose_figure(Image scene_image, const RenderOptions& o, const LegendInfo& legend, const std::string& note) {
  const int strip = o.legend == LegendPlace::outside_right ? kStripWidth : 0, data_w = scene_image.width;
  int beside_note = 0;  // width the legend takes along the bottom edge, left of the note
  Image img = std::move(scene_image);
  if (strip > 0) {
    Image wide;
    wide.width = data_w + strip;
    wide.height = img.height;
    wide.rgba.assign(static_cast<std::size_t>(wide.width) * wide.height * 4, 255);
    const std::uint8_t bg[3] = {static_cast<std::uint8_t>(std::lround(kBackground.x * 255)), static_cast<std::uint8_t>(std::lround(kBackground.y * 255)),
                                static_cast<std::uint8_t>(std::lround(kBackground.z * 255))};
    fill(wide, data_w, 0, strip, wide.height, bg, 1.0);
    for (int y = 0; y < img.height; ++y)
      std::copy_n(&img.rgba[static_cast<std::size_t>(y) * data_w * 4], data_w * 4, &wide.rgba[static_cast<std::size_t>(y) * wide.width * 4]);
    img = std::move(wide);
    draw_vertical(img, legend, data_w);
  } else if (o.legend != LegendPlace::off) {
    const bool left = o.legend == LegendPlace::bottom_left || o.legend == LegendPlace::top_left;
    const bool top = o.legend == LegendPlace::top_left || o.legend == LegendPlace::top_right;
    const Panel panel = corner_panel(legend, data_w);
    if (o.legend == LegendPlace::bottom_left) beside_note = panel.width + kMargin;
    draw_horizontal(img, legend, panel, left ? kMargin : data_w - kMargin - panel.width, top ? kMargin : img.height - kMargin - panel.height);
  }
  if (!o.title.empty()) draw_label(img, std::max(4, (data_w - text_width(o.title)) / 2), kMargin, o.title, kWhite);
  if (o.scale_note && !note.empty()) {
    // Bottom-right, wrapped at " | " to the width the legend leaves; top-right when the legend is
    // bottom-right or leaves fewer than 16 characters.
    int chars = (data_w - 2 * kMargin - beside_note) / kFontWidth;
    const bool top = o.legend == LegendPlace::bottom_right || chars < 16;
    if (top) chars = (data_w - 2 * kMargin) / kFontWidth;
    const auto lines = method_lines(note, std::max(8, chars));
    const int n = static_cast<int>(lines.size());
    for (int i = 0; i < n; ++i) {
      const int y = top ? kMargin + i * (kLine + 4) : img.height - kMargin - kFontHeight - (n - 1 - i) * (kLine + 4);
      draw_label(img, std::max(4, data_w - kMargin - text_width(lines[i])), y, lines[i], kGrey);
    }
  }
  return img;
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

}  // namespace ocast::render
