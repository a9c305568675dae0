// SPDX-License-Identifier: MIT
// ocast-dem: any GDAL raster of elevation, cropped, area-averaged and encoded as rgb24
// (ocast/dem_texture.hpp).
#include "ocast/dem.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "ocast/cf.hpp"
#include "ocast/native_grid.hpp"
#include "ocast/dem_texture.hpp"
#include "ocast/descriptor.hpp"
#include "ocast/error.hpp"
#include "ocast/png.hpp"
#include "ocast/rgb24.hpp"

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


// The raster's pixels whose centres lie in the region, in output order (row 0 the first
// latitude of the picked axis), physical values with nodata as NaN.
struct Crop {
  AxisPick px, py;
  std::vector<double> values;  // [j * nx + i]
  std::size_t nx() const { return px.source.size(); }
  std::size_t ny() const { return py.source.size(); }
};

// Checks the georeferencing and picks the pixels in the region.
Crop pick_crop(GDALDataset& ds, const DemOptions& o, std::size_t limit) {
  double gt[6];
  if (ds.GetGeoTransform(gt) != CE_None)
    throw Error(Exit::input, o.input + ": raster has no georeferencing (geotransform)");
  if (gt[2] != 0 || gt[4] != 0) throw Error(Exit::input, o.input + ": rotated rasters are not supported");
  if (const OGRSpatialReference* srs = ds.GetSpatialRef(); srs && srs->IsProjected())
    throw Error(Exit::input, o.input + ": raster is in a projected CRS; reproject to geographic lon/lat (gdalwarp -t_srs EPSG:4326)");
  const int W = ds.GetRasterXSize(), H = ds.GetRasterYSize();
  // A raster that goes round the globe is periodic in whole columns: its step is 360 / P, P the
  // columns in 360 degrees, and a cyclic column repeating the first (Ferret's ETOPO20 has 1081
  // columns of 0.3333333 degrees from 20 to 380) is dropped. Otherwise the columns wrapped by
  // 360 degrees sit 3.6e-5 degrees off the others and the crop is not a regular grid.
  double xstep = gt[1];
  int columns = W;
  if (const double P = std::round(360.0 / std::fabs(gt[1]));
      P >= 1 && P <= W && std::fabs(P * std::fabs(gt[1]) - 360.0) < 0.1 * std::fabs(gt[1])) {
    columns = static_cast<int>(P);
    xstep = std::copysign(360.0 / P, gt[1]);
  }
  std::vector<double> lons(static_cast<std::size_t>(columns)), lats(static_cast<std::size_t>(H));
  for (int i = 0; i < columns; ++i) lons[static_cast<std::size_t>(i)] = gt[0] + (i + 0.5) * xstep;
  for (int j = 0; j < H; ++j) lats[static_cast<std::size_t>(j)] = gt[3] + (j + 0.5) * gt[5];
  // Every pixel that touches the region (centre less than half a pixel outside), plus the
  // neighbour bilinear filtering at the region's edge needs: centres less than 1.5 pixels outside.
  const double mx = 1.5 * std::fabs(gt[1]) * (1 - 1e-9), my = 1.5 * std::fabs(gt[5]) * (1 - 1e-9);
  Region crop = o.region;
  if (crop.width() + 2 * mx < 360) {
    crop.west -= mx;
    crop.east += mx;
  } else {
    crop.east = crop.west + 360;
  }
  crop.south = std::max(-90.0, crop.south - my);
  crop.north = std::min(90.0, crop.north + my);
  Crop c;
  try {
    c.px = pick_longitudes(lons, crop, o.input + ": raster columns");
    c.py = pick_latitudes(lats, crop, o.input + ": raster rows");
  } catch (const Error& e) {
    if (e.code() != Exit::selection) throw;
    throw Error(Exit::selection, o.input + ": region " + o.region.str() + " touches no pixel of the raster (pixel centres " +
                                     num(lons.front()) + ".." + num(lons.back()) + " E, " + num(lats.front()) + ".." +
                                     num(lats.back()) + " N)");
  }
  check_memory(static_cast<double>(c.nx()) * static_cast<double>(c.ny()) * sizeof(double) * 2, limit,
               o.input + " (" + std::to_string(c.nx()) + " x " + std::to_string(c.ny()) + " pixels)");
  return c;
}

// Reads the crop's pixels in runs of contiguous columns.
void read_crop(GDALRasterBand& band, Crop& c, const std::string& input) {
  const std::size_t nx = c.nx(), ny = c.ny();
  int has_nodata = 0;
  const double nodata = band.GetNoDataValue(&has_nodata);
  const double scale = band.GetScale(), offset = band.GetOffset();
  c.values.assign(nx * ny, NAN);
  auto [jlo, jhi] = std::minmax_element(c.py.source.begin(), c.py.source.end());
  const int j0 = static_cast<int>(*jlo), nj = static_cast<int>(*jhi - *jlo + 1);
  std::vector<std::ptrdiff_t> out_row(static_cast<std::size_t>(nj), -1);
  for (std::size_t j = 0; j < ny; ++j) out_row[c.py.source[j] - *jlo] = static_cast<std::ptrdiff_t>(j);
  std::vector<double> buf;
  for (std::size_t i = 0; i < nx;) {
    std::size_t len = 1;
    while (i + len < nx && c.px.source[i + len] == c.px.source[i] + len) ++len;
    buf.resize(len * static_cast<std::size_t>(nj));
    if (band.RasterIO(GF_Read, static_cast<int>(c.px.source[i]), j0, static_cast<int>(len), nj, buf.data(),
                      static_cast<int>(len), nj, GDT_Float64, 0, 0) != CE_None)
      throw Error(Exit::input, input + ": read failed (" + last_gdal_error() + ")");
    for (int jj = 0; jj < nj; ++jj) {
      std::ptrdiff_t j = out_row[static_cast<std::size_t>(jj)];
      if (j < 0) continue;
      for (std::size_t ii = 0; ii < len; ++ii) {
        double raw = buf[static_cast<std::size_t>(jj) * len + ii];
        double v = (has_nodata && raw == nodata) || !std::isfinite(raw) ? NAN : raw * scale + offset;
        c.values[static_cast<std::size_t>(j) * nx + i + ii] = v;
      }
    }
    i += len;
  }
}

