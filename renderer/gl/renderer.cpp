// SPDX-License-Identifier: MIT
#include "renderer.hpp"

#include <epoxy/gl.h>

#include <algorithm>
#include <limits>
#include <chrono>
#include <cmath>
#include <cstring>

#include "colormap.hpp"
#include "legend.hpp"
#include "ocast/colour_mapping.hpp"
#include "ocast/error.hpp"
#include "ocast/memory.hpp"
#include "preintegration.hpp"
#include "scene_geometry.hpp"
#include "shaders.hpp"

namespace ocast::render {
namespace {

constexpr float kFar = 3.0e38f;
constexpr int kMaxSamples = 65536;

// Error(gl) "OpenGL error 0xCODE in WHERE".
Error gl_error(GLenum e, const std::string& where) {
  char b[16];
  std::snprintf(b, sizeof b, "%x", e);
  return Error(Exit::gl, std::string("OpenGL error 0x") + b + " in " + where);
}

void check_gl(const char* where) {
  if (const GLenum e = glGetError(); e != GL_NO_ERROR) throw gl_error(e, where);
}

void set1i(GLuint p, GLint at, int v) { glProgramUniform1i(p, at, v); }
void set1f(GLuint p, GLint at, double v) { glProgramUniform1f(p, at, static_cast<float>(v)); }
void set2f(GLuint p, GLint at, double a, double b) { glProgramUniform2f(p, at, float(a), float(b)); }
void set3f(GLuint p, GLint at, const dvec3& v) { glProgramUniform3f(p, at, float(v.x), float(v.y), float(v.z)); }
void set4f(GLuint p, GLint at, double a, double b, double c, double d) {
  glProgramUniform4f(p, at, float(a), float(b), float(c), float(d));
}
void set3d(GLuint p, GLint at, const dvec3& v) { glProgramUniform3d(p, at, v.x, v.y, v.z); }
void setmat(GLuint p, GLint at, const dmat4& m) {
  const auto f = m.to_float();
  glProgramUniformMatrix4fv(p, at, 1, GL_FALSE, f.data());
}

// Error(gl) naming the GL limit and the sizes when a texture of w x h x d texels is larger
// than this GL allows; checked before the allocation.
void check_texture_fits(GLenum target, int w, int h, int d, const std::string& what) {
  GLint max = 0;
  glGetIntegerv(target == GL_TEXTURE_3D ? GL_MAX_3D_TEXTURE_SIZE : GL_MAX_TEXTURE_SIZE, &max);
  const char* limit = target == GL_TEXTURE_3D ? "GL_MAX_3D_TEXTURE_SIZE" : "GL_MAX_TEXTURE_SIZE";
  if (max > 0 && (w > max || h > max || d > max))
    throw Error(Exit::gl, what + " (" + std::to_string(w) + " x " + std::to_string(h) + " x " + std::to_string(d) +
                              " texels) exceeds this GL's largest texture side (" + limit + " = " + std::to_string(max) +
                              "); choose a smaller --region or --depth-max when packing");
}

// Error(gl) naming the request when the GL ran out of memory allocating `what`.
void check_allocation(double bytes, const std::string& what) {
  const GLenum e = glGetError();
  if (e == GL_OUT_OF_MEMORY)
    throw Error(Exit::gl, what + ": the GL is out of memory for " + human_bytes(bytes) + " of texture");
  if (e != GL_NO_ERROR) throw gl_error(e, "uploading " + what);
}

GLuint make_texture(GLenum target, GLenum internal, int w, int h, int d, GLenum filter) {
  GLuint t = 0;
  glCreateTextures(target, 1, &t);
  if (target == GL_TEXTURE_1D) glTextureStorage1D(t, 1, internal, w);
  else if (target == GL_TEXTURE_2D) glTextureStorage2D(t, 1, internal, w, h);
  else glTextureStorage3D(t, 1, internal, w, h, d);
  glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(t, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTextureParameteri(t, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
  return t;
}

// Bytes per texel of the internal formats the renderer allocates.
double texel_bytes(GLenum internal) {
  switch (internal) {
    case GL_R8: return 1;
    case GL_RG8: return 2;
    case GL_RG16: case GL_RG16UI: case GL_RGBA8: case GL_R32F: return 4;
    case GL_RG32F: return 8;
    case GL_RGBA32F: return 16;
    default: throw Error(Exit::internal, "texel_bytes: an internal format it does not know");
  }
}

double continuous_lon(double lon, double centre) {
  while (lon < centre - 180) lon += 360;
  while (lon >= centre + 180) lon -= 360;
  return lon;
}

void push_vertex(std::vector<float>& v, const dvec3& p, const dvec3& n, double value) {
  v.insert(v.end(), {float(p.x), float(p.y), float(p.z), float(n.x), float(n.y), float(n.z), float(value)});
}

}  // namespace

Renderer::Renderer(const Scene& scene, const RenderOptions& options) : scene_(scene), options_(options) {
  var_ = find_variable(scene_, options_.var);
  ranges_trilinear_ = options_.interp == Interp::trilinear;
  if (options_.proxy == ProxyKind::minimal && !scene_.proxy)
    throw Error(Exit::usage, "--proxy minimal: " + scene_.file.string() +
                                 " has no proxy mesh (add one with ocast-proxy, or use --proxy shell)");
  const Region& r = scene_.region;
  origin_ = ecef((r.west + r.east_unwrapped()) / 2, (r.south + r.north) / 2, scene_.earth_radius_m);
  glCreateVertexArrays(1, &empty_vao_);
  upload_scene();
  check_gl("uploading the scene");
}

Renderer::~Renderer() {
  for (MeshBuffers* m : {&terrain_, &proxy_}) free_mesh(*m);
  for (GLuint p : {terrain_prog_, proxy_prog_, background_prog_[0], background_prog_[1]})
    if (p) glDeleteProgram(p);
  for (const auto& [key, program] : raycast_programs_) glDeleteProgram(program.first);
  GLuint tex[] = {pool_tex_, pool_next_tex_, pages_tex_, brick_occupancy_tex_, preint_tex_, occupancy_tex_, volume_next_tex_, volume_tex_, depthid_tex_, dem_tex_, transfer_tex_, color_tex_, aux_tex_, surface_color_tex_, surface_hit_tex_,
                  entry_tex_, exit_tex_};
  glDeleteTextures(sizeof tex / sizeof tex[0], tex);
  glDeleteRenderbuffers(1, &depth_rb_);
  GLuint fbo[] = {surface_fbo_, proxy_fbo_, volume_fbo_};
  glDeleteFramebuffers(3, fbo);
  glDeleteVertexArrays(1, &empty_vao_);
}

void Renderer::upload_scene() {
  upload_volume();
  upload_lookup_tables();
}

namespace {
// The volume texture's texels, RG16 premultiplied: valid x the value scaled to [0, 1] over the
// packed range [tex_min, tex_max], and valid (raycast: volume.glsl's step_value). With blocks
// (fx or fy > 1) each texel is an fx x fy block of cells in one layer: the mean of its valid
// cells, valid where any is (the DEM's seabed test still clips what the coarser mask lets
// through).
std::vector<std::uint16_t> volume_texels(const Variable& v, const VolumeGrid& g, int nx, int ny) {
  const int fx = g.fx, fy = g.fy, cx = g.lon.size(), cy = g.lat.size(), nz = static_cast<int>(v.values.size() / (static_cast<std::size_t>(nx) * ny));
  std::vector<std::uint16_t> rg(static_cast<std::size_t>(cx) * cy * nz * 2);
  for (int k = 0; k < nz; ++k)
    for (int J = 0; J < cy; ++J)
      for (int I = 0; I < cx; ++I) {
        const auto texel = block_texel(v, nx, ny, k, I * fx, I * fx + fx, J * fy, J * fy + fy);
        std::copy(texel.begin(), texel.end(), rg.begin() + 2 * ((static_cast<std::ptrdiff_t>(k) * cy + J) * cx + I));
      }
  return rg;
}
std::array<float, 2> volume_scale(const Variable& v) {
  return {static_cast<float>(v.tex_min), static_cast<float>(v.tex_max > v.tex_min ? v.tex_max - v.tex_min : 1.0)};
}
// Per macrocell (kMacro x kMacro texels of grid g's layer k, the cells a sample between layers k
// and k + 1 interpolates from: texels kMacro M .. kMacro M + kMacro in x and y, layers k and
// k + 1) the range of the normalized values it can produce, from the scene's cells under those
// texels rather than their block means (bricks draw finer levels): the valid
// cells' min and max, and 0 too where trilinear reads missing cells as the minimum. Empty
// (min > max) without water.
std::vector<std::array<float, 2>> macrocell_ranges(const Variable& v, const VolumeGrid& g, int nx, int ny, bool trilinear) {
  const int fx = g.fx, fy = g.fy, mx = (g.lon.size() + kMacro - 1) / kMacro, my = (g.lat.size() + kMacro - 1) / kMacro;
  const int nz = static_cast<int>(v.values.size() / (static_cast<std::size_t>(nx) * ny));
  const double span = v.tex_max > v.tex_min ? v.tex_max - v.tex_min : 1.0;
  std::vector<std::array<float, 2>> out(static_cast<std::size_t>(mx) * my * nz, {2.0f, -1.0f});
  // The macrocells whose texel span [kMacro N, kMacro N + kMacro] holds texel t: t / kMacro, and
  // the one before where t is on its boundary.
  auto cells_of = [](int t, int n, int (&c)[2]) {
    c[0] = std::min(t / kMacro, n - 1);
    c[1] = t % kMacro == 0 && t > 0 ? t / kMacro - 1 : c[0];
  };
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) {
      int mj[2];
      cells_of(j / fy, my, mj);
      for (int i = 0; i < nx; ++i) {
        const std::size_t at = (static_cast<std::size_t>(k) * ny + j) * nx + i;
        if (!v.valid[at] && !trilinear) continue;
        const float value = v.valid[at] ? static_cast<float>(std::clamp((v.values[at] - v.tex_min) / span, 0.0, 1.0)) : 0.0f;
        int mi[2];
        cells_of(i / fx, mx, mi);
        for (int kk = std::max(k - 1, 0); kk <= k; ++kk)
          for (int M : {mj[0], mj[1]})
            for (int N : {mi[0], mi[1]}) {
              std::array<float, 2>& r = out[(static_cast<std::size_t>(kk) * my + M) * mx + N];
              r = {std::min(r[0], value), std::max(r[1], value)};
            }
      }
    }
  return out;
}

}  // namespace

// The coarsest level the volume needs: every cell unless a side exceeds the largest 3D texture
// (GL_MAX_3D_TEXTURE_SIZE, or --max-texture below it); then f x f blocks, f the smallest factor
// that fits both sides (bricks draw what the view sees finer). The block's centre is the mean of
// its cells' centres.
VolumeGrid volume_grid(const Scene& scene, int max_side) {
  auto fit = [max_side](int cells) { return std::max(1, (cells + max_side - 1) / max_side); };
  const int f = std::max(fit(scene.lon.size()), fit(scene.lat.size()));
  auto blocks = [f](const RegularAxis& a) { return RegularAxis{a.first + 0.5 * (f - 1) * a.step, a.step * f, (a.count + f - 1) / f}; };
  VolumeGrid g;
  g.fx = g.fy = f;
  g.lon = blocks(scene.lon);
  g.lat = blocks(scene.lat);
  return g;
}

void Renderer::reload_volume() {
  if (volume_tex_) {  // else ensure_volume_texture builds it from this step when a frame needs it
    const int nz = static_cast<int>(scene_.depths_m.size());
    const std::vector<std::uint16_t> rg = volume_texels(scene_.variables[var_], grid_, scene_.lon.size(), scene_.lat.size());
    glTextureSubImage3D(volume_tex_, 0, 0, 0, 0, grid_.lon.size(), grid_.lat.size(), nz, GL_RG, GL_UNSIGNED_SHORT, rg.data());
  }
  volume_scale_ = volume_scale(scene_.variables[var_]);
  if (pool_next_tex_ && next_step_ == scene_.step) {
    // Tweening on to the step the next pool holds: it becomes the pool, and the next frame fills
    // the other with the step after (set_next_step's), slot for slot, for the bricks resident now.
    std::swap(pool_tex_, pool_next_tex_);
    next_pool_stale_ = true;
  } else {
    forget_bricks();  // update_bricks uploads the new step's bricks
  }
  macro_ranges_.clear();  // update_occupancy computes them again when SKIP needs them
  occupancy_key_.clear();
  check_gl("uploading a time step");
}

// The pool's bricks are another step's: none is resident any more, and the next frame chooses
// and uploads the view's bricks again.
void Renderer::forget_bricks() {
  resident_.clear();
  std::fill(slot_brick_.begin(), slot_brick_.end(), std::nullopt);
  for (auto& r : slot_ranges_) r.clear();
  bricks_.clear();
  stand_ins_.clear();
  bricks_key_.clear();
  floor_drawn_ = false;
}

// The pool's shape, once: the floor (floor_, its level the volume texture's blocks' where those
// are a power of two, else the next finer, or the first coarser whose bricks take at most half
// the slots), its capacity (the floor and the slots --brick-memory allows, or every brick finer
// than the floor's if fewer, within the GL's largest 3D texture; rounded up to whole rows of
// slots) and its columns (about the square root of that, so that it grows by rows of a few MiB),
// and the page table. The floor is not counted in --brick-memory: it holds what the volume
// texture holds, again, in bricks. The pool itself is allocated by grow_pool as views need
// slots; while tweening there are two pools (the next step's too), and --brick-memory counts both.
void Renderer::plan_pool() {
  const int nx = scene_.lon.size(), ny = scene_.lat.size(), nz = static_cast<int>(scene_.depths_m.size());
  constexpr int side = kBrick + 2;
  GLint max = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max);  // the pool's own limit; --max-texture caps the whole volume's texture
  const int per_side = std::max(1, (max > 0 ? max : 1 << 14) / side);
  const auto bricks_at = [&](int l) { return static_cast<long>(level_bricks(nx, l)) * level_bricks(ny, l); };
  floor_level_ = 0;
  while ((2 << floor_level_) <= grid_.lod()) ++floor_level_;
  while (bricks_at(floor_level_) > static_cast<long>(per_side) * per_side / 2) ++floor_level_;
  floor_.clear();
  for (int bx = 0; bx < level_bricks(nx, floor_level_); ++bx)  // in BrickKey's order
    for (int by = 0; by < level_bricks(ny, floor_level_); ++by) floor_.push_back({floor_level_, bx, by});
  const long floor = static_cast<long>(floor_.size());
  long all = floor;
  for (int l = 0; l < floor_level_; ++l) all += bricks_at(l);
  const double pools = tweening_bricks() ? 2.0 : 1.0;
  const long budget = std::max(1L, static_cast<long>(options_.brick_memory_mib * 1048576.0 / (pools * 4.0 * side * side * nz)));
  const long slots = std::min({all, floor + budget, static_cast<long>(per_side) * per_side});
  pool_columns_ = static_cast<int>(std::min<long>(per_side, std::lround(std::ceil(std::sqrt(static_cast<double>(slots))))));
  pool_rows_max_ = static_cast<int>((slots + pool_columns_ - 1) / pool_columns_);
  pages_tex_ = new_texture(GL_TEXTURE_2D, GL_RG16UI, level_bricks(nx, 0), level_bricks(ny, 0), 1, GL_NEAREST);
}

// Transfer-function skipping in bricks: per pool slot, layer and macrocell of the brick
// (kBrickMacros x kBrickMacros), the occupancy byte of its values (slot_ranges_), its hidden
// neighbours' bits and its column's run of hidden layers (brick_occupancy_texels), at texel
// (slot % pool_columns_ x kBrickMacros + mx, slot / pool_columns_ x kBrickMacros + my, layer) of
// an RGBA8 texture as large as the pool can grow.
// Only the slots whose ranges or transfer function changed since the last frame that skipped
// are written.
void Renderer::update_brick_occupancy(const std::function<std::uint8_t(std::array<float, 2>)>& occupancy, bool all) {
  const int nz = static_cast<int>(scene_.depths_m.size()), n = kBrickMacros;
  if (!brick_occupancy_tex_) {
    brick_occupancy_tex_ = new_texture(GL_TEXTURE_3D, GL_RGBA8, pool_columns_ * n, pool_rows_max_ * n, nz, GL_NEAREST);
    all = true;
  }
  std::vector<std::uint8_t> occ(static_cast<std::size_t>(n) * n * nz);
  for (std::size_t slot = 0; slot < slot_ranges_.size(); ++slot) {
    if (slot_ranges_[slot].empty() || (!all && !slot_stale_[slot])) continue;
    for (std::size_t m = 0; m < occ.size(); ++m) occ[m] = occupancy(slot_ranges_[slot][m]);
    const std::vector<std::uint8_t> texels = brick_occupancy_texels(occ, nz, slot_brick_[slot]->level);
    glTextureSubImage3D(brick_occupancy_tex_, 0, static_cast<int>(slot) % pool_columns_ * n, static_cast<int>(slot) / pool_columns_ * n, 0,
                        n, n, nz, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  slot_stale_.assign(slot_ranges_.size(), 0);
}

// A pool of at least `slots` slots (at most the planned capacity): whole rows, at least half as
// many again as it had, so a view that needs a few more slots does not reallocate every frame.
// What the old pool held is copied into the new one, so resident bricks keep their slots.
void Renderer::grow_pool(std::size_t slots) {
  const int rows_now = pool_size_[1] / (kBrick + 2);
  if (slots <= slot_used_.size()) return;
  const int need = static_cast<int>((slots + pool_columns_ - 1) / pool_columns_);
  const int rows = std::min(pool_rows_max_, std::max(need, rows_now + rows_now / 2));
  const int nz = static_cast<int>(scene_.depths_m.size());
  const std::array<int, 3> size{pool_columns_ * (kBrick + 2), rows * (kBrick + 2), nz};
  auto grow = [&](GLuint& pool, const char* what) {
    const GLuint tex = new_texture(GL_TEXTURE_3D, GL_RG16, size[0], size[1], nz, GL_LINEAR);
    check_allocation(4.0 * size[0] * size[1] * nz, what);
    if (pool) {
      glCopyImageSubData(pool, GL_TEXTURE_3D, 0, 0, 0, 0, tex, GL_TEXTURE_3D, 0, 0, 0, 0, pool_size_[0], pool_size_[1], nz);
      glDeleteTextures(1, &pool);
      texture_bytes_.erase(pool);
    }
    pool = tex;
  };
  grow(pool_tex_, "the brick pool");
  if (tweening_bricks()) grow(pool_next_tex_, "the next step's brick pool");
  pool_size_ = size;
  slot_used_.resize(static_cast<std::size_t>(pool_columns_) * rows, -1);
  slot_brick_.resize(slot_used_.size(), std::nullopt);
  slot_ranges_.resize(slot_used_.size());
  slot_stale_.resize(slot_used_.size(), 1);
  check_gl("growing the brick pool");
}

// Bricks (--bricks on): where the volume is drawn as blocks (grid_.lod() > 1), the bricks the
// view needs (wanted_bricks) finer than the floor's, over the floor (plan_pool; it comes with
// the view's first brick), in a pool that grows to what the views ask for
// up to --brick-memory (plan_pool, grow_pool), streamed in as the view asks for them: bricks
// still in the pool from earlier frames are not uploaded again, and the least recently drawn
// give their slots to new ones. Once all have come the page table maps only the bricks this view
// asks for, so a headless frame's image does not depend on the frames before it. In the window at
// most --brick-uploads are uploaded per frame, the floor's first (until it is whole the volume
// texture draws), then the view's, finest first; until the rest follow
// (bricks_pending), resident bricks of other levels stand in where there are any
// (stand_in_bricks), else the floor draws. A view that asks for no brick has no floor either:
// the volume texture draws it (BRICKS 0). While tweening each slot holds the
// brick in both steps, in pool_tex_ and pool_next_tex_ (set_next_step, reload_volume).
void Renderer::update_bricks(int width, int height) {
  const bool on = options_.bricks && grid_.lod() > 1 && (options_.tween == 0 || next_variable_);
  if (on && !pages_tex_) plan_pool();
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed_ms = [&] { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count(); };
  brick_work_ = {};
  if (next_pool_stale_) {  // after reload_volume's swap: the resident bricks in the next step
    for (const auto& [b, slot] : resident_) write_slot(pool_next_tex_, slot, brick_texels(*next_variable_, scene_.lon.size(), scene_.lat.size(), b));
    next_pool_stale_ = false;
    brick_work_.refilled = static_cast<int>(resident_.size());
    brick_work_.ms = elapsed_ms();
    std::fprintf(stderr, "ocast-render: the next step's %zu resident bricks uploaded (%.0f ms)\n", resident_.size(), brick_work_.ms);
  }
  ++frame_count_;
  // The same view asks for the same bricks: choose them again only when it changes.
  const bool far_side = !options_.globe && !options_.terrain;
  const CameraFrame& f = frame_;
  std::vector<double> key{f.eye.x, f.eye.y, f.eye.z, f.right.x, f.right.y, f.right.z, f.up.x, f.up.y, f.up.z, f.tan_half_fov_y,
                          f.aspect, double(width), double(height), options_.exaggeration, double(far_side), double(on)};
  const bool same_view = key == bricks_key_;
  if (!same_view) {
    bricks_key_ = key;
    bricks_want_ = on ? wanted_bricks(scene_, frame_, width, height, options_.exaggeration, 1 << floor_level_, view_capacity(), far_side)
                      : std::vector<BrickKey>{};
  }
  const std::vector<BrickKey>& want = bricks_want_;
  // The floor comes with the view's first brick: a view that asks for none draws from the volume
  // texture alone, its one fetch a sample without the page table's.
  // A drawn floor is resident: eviction spares the bricks of the frame (the floor among them),
  // and forget_bricks, which drops them all, clears floor_drawn_.
  const bool floor_wanted = on && !want.empty();
  if ((same_view || want == bricks_) && !bricks_pending_ && floor_drawn_ == floor_wanted) {
    for (const BrickKey& b : bricks_) slot_used_[resident_.at(b)] = frame_count_;  // bricks_ == want here
    for (const BrickKey& b : brick_floor()) slot_used_[resident_.at(b)] = frame_count_;
    return;
  }
  bricks_pending_ = false;
  bricks_.clear();
  stand_ins_.clear();
  floor_drawn_ = false;
  if (!floor_wanted) return;
  const int budget = options_.window ? options_.brick_uploads : std::numeric_limits<int>::max();  // headless: all
  const int floor_missing = static_cast<int>(std::count_if(floor_.begin(), floor_.end(), [&](const BrickKey& b) { return resident_.count(b) == 0; }));
  // In the window the budget counts the floor's too, which come first: until the floor is
  // whole no brick draws and the volume texture does, at the floor's level or coarser. Headless
  // (no budget) the floor comes last, so that the view's bricks take the slots they took before
  // the floor: a brick in another slot is read at other float coordinates.
  int floor_uploaded = 0;
  if (options_.window && floor_missing > 0) {
    grow_pool(floor_.size() + want.size());
    floor_uploaded = upload_bricks(floor_, budget);
    if (floor_uploaded < floor_missing) {
      bricks_pending_ = true;
      brick_work_.floor_uploaded = floor_uploaded;
      brick_work_.ms = elapsed_ms();
      std::fprintf(stderr, "ocast-render: the floor of %zu bricks of blocks %d x %d first (%d uploaded, %d in the next frames; %.0f ms): the volume texture draws meanwhile\n",
                   floor_.size(), 1 << floor_level_, 1 << floor_level_, floor_uploaded, floor_missing - floor_uploaded, brick_work_.ms);
      return;
    }
  }
  const int left = budget - floor_uploaded;  // what this frame may still upload
  // Coarse parents first where the budget leaves places missing, then want, then the floor.
  std::vector<BrickKey> order = left > 0 ? parent_bricks(want, left) : std::vector<BrickKey>{};
  order.insert(order.end(), want.begin(), want.end());
  order.insert(order.end(), floor_.begin(), floor_.end());
  grow_pool(order.size());
  const int uploaded = upload_bricks(order, left) - (floor_missing - floor_uploaded);  // the floor's left come all the same
  floor_drawn_ = true;
  if (volume_for_floor_) release_volume_texture();  // as where the floor came at once, not held beside it
  brick_work_.uploaded = uploaded;
  brick_work_.floor_uploaded = floor_missing;
  for (const BrickKey& b : want)
    if (resident_.count(b)) bricks_.push_back(b);
  bricks_pending_ = bricks_.size() < want.size();
  stand_ins_ = bricks_pending_ ? stand_in_bricks(want) : std::vector<BrickKey>{};
  write_pages();
  std::string levels;
  for (const auto& [block, n] : bricks_per_block(want))
    levels += (levels.empty() ? "" : ", ") + std::to_string(n) + " of blocks " + std::to_string(block) + " x " + std::to_string(block);
  const double ms = elapsed_ms();
  brick_work_.ms = ms;
  const std::string later = !bricks_pending_ ? ""
                            : ", " + std::to_string(want.size() - bricks_.size()) + " in the next frames, " + std::to_string(stand_ins_.size()) +
                                  " resident of other levels meanwhile";
  std::fprintf(stderr, "ocast-render: the view's cells as %zu bricks of %d x %d (%s; %d uploaded, pool of %zu%s; %.0f ms) over a floor of %zu of blocks %d x %d (%d uploaded)\n",
               want.size(), kBrick, kBrick, levels.c_str(), uploaded, slot_used_.size(), later.c_str(), ms, floor_.size(), 1 << floor_level_,
               1 << floor_level_, floor_missing);
}

// Uploads the bricks of `want` not in the pool, in its order (update_bricks: the floor's, or
// parent_bricks', then the view's, finest first, then the floor's), at most `budget`:
// resident bricks keep their slots; new ones take free slots, then the least recently drawn,
// never one of this frame's (want fits the pool). Returns how many it uploaded.
int Renderer::upload_bricks(const std::vector<BrickKey>& want, int budget) {
  const int nx = scene_.lon.size(), ny = scene_.lat.size(), nz = static_cast<int>(scene_.depths_m.size());
  for (const BrickKey& b : want)
    if (auto it = resident_.find(b); it != resident_.end()) slot_used_[it->second] = frame_count_;
  std::vector<int> order(slot_used_.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return slot_used_[a] < slot_used_[b]; });
  std::size_t next = 0;
  int uploaded = 0;
  for (const BrickKey& b : want) {
    if (resident_.count(b)) continue;
    if (uploaded >= budget) break;
    const int slot = order[next++];
    if (slot_brick_[slot]) resident_.erase(*slot_brick_[slot]);
    resident_[b] = slot;
    slot_brick_[slot] = b;
    slot_used_[slot] = frame_count_;
    const std::vector<std::uint16_t> texels = brick_texels(variable(), nx, ny, b);
    write_slot(pool_tex_, slot, texels);
    if (pool_next_tex_) write_slot(pool_next_tex_, slot, brick_texels(*next_variable_, nx, ny, b));
    slot_ranges_[slot] = brick_ranges(texels, nz, ranges_trilinear_);  // SKIP's (update_occupancy)
    slot_stale_[slot] = 1;
    ++uploaded;
  }
  check_gl("uploading bricks");
  return uploaded;
}

// A brick's texels (brick_texels) into pool slot `slot` of `pool` (pool_tex_ or pool_next_tex_).
void Renderer::write_slot(unsigned pool, int slot, const std::vector<std::uint16_t>& texels) {
  constexpr int side = kBrick + 2;
  glTextureSubImage3D(pool, 0, (slot % pool_columns_) * side, (slot / pool_columns_) * side, 0, side, side,
                      static_cast<int>(scene_.depths_m.size()), GL_RG, GL_UNSIGNED_SHORT, texels.data());
}

// Progressive streaming in the window: when more of the view's bricks are missing than one
// frame's budget uploads, the parents (one level coarser, each over four of them) of the missing
// ones that are not resident, to upload first: a new view is drawn everywhere from one level
// coarser within a frame or two (the parents stand in, stand_in_bricks), then refined. None that
// the whole volume's blocks already match, and none where want and they would overflow the pool.
std::vector<BrickKey> Renderer::parent_bricks(const std::vector<BrickKey>& want, int budget) const {
  std::vector<BrickKey> parents;
  int missing = 0;
  for (const BrickKey& b : want) {
    if (resident_.count(b)) continue;
    ++missing;
    const BrickKey p{b.level + 1, b.bx >> 1, b.by >> 1};
    if (p.level < floor_level_ && !resident_.count(p) && !std::binary_search(want.begin(), want.end(), p)) parents.push_back(p);
  }
  std::sort(parents.begin(), parents.end());
  parents.erase(std::unique(parents.begin(), parents.end()), parents.end());
  if (missing <= budget || want.size() + parents.size() > view_capacity()) return {};
  return parents;
}

// Calls f(t) for the page table texel t (one per level-0 brick, px to a row) of each level-0
// brick under brick b, in a table of px x py.
template <class F>
static void for_pages(const BrickKey& b, int px, int py, F f) {
  for (int ty = b.by << b.level; ty < std::min(py, (b.by + 1) << b.level); ++ty)
    for (int tx = b.bx << b.level; tx < std::min(px, (b.bx + 1) << b.level); ++tx) f(static_cast<std::size_t>(ty) * px + tx);
}

// Where bricks the view asks for are still to come (the window's --brick-uploads), the resident
// bricks of other levels over them, kept from earlier frames (a zoom's coarser ones, or finer
// ones when it draws back): those places draw from them, not from the whole volume's blocks,
// until their own come. Marked drawn this frame, so they are the last to give up their slots.
std::vector<BrickKey> Renderer::stand_in_bricks(const std::vector<BrickKey>& want) {
  const int px = level_bricks(scene_.lon.size(), 0), py = level_bricks(scene_.lat.size(), 0);
  pending_pages_.assign(static_cast<std::size_t>(px) * py, 0);
  for (const BrickKey& b : want)
    if (!resident_.count(b)) for_pages(b, px, py, [&](std::size_t t) { pending_pages_[t] = 1; });
  std::vector<BrickKey> out;
  for (const auto& [b, slot] : resident_) {
    if (b.level >= floor_level_ || std::binary_search(want.begin(), want.end(), b)) continue;  // want is sorted (wanted_bricks)
    bool over = false;
    for_pages(b, px, py, [&](std::size_t t) { over = over || pending_pages_[t]; });
    if (!over) continue;
    out.push_back(b);
    slot_used_[slot] = frame_count_;
  }
  return out;
}

// The page table: per level-0 brick, the finest brick drawn over it (coarse ones written first),
// of bricks_ and, only where the view's own are still to come, of stand_ins_; 0 where none is.
void Renderer::write_pages() {
  const int px = level_bricks(scene_.lon.size(), 0), py = level_bricks(scene_.lat.size(), 0);
  std::vector<std::uint16_t> pages(2 * static_cast<std::size_t>(px) * py, 0);
  std::vector<std::pair<BrickKey, bool>> coarse_first;  // brick, whether it stands in
  for (const BrickKey& b : brick_floor()) coarse_first.emplace_back(b, false);
  for (const BrickKey& b : bricks_) coarse_first.emplace_back(b, false);
  for (const BrickKey& b : stand_ins_) coarse_first.emplace_back(b, true);
  std::stable_sort(coarse_first.begin(), coarse_first.end(), [](const auto& a, const auto& b) { return a.first.level > b.first.level; });
  for (const auto& [b, stand_in] : coarse_first)
    for_pages(b, px, py, [&, stand_in = stand_in, b = b](std::size_t t) {
      if (stand_in && !pending_pages_[t]) return;
      pages[2 * t] = static_cast<std::uint16_t>(resident_.at(b) + 1);
      pages[2 * t + 1] = static_cast<std::uint16_t>(b.level);
    });
  glTextureSubImage2D(pages_tex_, 0, 0, 0, px, py, GL_RG_INTEGER, GL_UNSIGNED_SHORT, pages.data());
  check_gl("writing the page table");
}

void Renderer::set_next_step(Variable next, std::size_t step) {
  const int nz = static_cast<int>(scene_.depths_m.size());
  if (next.values.size() != scene_.variables[var_].values.size())
    throw Error(Exit::internal, "set_next_step: the next step's volume has another size");
  if (!volume_next_tex_) volume_next_tex_ = new_texture(GL_TEXTURE_3D, GL_RG16, grid_.lon.size(), grid_.lat.size(), nz, GL_LINEAR);
  glTextureSubImage3D(volume_next_tex_, 0, 0, 0, 0, grid_.lon.size(), grid_.lat.size(), nz, GL_RG, GL_UNSIGNED_SHORT,
                      volume_texels(next, grid_, scene_.lon.size(), scene_.lat.size()).data());
  volume_next_scale_ = volume_scale(next);
  if (tweening_bricks()) {
    next_variable_ = std::move(next);
    next_step_ = step;
    if (!next_pool_stale_) forget_bricks();  // the pools hold both steps' bricks: upload them again
  }
  check_gl("uploading the next time step");
}

void Renderer::upload_volume() {
  const Variable& v = scene_.variables[var_];
  GLint max = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max);
  if (options_.max_texture > 0) max = max > 0 ? std::min(max, options_.max_texture) : options_.max_texture;
  max_side_ = max > 0 ? max : 1 << 30;
  grid_ = render::volume_grid(scene_, max_side_);
  if (grid_.lod() > 1)
    std::fprintf(stderr, "ocast-render: the volume's %d x %d cells exceed the largest 3D texture side (%d): drawn as %d x %d blocks of %d x %d\n",
                 scene_.lon.size(), scene_.lat.size(), max, grid_.lon.size(), grid_.lat.size(), grid_.fx, grid_.fy);
  volume_scale_ = volume_scale(v);
  macro_ranges_.clear();
  occupancy_key_.clear();
  // Where bricks may draw, the texture waits for the first frame that draws from it (draw): a
  // view of bricks reads the pool alone, whose floor holds the same cells again.
  if (!(options_.bricks && grid_.lod() > 1)) ensure_volume_texture();
}

// The volume texture of the variable's present step, once: where bricks draw every frame (a
// headless close-up of a volume larger than one texture) it is never allocated.
void Renderer::ensure_volume_texture() {
  if (volume_tex_) return;
  const Variable& v = scene_.variables[var_];
  const int nx = grid_.lon.size(), ny = grid_.lat.size(), nz = static_cast<int>(scene_.depths_m.size());
  const std::vector<std::uint16_t> rg = volume_texels(v, grid_, scene_.lon.size(), scene_.lat.size());
  const std::string what = "the volume of '" + v.name + "'";
  volume_bytes_ = static_cast<double>(rg.size()) * sizeof(std::uint16_t);
  check_texture_fits(GL_TEXTURE_3D, nx, ny, nz, what);
  volume_tex_ = new_texture(GL_TEXTURE_3D, GL_RG16, nx, ny, nz, GL_LINEAR);
  glTextureSubImage3D(volume_tex_, 0, 0, 0, 0, nx, ny, nz, GL_RG, GL_UNSIGNED_SHORT, rg.data());
  check_allocation(volume_bytes_, what + " (" + std::to_string(nx) + " x " + std::to_string(ny) + " x " + std::to_string(nz) + " cells, RG16)");
}

// The volume texture that drew while the floor streamed in (draw's volume_for_floor_), freed once
// the floor is whole; ensure_volume_texture builds it again if a later view asks for no brick.
void Renderer::release_volume_texture() {
  std::fprintf(stderr, "ocast-render: the floor is whole: the volume texture that drew meanwhile is freed (%.1f MiB)\n", volume_bytes_ / 1048576.0);
  glDeleteTextures(1, &volume_tex_);
  texture_bytes_.erase(volume_tex_);
  volume_tex_ = 0;
  volume_bytes_ = 0;
  volume_for_floor_ = false;
}

// The depth-identification table, the DEM (or one deep texel) and the transfer table's texture.
void Renderer::upload_lookup_tables() {
  const DepthIdTable& did = scene_.depthid;
  const int n = static_cast<int>(did.layer.size());
  // Texel t: the texture's layer L at or above its depth and the depths of layers L, L + 1 and
  // L + 2, so that a sample reads its layer's bounds in the same fetch (volume.glsl's
  // layer_index: a uniform array read at a per-sample index cost 6% of llvmpipe's frame each
  // pair). Past the last layer each bound is one more of the last interval, which the
  // adaptive step then uses, as the texture's interval below the deepest layer.
  const std::vector<double>& z = scene_.depths_m;
  const int nz = static_cast<int>(z.size());
  const double last = nz > 1 ? z[nz - 1] - z[nz - 2] : 0.0;
  auto bound = [&](int k) { return static_cast<float>(k < nz ? z[k] : z[nz - 1] + (k - nz + 1) * last); };
  std::vector<float> d(4 * n);
  for (int t = 0; t < n; ++t) {
    const int layer = static_cast<int>(did.layer[t]);
    d[4 * t] = did.layer[t];
    d[4 * t + 1] = bound(layer);
    d[4 * t + 2] = bound(layer + 1);
    d[4 * t + 3] = bound(layer + 2);
  }
  depthid_tex_ = new_texture(GL_TEXTURE_1D, GL_RGBA32F, n, 1, 1, GL_NEAREST);
  glTextureSubImage1D(depthid_tex_, 0, 0, n, GL_RGBA, GL_FLOAT, d.data());
  if (scene_.dem) {
    const int w = scene_.dem->lon.size(), h = scene_.dem->lat.size();
    check_texture_fits(GL_TEXTURE_2D, w, h, 1, "the DEM");
    dem_tex_ = new_texture(GL_TEXTURE_2D, GL_R32F, w, h, 1, GL_LINEAR);
    const std::vector<float> elevation(scene_.dem->elevation_m.begin(), scene_.dem->elevation_m.end());
    glTextureSubImage2D(dem_tex_, 0, 0, 0, w, h, GL_RED, GL_FLOAT, elevation.data());
  } else {
    const float deep = static_cast<float>(kNoDataElevation);
    dem_tex_ = new_texture(GL_TEXTURE_2D, GL_R32F, 1, 1, 1, GL_LINEAR);
    glTextureSubImage2D(dem_tex_, 0, 0, 0, 1, 1, GL_RED, GL_FLOAT, &deep);
  }
  transfer_tex_ = new_texture(GL_TEXTURE_1D, GL_RGBA32F, kTransferSize, 1, 1, GL_NEAREST);
}

// The transfer table: texel i holds the colour and opacity of V = i / (kTransferSize - 1), the
// colormap at V' = nonlinear_map(V, L) filtered as a 256-texel linear texture would be, and the
// interval transfer function's alpha at V (opacity_at). Rebuilt when L or the intervals change.
void Renderer::update_transfer_table() {
  const double L = nonlinear_L();
  const std::vector<Interval> tf = opacity();
  // With opacity correction the ray caster reads log2 of the transmittance per reference length
  // (composite_point: 1 - exp2(len x it) is 1 - (1 - a)^len, one exp2 a sample instead of pow's
  // log2 and exp2); otherwise the opacity itself.
  const bool log_transmittance = options_.opacity_correction && !options_.preintegrate;
  std::vector<double> key{L, static_cast<double>(options_.preintegrate), static_cast<double>(log_transmittance)};
  for (const Interval& i : tf) key.insert(key.end(), {i.from, i.to, i.alpha});
  if (key == transfer_key_) return;
  transfer_key_ = key;
  const Colormap cm = variable_colormap(variable(), options_);
  std::vector<float> table(4 * kTransferSize);
  for (int i = 0; i < kTransferSize; ++i) {
    const double v = static_cast<double>(i) / (kTransferSize - 1);
    const double c = std::clamp(nonlinear_map(v, L), 0.0, 1.0) * 255.0;
    const int c0 = std::min(static_cast<int>(c), 254);
    const double f = c - c0;
    for (int ch = 0; ch < 3; ++ch) table[4 * i + ch] = static_cast<float>(((1 - f) * cm[c0][ch] + f * cm[c0 + 1][ch]) / 255.0);
    table[4 * i + 3] = static_cast<float>(opacity_at(tf, v));
  }
  std::vector<float> shader_table = table;
  if (log_transmittance)
    for (int i = 0; i < kTransferSize; ++i)
      shader_table[4 * i + 3] = static_cast<float>(std::log2(1.0 - std::min<double>(table[4 * i + 3], 0.9999)));
  glTextureSubImage1D(transfer_tex_, 0, 0, kTransferSize, GL_RGBA, GL_FLOAT, shader_table.data());
  if (options_.preintegrate) {  // the integral functions of the point table (preintegration.hpp)
    const std::vector<float> integrals = integral_table(table);
    if (!preint_tex_) preint_tex_ = new_texture(GL_TEXTURE_1D, GL_RGBA32F, kTransferSize, 1, 1, GL_LINEAR);
    glTextureSubImage1D(preint_tex_, 0, 0, kTransferSize, GL_RGBA, GL_FLOAT, integrals.data());
  }
}

// Per macrocell: 0 where the transfer function hides every value the macrocell can produce
// (the largest opacity over them is zero; the ray caster steps over those), else 255 x the
// factor its adaptive step is scaled by, 1 / (1 + (F - 1) c), F = --tf-refine, c the
// change of opacity over the macrocell's values as a fraction of the function's largest: where
// a ray crosses a band's edge (the warm pool's V = 0.9) it takes up to F times the samples,
// where the opacity is one value the normal step. The values are mapped to V through
// the colour range as the ray caster maps them (texture range first). Only for the SKIP
// program, which is never built while tweening (the next step's values differ).
void Renderer::update_occupancy() {
  const Variable& var = variable();
  const ColourRange range = colour_range(var, options_);
  const std::vector<Interval> tf = opacity();
  const bool trilinear = options_.interp == Interp::trilinear;
  std::vector<double> key{range.min, range.max, volume_scale_[0], volume_scale_[1], options_.tf_refine, double(trilinear)};
  for (const Interval& i : tf) key.insert(key.end(), {i.from, i.to, i.alpha});
  const bool changed = key != occupancy_key_;
  if (trilinear != ranges_trilinear_) {  // the interpolation changed (the window's I key): the ranges too
    ranges_trilinear_ = trilinear;
    macro_ranges_.clear();
    const int nx = scene_.lon.size(), ny = scene_.lat.size(), nz = static_cast<int>(scene_.depths_m.size());
    for (std::size_t slot = 0; slot < slot_ranges_.size(); ++slot)
      if (!slot_ranges_[slot].empty()) slot_ranges_[slot] = brick_ranges(brick_texels(var, nx, ny, *slot_brick_[slot]), nz, trilinear);
  }
  const double largest = opacity_bounds(tf, 0.0, 1.0)[1];
  auto occupancy = [&](std::array<float, 2> r) -> std::uint8_t {
    if (r[0] > r[1]) return 0;  // no water
    auto to_v = [&](double n) {
      return std::clamp((volume_scale_[0] + n * volume_scale_[1] - range.min) / (range.max - range.min), 0.0, 1.0);
    };
    // Widened by half a transfer-table step: a V the table rounds into a visible texel counts.
    const double half = 0.5 / (kTransferSize - 1);
    const auto [least, most] = opacity_bounds(tf, to_v(r[0]) - half, to_v(r[1]) + half);
    if (most <= 0) return 0;  // hidden
    const double scale = 1.0 / (1.0 + (options_.tf_refine - 1) * (most - least) / largest);
    return static_cast<std::uint8_t>(std::clamp<long>(std::lround(255.0 * scale), 1, 255));
  };
  if (!slot_ranges_.empty()) update_brick_occupancy(occupancy, changed);
  if (!changed) return;
  occupancy_key_ = key;
  const int mx = (grid_.lon.size() + kMacro - 1) / kMacro, my = (grid_.lat.size() + kMacro - 1) / kMacro;
  const int nz = static_cast<int>(scene_.depths_m.size());
  if (macro_ranges_.empty())  // once per volume, and only for the SKIP program
    macro_ranges_ = macrocell_ranges(scene_.variables[var_], grid_, scene_.lon.size(), scene_.lat.size(), trilinear);
  std::vector<std::uint8_t> occ(macro_ranges_.size());
  for (std::size_t m = 0; m < occ.size(); ++m) occ[m] = occupancy(macro_ranges_[m]);
  const std::vector<std::uint8_t> texels = with_hidden_neighbours(occ, mx, my, nz);
  if (!occupancy_tex_) occupancy_tex_ = new_texture(GL_TEXTURE_3D, GL_RGBA8, mx, my, nz, GL_NEAREST);
  glTextureSubImage3D(occupancy_tex_, 0, 0, 0, 0, mx, my, nz, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
}

GLuint Renderer::new_texture(GLenum target, GLenum internal, int w, int h, int d, GLenum filter) {
  const GLuint t = make_texture(target, internal, w, h, d, filter);
  texture_bytes_[t] = static_cast<double>(w) * h * d * texel_bytes(internal);
  double held = 0;
  for (const auto& [name, bytes] : texture_bytes_) held += bytes;
  peak_texture_bytes_ = std::max(peak_texture_bytes_, held);
  return t;
}

Renderer::GpuBytes Renderer::gpu_bytes() const {
  GpuBytes g;
  g.textures = peak_texture_bytes_;  // never below what is held now; the brick pool's growth held two pools at once
  g.buffers = terrain_.bytes + proxy_.bytes + 4.0 * width_ * height_;  // + the DEPTH_COMPONENT32F renderbuffer
  return g;
}

// A mesh's triangles in draws of at most kPartTriangles, each flushed. llvmpipe bins a whole
// scene's triangles on the calling thread before its threads rasterize any; flushed in parts,
// binning one overlaps rasterizing the last. The North Atlantic's defaults at sf 0.147, 1280x720
// (347,282 terrain triangles, 90,516 in the proxy): 136-152 ms a frame against 142-183 in one
// draw each, interleaved; while the globe was a mesh drawn before the terrain, the terrain alone
// took twice its time in one draw (274-293 against 165-192 ms by GL timestamps, the globe having
// split the scene). A GPU driver takes a flush as an early submit.
void Renderer::draw_in_parts(const MeshBuffers& m) {
  glBindVertexArray(m.vao);
  constexpr int kPartTriangles = 1 << 15;
  for (int first = 0; first < m.count; first += 3 * kPartTriangles) {
    const int n = std::min(m.count - first, 3 * kPartTriangles);
    glDrawElements(GL_TRIANGLES, n, GL_UNSIGNED_INT, reinterpret_cast<const void*>(static_cast<std::uintptr_t>(first) * 4));
    if (m.count > 3 * kPartTriangles) glFlush();
  }
}

void Renderer::free_mesh(MeshBuffers& m) {
  if (m.vao) glDeleteVertexArrays(1, &m.vao);
  if (m.vbo) glDeleteBuffers(1, &m.vbo);
  if (m.ibo) glDeleteBuffers(1, &m.ibo);
  m = {};
}

Renderer::MeshBuffers Renderer::upload_mesh(const std::vector<float>& vertices, const std::vector<std::uint32_t>& indices) {
  MeshBuffers m;
  glCreateVertexArrays(1, &m.vao);
  glCreateBuffers(1, &m.vbo);
  glCreateBuffers(1, &m.ibo);
  glNamedBufferStorage(m.vbo, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)), vertices.data(), 0);
  glNamedBufferStorage(m.ibo, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(), 0);
  m.bytes = static_cast<double>(vertices.size() * sizeof(float) + indices.size() * sizeof(std::uint32_t));
  glVertexArrayVertexBuffer(m.vao, 0, m.vbo, 0, 7 * sizeof(float));
  glVertexArrayElementBuffer(m.vao, m.ibo);
  const int sizes[3] = {3, 3, 1}, offsets[3] = {0, 3, 6};
  for (int a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(m.vao, a);
    glVertexArrayAttribFormat(m.vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a] * sizeof(float));
    glVertexArrayAttribBinding(m.vao, a, 0);
  }
  m.count = static_cast<int>(indices.size());
  return m;
}

