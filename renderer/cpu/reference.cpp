// SPDX-License-Identifier: MIT
#include "reference.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "legend.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/document.hpp"

namespace ocast::render {

void write_reference_stats(const std::string& file, const ReferenceStats& st, int threads) {
  json doc = document_head("ocast-reference-stats", "ocast-reference");
  doc.update({{"seconds", st.seconds},
              {"threads", threads},
              {"covered_pixels", st.covered_pixels},
              {"nyquist_samples_per_ray", st.nyquist_mean},
              {"substeps_per_ray", st.substeps_mean}});
  validate_document(doc, file, "ocast-reference-stats");
  write_text_atomic(file, dump_json(doc));
}

Reference::Reference(const Scene& scene, const RenderOptions& options)
    : scene_(scene), var_(scene.variables[find_variable(scene, options.var)]), options_(options) {
  colors_ = variable_colormap(var_, options);
  L_ = nonlinear_factor(var_, options);
  range_ = colour_range(var_, options);
  ds_ref_ = opacity_reference_length(options.exaggeration, scene.depth_max());
  options_.opacity = effective_opacity(options);
  substeps_ = default_substeps(options_.opacity);
}

int Reference::default_substeps(const std::vector<Interval>& opacity) {
  const auto [least, most] = opacity_bounds(opacity.empty() ? default_transfer_function() : opacity, 0.0, 1.0);
  return least == most ? 16 : 64;
}

// Layer k's bilinear weights over the cells around fractional cell coordinates (x, y): the sum
// of weight x value and of the weights, over the valid cells only with the seabed rule (plain
// weights otherwise, which sum to 1).
void Reference::layer_sums(double x, double y, int k, double& sum, double& weight) const {
  const int nx = scene_.lon.size(), ny = scene_.lat.size();
  const int i0 = static_cast<int>(std::floor(x)), j0 = static_cast<int>(std::floor(y));
  const double fx = x - i0, fy = y - j0;
  sum = 0;
  weight = 0;
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const int i = std::clamp(i0 + di, 0, nx - 1), j = std::clamp(j0 + dj, 0, ny - 1);
      const std::size_t at = (static_cast<std::size_t>(k) * ny + j) * nx + i;
      if (options_.interp == Interp::seabed && !var_.valid[at]) continue;
      const double w = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy);
      sum += w * var_.values[at];
      weight += w;
    }
}

double Reference::seabed(double lon, double lat) const {
  if (!scene_.dem) return 1e30;
  const Dem& d = *scene_.dem;
  const double u = d.lon.index(lon), v = d.lat.index(lat);
  const int i0 = static_cast<int>(std::floor(u)), j0 = static_cast<int>(std::floor(v));
  const double fu = u - i0, fv = v - j0;
  auto at = [&](int i, int j) {
    i = std::clamp(i, 0, d.lon.size() - 1);
    j = std::clamp(j, 0, d.lat.size() - 1);
    return static_cast<double>(d.at(static_cast<std::size_t>(j), static_cast<std::size_t>(i)));
  };
  const double e = (1 - fv) * ((1 - fu) * at(i0, j0) + fu * at(i0 + 1, j0)) + fv * ((1 - fu) * at(i0, j0 + 1) + fu * at(i0 + 1, j0 + 1));
  return -e;
}

bool Reference::sample(double lon, double lat, double depth, double& value, long& voxel) const {
  const double x = scene_.lon.index(lon), y = scene_.lat.index(lat);
  const int nx = scene_.lon.size(), ny = scene_.lat.size(), nz = static_cast<int>(scene_.depths_m.size());
  if (x < -0.5 || y < -0.5 || x > nx - 0.5 || y > ny - 0.5) return false;
  if (depth < 0 || depth > scene_.depths_m.back()) return false;
  const double cx = std::clamp(x, 0.0, nx - 1.0), cy = std::clamp(y, 0.0, ny - 1.0);
  const auto& z = scene_.depths_m;
  int k = static_cast<int>(std::upper_bound(z.begin(), z.end(), depth) - z.begin()) - 1;
  k = std::clamp(k, 0, nz - 1);
  const double w = k + 1 < nz ? std::clamp((depth - z[k]) / (z[k + 1] - z[k]), 0.0, 1.0) : 0.0;
  double su = 0, wu = 0, sl = 0, wl = 0;
  layer_sums(cx, cy, k, su, wu);
  if (w > 0) layer_sums(cx, cy, k + 1, sl, wl);
  // Trilinear over the eight cells around the sample; with the seabed rule over the valid ones
  // only, the weights renormalized (ocast-render's one fetch of the premultiplied texture: r / g).
  // Where one layer has no valid cell the other's value stands alone.
  const double sum = (1 - w) * su + w * sl, weight = (1 - w) * wu + w * wl;
  if (options_.interp == Interp::seabed) {
    if (depth >= seabed(lon, lat)) return false;
    if (weight <= 1e-9) return false;
    value = sum / weight;
  } else {
    value = sum;
  }
  voxel = (static_cast<long>(k) * ny + std::lround(cy)) * nx + std::lround(cx);
  return true;
}