// Exact area average of the valid pixels of src (nx x ny) onto ox x oy cells.
std::vector<double> area_average(const std::vector<double>& src, std::size_t nx, std::size_t ny, std::size_t ox, std::size_t oy) {
  std::vector<double> dem(ox * oy, NAN);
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
  return dem;
}

// The axis of m cells spanning the same extent as `a` (cell edges kept).
RegularAxis coarsen(const RegularAxis& a, std::size_t m) {
  if (m == a.count) return a;
  RegularAxis r;
  r.step = a.step * static_cast<double>(a.count) / static_cast<double>(m);
  r.first = a.first - a.step / 2 + r.step / 2;
  r.count = m;
  return r;
}


// A ROMS file's seabed: -h resampled from its curvilinear grid onto a regular one over the
// region (land and outside the grid: nodata). nullopt for anything else, which GDAL reads.
std::optional<Field> roms_seabed(const DemOptions& o) {
  if (!is_netcdf_file(o.input)) return std::nullopt;
  const std::string var = o.variable.empty() ? "h" : o.variable;
  if (!has_curvilinear_coordinates(o.input)) {
    if (o.resolution) throw Error(Exit::usage, o.input + ": --resolution applies to ROMS (curvilinear) files only");
    return std::nullopt;
  }
  if (!netcdf_has_variable(o.input, var))
    throw Error(Exit::variable, o.input + ": a curvilinear (ROMS) file without '" + var +
                                    "' (the seabed depth); give its bathymetry variable with --var, or a bathymetry raster");
  if (!is_curvilinear(o.input, var)) return std::nullopt;
  ReadRequest r;
  r.variable = var;
  r.region = o.region;
  r.resolution = o.resolution;
  r.memory_limit = o.memory_limit;
  Field f = read_field(o.input, r);
  if (f.nz() != 1) throw Error(Exit::variable, o.input + ": '" + var + "' is not a 2-D seabed depth");
  for (double& v : f.values) v = -v;  // depth positive down -> elevation
  return f;
}

}  // namespace

json run_dem(const DemOptions& o) {
  if (o.max_size < 2) throw Error(Exit::usage, "--max-size must be at least 2");
  const std::size_t limit = o.memory_limit ? o.memory_limit : default_memory_limit();
  std::vector<double> src;
  std::size_t nx = 0, ny = 0;
  RegularAxis lon0, lat0;
  json source;
  std::optional<Field> roms = roms_seabed(o);
  if (roms) {
    src = std::move(roms->values);
    nx = roms->nx();
    ny = roms->ny();
    lon0 = roms->lon;
    lat0 = roms->lat;
    source = source_json(o.input);
    source["width"] = roms->resampling->native_nx;
    source["height"] = roms->resampling->native_ny;
  } else {
    Dataset ds = open_raster(o.input, o.variable);
    Crop crop = pick_crop(*ds, o, limit);
    read_crop(*ds->GetRasterBand(1), crop, o.input);
    src = std::move(crop.values);
    nx = crop.nx();
    ny = crop.ny();
    lon0 = crop.px.axis;
    lat0 = crop.py.axis;
    source = source_json(o.input);
    source["width"] = ds->GetRasterXSize();
    source["height"] = ds->GetRasterYSize();
  }

  // Reduce by exact area averaging of valid pixels when the crop exceeds --max-size.
  std::size_t ox = nx, oy = ny;
  const std::size_t longer = std::max(nx, ny);
  if (longer > static_cast<std::size_t>(o.max_size)) {
    const double f = static_cast<double>(longer) / o.max_size;
    ox = std::clamp<std::size_t>(static_cast<std::size_t>(std::floor(static_cast<double>(nx) / f)), 1, nx);
    oy = std::clamp<std::size_t>(static_cast<std::size_t>(std::floor(static_cast<double>(ny) / f)), 1, ny);
  }
  const std::vector<double> dem = ox == nx && oy == ny ? src : area_average(src, nx, ny, ox, oy);
  const RegularAxis lon_axis = coarsen(lon0, ox), lat_axis = coarsen(lat0, oy);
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
  json d = document_head("ocast-dem", "ocast-dem");
  d.update({
      {"source", source},
      {"region", region_json(o.region)},
      {"grid", {{"lon", axis_json(lon_axis)}, {"lat", axis_json(lat_axis)}}},
      {"resampling",
       {{"method", ox == nx && oy == ny ? "none" : "area-average"}, {"crop_width", nx}, {"crop_height", ny}}},
      {"texture", dem_texture_json(out.filename().string(), sha256_file(png.temp_path().string()), ox, oy, vmin, vmax)},
      {"quantization", q.report(dem.size() - valid)},
  });
  if (roms) d["curvilinear"] = resampling_json(*roms->resampling, "m");
  commit_with_descriptor(png, d, "ocast-dem");
  std::cerr << "ocast-dem: wrote " << o.out << " (" << ox << " x " << oy << " from a " << nx << " x " << ny
            << " crop, elevation " << vmin << " .. " << vmax << " m)\n";
  return d;
}

}  // namespace ocast
