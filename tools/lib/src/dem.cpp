// SPDX-License-Identifier: MIT
// ocast-dem: any GDAL raster of elevation, cropped, area-averaged and encoded as rgb24.
#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>

#include "ocast/error.hpp"
#include "ocast/tools.hpp"

namespace ocast {
namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};
using Dataset = std::unique_ptr<GDALDataset, DatasetCloser>;

std::string last_gdal_error() {
  std::string m = CPLGetLastErrorMsg();
  return m.empty() ? "unknown GDAL error" : m;
}

Dataset open_raster(const std::string& file, const std::string& variable) {
  GDALAllRegister();
  CPLSetErrorHandler(CPLQuietErrorHandler);
  std::filesystem::path p(file);
  if (!std::filesystem::exists(p)) throw Error(Exit::input, file + ": cannot open file (does it exist?)");
  Dataset ds(GDALDataset::Open(file.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!ds) throw Error(Exit::input, file + ": GDAL cannot read it as a raster (" + last_gdal_error() + ")");
  if (ds->GetRasterCount() > 0 && variable.empty()) return ds;
  // Multi-variable containers (NetCDF, HDF5): pick a subdataset.
  char** sub = ds->GetMetadata("SUBDATASETS");
  std::vector<std::string> names;
  for (int i = 0; sub && sub[i]; ++i) {
    std::string kv = sub[i];
    auto eq = kv.find('=');
    if (kv.find("_NAME=") != std::string::npos && eq != std::string::npos) names.push_back(kv.substr(eq + 1));
  }
  std::string chosen;
  for (const std::string& n : names) {
    std::string var = n.substr(n.rfind(':') + 1);
    if (!variable.empty() ? var == variable : (var == "elevation" || var == "z" || var == "Band1")) chosen = n;
  }
  if (chosen.empty() && variable.empty() && names.size() == 1) chosen = names[0];
  if (chosen.empty()) {
    if (!variable.empty() && ds->GetRasterCount() > 0 && names.empty()) return ds;
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n.substr(n.rfind(':') + 1);
    throw Error(Exit::variable, file + ": " + (variable.empty() ? "several rasters" : "no raster '" + variable + "'") +
                                    (list.empty() ? "" : " (available: " + list + ")") + "; choose one with --var");
  }
  Dataset sds(GDALDataset::Open(chosen.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!sds) throw Error(Exit::input, file + ": cannot open " + chosen + " (" + last_gdal_error() + ")");
  return sds;
}

// Area-average weights of source cells [0, n) onto m output cells covering the same span.
struct Weights {
  std::vector<std::size_t> first;           // first source cell of each output cell
  std::vector<std::vector<double>> weight;  // overlap fractions
};
Weights area_weights(std::size_t n, std::size_t m) {
  Weights w;
  const double scale = static_cast<double>(n) / static_cast<double>(m);
  for (std::size_t o = 0; o < m; ++o) {
    const double a = static_cast<double>(o) * scale, b = static_cast<double>(o + 1) * scale;
    const auto s0 = static_cast<std::size_t>(std::floor(a));
    const auto s1 = std::min(n, static_cast<std::size_t>(std::ceil(b)));
    w.first.push_back(s0);
    std::vector<double> ws;
    for (std::size_t s = s0; s < s1; ++s)
      ws.push_back(std::min(b, static_cast<double>(s + 1)) - std::max(a, static_cast<double>(s)));
    w.weight.push_back(std::move(ws));
  }
  return w;
}

}  // namespace

json run_dem(const DemOptions& o) {
  if (o.max_size < 2) throw Error(Exit::usage, "--max-size must be at least 2");
  const std::size_t limit = o.memory_limit ? o.memory_limit : default_memory_limit();
  Dataset ds = open_raster(o.input, o.variable);
  GDALRasterBand* band = ds->GetRasterBand(1);
  double gt[6];
  if (ds->GetGeoTransform(gt) != CE_None)
    throw Error(Exit::input, o.input + ": raster has no georeferencing (geotransform)");
  if (gt[2] != 0 || gt[4] != 0) throw Error(Exit::input, o.input + ": rotated rasters are not supported");
  if (const OGRSpatialReference* srs = ds->GetSpatialRef(); srs && srs->IsProjected())
    throw Error(Exit::input, o.input + ": raster is in a projected CRS; reproject to geographic lon/lat (gdalwarp -t_srs EPSG:4326)");
  const int W = ds->GetRasterXSize(), H = ds->GetRasterYSize();
  std::vector<double> lons(static_cast<std::size_t>(W)), lats(static_cast<std::size_t>(H));
  for (int i = 0; i < W; ++i) lons[static_cast<std::size_t>(i)] = gt[0] + (i + 0.5) * gt[1];
  for (int j = 0; j < H; ++j) lats[static_cast<std::size_t>(j)] = gt[3] + (j + 0.5) * gt[5];
  AxisPick px = pick_longitudes(lons, o.region, o.input + ": raster columns");
  AxisPick py = pick_latitudes(lats, o.region, o.input + ": raster rows");
  const std::size_t nx = px.source.size(), ny = py.source.size();
  check_memory(static_cast<double>(nx) * static_cast<double>(ny) * sizeof(double) * 2, limit,
               o.input + " (" + std::to_string(nx) + " x " + std::to_string(ny) + " pixels)");

  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  const double scale = band->GetScale(), offset = band->GetOffset();
  std::vector<double> src(nx * ny, NAN);
  auto [jlo, jhi] = std::minmax_element(py.source.begin(), py.source.end());
  const int j0 = static_cast<int>(*jlo), nj = static_cast<int>(*jhi - *jlo + 1);
  std::vector<std::ptrdiff_t> out_row(static_cast<std::size_t>(nj), -1);
  for (std::size_t j = 0; j < ny; ++j) out_row[py.source[j] - *jlo] = static_cast<std::ptrdiff_t>(j);
  std::vector<double> buf;
  for (std::size_t i = 0; i < nx;) {  // contiguous column runs
    std::size_t len = 1;
    while (i + len < nx && px.source[i + len] == px.source[i] + len) ++len;
    buf.resize(len * static_cast<std::size_t>(nj));
    if (band->RasterIO(GF_Read, static_cast<int>(px.source[i]), j0, static_cast<int>(len), nj, buf.data(),
                       static_cast<int>(len), nj, GDT_Float64, 0, 0) != CE_None)
      throw Error(Exit::input, o.input + ": read failed (" + last_gdal_error() + ")");
    for (int jj = 0; jj < nj; ++jj) {
      std::ptrdiff_t j = out_row[static_cast<std::size_t>(jj)];
      if (j < 0) continue;
      for (std::size_t ii = 0; ii < len; ++ii) {
        double raw = buf[static_cast<std::size_t>(jj) * len + ii];
        double v = (has_nodata && raw == nodata) || !std::isfinite(raw) ? NAN : raw * scale + offset;
        src[static_cast<std::size_t>(j) * nx + i + ii] = v;
      }
    }
    i += len;
  }

  // Reduce by exact area averaging of valid pixels when the crop exceeds --max-size.
  std::size_t ox = nx, oy = ny;
  const std::size_t longer = std::max(nx, ny);
  if (longer > static_cast<std::size_t>(o.max_size)) {
    const double f = static_cast<double>(longer) / o.max_size;
    ox = std::clamp<std::size_t>(static_cast<std::size_t>(std::floor(static_cast<double>(nx) / f)), 1, nx);
    oy = std::clamp<std::size_t>(static_cast<std::size_t>(std::floor(static_cast<double>(ny) / f)), 1, ny);
  }
  std::vector<double> dem(ox * oy, NAN);
  if (ox == nx && oy == ny) {
    dem = src;
  } else {
    Weights wx = area_weights(nx, ox), wy = area_weights(ny, oy);
    std::vector<double> sum(ox * ny, 0), wsum(ox * ny, 0);  // horizontal pass
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t o2 = 0; o2 < ox; ++o2)
        for (std::size_t s = 0; s < wx.weight[o2].size(); ++s) {
          double v = src[j * nx + wx.first[o2] + s];
          if (std::isnan(v)) continue;
          sum[j * ox + o2] += wx.weight[o2][s] * v;
          wsum[j * ox + o2] += wx.weight[o2][s];
        }
    for (std::size_t o1 = 0; o1 < oy; ++o1)  // vertical pass
      for (std::size_t i = 0; i < ox; ++i) {
        double a = 0, w = 0;
        for (std::size_t s = 0; s < wy.weight[o1].size(); ++s) {
          a += wy.weight[o1][s] * sum[(wy.first[o1] + s) * ox + i];
          w += wy.weight[o1][s] * wsum[(wy.first[o1] + s) * ox + i];
        }
        if (w > 0) dem[o1 * ox + i] = a / w;
      }
  }
  RegularAxis lon_axis = px.axis, lat_axis = py.axis;
  if (ox != nx) {
    lon_axis.step = px.axis.step * static_cast<double>(nx) / static_cast<double>(ox);
    lon_axis.first = px.axis.first - px.axis.step / 2 + lon_axis.step / 2;
    lon_axis.count = ox;
  }
  if (oy != ny) {
    lat_axis.step = py.axis.step * static_cast<double>(ny) / static_cast<double>(oy);
    lat_axis.first = py.axis.first - py.axis.step / 2 + lat_axis.step / 2;
    lat_axis.count = oy;
  }
  double vmin = INFINITY, vmax = -INFINITY;
  std::size_t valid = 0;
  for (double v : dem)
    if (!std::isnan(v)) {
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
      ++valid;
    }
  if (valid == 0) throw Error(Exit::selection, o.input + ": every pixel in region " + o.region.str() + " is nodata");
  std::vector<std::uint8_t> rgba(ox * oy * 4, 0);
  Quantizer q(vmin, vmax);
  for (std::size_t p = 0; p < dem.size(); ++p)
    if (!std::isnan(dem[p])) q.put(dem[p], &rgba[p * 4]);
  std::filesystem::path out(o.out);
  AtomicFile png(out);
  write_png(png, static_cast<int>(ox), static_cast<int>(oy), 4, rgba);
  json d = {
      {"kind", "ocast-dem"},
      {"format_version", kFormatVersion},
      {"tool", tool_json("ocast-dem")},
      {"source", source_json(o.input)},
      {"region", region_json(o.region)},
      {"grid", {{"lon", axis_json(lon_axis)}, {"lat", axis_json(lat_axis)}}},
      {"resampling",
       {{"method", ox == nx && oy == ny ? "none" : "area-average"}, {"crop_width", nx}, {"crop_height", ny}}},
      {"texture",
       {{"path", out.filename().string()},
        {"sha256", sha256_file(png.temp_path().string())},
        {"width", ox},
        {"height", oy},
        {"encoding", "rgb24"},
        {"units", "m"},
        {"min", vmin},
        {"max", vmax}}},
      {"quantization", q.report(dem.size() - valid)},
  };
  d["source"]["width"] = W;
  d["source"]["height"] = H;
  commit_with_descriptor(png, d, "ocast-dem");
  std::cerr << "ocast-dem: wrote " << o.out << " (" << ox << " x " << oy << " from a " << nx << " x " << ny
            << " crop, elevation " << vmin << " .. " << vmax << " m)\n";
  return d;
}

}  // namespace ocast
