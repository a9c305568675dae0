// SPDX-License-Identifier: MIT
// ocast-pack: a variable's depth layers as one rgb24 RGBA8 PNG atlas (ocast/atlas.hpp).
#include "ocast/pack.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <cstdio>
#include <iostream>
#include <memory>

#include "ocast/atlas.hpp"
#include "ocast/descriptor.hpp"
#include "ocast/error.hpp"
#include "ocast/png.hpp"

namespace ocast {

namespace {
// libpng's simplified API (png_image_write_*, png_image_finish_read) refuses an image whose
// RGBA8 buffer passes 32 bits, and its reader refuses a side above 1,000,000 (its default user
// limit). The atlas is never a GL texture (the renderer builds its 3D texture from the cells),
// so these are its only bounds.
constexpr std::size_t kMaxAtlasBytes = 0xffffffffu, kMaxAtlasSide = 1000000;

json axis_fit_json(const AxisFit& a) { return {{"stored_type", a.stored_type}, {"max_deviation_deg", a.max_deviation}}; }

// The steps to pack (positions along the variable's time axis) and the axis, when it has one.
std::pair<std::vector<std::size_t>, std::optional<TimeAxis>> pack_steps(const PackOptions& o) {
  std::optional<TimeAxis> axis = read_time_axis(o.input, o.read.variable, o.read.memory_limit);
  const TimeSelection sel = parse_time_selection(o.time.value_or(std::to_string(o.read.time)));
  if (!axis) {
    if (sel.kind == TimeSelection::Kind::all || (sel.kind == TimeSelection::Kind::index && sel.first == 0)) return {{0}, axis};
    throw Error(Exit::selection, o.input + ": variable '" + o.read.variable + "': --time " + sel.text + " given but the variable has no time axis");
  }
  return {select_steps(sel, *axis, o.input + ": variable '" + o.read.variable + "'"), axis};
}

// OUT for one step; OUT's stem + "_tNNNN" (the source index) for each of several.
std::filesystem::path step_file(const std::filesystem::path& out, std::size_t index, bool several) {
  if (!several) return out;
  char tag[32];
  std::snprintf(tag, sizeof tag, "_t%04zu", index);
  return out.parent_path() / (out.stem().string() + tag + out.extension().string());
}

Field read_step(const PackOptions& o, std::size_t index, bool first = false) {
  ReadRequest r = o.read;
  r.time = index;
  r.estimate_error = first;  // curvilinear grids: the resampling error, once
  return read_field(o.input, r);
}

struct Range {
  double min = INFINITY, max = -INFINITY;
  std::size_t valid = 0;
  void add(const Field& f) {
    for (double v : f.values)
      if (!std::isnan(v)) {
        min = std::min(min, v);
        max = std::max(max, v);
        ++valid;
      }
  }
};

}  // namespace

json run_pack(const PackOptions& o) {
  const auto [steps, axis] = pack_steps(o);
  const bool several = steps.size() > 1;
  // Pass 1 (several steps): the shared encoding range, one step in memory at a time.
  Range range;
  std::optional<Field> first;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    Field f = read_step(o, axis ? axis->steps[steps[n]].index : 0, n == 0);
    range.add(f);
    if (several) std::cerr << "ocast-pack: range of step " << n + 1 << " of " << steps.size() << " ("
                           << (axis->steps[steps[n]].iso.empty() ? "index " + std::to_string(f.time) : axis->steps[steps[n]].iso) << ")\n";
    if (n == 0) {
      if (several) std::vector<double>().swap(f.values);  // its grid is kept; its values are read again
      first = std::move(f);
    }
  }
  const Field& f0 = *first;
  if (range.valid == 0)
    throw Error(Exit::selection, o.input + ": variable '" + f0.variable + "': every value in region " + f0.region.str() +
                                     " is missing (_FillValue / missing_value / valid range)");
  const AtlasLayout layout = AtlasLayout::for_grid(f0.nx(), f0.ny(), f0.nz());
  const std::size_t width = layout.width(), height = layout.height();
  if (width > kMaxAtlasSide || height > kMaxAtlasSide || width * height > kMaxAtlasBytes / 4)
    throw Error(Exit::selection, o.input + ": atlas of " + std::to_string(width) + " x " + std::to_string(height) +
                                     " pixels exceeds PNG's 4 GiB image (libpng's simplified API)" +
                                     "; choose a smaller --region or --depth-max");
  // Pass 2: every step encoded on the one range, so a colour means one value in every frame.
  Quantizer q(range.min, range.max);
  const std::filesystem::path out(o.out);
  std::vector<std::unique_ptr<AtomicFile>> pngs;
  std::vector<std::string> hashes;  // of each step's atlas, once
  json time_steps = json::array();
  std::size_t cells = 0;
  for (std::size_t n = 0; n < steps.size(); ++n) {
    const bool reuse = n == 0 && !several;
    Field step;
    if (!reuse) step = read_step(o, axis->steps[steps[n]].index);
    const Field& f = reuse ? *first : step;
    cells += f.values.size();
    const std::vector<std::uint8_t> px = encode_atlas(layout, f.values, q);
    pngs.push_back(std::make_unique<AtomicFile>(step_file(out, f.time, several)));
    write_png(*pngs.back(), static_cast<int>(width), static_cast<int>(height), 4, px);
    hashes.push_back(sha256_file(pngs.back()->temp_path().string()));
    if (axis) {
      const TimeStep& t = axis->steps[steps[n]];
      json st = {{"index", t.index}, {"value", t.value}, {"path", pngs.back()->target().filename().string()},
                 {"sha256", hashes.back()},
                 {"missing_cells", static_cast<std::size_t>(std::count_if(f.values.begin(), f.values.end(), [](double v) { return std::isnan(v); }))}};
      if (!t.iso.empty()) st["iso"] = t.iso;
      time_steps.push_back(st);
    }
    if (several) std::cerr << "ocast-pack: wrote step " << n + 1 << " of " << steps.size() << "\n";
  }
  json d = document_head("ocast-pack", "ocast-pack");
  d.update({
      {"source", source_json(o.input)},
      {"variable",
       {{"name", f0.variable}, {"units", f0.units}, {"long_name", f0.long_name}, {"standard_name", f0.standard_name}}},
      {"region", region_json(f0.region)},
      {"grid", {{"lon", axis_json(f0.lon)}, {"lat", axis_json(f0.lat)}, {"depths_m", f0.depths}}},
      {"texture", atlas_texture_json(layout, pngs.front()->target().filename().string(), hashes.front(), range.min, range.max)},
      {"quantization", q.report(cells - range.valid)},
      {"grid_fit", {{"lon", axis_fit_json(f0.lon_fit)}, {"lat", axis_fit_json(f0.lat_fit)}}},
  });
  d["source"]["time_index"] = f0.time;
  if (f0.resampling) d["resampling"] = resampling_json(*f0.resampling, f0.units);
  if (axis) {
    d["time"] = {{"axis", axis->name}, {"units", axis->units}, {"calendar", calendar_name(axis->calendar)},
                 {"climatology", axis->climatology}, {"steps", time_steps}};
    if (axis->units.empty()) d["time"].erase("units");
  }
  commit_with_descriptor(pngs, out, d, "ocast-pack");
  std::cerr << "ocast-pack: wrote " << o.out << (several ? " (" + std::to_string(steps.size()) + " steps, " : " (")
            << width << " x " << height << ", " << f0.nz() << " layers of " << f0.nx() << " x " << f0.ny()
            << ", max quantization error " << q.max_error() << " " << f0.units << ")\n";
  return d;
}

}  // namespace ocast
