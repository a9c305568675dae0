// SPDX-License-Identifier: MIT
// ocast-render: spherical adaptive ray casting of an OceanCast scene, headless (EGL) or in a window.
#include "app.hpp"
#include "cli_options.hpp"
#include "ocast/error.hpp"

int main(int argc, char** argv) {
  using namespace ocast;
  using namespace ocast::render;
  CLI::App app{"Direct volume rendering of an OceanCast scene on the sphere, fused with the seabed", "ocast-render"};
  RenderOptions o;
  CliText text;
  app.add_option("SCENE", o.scene, "Scene manifest (ocast-manifest's output)")->required();
  app.add_option("--out", o.out, "Output PNG (headless: required; window: the screenshot file)");
  app.add_flag("--window", o.window, "Interactive GLFW window instead of headless EGL");
  add_view_options(app, o, text);
  add_method_options(app, o, text, true);
  app.add_option("--save-view", o.save_view, "Write this rendering's view as JSON (window: at the last --exit-after frame; key v saves more)");
  app.add_option("--time", o.time, "Time step(s): index I, inclusive range I:J, all, or an ISO 8601 date; several make an animation (--out NAME.mp4 or DIR/frame_%04d.png)");
  app.add_option("--fps", o.fps, "Frames per second of an MP4 animation (default 4)")->check(CLI::Range(1, 120));
  app.add_option("--tween", o.tween, "Frames interpolated in time between consecutive steps, on the GPU (default 0)")->check(CLI::Range(0, 1000));
  app.add_option("--camera-path", o.camera_path, "Camera keyframes JSON (schemas/camera-path.schema.json): frame k's camera is the path's at k / fps "
                 "(window: flown at --fps, or one frame a frame with --exit-after, until the mouse moves the camera)");
  app.add_option("--max-texture", o.max_texture, "Largest 3D texture side the volume may take (default: the GL's); a larger grid is drawn as blocks of f x f cells")
      ->check(CLI::Range(16, 65536));
  std::string bricks;
  app.add_option("--bricks", bricks,
                 "on (default) or off: where the volume is drawn as blocks, draw the cells the view sees as bricks of 32 x 32 cells "
                 "at the coarsest level whose cells span at most a pixel, streamed into a pool as the view asks for them")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--brick-memory", o.brick_memory_mib, "The most GPU memory in MiB the brick pool grows to (default 256), besides its floor (the volume's coarse cells again, as bricks); a view that needs more draws coarser")
      ->check(CLI::Range(1.0, 1048576.0));
  app.add_option("--brick-uploads", o.brick_uploads,
                 "Window: the most bricks uploaded per frame (default 64), the floor's first; the rest follow in the next frames, drawn "
                 "coarser until then. Images written headless always wait for every brick")
      ->check(CLI::Range(1, 1000000));
  app.add_option("--frames", o.frames, "Headless: draw this many frames and report the median time (default 1)")->check(CLI::Range(1, 1000));
  app.add_option("--exit-after", o.exit_after, "Window: close after this many frames, saving the last to --out (scripted runs)")
      ->check(CLI::Range(1, 100000));
  return ocast::cli_main(app, argc, argv, [&] {
    finish_view_options(app, o, text);
    if (!bricks.empty()) o.bricks = bricks == "on";
    if (!o.window && o.out.empty()) throw ocast::Error(ocast::Exit::usage, "--out is required (or use --window)");
    if (o.window) run_window(o);
    else run_headless(o);
  });
}