// Proxy vertices: below the surface the depth is exaggerated, the lift above it is not.
Renderer::MeshBuffers Renderer::proxy_mesh(const Mesh& mesh) const {
  const double R = scene_.earth_radius_m, K = options_.exaggeration;
  std::vector<float> v;
  std::vector<dvec3> p(mesh.lon.size());
  for (std::size_t i = 0; i < mesh.lon.size(); ++i) {
    const double d = mesh.depth[i];
    p[i] = ecef(mesh.lon[i], mesh.lat[i], d > 0 ? R - K * d : R - d);
    push_vertex(v, p[i] - origin_, {0, 0, 0}, d);
  }
  double volume = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    volume += dot(p[mesh.indices[t]], cross(p[mesh.indices[t + 1]], p[mesh.indices[t + 2]]));
  MeshBuffers m = upload_mesh(v, mesh.indices);
  m.clockwise = volume < 0;
  return m;
}

void Renderer::build_meshes() {
  free_mesh(terrain_);
  terrain_ = terrain_mesh();
  free_mesh(proxy_);
  proxy_ = proxy_mesh(options_.proxy == ProxyKind::minimal ? *scene_.proxy : shell_mesh(scene_, 64));
  built_exaggeration_ = options_.exaggeration;
  built_proxy_ = options_.proxy;
}

