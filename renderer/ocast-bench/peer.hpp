// SPDX-License-Identifier: MIT
// The frame-time comparison with VTK's GPU ray caster: the same scene drawn by ocast-render's
// renderer (the volume alone, as VTK draws it: minimal proxy, adaptive sf 4, no terrain or
// globe; and with the default terrain and globe besides) and by
// vtkGPUVolumeRayCastMapper (vtk_peer.py, Debian python3-vtk9, run under xvfb-run on the same
// GL driver) in one run, as ms per frame, microseconds per covered pixel and nanoseconds per
// sample; and both at equal accuracy: each swept over its step (ocast-render's sf, VTK's sample
// distance) and measured against its own converged image (sf 64; a sixteenth of VTK's distance)
// by PSNR over the pixels that image covers, so that ocast-render's frame time at the PSNR of
// VTK's own sample distance is read off its sweep; ocast-render's defaults are swept the same
// way, over the pixels the volume covers.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "ocast/document.hpp"
#include "ocast/scene.hpp"

namespace ocast::render {

struct PeerSide {
  std::string gl;
  double frame_ms = 0, samples_per_ray = 0;
  long covered_pixels = 0;
  double us_per_pixel() const { return covered_pixels ? 1e3 * frame_ms / covered_pixels : 0; }
  double ns_per_sample() const { return covered_pixels && samples_per_ray > 0 ? 1e6 * frame_ms / (covered_pixels * samples_per_ray) : 0; }
};

// One point of a sweep: the step (sf, or the multiple of VTK's sample distance), the frame and
// the PSNR (dB) against the converged image over the pixels that image covers.
struct AccuracyPoint {
  double step = 0, frame_ms = 0, samples_per_ray = 0, psnr = 0;
};

// ocast-render's frame at the PSNR VTK reaches at its own sample distance, interpolated
// linearly in PSNR between the sweep's points around it; at_most: even the coarsest sf reaches
// it (its frame is an upper bound); absent where no sf of the sweep reaches it.
struct EqualAccuracy {
  double psnr = 0, frame_ms = 0, sf = 0;
  bool at_most = false;
};

struct PeerResult {
  int width = 0, height = 0, frames = 0;
  PeerSide ours;           // the volume alone (terrain and globe off): the comparison
  PeerSide ours_defaults;  // ocast-render's defaults (terrain and globe drawn too)
  std::optional<PeerSide> vtk;  // absent when python3-vtk9 or xvfb-run is missing
  std::string vtk_note;         // why it is absent, or how the box was set up
  std::vector<AccuracyPoint> ours_sweep, vtk_sweep;  // sf / distance multiple ascending; with vtk only
  // ocast-render's defaults swept as ours_sweep, against their own converged image over the
  // pixels the volume alone's converged image covers; with vtk only.
  std::vector<AccuracyPoint> defaults_sweep;
  std::optional<EqualAccuracy> equal, equal_defaults;
  double vtk_psnr = 0;          // VTK's PSNR at its sample distance (the vtk side)
  // At equal accuracy, per covered pixel: ocast-render's frame at e over VTK's, with side's
  // covered pixels (0 without).
  double pixel_ratio_at(const std::optional<EqualAccuracy>& e, const PeerSide& side) const;
  double equal_pixel_ratio() const { return pixel_ratio_at(equal, ours); }
  double equal_defaults_pixel_ratio() const { return pixel_ratio_at(equal_defaults, ours_defaults); }
};

// Draws `manifest`'s first variable both ways at width x height, `frames` timed frames each
// after a warm-up; work files go to dir. script: vtk_peer.py.
PeerResult measure_peer(const std::string& manifest, const std::string& script, const std::string& dir, int width, int height,
                        int frames);
// The result as markdown (a section of summary.md) and JSON (summary.json's "peer").
std::string peer_markdown(const PeerResult& p);
json peer_json(const PeerResult& p);

}  // namespace ocast::render
