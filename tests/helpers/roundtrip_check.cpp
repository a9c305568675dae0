// SPDX-License-Identifier: MIT
// ocast-test-roundtrip DESCRIPTOR SOURCE VAR: decodes an ocast-pack or ocast-dem PNG with its
// descriptor and compares every cell with the source variable read independently of the
// library: the whole variable through netCDF-C, _FillValue/missing_value/scale/offset applied
// by hand, each output cell matched to its source cell by coordinate value. Exits 1 on any
// mismatch beyond the descriptor's reported quantization error.
#include <netcdf.h>

#include <OpenImageIO/imageio.h>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

using json = nlohmann::json;

static void ok(int rc, const char* what) {
  if (rc != NC_NOERR) {
    std::fprintf(stderr, "%s: %s\n", what, nc_strerror(rc));
    std::exit(2);
  }
}

static std::vector<double> coord(int id, const char* dim) {
  int dimid, var;
  size_t n;
  ok(nc_inq_dimid(id, dim, &dimid), dim);
  ok(nc_inq_dimlen(id, dimid, &n), dim);
  ok(nc_inq_varid(id, dim, &var), dim);
  std::vector<double> v(n);
  ok(nc_get_var_double(id, var, v.data()), dim);
  char pos[16] = {0};
  if (nc_get_att_text(id, var, "positive", pos) == NC_NOERR && std::string(pos, 2) == "up")
    for (double& x : v) x = -x;
  return v;
}

static std::size_t find(const std::vector<double>& axis, double x, bool modulo) {
  for (std::size_t i = 0; i < axis.size(); ++i) {
    double d = modulo ? std::remainder(axis[i] - x, 360.0) : axis[i] - x;
    if (std::fabs(d) < 1e-6) return i;
  }
  std::fprintf(stderr, "no source cell at coordinate %.9g\n", x);
  std::exit(1);
}

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: ocast-test-roundtrip DESCRIPTOR SOURCE.nc VAR\n");
    return 2;
  }
  json d = json::parse(std::ifstream(argv[1]));
  std::string png = std::string(argv[1]).substr(0, std::string(argv[1]).rfind('/') + 1) + d["texture"]["path"].get<std::string>();
  if (std::string(argv[1]).find('/') == std::string::npos) png = d["texture"]["path"];
  auto in = OIIO::ImageInput::open(png);
  if (!in) {
    std::fprintf(stderr, "cannot open %s\n", png.c_str());
    return 2;
  }
  const auto& spec = in->spec();
  std::vector<unsigned char> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, -1, OIIO::TypeDesc::UINT8, px.data());
  const double lo = d["texture"]["min"], hi = d["texture"]["max"];
  const bool pack = d["kind"] == "ocast-pack";
  const std::size_t nx = d["grid"]["lon"]["count"], ny = d["grid"]["lat"]["count"];
  const double lon0 = d["grid"]["lon"]["first"], dlon = d["grid"]["lon"]["step"];
  const double lat0 = d["grid"]["lat"]["first"], dlat = d["grid"]["lat"]["step"];
  std::vector<double> depths = pack ? d["grid"]["depths_m"].get<std::vector<double>>() : std::vector<double>{0};
  const std::size_t cols = pack ? d["texture"]["columns"].get<std::size_t>() : 1;

  int id, var, ndims;
  ok(nc_open(argv[2], NC_NOWRITE, &id), argv[2]);
  ok(nc_inq_varid(id, argv[3], &var), argv[3]);
  ok(nc_inq_varndims(id, var, &ndims), argv[3]);
  std::vector<int> dimids(static_cast<std::size_t>(ndims));
  nc_inq_vardimid(id, var, dimids.data());
  std::vector<std::string> names;
  std::vector<std::size_t> sizes;
  std::size_t total = 1;
  for (int dd : dimids) {
    char nm[NC_MAX_NAME + 1];
    size_t len;
    nc_inq_dim(id, dd, nm, &len);
    names.push_back(nm);
    sizes.push_back(len);
    total *= len;
  }
  // Layout assumed by this checker: ([time,] [z,] lat, lon), the order of every test input.
  const std::size_t nd = names.size();
  std::vector<double> lons = coord(id, names[nd - 1].c_str()), lats = coord(id, names[nd - 2].c_str());
  std::vector<double> zs = nd >= 3 ? coord(id, names[nd - 3].c_str()) : std::vector<double>{0};
  std::vector<double> raw(total);
  ok(nc_get_var_double(id, var, raw.data()), "data");  // time index 0
  double fill = NAN, missing = NAN, scale = 1, offset = 0;
  nc_get_att_double(id, var, "_FillValue", &fill);
  nc_get_att_double(id, var, "missing_value", &missing);
  nc_get_att_double(id, var, "scale_factor", &scale);
  nc_get_att_double(id, var, "add_offset", &offset);
  nc_close(id);

  const double reported = d["quantization"]["max_abs_error"];
  const double half_level = (hi - lo) / 16777215.0 / 2;
  double worst = 0;
  std::size_t valid = 0, missing_cells = 0, bad = 0;
  for (std::size_t k = 0; k < depths.size(); ++k) {
    std::size_t zk = find(zs, depths[k], false);
    for (std::size_t j = 0; j < ny; ++j) {
      std::size_t sj = find(lats, lat0 + static_cast<double>(j) * dlat, false);
      for (std::size_t i = 0; i < nx; ++i) {
        std::size_t si = find(lons, lon0 + static_cast<double>(i) * dlon, true);
        double r = raw[(zk * lats.size() + sj) * lons.size() + si];
        bool miss = r == fill || r == missing || !std::isfinite(r);
        double src = r * scale + offset;
        std::size_t px_x = (k % cols) * nx + i, px_y = (k / cols) * ny + j;
        const unsigned char* p = &px[(px_y * spec.width + px_x) * spec.nchannels];
        if (miss) {
          ++missing_cells;
          if (p[3] != 0) ++bad;
          continue;
        }
        ++valid;
        if (p[3] != 255) {
          ++bad;
          continue;
        }
        double dec = lo + ((p[0] << 16) | (p[1] << 8) | p[2]) / 16777215.0 * (hi - lo);
        double e = std::fabs(dec - src);
        worst = std::max(worst, e);
        if (e > reported * (1 + 1e-9) + 1e-12) ++bad;
      }
    }
  }
  std::printf("checked %zu cells: %zu valid, %zu missing; max |decoded - source| %.3g (reported %.3g, half a level %.3g); %zu bad\n",
              valid + missing_cells, valid, missing_cells, worst, reported, half_level, bad);
  if (valid != d["quantization"]["valid_cells"].get<std::size_t>()) {
    std::printf("valid cell count disagrees with the descriptor (%zu)\n", d["quantization"]["valid_cells"].get<std::size_t>());
    return 1;
  }
  if (reported > half_level * (1 + 1e-6) + 1e-12) {
    std::printf("reported error exceeds half a quantization level\n");
    return 1;
  }
  return bad == 0 && std::fabs(worst - reported) <= 1e-9 * (hi - lo) ? 0 : 1;
}