// The seabed and coast heightfield: the DEM (or a flat floor at the deepest layer), at most
// 512 vertices a side, over the region plus one cell. Empty when fewer than 2x2 vertices fall inside.
Renderer::MeshBuffers Renderer::terrain_mesh() const {
  const double R = scene_.earth_radius_m, K = options_.exaggeration;
  const Region& region = scene_.region;
  const double west = region.west, east = region.east_unwrapped();
  Dem flat;
  const Dem* dem = scene_.dem ? &*scene_.dem : nullptr;
  if (!dem) {
    flat.lon = {west, (east - west) / 63, 64};
    flat.lat = {region.south, (region.north - region.south) / 63, 64};
    flat.elevation_m.assign(64 * 64, -scene_.depth_max());
    dem = &flat;
  }
  const double centre = (west + east) / 2;
  const int stride = std::max(1, static_cast<int>(std::ceil(std::max(dem->lon.count, dem->lat.count) / 512.0)));
  std::vector<int> cols, rows;
  const double mx = std::fabs(dem->lon.step) * stride, my = std::fabs(dem->lat.step) * stride;
  for (int i = 0; i < dem->lon.size(); i += stride) {
    const double lon = continuous_lon(dem->lon.value(i), centre);
    if (lon >= west - mx && lon <= east + mx) cols.push_back(i);
  }
  for (int j = 0; j < dem->lat.size(); j += stride) {
    const double lat = dem->lat.value(j);
    if (lat >= region.south - my && lat <= region.north + my) rows.push_back(j);
  }
  const int w = static_cast<int>(cols.size()), h = static_cast<int>(rows.size());
  if (w < 2 || h < 2) return {};
  std::vector<dvec3> p(static_cast<std::size_t>(w) * h);
  std::vector<double> e(p.size());
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      // In float, as the DEM texture the ray caster's seabed test samples holds it.
      const double elev = static_cast<float>(dem->at(static_cast<std::size_t>(rows[r]), static_cast<std::size_t>(cols[c])));
      e[r * w + c] = elev;
      p[r * w + c] = ecef(continuous_lon(dem->lon.value(cols[c]), centre), dem->lat.value(rows[r]), R + K * elev);
    }
  std::vector<float> v;
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const dvec3 dx = p[r * w + std::min(c + 1, w - 1)] - p[r * w + std::max(c - 1, 0)];
      const dvec3 dy = p[std::min(r + 1, h - 1) * w + c] - p[std::max(r - 1, 0) * w + c];
      dvec3 n = normalize(cross(dx, dy));
      if (dot(n, p[r * w + c]) < 0) n = n * -1.0;
      push_vertex(v, p[r * w + c] - origin_, n, e[r * w + c]);
    }
  std::vector<std::uint32_t> idx;
  for (int r = 0; r + 1 < h; ++r)
    for (int c = 0; c + 1 < w; ++c) {
      const std::uint32_t a = r * w + c, b = a + 1, cc = a + w, d = cc + 1;
      idx.insert(idx.end(), {a, b, d, a, d, cc});
    }
  return upload_mesh(v, idx);
}

