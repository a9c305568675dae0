// SPDX-License-Identifier: MIT
// ocast-synth: deterministic inputs shaped like the paper's datasets, all drawn from one
// analytic world so that they agree: land is a set of ellipses (written as polygons),
// elevation and the seabed follow the distance to them, and temperature and salinity
// have a mixed layer, a thermocline near 100-200 m, a meridional gradient, mesoscale
// eddies and river plumes. Data cells exist only where the seabed lies below the layer.
#include <netcdf.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "ocast/synth.hpp"

#include "nc_out.hpp"

#include "ocast/document.hpp"
#include "ocast/earth.hpp"
#include "ocast/error.hpp"

namespace ocast {
namespace {


struct Blob {
  const char* name;
  double lon, lat, a, b, angle_deg, height;
};
// Land masses of the two study areas, very roughly placed.
constexpr std::array<Blob, 15> kLand = {{
    {"Indochina", 103.5, 15.5, 5.0, 8.0, 20, 900},
    {"Malaya-Sumatra", 101.0, 1.5, 2.2, 7.0, -40, 700},
    {"Borneo", 114.0, 1.0, 5.0, 3.6, 30, 1200},
    {"Luzon", 121.3, 16.5, 1.3, 2.8, -10, 800},
    {"Visayas-Mindanao", 124.5, 9.0, 2.2, 2.6, 0, 700},
    {"Taiwan", 121.0, 23.7, 0.7, 1.8, 15, 1500},
    {"South China", 112.0, 28.0, 11.5, 5.2, 0, 600},
    {"Hainan", 109.7, 19.2, 1.2, 0.9, 0, 500},
    {"Java", 110.0, -7.6, 6.0, 1.1, -5, 900},
    {"Sulawesi", 121.0, -1.5, 1.4, 3.0, 0, 900},
    {"North China", 115.5, 35.5, 4.5, 7.0, 0, 400},
    {"Shandong", 121.0, 36.8, 1.8, 0.7, 20, 300},
    {"Liaoning", 122.5, 41.8, 3.5, 1.3, 0, 400},
    {"Korea", 127.4, 37.0, 1.6, 3.2, 15, 700},
    {"Kyushu", 130.8, 32.5, 0.9, 1.3, 0, 600},
}};

struct River {
  double lon, lat, strength;
};
constexpr std::array<River, 6> kRivers = {{
    {106.6, 9.6, 1.6},   // Mekong
    {113.6, 22.1, 1.8},  // Pearl
    {106.9, 20.2, 1.5},  // Red
    {121.9, 31.3, 3.0},  // Yangtze
    {119.2, 37.8, 1.5},  // Yellow
    {121.8, 40.8, 1.2},  // Liao
}};

struct Eddy {
  double lon, lat, radius, amplitude;
};

// Deterministic uniform numbers in [0, 1): splitmix64, identical on every platform.
struct Rng {
  std::uint64_t s;
  double next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1.0p-53;
  }
  double range(double a, double b) { return a + (b - a) * next(); }
};

double smoothstep(double e0, double e1, double x) {
  double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Normalized radius of (lon, lat) in a blob's ellipse (1 on the coast).
double blob_radius(const Blob& b, double lon, double lat) {
  double c = std::cos(b.angle_deg * kPi / 180), s = std::sin(b.angle_deg * kPi / 180);
  double dx = lon - b.lon, dy = lat - b.lat;
  double u = (c * dx + s * dy) / b.a, v = (-s * dx + c * dy) / b.b;
  return std::sqrt(u * u + v * v);
}

class World {
 public:
  explicit World(std::uint64_t seed) {
    Rng rng{seed};
    for (int i = 0; i < 40; ++i) {  // eddies over both study areas
      bool north = i % 4 == 0;
      eddies_.push_back({rng.range(north ? 118.5 : 100.0, north ? 126.0 : 129.0),
                         rng.range(north ? 32.5 : -7.0, north ? 40.0 : 27.0), rng.range(0.5, 1.5),
                         rng.range(-2.0, 2.0)});
    }
    for (int i = 0; i < 6; ++i) mounts_.push_back({rng.range(110, 122), rng.range(6, 20), rng.range(0.3, 0.8), rng.range(800, 2500)});
  }

  // Elevation in metres (negative below sea level).
  double elevation(double lon, double lat) const {
    double rmin = 1e9, dist = 1e9, height = 0;
    for (const Blob& b : kLand) {
      double r = blob_radius(b, lon, lat);
      if (r < rmin) {
        rmin = r;
        height = b.height;
      }
      dist = std::min(dist, (r - 1) * std::min(b.a, b.b));
    }
    if (rmin < 1) return 20 + height * std::sqrt(1 - rmin);
    double depth = 10 + 80 * std::tanh(dist / 1.0);
    double basin = 4200 * smoothstep(1.0, 3.5, dist) * smoothstep(30, 24, lat);
    for (const Eddy& m : mounts_) {
      double g = std::exp(-((lon - m.lon) * (lon - m.lon) + (lat - m.lat) * (lat - m.lat)) / (m.radius * m.radius));
      basin -= m.amplitude * g * smoothstep(0, 1500, basin);
    }
    return -(depth + std::max(0.0, basin));
  }

  // Per-column quantities, computed once per water column.
  struct Column {
    double sst, thermocline, eddy, fresh;
  };
  Column column(double lon, double lat) const {
    Column c{};
    double l = std::max(0.0, lat - 5.0);
    c.sst = 29.5 - 0.011 * l * l;
    double e = 0;
    for (const Eddy& d : eddies_) {
      double r2 = ((lon - d.lon) * (lon - d.lon) + (lat - d.lat) * (lat - d.lat)) / (d.radius * d.radius);
      if (r2 < 16) e += d.amplitude * std::exp(-r2);
    }
    c.eddy = e;
    c.thermocline = 100 + 25 * e;
    double fresh = 0;
    for (const River& r : kRivers) {
      double r2 = ((lon - r.lon) * (lon - r.lon) + (lat - r.lat) * (lat - r.lat)) / (3.8 * 3.8);
      if (r2 < 16) fresh += r.strength * std::exp(-r2);
    }
    c.fresh = fresh;
    return c;
  }
  static double temperature(const Column& c, double z) {
    double deep = 2.0 + 8.0 * std::exp(-z / 600.0);
    double upper = c.sst + 0.8 * c.eddy * std::exp(-z / 150.0);
    return deep + (upper - deep) * 0.5 * (1 - std::tanh((z - c.thermocline) / 55.0));
  }
  static double salinity(const Column& c, double z) {
    return 34.45 + 0.15 * std::tanh((z - 120.0) / 80.0) - c.fresh * std::exp(-z / 40.0) + 0.05 * c.eddy * std::exp(-z / 100.0);
  }

 private:
  std::vector<Eddy> eddies_, mounts_;
};

std::vector<double> linspace(double a, double b, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = n > 1 ? a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1) : a;
  return v;
}

const std::vector<double> kHycomLevels = {0,   2,   4,   6,   8,   10,  12,  15,   20,   25,   30,   35,   40,  45,
                                          50,  60,  70,  80,  90,  100, 125, 150,  200,  250,  300,  350,  400, 500,
                                          600, 700, 800, 900, 1000, 1250, 1500, 2000, 2500, 3000, 4000, 5000};
const std::vector<double> kRomsLevels = {0, 5, 10, 15, 20, 30, 40, 50, 75, 100, 120};

// Writes an ocean file: HYCOM-like (packed shorts, depth down) or ROMS-like (floats,
// negative heights, descending latitude).
void write_ocean(const SynthOptions& o, bool hycom) {
  World w(o.seed);
  const bool sized = hycom && o.size_given;
  const auto lons = hycom ? linspace(98.8, 130.0, sized ? o.nx : 391) : linspace(117.6, 127.1, 287);
  const auto lats = hycom ? linspace(-9.0, 27.96, sized ? o.ny : 463) : linspace(41.0, 31.9, 274);
  const std::vector<double> levels =
      !hycom ? kRomsLevels : std::vector<double>(kHycomLevels.begin(), kHycomLevels.begin() + (sized ? o.nz : kHycomLevels.size()));
  const std::size_t nx = lons.size(), ny = lats.size(), nz = levels.size();
  AtomicFile af(o.out);
  NcOut nc(af.temp_path().string(), o.out);
  int dt, dz, dy, dx;
  nc.check(nc_def_dim(nc.id(), hycom ? "time" : "ocean_time", 1, &dt));
  nc.check(nc_def_dim(nc.id(), hycom ? "depth" : "z_level", nz, &dz));
  nc.check(nc_def_dim(nc.id(), "lat", ny, &dy));
  nc.check(nc_def_dim(nc.id(), "lon", nx, &dx));
  int vt = nc.coord(hycom ? "time" : "ocean_time", dt, hycom ? "hours since 2000-01-01 00:00:00" : "seconds since 2020-01-01 00:00:00", "T", "time");
  int vz = nc.coord(hycom ? "depth" : "z_level", dz, "m", "Z", hycom ? "depth" : "height");
  nc.text(vz, "positive", hycom ? "down" : "up");
  const nc_type axis_type = o.float_axes ? NC_FLOAT : NC_DOUBLE;
  int vy = nc.coord("lat", dy, "degrees_north", "Y", "latitude", axis_type);
  int vx = nc.coord("lon", dx, "degrees_east", "X", "longitude", axis_type);
  int dims[4] = {dt, dz, dy, dx};
  int vT, vS;
  const char* tname = hycom ? "water_temp" : "temp";
  const char* sname = hycom ? "salinity" : "salt";
  nc.check(nc_def_var(nc.id(), tname, hycom ? NC_SHORT : NC_FLOAT, 4, dims, &vT));
  nc.check(nc_def_var(nc.id(), sname, hycom ? NC_SHORT : NC_FLOAT, 4, dims, &vS));
  for (int v : {vT, vS}) {
    if (hycom) {
      short fill = -30000;
      float scale = 0.001f, offset = 20.0f;
      nc.check(nc_put_att_short(nc.id(), v, "_FillValue", NC_SHORT, 1, &fill));
      nc.check(nc_put_att_short(nc.id(), v, "missing_value", NC_SHORT, 1, &fill));
      nc.check(nc_put_att_float(nc.id(), v, "scale_factor", NC_FLOAT, 1, &scale));
      nc.check(nc_put_att_float(nc.id(), v, "add_offset", NC_FLOAT, 1, &offset));
    } else {
      float fill = 1e37f;
      nc.check(nc_put_att_float(nc.id(), v, "_FillValue", NC_FLOAT, 1, &fill));
    }
  }
  nc.text(vT, "units", "degC");
  nc.text(vT, "long_name", hycom ? "Water Temperature" : "potential temperature");
  nc.text(vT, "standard_name", "sea_water_temperature");
  nc.text(vS, "units", "psu");
  nc.text(vS, "long_name", hycom ? "Salinity" : "salinity");
  nc.text(vS, "standard_name", "sea_water_salinity");
  nc.text(NC_GLOBAL, "Conventions", "CF-1.6");
  nc.text(NC_GLOBAL, "title", std::string("OceanCast synthetic ") + (hycom ? "HYCOM" : "ROMS") + "-like field (ocast-synth, seed " + std::to_string(o.seed) + ")");
  nc.check(nc_enddef(nc.id()));
  double t0 = 0;
  nc.check(nc_put_var_double(nc.id(), vt, &t0));
  std::vector<double> zv = levels;
  if (!hycom)
    for (double& z : zv) z = -z;
  nc.check(nc_put_var_double(nc.id(), vz, zv.data()));
  nc.check(nc_put_var_double(nc.id(), vy, lats.data()));
  nc.check(nc_put_var_double(nc.id(), vx, lons.data()));

  std::vector<double> seabed(nx * ny);
  std::vector<World::Column> cols(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) {
      seabed[j * nx + i] = -w.elevation(lons[i], lats[j]);
      cols[j * nx + i] = w.column(lons[i], lats[j]);
    }
  std::vector<short> ts(nx * ny), ss(nx * ny);
  std::vector<float> tf(nx * ny), sf(nx * ny);
  for (std::size_t k = 0; k < nz; ++k) {
    const double z = levels[k];
    for (std::size_t p = 0; p < nx * ny; ++p) {
      bool wet = seabed[p] > z;
      double T = World::temperature(cols[p], z), S = World::salinity(cols[p], z);
      if (hycom) {
        ts[p] = wet ? static_cast<short>(std::lround((T - 20.0) / 0.001)) : short{-30000};
        ss[p] = wet ? static_cast<short>(std::lround((S - 20.0) / 0.001)) : short{-30000};
      } else {
        tf[p] = wet ? static_cast<float>(T) : 1e37f;
        sf[p] = wet ? static_cast<float>(S) : 1e37f;
      }
    }
    size_t start[4] = {0, k, 0, 0}, count[4] = {1, 1, ny, nx};
    if (hycom) {
      nc.check(nc_put_vara_short(nc.id(), vT, start, count, ts.data()));
      nc.check(nc_put_vara_short(nc.id(), vS, start, count, ss.data()));
    } else {
      nc.check(nc_put_vara_float(nc.id(), vT, start, count, tf.data()));
      nc.check(nc_put_vara_float(nc.id(), vS, start, count, sf.data()));
    }
  }
  nc.close();
  af.commit();
}

// Renderer test field: 64 x 64 cells of 0.1 degrees (110-116.3E, 10-16.3N), HYCOM's levels
// down to 300 m, all sea. "uniform" is 10 everywhere; "front" is 0 except one column of cells
// (lon 113.2E, every depth and latitude) at 1: a feature one cell (about 11 km) wide.
void write_probe(const SynthOptions& o) {
  std::vector<double> lons(64), lats(64), levels;
  for (int i = 0; i < 64; ++i) {
    lons[i] = 110.0 + 0.1 * i;
    lats[i] = 10.0 + 0.1 * i;
  }
  for (double z : kHycomLevels)
    if (z <= 300) levels.push_back(z);
  const std::size_t nx = 64, ny = 64, nz = levels.size();
  AtomicFile af(o.out);
  NcOut nc(af.temp_path().string(), o.out);
  int dz, dy, dx;
  nc.check(nc_def_dim(nc.id(), "depth", nz, &dz));
  nc.check(nc_def_dim(nc.id(), "lat", ny, &dy));
  nc.check(nc_def_dim(nc.id(), "lon", nx, &dx));
  int vz = nc.coord("depth", dz, "m", "Z", "depth");
  nc.text(vz, "positive", "down");
  int vy = nc.coord("lat", dy, "degrees_north", "Y", "latitude");
  int vx = nc.coord("lon", dx, "degrees_east", "X", "longitude");
  int dims[3] = {dz, dy, dx};
  int vu, vf;
  nc.check(nc_def_var(nc.id(), "uniform", NC_FLOAT, 3, dims, &vu));
  nc.check(nc_def_var(nc.id(), "front", NC_FLOAT, 3, dims, &vf));
  nc.text(vu, "units", "1");
  nc.text(vu, "long_name", "Uniform field");
  nc.text(vf, "units", "1");
  nc.text(vf, "long_name", "Thin front");
  nc.text(NC_GLOBAL, "Conventions", "CF-1.6");
  nc.text(NC_GLOBAL, "title", "OceanCast renderer probe field (ocast-synth --kind probe)");
  nc.check(nc_enddef(nc.id()));
  nc.check(nc_put_var_double(nc.id(), vz, levels.data()));
  nc.check(nc_put_var_double(nc.id(), vy, lats.data()));
  nc.check(nc_put_var_double(nc.id(), vx, lons.data()));
  std::vector<float> u(nx * ny * nz, 10.0f), f(nx * ny * nz, 0.0f);
  for (std::size_t k = 0; k < nz; ++k)
    for (std::size_t j = 0; j < ny; ++j) f[(k * ny + j) * nx + 32] = 1.0f;
  nc.check(nc_put_var_float(nc.id(), vu, u.data()));
  nc.check(nc_put_var_float(nc.id(), vf, f.data()));
  nc.close();
  af.commit();
}

const Region kHycomRegion{98.8, -9.0, 130.0, 28.0};

void write_gebco(const SynthOptions& o) {
  World w(o.seed);
  const Region r = o.region.value_or(kHycomRegion);
  const double res = 1.0 / 60.0;  // one arc-minute cells, edges on the region
  const auto nx = static_cast<std::size_t>(std::llround(r.width() / res));
  const auto ny = static_cast<std::size_t>(std::llround((r.north - r.south) / res));
  if (nx == 0 || ny == 0) throw Error(Exit::usage, "--region " + r.str() + " is smaller than one arc-minute");
  std::vector<double> lons(nx), lats(ny);
  for (std::size_t i = 0; i < nx; ++i) lons[i] = r.west + (static_cast<double>(i) + 0.5) * res;
  for (std::size_t j = 0; j < ny; ++j) lats[j] = r.south + (static_cast<double>(j) + 0.5) * res;
  AtomicFile af(o.out);
  NcOut nc(af.temp_path().string(), o.out);
  int dy, dx;
  nc.check(nc_def_dim(nc.id(), "lat", ny, &dy));
  nc.check(nc_def_dim(nc.id(), "lon", nx, &dx));
  int vy = nc.coord("lat", dy, "degrees_north", "Y", "latitude");
  int vx = nc.coord("lon", dx, "degrees_east", "X", "longitude");
  int dims[2] = {dy, dx}, ve;
  nc.check(nc_def_var(nc.id(), "elevation", NC_SHORT, 2, dims, &ve));
  nc.text(ve, "units", "m");
  nc.text(ve, "long_name", "Elevation relative to sea level");
  nc.text(ve, "standard_name", "height_above_mean_sea_level");
  nc.text(NC_GLOBAL, "Conventions", "CF-1.6");
  nc.text(NC_GLOBAL, "title", "OceanCast synthetic GEBCO-like relief (ocast-synth, seed " + std::to_string(o.seed) + ")");
  nc.check(nc_enddef(nc.id()));
  nc.check(nc_put_var_double(nc.id(), vy, lats.data()));
  nc.check(nc_put_var_double(nc.id(), vx, lons.data()));
  std::vector<short> row(nx);
  for (std::size_t j = 0; j < ny; ++j) {
    for (std::size_t i = 0; i < nx; ++i) row[i] = static_cast<short>(std::lround(w.elevation(lons[i], lats[j])));
    size_t start[2] = {j, 0}, count[2] = {1, nx};
    nc.check(nc_put_vara_short(nc.id(), ve, start, count, row.data()));
  }
  nc.close();
  af.commit();
}

void write_land(const SynthOptions& o) {
  std::ostringstream s;
  s << "{\n\"type\": \"FeatureCollection\",\n\"name\": \"ocast-synth land\",\n\"features\": [\n";
  char buf[64];
  for (std::size_t n = 0; n < kLand.size(); ++n) {
    const Blob& b = kLand[n];
    s << "{\"type\": \"Feature\", \"properties\": {\"name\": \"" << b.name
      << "\"}, \"geometry\": {\"type\": \"Polygon\", \"coordinates\": [[";
    const int N = 256;
    double c = std::cos(b.angle_deg * kPi / 180), si = std::sin(b.angle_deg * kPi / 180);
    for (int k = 0; k <= N; ++k) {  // counter-clockwise, closed
      double t = 2 * kPi * (k % N) / N;
      double u = b.a * std::cos(t), v = b.b * std::sin(t);
      std::snprintf(buf, sizeof buf, "[%.6f, %.6f]", b.lon + c * u - si * v, b.lat + si * u + c * v);
      s << (k ? ", " : "") << buf;
    }
    s << "]]}}" << (n + 1 < kLand.size() ? "," : "") << "\n";
  }
  s << "]\n}\n";
  AtomicFile af(o.out);
  af.write(s.str());
  af.commit();
}

}  // namespace

void run_synth(const SynthOptions& o) {
  if (o.kind == "hycom") write_ocean(o, true);
  else if (o.kind == "roms") write_ocean(o, false);
  else if (o.kind == "gebco") write_gebco(o);
  else if (o.kind == "land") write_land(o);
  else if (o.kind == "probe") write_probe(o);
  else if (o.kind == "roms-native") write_roms_native(o);
  else throw Error(Exit::usage, "--kind '" + o.kind + "': expected hycom, roms, roms-native, gebco, land or probe");
  std::cerr << "ocast-synth: wrote " << o.out << " (" << o.kind << ", seed " << o.seed << ")\n";
}

}  // namespace ocast