int Reference::shell_segments(const dvec3& eye, const dvec3& dir, double segments[2][2]) const {
  const double R = scene_.earth_radius_m, Rb = R - options_.exaggeration * scene_.depth_max();
  // The shell between the sea surface and the deepest layer: [t0, t1] minus (u0, u1).
  const double b = dot(eye, dir), len = length(eye);
  const double disc = b * b - (len - R) * (len + R);
  if (disc <= 0) return 0;
  double t0 = -b - std::sqrt(disc), t1 = -b + std::sqrt(disc);
  t0 = std::max(t0, 0.0);
  if (t1 <= t0) return 0;
  segments[0][0] = t0;
  segments[0][1] = t1;
  int nseg = 1;
  const double disc_in = b * b - (len - Rb) * (len + Rb);
  if (disc_in > 0) {
    const double u0 = -b - std::sqrt(disc_in), u1 = -b + std::sqrt(disc_in);
    if (u0 > t0 && u0 < t1) {
      segments[0][1] = u0;
      if (u1 < t1) {
        segments[1][0] = u1;
        segments[1][1] = t1;
        nseg = 2;
      }
    }
  }
  return nseg;
}

void Reference::composite(double value, double h, RayResult& out, double& transmittance) const {
  const double v = std::clamp((value - range_.min) / (range_.max - range_.min), 0.0, 1.0);
  const double alpha = opacity_at(options_.opacity, v);
  if (alpha <= 0) return;
  const double a = options_.opacity_correction ? 1 - std::pow(1 - std::min(alpha, 0.9999), h / ds_ref_) : alpha;
  const double c = std::clamp(nonlinear_map(v, L_), 0.0, 1.0) * 255.0;
  const int c0 = std::min(static_cast<int>(c), 255), c1 = std::min(c0 + 1, 255);
  const double f = c - c0;
  double rgb[3];
  for (int ch = 0; ch < 3; ++ch) rgb[ch] = ((1 - f) * colors_[c0][ch] + f * colors_[c1][ch]) / 255.0;
  out.r += transmittance * a * rgb[0];
  out.g += transmittance * a * rgb[1];
  out.b += transmittance * a * rgb[2];
  transmittance *= 1 - a;
}