// Whether the ray caster reads the macrocells (SKIP): where the transfer function is zero
// somewhere on [0, 1], to step over what it hides, and with adaptive sampling where its
// opacity changes at all, to shorten the step there; never while tweening. The default, faint
// and uniform, needs neither (it hides only dry macrocells, which rays pass cheaply, and the
// code costs the default 18% on llvmpipe).
bool Renderer::skips() const {
  if (options_.tween > 0) return false;
  const auto [least, most] = opacity_bounds(opacity(), 0.0, 1.0);
  return least == 0.0 || (options_.sampling == Sampling::adaptive && options_.tf_refine > 1 && least != most);
}

// Adaptive sampling's layer interval (--layer-step): root where asked, or by default where the
// transfer function's opacity is one constant on [0, 1]; the paper's elsewhere, and with fewer
// than two layers.
bool Renderer::layer_step_root() const {
  if (options_.sampling != Sampling::adaptive || scene_.depths_m.size() < 2 || options_.layer_step == LayerStep::paper) return false;
  const auto [least, most] = opacity_bounds(opacity(), 0.0, 1.0);
  return options_.layer_step == LayerStep::root || least == most;
}

const char* Renderer::layer_step() const {
  return options_.sampling == Sampling::uniform ? "none" : layer_step_root() ? "root" : "paper";
}

