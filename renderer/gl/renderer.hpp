// SPDX-License-Identifier: MIT
// The GPU renderer: uploads a Scene once, then draws frames for a camera and options.
// Passes: (1) terrain surface -> colour, distance, land flag; (2) proxy front and back faces
// -> ray entry and exit distances; (3) ray casting between them, composited over the terrain
// and the globe (a sphere, intersected per pixel) by depth. Every pass draws into the
// renderer's own framebuffer.
#pragma once
#include <algorithm>
#include <array>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bricks.hpp"
#include "geo.hpp"
#include "options.hpp"
#include "uniforms.hpp"
#include "ocast/png.hpp"
#include "ocast/scene.hpp"

namespace ocast::render {

struct FrameStats {
  double samples_mean = 0;       // over covered pixels
  double samples_max = 0;
  long covered_pixels = 0;       // pixels whose ray meets the proxy (and, for seabed, water)
  long volume_pixels = 0;        // volume opacity > 1/255
  long opaque_pixels = 0;        // volume opacity > 0.5
  long land_pixels = 0;          // pixels whose first surface hit is land
  long land_pixels_with_volume = 0;  // ... that still get volume opacity > 1/255
  // Precision: the shader's depth of each ray's last contributing sample against the exact
  // depth recomputed on the host in long double from the same ray (exaggeration 1 only).
  long depth_checked = 0;
  double depth_max_error_m = 0;
  double depth_naive_float_max_error_m = 0;  // the same samples through length(vec3) - R in float
};

// Macrocell side in volume texels: the unit of transfer-function skipping (u_macro), as a
// brick's macrocells are in its cells.
inline constexpr int kMacro = kBrickMacro;

// The grid the volume texture holds: the scene's cells, or f x f blocks of them where the scene
// exceeds the largest 3D texture (then bricks draw the view's cells finer: bricks.hpp).
struct VolumeGrid {
  RegularAxis lon, lat;
  int fx = 1, fy = 1;
  int lod() const { return std::max(fx, fy); }  // the larger block side
};
VolumeGrid volume_grid(const Scene& scene, int max_side);

class Renderer {
 public:
  Renderer(const Scene& scene, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Changes that need new programs or buffers are applied lazily by draw(); the variable is fixed.
  RenderOptions& options() { return options_; }
  const RenderOptions& options() const { return options_; }

  // Draws one frame at width x height; returns its time in ms by the wall clock, from the call
  // to the GL's completion of the frame (glFinish), as VTK's peer is timed (vtk_peer.py: Render
  // and WaitForCompletion). GL timestamps around the passes, used until 2026-12-18, missed
  // llvmpipe's binning of the first pass's triangles, done before its threads start. Leaves the
  // result in the framebuffer.
  double draw(const Camera& camera, int width, int height);
  // Reads the last frame (colour, row 0 at the top) and computes its statistics.
  Image read_image(FrameStats& stats);
  unsigned color_texture() const { return color_tex_; }

  // Uploads the variable's values again (after load_time_step changed the scene's step).
  void reload_volume();
  // With options().tween > 0: draws the field between the scene's step (u = 0) and `next`, the
  // variable at the following step (u = 1, the scene's step `step`), interpolated in the shader at
  // set_tween's u. Where bricks draw it is kept, for the next step's bricks; when reload_volume
  // then moves on to `step`, its bricks are reused and only the step after is uploaded.
  void set_next_step(Variable next, std::size_t step);
  void set_tween(double u) { tween_u_ = u; }

  double nonlinear_L() const;        // the L in use
  const VolumeGrid& volume_grid() const { return grid_; }
  // The bricks the last frame drew (--bricks) over the floor, sorted; the pool texture's texels; its bytes.
  const std::vector<BrickKey>& bricks() const { return bricks_; }
  // Where bricks draw, the floor under them: every brick of one coarse level over the whole
  // scene, resident in the pool, drawn where no finer brick is (update_bricks); empty otherwise
  // (no brick drawn: the volume texture draws).
  const std::vector<BrickKey>& brick_floor() const {
    static const std::vector<BrickKey> none;
    return floor_drawn_ ? floor_ : none;
  }
  // In the window (--brick-uploads): the view still lacks bricks that the next frames upload.
  bool bricks_pending() const { return bricks_pending_; }
  // The last frame's brick work: bricks uploaded over the floor and the floor's (into both pools
  // while tweening, each counted once), the resident ones (the floor's too) refilled with the
  // next step after a step's swap, and the time taken.
  struct BrickWork { int uploaded = 0, floor_uploaded = 0, refilled = 0; double ms = 0; };
  BrickWork brick_work() const { return brick_work_; }
  std::array<int, 3> brick_pool_size() const { return pool_size_; }
  int brick_pools() const { return pool_next_tex_ ? 2 : 1; }  // 2 while tweening: the next step's, slot for slot
  // The volume texture's bytes (one step): 0 until a frame draws from it (ensure_volume_texture).
  double volume_bytes() const { return volume_bytes_; }
  // What the renderer holds on the GPU now: its textures, and its buffers and renderbuffer
  // (bytes as allocated: texels x texel size, vertices and indices; not the driver's overhead).
  // textures: the most ever held at once (the brick pool grows by copying into a larger one).
  struct GpuBytes { double textures = 0, buffers = 0; };
  GpuBytes gpu_bytes() const;
  const Variable& variable() const { return scene_.variables[var_]; }
  std::vector<Interval> opacity() const { return effective_opacity(options_); }
  std::string method_line() const;
  // The layer step that draws (--layer-step): "root" (layer_root), "paper" (the paper's D_n,
  // also for --sampling paper) or "none" (a uniform step); --stats-json's layer_step.
  const char* layer_step() const;

 private:
  struct MeshBuffers { unsigned vao = 0, vbo = 0, ibo = 0; int count = 0; bool clockwise = false; double bytes = 0; };
  void upload_scene();
  void upload_volume();
  void ensure_volume_texture();
  void release_volume_texture();
  void upload_lookup_tables();
  void build_meshes();
  MeshBuffers terrain_mesh() const;
  void build_programs();
  void ensure_targets(int width, int height);
  // make_texture, with its bytes counted in texture_bytes_ (gpu_bytes).
  unsigned new_texture(unsigned target, unsigned internal, int w, int h, int d, unsigned filter);
  static MeshBuffers upload_mesh(const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices);
  static void free_mesh(MeshBuffers& m);
  static void draw_in_parts(const MeshBuffers& m);
  MeshBuffers proxy_mesh(const Mesh& mesh) const;
  // The three passes of draw().
  dvec3 light_direction() const;
  void draw_surfaces(const dmat4& view, const dmat4& proj);
  void draw_proxy(const dmat4& view, const dmat4& proj);
  void draw_volume(int width, int height);
  // The ray caster's uniforms, or background.frag's (those it lacks are location -1: ignored).
  void set_volume_uniforms(unsigned program, const RaycastUniforms& u, int width, int height);
  void update_transfer_table();
  void update_occupancy();
  bool skips() const;
  bool tf_edges() const;
  bool layer_step_root() const;
  double layer_root() const;

  const Scene& scene_;
  RenderOptions options_;
  std::size_t var_ = 0;
  dvec3 origin_;                       // scene origin (region centre on the sphere)
  CameraFrame frame_{};
  int width_ = 0, height_ = 0;
  double built_exaggeration_ = -1;
  ProxyKind built_proxy_ = ProxyKind::minimal;
  std::string built_defines_;
  // Ray-casting programs by their defines: bricks switch BRICKS on and off as the
  // camera moves, and each program is linked once.
  std::map<std::string, std::pair<unsigned, RaycastUniforms>> raycast_programs_;
  unsigned volume_next_tex_ = 0;  // the next step's values (tween)
  VolumeGrid grid_;          // what volume_tex_ holds
  int max_side_ = 1 << 30;  // the largest 3D texture side the volume may take
  // Bricks (update_bricks): the pool (RG16, pool_size_ texels: slots of kBrick + 2 a side, every
  // layer, pool_columns_ to a row, up to pool_rows_max_ rows as views need them) and the page
  // table (RG16UI, one texel per level-0 brick: slot + 1 of the finest brick drawn over it, 0 for
  // none, and its level).
  void update_bricks(int width, int height);
  int upload_bricks(const std::vector<BrickKey>& want, int budget);
  void write_pages();
  std::vector<BrickKey> stand_in_bricks(const std::vector<BrickKey>& want);
  std::vector<BrickKey> parent_bricks(const std::vector<BrickKey>& want, int budget) const;
  void plan_pool();
  // The slots the view's bricks may take: the pool's capacity less the floor's.
  std::size_t view_capacity() const { return static_cast<std::size_t>(pool_columns_) * pool_rows_max_ - floor_.size(); }
  void grow_pool(std::size_t slots);
  void forget_bricks();
  void write_slot(unsigned pool, int slot, const std::vector<std::uint16_t>& texels);
  bool tweening_bricks() const { return options_.tween > 0 && options_.bricks && grid_.lod() > 1; }
  void update_brick_occupancy(const std::function<std::uint8_t(std::array<float, 2>)>& occupancy, bool all);
  std::vector<BrickKey> bricks_;            // what the page table maps now over the floor
  // The floor (plan_pool): level floor_level_'s bricks over the whole scene, the level of the
  // volume texture's blocks (the next finer where those are no power of two, as a level the view
  // asks for no bricks at draws there; coarser where its bricks would take more than half the
  // slots the GL's largest 3D texture holds). It comes with the view's first brick; once
  // resident (floor_drawn_) every page-table texel maps a brick, so the ray caster reads the pool
  // alone. A view that asks for no brick draws from the volume texture alone (BRICKS 0).
  std::vector<BrickKey> floor_;
  int floor_level_ = 0;
  bool floor_drawn_ = false;
  std::vector<BrickKey> bricks_want_;       // what the view asks for (bricks_ lacks some while bricks_pending_)
  std::vector<BrickKey> stand_ins_;         // while bricks_pending_: resident bricks of other levels over the missing ones
  std::vector<char> pending_pages_;         // per page table texel: whether a brick the view asks for is missing there
  bool bricks_pending_ = false;
  BrickWork brick_work_;
  std::vector<double> bricks_key_;          // the view and options they were chosen for
  std::map<BrickKey, int> resident_;       // brick -> pool slot
  std::vector<std::optional<BrickKey>> slot_brick_;  // pool slot -> the brick it holds
  std::vector<long> slot_used_;            // per slot: the frame that last drew it (least recently used goes first)
  long frame_count_ = 0;
  std::array<int, 3> pool_size_{0, 0, 0};
  int pool_columns_ = 0, pool_rows_max_ = 0;
  unsigned pool_tex_ = 0, pages_tex_ = 0;
  unsigned pool_next_tex_ = 0;                 // tweening: the next step's bricks, slot for slot as pool_tex_
  std::optional<Variable> next_variable_;      // tweening with bricks: the next step (set_next_step)
  std::optional<std::size_t> next_step_;       // its index in the scene's steps
  bool next_pool_stale_ = false;               // reload_volume swapped the pools: update_bricks refills pool_next_tex_
  std::vector<std::vector<std::array<float, 2>>> slot_ranges_;  // per slot: its brick's brick_ranges (SKIP)
  std::vector<char> slot_stale_;                                 // per slot: 1 where brick_occupancy_tex_ lags slot_ranges_
  unsigned brick_occupancy_tex_ = 0;                             // R8 per slot and layer, as occupancy_tex_
  bool ranges_trilinear_ = false;  // the interpolation macro_ranges_ and slot_ranges_ are for (set in the constructor)
  std::vector<std::array<float, 2>> macro_ranges_;  // normalized value range per macrocell (SKIP only, lazily)
  std::vector<double> occupancy_key_;               // the range and intervals occupancy_tex_ is for
  unsigned occupancy_tex_ = 0;                      // R8: 0 where the transfer function hides the macrocell
  double volume_bytes_ = 0;  // volume_tex_'s size (0 while it is not allocated)
  bool volume_for_floor_ = false;  // volume_tex_ came for the frames while the floor streamed in (freed once it is whole; draw)
  std::array<float, 2> volume_scale_{0, 1}, volume_next_scale_{0, 1};  // min, span of each texture's values
  double tween_u_ = 0;
  unsigned volume_tex_ = 0, depthid_tex_ = 0, dem_tex_ = 0, transfer_tex_ = 0;
  static constexpr int kTransferSize = 16384;  // texels of the transfer table (V steps of 1/16383)
  std::vector<double> transfer_key_;         // the L and intervals the table was built for
  unsigned preint_tex_ = 0;                  // RGBA32F integral functions K, T (--preintegrate), kTransferSize
  unsigned color_tex_ = 0, aux_tex_ = 0, surface_color_tex_ = 0, surface_hit_tex_ = 0, entry_tex_ = 0, exit_tex_ = 0,
           depth_rb_ = 0;
  unsigned surface_fbo_ = 0, proxy_fbo_ = 0, volume_fbo_ = 0, empty_vao_ = 0;
  unsigned terrain_prog_ = 0, proxy_prog_ = 0, raycast_prog_ = 0, background_prog_[2] = {0, 0};  // background: GLOBE 0, 1
  // Uniform locations, looked up once per program link.
  SurfaceUniforms terrain_u_;
  CameraUniforms proxy_u_;
  RaycastUniforms raycast_u_, background_u_[2];
  MeshBuffers terrain_, proxy_;
  std::map<unsigned, double> texture_bytes_;  // per texture name, from new_texture
  double peak_texture_bytes_ = 0;             // the most texture_bytes_ ever summed to
};

}  // namespace ocast::render
