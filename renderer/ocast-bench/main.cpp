// SPDX-License-Identifier: MIT
// ocast-bench: speed against accuracy for every sampling method (see bench.hpp).
#include "bench.hpp"
#include <cstdio>

#include "ocast/cli.hpp"
#include "ocast/error.hpp"

int main(int argc, char** argv) {
  using namespace ocast;
  using namespace ocast::render;
  CLI::App app{"Speed-accuracy benchmark of ocast-render against ocast-reference on synthetic scenes: CSV, charts, summary",
               "ocast-bench"};
  BenchOptions o;
  app.add_option("--out", o.out, "Output folder (scenes are prepared and cached under OUT/scenes)")->required();
  app.add_flag("--quick", o.quick, "Reduced sweep (one 12 x 12 degree scene, 3 cameras, 160 x 90), for CI");
  app.add_option("--width", o.width, "Image width (default 320; --quick 160)")->check(CLI::Range(32, 4096));
  app.add_option("--height", o.height, "Image height (default 180; --quick 90)")->check(CLI::Range(18, 4096));
  app.add_option("--frames", o.frames, "Timed frames per configuration after one warm-up frame (default 3; --quick 1)")
      ->check(CLI::Range(1, 100));
  app.add_option("--view", o.view, "Saved view JSON: its colour range, L, colormap, exaggeration and interpolation for every scene, "
                                  "its transfer function and camera angles swept besides the built-in ones");
  app.add_option("--threads", o.threads, "Reference renderer threads (default: all cores)")->check(CLI::Range(0, 256));
  o.vtk_peer = OCAST_VTK_PEER;
  std::string peer = "1280x720";
  app.add_option("--peer", peer, "Size WxH of the comparison with VTK's GPU ray caster on the main scene, or off (default 1280x720; --quick 320x180)");
  app.add_option("--vtk-peer", o.vtk_peer, "The VTK peer script (default: renderer/ocast-bench/vtk_peer.py of the source tree)");
  app.add_option("--peer-only", o.peer_scene, "Only the comparison with VTK, on this scene manifest (its first variable): OUT/peer.md and OUT/peer.json");
  return ocast::cli_main(app, argc, argv, [&] {
    if (o.quick && app.count("--peer") == 0) peer = "320x180";
    if (peer == "off") o.peer_width = o.peer_height = 0;
    else if (int end = 0; std::sscanf(peer.c_str(), "%dx%d%n", &o.peer_width, &o.peer_height, &end) != 2 ||
                          end != static_cast<int>(peer.size()) || o.peer_width < 16 || o.peer_height < 16 || o.peer_width > 4096 ||
                          o.peer_height > 4096)
      throw ocast::Error(ocast::Exit::usage, "--peer: expected WxH (16 to 4096 each) or off, got '" + peer + "'");
    if (o.quick) {
      if (app.count("--width") == 0) o.width = 160;
      if (app.count("--height") == 0) o.height = 90;
      if (app.count("--frames") == 0) o.frames = 1;
    }
    run_bench(o);
  });
}