// u_layerRoot: with the root step, the mean of the layer intervals' square roots (m^0.5), so that
// sqrt(D_n) times it gives a whole column the paper's samples; 0 for the paper's step. Under a
// constant opacity a pixel weighs each layer by its thickness, and the layers of ocean data are
// spaced so that each holds a like change of the field (thin where it changes fast): the
// field's change per metre goes about as 1 / D_n, and a first-order error over the column is
// least with samples per layer in proportion to sqrt(D_n) (the paper's: the same in each; a
// uniform step's: D_n). Measured in docs/where-methods-fail.md, "Adaptive sampling where thin
// layers do not matter".
double Renderer::layer_root() const {
  if (!layer_step_root()) return 0.0;
  const std::vector<double>& z = scene_.depths_m;
  double sum = 0;
  for (std::size_t k = 0; k + 1 < z.size(); ++k) sum += std::sqrt(z[k + 1] - z[k]);
  return sum / static_cast<double>(z.size() - 1);
}

// Whether adaptive sampling searches the transfer function's edges (TFEDGE): where its opacity
// is about 0 (raycast.frag's kShown) on part of [0, 1] and not on all of it, an interval
// function's hidden and shown values meet.
bool Renderer::tf_edges() const {
  constexpr double kShown = 1e-6;
  if (options_.sampling != Sampling::adaptive || options_.interp != Interp::seabed) return false;
  const auto [least, most] = opacity_bounds(opacity(), 0.0, 1.0);
  return least <= kShown && most > kShown;
}