RayResult Reference::trace(const dvec3& eye, const dvec3& dir) const {
  RayResult out;
  const double R = scene_.earth_radius_m, K = options_.exaggeration;
  const double west = scene_.longitude_seam();
  double segments[2][2] = {{0, 0}, {0, 0}};
  const int nseg = shell_segments(eye, dir, segments);
  const auto& z = scene_.depths_m;
  const double dlon = radians(std::fabs(scene_.lon.step)), dlat = radians(std::fabs(scene_.lat.step));
  double transmittance = 1;
  long last_voxel = -1;
  // Height of the water above the seabed (m) at ray parameter t: where a sub-step crosses the
  // seabed only its water part counts, the crossing found linearly between the sub-step's ends
  // (the midpoint alone counted a whole sub-step or none, and in a shallow sea, where every ray
  // ends on the seabed, 16 sub-steps stayed 60 dB from 64 on Yellow/Bohai).
  const bool cut = options_.interp == Interp::seabed && scene_.dem.has_value();
  auto above_seabed = [&](double t) {
    const dvec3 p = eye + dir * t;
    const double r = length(p);
    const auto [lon, lat] = lon_lat(p, r, west);
    return seabed(lon, lat) - (R - r) / K;
  };
  for (int s = 0; s < nseg && transmittance > 1e-5; ++s) {
    double t = segments[s][0];
    const double end = segments[s][1];
    double f0 = cut ? above_seabed(t) : 1.0;
    while (t < end && transmittance > 1e-5) {
      const dvec3 p = eye + dir * t;
      const double r = length(p);
      const double depth = std::max((R - r) / K, 0.0);
      // Sub-step: 1/substeps (16) of the local layer interval vertically and of the cell horizontally.
      int k = static_cast<int>(std::upper_bound(z.begin(), z.end(), depth) - z.begin()) - 1;
      k = std::clamp(k, 0, static_cast<int>(z.size()) - 1);
      const double interval = z.size() > 1 ? (k + 1 < static_cast<int>(z.size()) ? z[k + 1] - z[k] : z[k] - z[k - 1]) : z[0] + 1;
      const double cos_a = std::fabs(dot(dir, p) / r), sin_a = std::sqrt(std::max(1 - cos_a * cos_a, 0.0));
      const double lat_p = std::asin(std::clamp(p.z / r, -1.0, 1.0));
      const double cell = r * std::min(dlon * std::cos(lat_p), dlat);
      const double n = substeps_;
      double h = std::min(K * interval / (n * std::max(cos_a, 1e-9)), cell / (n * std::max(sin_a, 1e-9)));
      h = std::min(std::max(h, 1e-3), end - t);
      // The water part [a, b] of the sub-step: all of it, or up to or from the seabed.
      double a = t, b = t + h;
      const double f1 = cut ? above_seabed(t + h) : 1.0;
      if (cut && (f0 > 0) != (f1 > 0)) {
        const double x = t + h * f0 / (f0 - f1);
        if (f0 > 0) b = x;
        else a = x;
      }
      ++out.substeps;
      if (b > a && (!cut || f0 > 0 || f1 > 0)) {
        const dvec3 m = eye + dir * (0.5 * (a + b));  // midpoint rule
        const double rm = length(m);
        const double dm = (R - rm) / K;
        const auto [lon, lat] = lon_lat(m, rm, west);
        double value = 0;
        long voxel = -1;
        if (sample(lon, lat, std::max(dm, 0.0), value, voxel)) {
          if (voxel != last_voxel) {
            ++out.voxels;
            last_voxel = voxel;
          }
          composite(value, b - a, out, transmittance);
        }
      }
      t += h;
      f0 = f1;
    }
  }
  out.alpha = 1 - transmittance;
  return out;
}

Image Reference::render(const Camera& camera, int width, int height, int threads, ReferenceStats& stats) const {
  const auto start = std::chrono::steady_clock::now();
  const CameraFrame frame = camera_frame(camera, scene_.earth_radius_m, width, height);
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.assign(static_cast<std::size_t>(width) * height * 4, 255);
  std::vector<long> voxels(static_cast<std::size_t>(width) * height, 0), substeps(voxels.size(), 0);
  auto rows = [&](int first) {
    for (int y = first; y < height; y += threads)
      for (int x = 0; x < width; ++x) {
        // Row y from the top is GL row height-1-y.
        const dvec3 d = pixel_ray(frame, x + 0.5, (height - 1 - y) + 0.5, width, height);
        const RayResult r = trace(frame.eye, d);
        const std::size_t i = static_cast<std::size_t>(y) * width + x;
        const double bg[3] = {kBackground.x, kBackground.y, kBackground.z}, c[3] = {r.r, r.g, r.b};
        for (int ch = 0; ch < 3; ++ch)
          img.rgba[4 * i + ch] = static_cast<std::uint8_t>(std::lround(std::clamp(c[ch] + (1 - r.alpha) * bg[ch], 0.0, 1.0) * 255));
        voxels[i] = r.voxels;
        substeps[i] = r.substeps;
      }
  };
  threads = std::max(1, threads);
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(rows, t);
  for (auto& t : pool) t.join();
  stats = ReferenceStats{};
  double nyq = 0, sub = 0;
  for (std::size_t i = 0; i < voxels.size(); ++i)
    if (voxels[i] > 0) {
      ++stats.covered_pixels;
      nyq += 2.0 * voxels[i];
      sub += substeps[i];
    }
  if (stats.covered_pixels) {
    stats.nyquist_mean = nyq / stats.covered_pixels;
    stats.substeps_mean = sub / stats.covered_pixels;
  }
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return img;
}

}  // namespace ocast::render
