// SPDX-License-Identifier: MIT
#include "app.hpp"

#include <epoxy/gl.h>
#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "animation.hpp"
#include "camera_path.hpp"
#include "colormap.hpp"
#include "gl_context.hpp"
#include "legend.hpp"
#include "ocast/document.hpp"
#include "ocast/error.hpp"
#include "ocast/scene.hpp"
#include "renderer.hpp"
#include "scene_geometry.hpp"
#include "view.hpp"

namespace ocast::render {
namespace {

// The figure of the frame r drew last: legend (as r's options place it, with the date after the
// title: the loaded step's unless given), title, scale note.
Image figure(Renderer& r, const Scene& scene, Image frame, std::string date = "") {
  const RenderOptions& o = r.options();
  LegendInfo legend = legend_info(r.variable(), o, r.nonlinear_L(), r.method_line());
  if (date.empty()) date = scene_date(scene);
  if (!date.empty()) legend.title += ", " + date;
  return compose_figure(std::move(frame), o, legend, scale_note(scene, o, date));
}

json camera_json(const Camera& cam) { return {cam.lon, cam.lat, cam.range_m / 1000.0, cam.heading, cam.pitch}; }
json samples_json(const FrameStats& st) { return {{"mean", st.samples_mean}, {"max", st.samples_max}}; }

// The stats document of a still (times: its --frames) or of an animation (frames: one entry per
// frame, times their draw times; st, cam and the bricks: its last frame's).
json stats_json(const RenderOptions& o, const Renderer& r, const GlContext& ctx, const FrameStats& st,
                const std::vector<double>& times, const Camera& cam, const Scene& scene, const json& frames = nullptr) {
  std::vector<double> sorted = times;
  std::sort(sorted.begin(), sorted.end());
  json j = document_head("ocast-render-stats", "ocast-render");
  j.update({
      {"gl", ctx.description()},
      {"platform", ctx.platform()},
      {"width", o.width},
      {"height", o.height},
      {"variable", r.variable().name},
      {"sampling", sampling_name(o.sampling)},
      {"sf", o.sf},
      {"proxy", o.proxy == ProxyKind::minimal ? "minimal" : "shell"},
      {"interp", o.interp == Interp::seabed ? "seabed" : "trilinear"},
      {"opacity_correction", o.opacity_correction},
      {"refine", o.refine},
      {"layer_step", r.layer_step()},
      {"tf_refine", o.tf_refine},
      {"preintegrate", o.preintegrate},
      {"exaggeration", o.exaggeration},
      {"L", r.nonlinear_L()},
      {"camera", camera_json(cam)},
      {"frame_ms", sorted[sorted.size() / 2]},
      {"frame_ms_all", times},
      {"samples_per_ray", samples_json(st)},
      {"covered_pixels", st.covered_pixels},
      {"volume_pixels", st.volume_pixels},
      {"opaque_pixels", st.opaque_pixels},
      {"land", {{"pixels", st.land_pixels}, {"pixels_with_volume", st.land_pixels_with_volume}}},
      {"volume_texture", {{"size", {r.volume_grid().lon.size(), r.volume_grid().lat.size(), static_cast<int>(scene.depths_m.size())}},
                          {"lod", r.volume_grid().lod()},
                          {"block", {r.volume_grid().fx, r.volume_grid().fy}},
                          {"bytes", r.volume_bytes()}}},
  });
  if (!r.brick_floor().empty()) {
    json levels = json::array();
    for (const auto& [block, n] : bricks_per_block(r.bricks())) levels.push_back({{"block", block}, {"bricks", n}});
    const auto pool = r.brick_pool_size();
    j["volume_texture"]["bricks"] = {{"side", kBrick}, {"count", r.bricks().size()}, {"levels", levels},
                                     {"floor", {{"block", 1 << r.brick_floor().front().level}, {"bricks", r.brick_floor().size()}}},
                                     {"pool", {pool[0], pool[1], pool[2]}}, {"pools", r.brick_pools()},
                                     {"pool_bytes", 4.0 * pool[0] * pool[1] * pool[2]}};
  }
  const Renderer::GpuBytes gpu = r.gpu_bytes();
  j["gpu_bytes"] = {{"textures", gpu.textures}, {"buffers", gpu.buffers}, {"total", gpu.textures + gpu.buffers}};
  if (st.depth_checked > 0)
    j["depth_check"] = {{"samples", st.depth_checked},
                        {"max_abs_error_m", st.depth_max_error_m},
                        {"naive_float32_max_abs_error_m", st.depth_naive_float_max_error_m},
                        {"min_layer_interval_m", scene.min_interval()}};
  if (!frames.is_null()) j["frames"] = frames;
  validate_document(j, o.stats_json, "ocast-render-stats");
  return j;
}

// One animation frame's entry in the stats document (schemas/render-stats.schema.json, frames).
json frame_json(std::size_t k, const std::string& label, const Camera& cam, double ms, const FrameStats& st, const Renderer& r) {
  const Renderer::BrickWork work = r.brick_work();
  return {{"frame", k},
          {"label", label},
          {"camera", camera_json(cam)},
          {"frame_ms", ms},
          {"samples_per_ray", samples_json(st)},
          {"covered_pixels", st.covered_pixels},
          {"bricks", {{"count", r.bricks().size()}, {"uploaded", work.uploaded}, {"floor_uploaded", work.floor_uploaded}, {"refilled", work.refilled}, {"ms", work.ms}}}};
}

// Writes the view of r's options with camera cam at a w x h image and says where.
void write_view(const std::string& name, const Renderer& r, const Camera& cam, int w, int h) {
  RenderOptions o = r.options();
  o.width = w;
  o.height = h;
  write_text_atomic(name, dump_json(view_document(o, cam, r.variable().name, colour_range(r.variable(), o), r.nonlinear_L())));
  std::cerr << "ocast-render: wrote " << name << " (reuse it with --view " << name << ")\n";
}

}  // namespace

// The frames of an animation: frame k shows step steps[k / (tween + 1)] blended by u toward the
// next one (tween frames between consecutive steps); with a camera path and one step, one frame
// per 1/fps of the path.
struct FramePlan {
  std::vector<std::size_t> steps;
  int tween = 0;
  std::size_t frames = 0;
  std::size_t step(std::size_t k) const { return std::min(k / (tween + 1), steps.size() - 1); }  // position in steps
  double u(std::size_t k) const { return step(k) + 1 < steps.size() ? static_cast<double>(k % (tween + 1)) / (tween + 1) : 0.0; }
};

// Frame k's date: the steps' instants interpolated by u.
std::string frame_label(const Scene& scene, const FramePlan& plan, std::size_t k) {
  if (!scene.time) return "step 0";
  const std::size_t i = plan.step(k);
  const double u = plan.u(k);
  TimeStep t = scene.time->steps[plan.steps[i]];
  if (u > 0) t.seconds += u * (scene.time->steps[plan.steps[i + 1]].seconds - t.seconds);
  return display_date(t, *scene.time) + (u > 0 && t.iso.empty() ? " +" + num(u) : "");
}

// One frame per step of `steps` (plus --tween frames between them), into the --out animation
// (animation.hpp); frame k's camera is the camera path's at k / fps (the path overrides
// --camera and a view's camera).
void run_animation(Scene& scene, const std::vector<std::size_t>& steps, const RenderOptions& o) {
  const FrameSink sink(o.out);
  if (o.frames > 1 || !o.save_view.empty()) throw Error(Exit::usage, "--frames and --save-view take one image, not an animation");
  const std::optional<CameraPath> path = o.camera_path.empty() ? std::nullopt : std::optional(read_camera_path(o.camera_path));
  FramePlan plan{steps, o.tween, (steps.size() - 1) * static_cast<std::size_t>(o.tween + 1) + 1};
  if (steps.size() == 1 && path) plan.frames = static_cast<std::size_t>(std::floor(path->duration() * o.fps)) + 1;
  load_time_step(scene, steps.front());
  auto ctx = GlContext::headless();
  Renderer r(scene, o);
  const Camera fixed = o.camera.value_or(default_camera(scene));
  const int w = scene_width(o, o.width);
  std::size_t next_loaded = SIZE_MAX;
  const std::size_t var = find_variable(scene, o.var);
  json frames = json::array();  // --stats-json: per frame
  std::vector<double> times;
  FrameStats last;
  Camera last_cam = fixed;
  write_frames(
      plan.frames,
      [&](std::size_t k) {
        const std::size_t i = plan.step(k);
        if (scene.step != steps[i]) {
          load_time_step(scene, steps[i]);
          r.reload_volume();
        }
        const std::size_t next = steps[std::min(i + 1, steps.size() - 1)];
        if (o.tween > 0 && next_loaded != next) {
          r.set_next_step(load_step_variable(scene, var, next), next);
          next_loaded = next;
        }
        r.set_tween(plan.u(k));
        const Camera cam = path ? path->at(static_cast<double>(k) / o.fps) : fixed;
        const double ms = r.draw(cam, w, o.height);
        FrameStats st;
        const std::string label = frame_label(scene, plan, k);
        Image img = figure(r, scene, r.read_image(st), label);
        if (!o.stats_json.empty()) {
          frames.push_back(frame_json(k, label, cam, ms, st, r));
          times.push_back(ms);
          last = st;
          last_cam = cam;
        }
        return img;
      },
      [&](std::size_t k) { return frame_label(scene, plan, k); }, sink, o.fps);
  if (!o.stats_json.empty())
    write_text_atomic(o.stats_json, dump_json(stats_json(o, r, *ctx, last, times, last_cam, scene, frames)));
}

void run_headless(const RenderOptions& o) {
  Scene scene = load_scene(o.scene);
  const std::vector<std::size_t> steps = select_scene_steps(scene, o.time);
  if (steps.size() > 1 || !o.camera_path.empty()) return run_animation(scene, steps, o);
  load_time_step(scene, steps.front());
  auto ctx = GlContext::headless();
  Renderer r(scene, o);
  const Camera cam = o.camera.value_or(default_camera(scene));
  std::vector<double> times;
  const int w = scene_width(o, o.width);
  for (int f = 0; f < o.frames; ++f) times.push_back(r.draw(cam, w, o.height));
  FrameStats st;
  const Image img = figure(r, scene, r.read_image(st));
  if (!o.save_view.empty()) write_view(o.save_view, r, cam, o.width, o.height);
  if (!o.stats_json.empty()) write_text_atomic(o.stats_json, dump_json(stats_json(o, r, *ctx, st, times, cam, scene)));
  write_png_rgba(o.out, img);
}

namespace {

struct WindowState {
  Camera cam;
  bool dirty = true, dragging = false, rotating = false, screenshot = false, save_view = false, has_proxy = false;
  double last_x = 0, last_y = 0;
  Renderer* renderer = nullptr;
  // The time steps the window plays (positions in scene->time), the one shown, and playback.
  Scene* scene = nullptr;
  std::vector<std::size_t> steps;
  std::size_t pos = 0;
  bool playing = false;
  double next_frame_s = 0;  // glfwGetTime() at which playback shows the next step
  // --camera-path: the camera flies it, frame k at k / fps as an animation's frames do (at --fps
  // in time, or one a frame in a scripted run), until its end or until the mouse takes the camera.
  std::optional<CameraPath> path;
  bool following = false;
  std::size_t path_frame = 0;
  double next_path_s = 0;
};

// Shows step position pos + delta (wrapping around the played steps).
void step_by(WindowState& s, std::ptrdiff_t delta) {
  if (s.steps.size() < 2) return;
  const auto n = static_cast<std::ptrdiff_t>(s.steps.size());
  s.pos = static_cast<std::size_t>(((static_cast<std::ptrdiff_t>(s.pos) + delta) % n + n) % n);
  load_time_step(*s.scene, s.steps[s.pos]);
  s.renderer->reload_volume();
  s.dirty = true;
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* s = static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  RenderOptions& o = s->renderer->options();
  const double L = s->renderer->nonlinear_L();
  switch (key) {
    case GLFW_KEY_ESCAPE: case GLFW_KEY_Q: glfwSetWindowShouldClose(w, GLFW_TRUE); break;
    case GLFW_KEY_1: o.sampling = Sampling::uniform; break;
    case GLFW_KEY_2: o.sampling = Sampling::paper; break;
    case GLFW_KEY_3: o.sampling = Sampling::adaptive; break;
    case GLFW_KEY_EQUAL: case GLFW_KEY_KP_ADD: o.sf = std::min(o.sf * 2, 64.0); break;
    case GLFW_KEY_MINUS: case GLFW_KEY_KP_SUBTRACT: o.sf = std::max(o.sf / 2, 0.25); break;
    case GLFW_KEY_L: o.nonlinear_L = (mods & GLFW_MOD_SHIFT) ? std::max(L / 1.25, 1.0 / 32) : std::min(L * 1.25, 32.0); break;
    case GLFW_KEY_N: o.nonlinear_L = 1.0; break;
    case GLFW_KEY_A: o.nonlinear_L.reset(); break;
    case GLFW_KEY_P:
      if (s->has_proxy) o.proxy = o.proxy == ProxyKind::minimal ? ProxyKind::shell : ProxyKind::minimal;
      break;
    case GLFW_KEY_I: o.interp = o.interp == Interp::seabed ? Interp::trilinear : Interp::seabed; break;
    case GLFW_KEY_O: o.opacity_correction = !o.opacity_correction; break;
    case GLFW_KEY_R: o.refine = !o.refine; break;
    case GLFW_KEY_T: o.terrain = !o.terrain; break;
    case GLFW_KEY_E: o.exaggeration = (mods & GLFW_MOD_SHIFT) ? std::max(o.exaggeration / 2, 1.0) : o.exaggeration * 2; break;
    // Feature presets (the paper's Figs 12 and 13), 0 restores the default transfer function.
    case GLFW_KEY_F1: o.opacity = {{0.9, 1.0, 1.0}}; break;
    case GLFW_KEY_F2: o.opacity = {{0.2, 0.3, 0.5}, {0.6, 0.9, 0.5}}; break;
    case GLFW_KEY_F3: o.opacity = {{0.4, 0.7, 0.5}}; break;
    case GLFW_KEY_F4: o.opacity = {{0.95, 1.0, 1.0}}; break;
    case GLFW_KEY_0: o.opacity.clear(); break;
    case GLFW_KEY_S: s->screenshot = true; break;
    case GLFW_KEY_SPACE:
      s->playing = !s->playing && s->steps.size() > 1;
      s->next_frame_s = glfwGetTime();
      break;
    case GLFW_KEY_RIGHT: case GLFW_KEY_PERIOD: s->playing = false; step_by(*s, 1); break;
    case GLFW_KEY_LEFT: case GLFW_KEY_COMMA: s->playing = false; step_by(*s, -1); break;
    case GLFW_KEY_V: s->save_view = true; break;
    default: return;
  }
  s->dirty = true;
}

void on_button(GLFWwindow* w, int button, int action, int) {
  auto* s = static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  glfwGetCursorPos(w, &s->last_x, &s->last_y);
  if (button == GLFW_MOUSE_BUTTON_LEFT) s->dragging = action == GLFW_PRESS;
  if (button == GLFW_MOUSE_BUTTON_RIGHT) s->rotating = action == GLFW_PRESS;
}

void on_cursor(GLFWwindow* w, double x, double y) {
  auto* s = static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  const double dx = x - s->last_x, dy = y - s->last_y;
  s->last_x = x;
  s->last_y = y;
  if (s->dragging || s->rotating) s->following = false;
  if (s->dragging) {
    // Orbit: move the target against the drag, scaled by the range.
    const double deg = s->cam.range_m / kEarthRadius * 57.3 / 600.0;
    const double h = radians(s->cam.heading);
    s->cam.lon -= (dx * std::cos(h) + dy * std::sin(h)) * deg / std::max(std::cos(radians(s->cam.lat)), 0.1);
    s->cam.lat = std::clamp(s->cam.lat + (dy * std::cos(h) - dx * std::sin(h)) * deg, -89.0, 89.0);
    s->dirty = true;
  } else if (s->rotating) {
    s->cam.heading += dx * 0.3;
    s->cam.pitch = std::clamp(s->cam.pitch + dy * 0.3, 0.0, 89.0);
    s->dirty = true;
  }
}

void on_scroll(GLFWwindow* w, double, double dy) {
  auto* s = static_cast<WindowState*>(glfwGetWindowUserPointer(w));
  s->following = false;
  s->cam.range_m = std::clamp(s->cam.range_m * std::pow(0.85, dy), 1000.0, 4e7);
  s->dirty = true;
}

}  // namespace

// The texture a composed figure goes through onto the window (its size follows the window's).
struct ShownTexture {
  GLuint tex = 0, fbo = 0;
  int width = 0, height = 0;
  ~ShownTexture() {
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
  }
};

// Uploads img (row 0 at the top) and blits it onto the default framebuffer.
void show(const Image& img, ShownTexture& t) {
  const int w = img.width, h = img.height;
  if (t.width != w || t.height != h) {
    glDeleteFramebuffers(1, &t.fbo);
    glDeleteTextures(1, &t.tex);
    glCreateTextures(GL_TEXTURE_2D, 1, &t.tex);
    glTextureStorage2D(t.tex, 1, GL_RGBA8, w, h);
    glCreateFramebuffers(1, &t.fbo);
    glNamedFramebufferTexture(t.fbo, GL_COLOR_ATTACHMENT0, t.tex, 0);
    t.width = w;
    t.height = h;
  }
  std::vector<std::uint8_t> flipped(img.rgba.size());
  for (int y = 0; y < h; ++y)
    std::copy_n(&img.rgba[static_cast<std::size_t>(h - 1 - y) * w * 4], w * 4, &flipped[static_cast<std::size_t>(y) * w * 4]);
  glTextureSubImage2D(t.tex, 0, 0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, flipped.data());
  glBlitNamedFramebuffer(t.fbo, 0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void run_window(const RenderOptions& o) {
  Scene scene = load_scene(o.scene);
  WindowState state;
  state.scene = &scene;
  // The steps --time names (default: every step), starting at the first.
  state.steps = select_scene_steps(scene, o.time.empty() && scene.time ? "all" : o.time);
  load_time_step(scene, state.steps.front());
  if (!o.camera_path.empty()) state.path = read_camera_path(o.camera_path);  // a bad path fails before a window opens
  state.following = state.path.has_value();
  auto ctx = GlContext::window(o.width, o.height, "ocast-render");
  Renderer r(scene, o);
  state.cam = o.camera.value_or(default_camera(scene));
  state.renderer = &r;
  state.has_proxy = scene.proxy.has_value();
  GLFWwindow* w = ctx->glfw_window();
  glfwSetWindowUserPointer(w, &state);
  glfwSetKeyCallback(w, on_key);
  glfwSetMouseButtonCallback(w, on_button);
  glfwSetCursorPosCallback(w, on_cursor);
  glfwSetScrollCallback(w, on_scroll);
  std::cerr << "ocast-render: " << ctx->description() << "\n"
            << "  drag: orbit, right-drag: heading/pitch, wheel: zoom; 1/2/3 uniform/paper/adaptive, +/- sf,\n"
            << "  l/L nonlinear L up/down, n linear, a auto L, p proxy, i interpolation, o opacity correction,\n"
            << "  r refinement, t terrain, e/E exaggeration, F1-F4 feature presets, 0 default opacity, s screenshot,\n"
            << "  v save the view (camera, range, L, transfer function, method) as JSON, q quit\n"
            << "  space play/pause the time steps, right/left (or . and ,) one step forward/back\n"
            << (state.path ? "  the camera flies --camera-path; drag or wheel to take it\n" : "");
  int frames = 0, shots = 0, views = 0;
  ShownTexture shown;
  while (!glfwWindowShouldClose(w)) {
    if (state.following && (o.exit_after > 0 || glfwGetTime() >= state.next_path_s)) {
      const double t = static_cast<double>(state.path_frame) / o.fps;
      state.following = t <= state.path->duration();
      if (state.following) {
        state.cam = state.path->at(t);
        ++state.path_frame;
        state.next_path_s = glfwGetTime() + 1.0 / o.fps;
        state.dirty = true;
      }
    }
    if (state.dirty) {
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(w, &fw, &fh);
      if (fw > 0 && fh > 0) {
        RenderOptions& ro = r.options();
        const LegendPlace place = ro.legend;
        if (place == LegendPlace::outside_right && !legend_strip_fits(fw)) ro.legend = LegendPlace::bottom_left;  // window too narrow
        const double ms = r.draw(state.cam, scene_width(ro, fw), fh);
        FrameStats st;
        Image img = figure(r, scene, r.read_image(st));
        ro.legend = place;
        show(img, shown);
        if (state.save_view) {
          write_view("ocast-view-" + std::to_string(++views) + ".json", r, state.cam, fw, fh);
          state.save_view = false;
        }
        glfwSwapBuffers(w);
        char title[400];
        const std::string date = scene_date(scene);
        std::snprintf(title, sizeof title, "ocast-render | %s%s%s | %.1f ms | %.1f samples/ray (max %.0f)",
                      date.empty() ? "" : date.c_str(), date.empty() ? "" : (state.playing ? " (playing) | " : " | "),
                      r.method_line().c_str(), ms, st.samples_mean, st.samples_max);
        glfwSetWindowTitle(w, title);
        const bool last = o.exit_after > 0 && frames + 1 >= o.exit_after;
        if (last && !o.save_view.empty()) write_view(o.save_view, r, state.cam, fw, fh);
        if (state.screenshot || (last && !o.out.empty())) {
          const std::string name = o.out.empty() ? "ocast-screenshot-" + std::to_string(++shots) + ".png" : o.out;
          write_png_rgba(name, img);
          std::cerr << "ocast-render: wrote " << name << "\n";
          state.screenshot = false;
        }
        ++frames;
      }
      state.dirty = r.bricks_pending();  // the view's remaining bricks come in the next frames
    }
    if (o.exit_after > 0) {
      if (frames >= o.exit_after) break;
      state.dirty = true;  // scripted run: keep drawing
      glfwPollEvents();
      continue;
    }
    if (state.playing) {
      const double now = glfwGetTime();
      if (now >= state.next_frame_s) {
        step_by(state, 1);
        state.next_frame_s = now + 1.0 / o.fps;
      }
      const double due = state.following ? std::min(state.next_frame_s, state.next_path_s) : state.next_frame_s;
      glfwWaitEventsTimeout(std::clamp(due - glfwGetTime(), 0.001, 0.1));
      continue;
    }
    if (state.following && !state.dirty) {
      glfwWaitEventsTimeout(std::clamp(state.next_path_s - glfwGetTime(), 0.001, 0.1));
      continue;
    }
    if (state.dirty) glfwPollEvents();
    else glfwWaitEventsTimeout(0.1);
  }
}

}  // namespace ocast::render