// Feature defines as NAME VALUE (shaders/defines.glsl): the enums' values are the shaders' constants.
void Renderer::build_programs() {
  auto define = [](const char* name, int value) { return std::string(name) + " " + std::to_string(value); };
  const std::vector<std::string> defines = {define("SAMPLING", static_cast<int>(options_.sampling)),
                                            define("INTERP", static_cast<int>(options_.interp)),
                                            // The segment table scales opacity by length itself.
                                            define("OPACITY_CORRECTION", options_.opacity_correction && !options_.preintegrate),
                                            define("PREINT", options_.preintegrate),
                                            define("REFINE", options_.refine), define("HAS_DEM", scene_.dem.has_value()),
                                            define("TWEEN", options_.tween > 0), define("SKIP", skips()),
                                            define("TFEDGE", tf_edges()),
                                            // A branch never taken still costs on llvmpipe (the old view window's: a
                                            // third of the frame, hycom40 at 1280x720), so bricks are a define.
                                            define("BRICKS", floor_drawn_), define("GLOBE", options_.globe)};
  std::string key;
  for (const auto& d : defines) key += d + ";";
  if (key == built_defines_) return;
  if (!terrain_prog_) {
    terrain_prog_ = build_program("mesh.vert", "surface.frag", {});
    proxy_prog_ = build_program("mesh.vert", "proxy.frag", {});
    terrain_u_ = SurfaceUniforms(terrain_prog_);
    for (int g = 0; g < 2; ++g) {
      background_prog_[g] = build_program("fullscreen.vert", "background.frag", {define("GLOBE", g)});
      background_u_[g] = RaycastUniforms(background_prog_[g]);
    }
    proxy_u_ = CameraUniforms(proxy_prog_);
  }
  auto [at, added] = raycast_programs_.try_emplace(key);
  if (added) {
    at->second.first = build_program("fullscreen.vert", "raycast.frag", defines);
    at->second.second = RaycastUniforms(at->second.first);
  }
  raycast_prog_ = at->second.first;
  raycast_u_ = at->second.second;
  built_defines_ = key;
}

