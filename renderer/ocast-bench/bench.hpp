// SPDX-License-Identifier: MIT
// ocast-bench: the speed-accuracy sweep. Prepares synthetic scenes with the preprocessing
// library, renders each configuration on the GPU (median GL-timer frame time after a warm-up
// frame), compares it with ocast-reference's image of the same view (PSNR, SSIM), relates the
// samples per ray to the Nyquist minimum the reference counts, and writes a CSV, gnuplot
// charts and a summary; and the main scene against VTK's GPU ray caster (peer.hpp).
#pragma once
#include <string>

namespace ocast::render {

struct BenchOptions {
  std::string out, view;  // view: an ocast-view file (see apply_bench_view)
  bool quick = false;
  int width = 320, height = 180, frames = 3, threads = 0;
  int peer_width = 1280, peer_height = 720;  // the VTK comparison's size; 0: skipped
  std::string vtk_peer;                       // vtk_peer.py
  std::string peer_scene;                     // --peer-only: just the comparison, on this manifest
};

void run_bench(const BenchOptions& o);

}  // namespace ocast::render
