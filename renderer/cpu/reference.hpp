// SPDX-License-Identifier: MIT
// The accuracy oracle: an independent CPU ray integrator in double precision, multi-threaded,
// of the same picture as ocast-render draws with --terrain off --globe off (the volume over the
// background). It shares the scene loading, camera and colormap tables with the renderer, not
// its marching: rays are intersected exactly with the spherical shell between the sea surface
// and the deepest layer, tested against the region per sample (no proxy mesh), and integrated
// with sub-steps of 1/16 of the local layer interval and of the horizontal cell along the ray.
#pragma once
#include "colormap.hpp"
#include "geo.hpp"
#include "options.hpp"
#include "ocast/png.hpp"
#include "ocast/scene.hpp"

namespace ocast::render {

struct RayResult {
  double r = 0, g = 0, b = 0, alpha = 0;  // premultiplied colour and opacity of the volume
  long voxels = 0;                       // distinct (cell, layer) voxels the ray samples water in
  long substeps = 0;
};

struct ReferenceStats {
  long covered_pixels = 0;        // rays that sample water
  double nyquist_mean = 0;        // mean over covered rays of 2 x voxels crossed
  double substeps_mean = 0;
  double seconds = 0;
};

// Writes the ocast-reference-stats document (schemas/reference-stats.schema.json) atomically.
void write_reference_stats(const std::string& file, const ReferenceStats& stats, int threads);

class Reference {
 public:
  Reference(const Scene& scene, const RenderOptions& options);
  // One ray from `eye` along unit `dir` (Earth-centred frame, metres of the exaggerated scene).
  RayResult trace(const dvec3& eye, const dvec3& dir) const;
  // The image (row 0 at the top) for a camera, over the renderer's background colour.
  Image render(const Camera& camera, int width, int height, int threads, ReferenceStats& stats) const;

  double nonlinear_L() const { return L_; }
  const Variable& variable() const { return var_; }
  double ds_ref() const { return ds_ref_; }
  const ColourRange& range() const { return range_; }
  // The value the integrator samples at (lon, lat, depth in true metres): trilinear over the
  // valid cells of the two layers around it, the weights renormalized, with the seabed rule;
  // false where it draws nothing.
  bool sample_at(double lon, double lat, double depth, double& value) const {
    long voxel = 0;
    return sample(lon, lat, depth, value, voxel);
  }
  // Sub-steps per local layer interval and per cell, for convergence checks. The default is
  // default_substeps of the transfer function.
  void set_substeps(int n) { substeps_ = n; }
  int substeps() const { return substeps_; }
  // 16 for a transfer function of one opacity, 64 where it has edges. At an edge the opacity
  // is a step in the value, and a midpoint sub-step of 1/16 of a layer misses the thin sheets
  // of water just past it: on the ROMS bench scene's warm pool (320x180, 30 degrees) 16 are
  // 46.4 dB from 256 sub-steps, 64 are 65.5 dB.
  static int default_substeps(const std::vector<Interval>& opacity);

 private:
  bool sample(double lon, double lat, double depth, double& value, long& voxel) const;
  void layer_sums(double x, double y, int k, double& sum, double& weight) const;
  double seabed(double lon, double lat) const;
  // The ray's parameter intervals inside the shell between the sea surface and the deepest layer.
  int shell_segments(const dvec3& eye, const dvec3& dir, double segments[2][2]) const;
  // Composites the sample of value v over a segment of length h into out.
  void composite(double value, double h, RayResult& out, double& transmittance) const;

  const Scene& scene_;
  const Variable& var_;
  RenderOptions options_;
  Colormap colors_{};
  double L_ = 1, ds_ref_ = 1;
  ColourRange range_;  // colour range in effect (options, else the statistics)
  int substeps_ = 16;
};

}  // namespace ocast::render