void Renderer::ensure_targets(int width, int height) {
  if (width == width_ && height == height_) return;
  GLuint tex[] = {color_tex_, aux_tex_, surface_color_tex_, surface_hit_tex_, entry_tex_, exit_tex_};
  glDeleteTextures(6, tex);
  for (GLuint t : tex) texture_bytes_.erase(t);
  glDeleteRenderbuffers(1, &depth_rb_);
  GLuint fbo[] = {surface_fbo_, proxy_fbo_, volume_fbo_};
  glDeleteFramebuffers(3, fbo);
  width_ = width;
  height_ = height;
  color_tex_ = new_texture(GL_TEXTURE_2D, GL_RGBA8, width, height, 1, GL_NEAREST);
  aux_tex_ = new_texture(GL_TEXTURE_2D, GL_RGBA32F, width, height, 1, GL_NEAREST);
  surface_color_tex_ = new_texture(GL_TEXTURE_2D, GL_RGBA8, width, height, 1, GL_NEAREST);
  surface_hit_tex_ = new_texture(GL_TEXTURE_2D, GL_RG32F, width, height, 1, GL_NEAREST);
  entry_tex_ = new_texture(GL_TEXTURE_2D, GL_R32F, width, height, 1, GL_NEAREST);
  exit_tex_ = new_texture(GL_TEXTURE_2D, GL_R32F, width, height, 1, GL_NEAREST);
  glCreateRenderbuffers(1, &depth_rb_);
  glNamedRenderbufferStorage(depth_rb_, GL_DEPTH_COMPONENT32F, width, height);
  auto fbo_with = [](std::initializer_list<GLuint> colors, GLuint depth) {
    GLuint f = 0;
    glCreateFramebuffers(1, &f);
    std::vector<GLenum> bufs;
    int i = 0;
    for (GLuint c : colors) {
      glNamedFramebufferTexture(f, GL_COLOR_ATTACHMENT0 + i, c, 0);
      bufs.push_back(GL_COLOR_ATTACHMENT0 + i++);
    }
    if (depth) glNamedFramebufferRenderbuffer(f, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    glNamedFramebufferDrawBuffers(f, static_cast<GLsizei>(bufs.size()), bufs.data());
    if (glCheckNamedFramebufferStatus(f, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error(Exit::gl, "framebuffer incomplete (float render targets unsupported?)");
    return f;
  };
  surface_fbo_ = fbo_with({surface_color_tex_, surface_hit_tex_}, depth_rb_);
  // The depth buffer, after the surface pass, marks the pixels the proxy covers (draw_volume).
  proxy_fbo_ = fbo_with({entry_tex_, exit_tex_}, depth_rb_);
  volume_fbo_ = fbo_with({color_tex_, aux_tex_}, depth_rb_);
}

double Renderer::nonlinear_L() const { return nonlinear_factor(variable(), options_); }

std::string Renderer::method_line() const {
  char b[200];
  const char* s = options_.sampling == Sampling::uniform ? "uniform" : options_.sampling == Sampling::paper ? "paper" : "adaptive";
  if (options_.sampling == Sampling::uniform)
    std::snprintf(b, sizeof b, "uniform step %.4g m", options_.step_m.value_or(options_.exaggeration * scene_.min_interval() / options_.sf));
  else
    std::snprintf(b, sizeof b, "%s%s sf %.4g", s, layer_step_root() ? " root" : "", options_.sf);  // root: --layer-step
  char c[300];
  std::snprintf(c, sizeof c, "%s | %s | %s | L %.3g | depth x%.4g", b,
                options_.proxy == ProxyKind::minimal ? "minimal proxy" : "shell proxy",
                options_.interp == Interp::seabed ? "seabed" : "trilinear", nonlinear_L(), options_.exaggeration);
  return c;
}

double Renderer::draw(const Camera& camera, int width, int height) {
  const auto started = std::chrono::steady_clock::now();
  if (built_exaggeration_ != options_.exaggeration || built_proxy_ != options_.proxy || !proxy_.vao) build_meshes();
  ensure_targets(width, height);
  frame_ = camera_frame(camera, scene_.earth_radius_m, width, height);
  update_bricks(width, height);
  // No brick: the volume texture draws, uploaded now if no frame has drawn from it yet; that
  // upload is the load's (before the frames where bricks cannot draw), not the frame's time.
  const auto uploading = std::chrono::steady_clock::now();
  const bool upload = !floor_drawn_ && !volume_tex_;
  if (upload) ensure_volume_texture();
  // Drawn only while the floor streams in (update_bricks), no view without bricks, in a scene of
  // one step: freed once the floor is whole. Where steps change, each reloads the texture in place.
  if (upload) volume_for_floor_ = bricks_pending_ && options_.tween == 0 && (!scene_.time || scene_.time->steps.size() < 2);
  const auto uploaded = upload ? std::chrono::steady_clock::now() - uploading : std::chrono::steady_clock::duration{};
  build_programs();  // after the bricks: BRICKS
  const dmat4 view = view_matrix(frame_, origin_), proj = projection_matrix(frame_);
  glViewport(0, 0, width, height);
  draw_surfaces(view, proj);
  draw_proxy(view, proj);
  draw_volume(width, height);
  glFinish();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started - uploaded).count();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl("drawing a frame");
  return ms;
}

// The light, from above the scene and over the viewer's left shoulder.
dvec3 Renderer::light_direction() const {
  const dvec3 vertical = normalize(origin_);
  return normalize(vertical * 0.8 + frame_.back * 0.4 - frame_.right * 0.35 + frame_.up * 0.35);
}

// (1) Terrain: colour, distance from the eye and land flag, with a depth test. The globe round
// it is met per pixel in pass (3) (shaders/pixel.glsl, globe_hit).
void Renderer::draw_surfaces(const dmat4& view, const dmat4& proj) {
  glBindFramebuffer(GL_FRAMEBUFFER, surface_fbo_);
  const float zero[4] = {0, 0, 0, 0}, far_hit[4] = {kFar, 0, 0, 0}, one = 1.0f;
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, far_hit);
  glClearBufferfv(GL_DEPTH, 0, &one);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const GLuint p = terrain_prog_;
  setmat(p, terrain_u_.camera.originToEye, view);
  setmat(p, terrain_u_.camera.eyeToClip, proj);
  set3f(p, terrain_u_.lightEarth, light_direction());
  if (options_.terrain && terrain_.vao) {
    glUseProgram(terrain_prog_);
    draw_in_parts(terrain_);
  }
  glDisable(GL_DEPTH_TEST);
}

// (2) Ray entry (nearest front face) and exit (farthest back face) of the proxy; every pixel
// it covers gets a depth below 1, for draw_volume.
void Renderer::draw_proxy(const dmat4& view, const dmat4& proj) {
  glBindFramebuffer(GL_FRAMEBUFFER, proxy_fbo_);
  const float entry_clear[4] = {kFar, 0, 0, 0}, exit_clear[4] = {-kFar, 0, 0, 0}, one = 1.0f;
  glClearBufferfv(GL_COLOR, 0, entry_clear);
  glClearBufferfv(GL_COLOR, 1, exit_clear);
  glClearBufferfv(GL_DEPTH, 0, &one);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE);
  glBlendEquationi(0, GL_MIN);
  glBlendEquationi(1, GL_MAX);
  glFrontFace(proxy_.clockwise ? GL_CW : GL_CCW);
  setmat(proxy_prog_, proxy_u_.originToEye, view);
  setmat(proxy_prog_, proxy_u_.eyeToClip, proj);
  glUseProgram(proxy_prog_);
  draw_in_parts(proxy_);
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glFrontFace(GL_CCW);
}

