// SPDX-License-Identifier: MIT
// The frame-time comparison with VTK's GPU ray caster: the same scene drawn by ocast-render's
// renderer (the volume alone, as VTK draws it: minimal proxy, adaptive sf 4, no terrain or
// globe; and with the default terrain and globe besides) and by
// vtkGPUVolumeRayCastMapper (vtk_peer.py, Debian python3-vtk9, run under xvfb-run on the same
// GL driver) in one run, as ms per frame, microseconds per covered pixel and nanoseconds per
// sample.
#pragma once
#include <optional>
#include <string>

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

struct PeerResult {
  int width = 0, height = 0, frames = 0;
  PeerSide ours;           // the volume alone (terrain and globe off): the comparison
  PeerSide ours_defaults;  // ocast-render's defaults (terrain and globe drawn too)
  std::optional<PeerSide> vtk;  // absent when python3-vtk9 or xvfb-run is missing
  std::string vtk_note;         // why it is absent, or how the box was set up
};

// Draws `manifest`'s first variable both ways at width x height, `frames` timed frames each
// after a warm-up; work files go to dir. script: vtk_peer.py.
PeerResult measure_peer(const std::string& manifest, const std::string& script, const std::string& dir, int width, int height,
                        int frames);
// The result as markdown (a section of summary.md) and JSON (summary.json's "peer").
std::string peer_markdown(const PeerResult& p);
json peer_json(const PeerResult& p);

}  // namespace ocast::render