// (3) Ray casting between entry and exit, composited over the surfaces: background.frag where
// the proxy pass wrote no depth (its triangle at depth 1, GL_LEQUAL), raycast.frag where it did
// (GL_GREATER), so each pixel meets its surface once. llvmpipe skips a fragment shader where the
// early depth test fails, but runs one that returns early to the end, every branch on all its
// SIMD lanes: on every pixel the ray caster cost the North Atlantic's 1280x720 frame 35 ms where
// no ray entered the volume.
void Renderer::draw_volume(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, volume_fbo_);
  // Texture units as the shaders' layout(binding = N) declare them.
  GLuint units[] = {entry_tex_,   exit_tex_, surface_color_tex_, surface_hit_tex_, volume_tex_, depthid_tex_, dem_tex_, transfer_tex_,
                    volume_next_tex_ ? volume_next_tex_ : volume_tex_};
  glBindTextures(0, 9, units);
  update_transfer_table();
  if (options_.preintegrate) glBindTextureUnit(10, preint_tex_);
  glBindTextureUnit(11, pool_tex_ ? pool_tex_ : volume_tex_);
  glBindTextureUnit(14, pool_next_tex_ ? pool_next_tex_ : (pool_tex_ ? pool_tex_ : volume_tex_));
  if (pages_tex_) glBindTextureUnit(12, pages_tex_);
  if (skips()) {
    update_occupancy();
    glBindTextureUnit(9, occupancy_tex_);
    if (brick_occupancy_tex_) glBindTextureUnit(13, brick_occupancy_tex_);
  }
  const int g = options_.globe ? 1 : 0;
  set_volume_uniforms(background_prog_[g], background_u_[g], width, height);
  set_volume_uniforms(raycast_prog_, raycast_u_, width, height);
  glBindVertexArray(empty_vao_);
  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  glUseProgram(background_prog_[g]);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthFunc(GL_GREATER);
  glUseProgram(raycast_prog_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);
}

void Renderer::set_volume_uniforms(unsigned p, const RaycastUniforms& u, int width, int height) {
  const double K = options_.exaggeration;
  const Variable& var = variable();
  set1f(p, u.tween, volume_next_tex_ ? tween_u_ : 0.0);
  set1i(p, u.macro, kMacro);
  const std::array<float, 2> next = volume_next_tex_ ? volume_next_scale_ : volume_scale_;
  glProgramUniform4f(p, u.volumeScale, volume_scale_[0], volume_scale_[1], next[0], next[1]);
  set3d(p, u.eyeEarth, frame_.eye);
  set3d(p, u.right, frame_.right);
  set3d(p, u.up, frame_.up);
  set3d(p, u.back, frame_.back);
  glProgramUniform2d(p, u.tanHalfFov, frame_.tan_half_fov_y * frame_.aspect, frame_.tan_half_fov_y);
  set2f(p, u.viewport, width, height);
  glProgramUniform1d(p, u.earthRadius, scene_.earth_radius_m);
  set3d(p, u.originEarthD, origin_);
  set3f(p, u.originEarth, origin_);
  set1f(p, u.exaggeration, K);
  set1f(p, u.west, scene_.longitude_seam());
  const ColourRange range = colour_range(var, options_);
  set2f(p, u.valueRange, range.min, range.max);
  set1f(p, u.sf, options_.sf);
  set1f(p, u.layerRoot, layer_root());
  set1f(p, u.step, options_.step_m.value_or(K * scene_.min_interval() / options_.sf));
  set1f(p, u.dsRef, opacity_reference_length(K, scene_.depth_max()));
  set1f(p, u.minStep, 1e-3 * K * scene_.min_interval());
  set1i(p, u.maxSamples, kMaxSamples);
  set1f(p, u.rateThreshold, options_.rate_threshold);
  set2f(p, u.cellAngle, radians(std::fabs(scene_.lon.step)), radians(std::fabs(scene_.lat.step)));
  set1f(p, u.gridBlock, grid_.lod());
  set3f(p, u.background, kBackground);
  set3f(p, u.lightEarth, light_direction());
  const Region& d = scene_.data;
  set4f(p, u.region, d.west, d.south, d.east, d.north);
  set1f(p, u.depthidResolution, scene_.depthid.resolution_m);
  const RegularAxis none{0, 1, 1};
  const RegularAxis dlon = scene_.dem ? scene_.dem->lon : none, dlat = scene_.dem ? scene_.dem->lat : none;
  set4f(p, u.demAxes, dlon.first, dlon.step, dlat.first, dlat.step);
  set4f(p, u.gridAxes, grid_.lon.first, grid_.lon.step, grid_.lat.first, grid_.lat.step);
  glProgramUniform3i(p, u.gridSize, grid_.lon.size(), grid_.lat.size(), static_cast<int>(scene_.depths_m.size()));
  set4f(p, u.sceneAxes, scene_.lon.first, scene_.lon.step, scene_.lat.first, scene_.lat.step);
  glProgramUniform2i(p, u.sceneSize, scene_.lon.size(), scene_.lat.size());
  glProgramUniform3i(p, u.poolSize, pool_size_[0], pool_size_[1], pool_size_[2]);
  set1i(p, u.poolColumns, pool_columns_);
  std::vector<float> depths(scene_.depths_m.begin(), scene_.depths_m.end());
  glProgramUniform1fv(p, u.depths, static_cast<GLsizei>(depths.size()), depths.data());
}

Image Renderer::read_image(FrameStats& st) {
  const int w = width_, h = height_;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  Image img;
  img.width = w;
  img.height = h;
  std::vector<std::uint8_t> flipped(n * 4);
  glGetTextureImage(color_tex_, 0, GL_RGBA, GL_UNSIGNED_BYTE, static_cast<GLsizei>(flipped.size()), flipped.data());
  img.rgba.resize(n * 4);
  for (int y = 0; y < h; ++y)
    std::memcpy(&img.rgba[static_cast<std::size_t>(y) * w * 4], &flipped[static_cast<std::size_t>(h - 1 - y) * w * 4], w * 4);
  std::vector<float> aux(n * 4), hit(n * 2), entry(n);
  glGetTextureImage(aux_tex_, 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(aux.size() * 4), aux.data());
  glGetTextureImage(surface_hit_tex_, 0, GL_RG, GL_FLOAT, static_cast<GLsizei>(hit.size() * 4), hit.data());
  glGetTextureImage(entry_tex_, 0, GL_RED, GL_FLOAT, static_cast<GLsizei>(entry.size() * 4), entry.data());
  check_gl("reading the frame back");
  st = FrameStats{};
  double sum = 0;
  const long double R = scene_.earth_radius_m, K = options_.exaggeration;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * w + x;
      const float samples = aux[4 * i], alpha = aux[4 * i + 1];
      if (samples > 0) {
        ++st.covered_pixels;
        sum += samples;
        st.samples_max = std::max<double>(st.samples_max, samples);
      }
      if (alpha > 1.0f / 255.0f) ++st.volume_pixels;
      if (alpha > 0.5f) ++st.opaque_pixels;
      const bool land = hit[2 * i + 1] > 0.5f && hit[2 * i] < kFar;
      if (land) {
        ++st.land_pixels;
        if (alpha > 1.0f / 255.0f) ++st.land_pixels_with_volume;
      }
      const float s = aux[4 * i + 3];
      if (s >= 0 && options_.exaggeration == 1.0) {
        // The same ray as the shader's, in long double.
        const dvec3 d = pixel_ray(frame_, x + 0.5, y + 0.5, w, h);
        const long double t = static_cast<long double>(entry[i]) + s;
        const long double px = frame_.eye.x + t * d.x, py = frame_.eye.y + t * d.y, pz = frame_.eye.z + t * d.z;
        const long double hexact = R - std::sqrt(px * px + py * py + pz * pz);
        const long double exact = hexact > 0 ? hexact / K : hexact;
        st.depth_max_error_m = std::max<double>(st.depth_max_error_m, std::fabs(static_cast<long double>(aux[4 * i + 2]) - exact));
        const float fx = static_cast<float>(px), fy = static_cast<float>(py), fz = static_cast<float>(pz);
        const float naive = static_cast<float>(R) - std::sqrt(fx * fx + fy * fy + fz * fz);
        st.depth_naive_float_max_error_m = std::max<double>(st.depth_naive_float_max_error_m, std::fabs(naive - exact));
        ++st.depth_checked;
      }
    }
  st.samples_mean = st.covered_pixels ? sum / st.covered_pixels : 0;
  return img;
}

}  // namespace ocast::render
