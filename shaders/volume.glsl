// SPDX-License-Identifier: MIT
// Reconstruction of the scalar field at (lon, lat, depth). Outside symbols: defines.glsl.
// Uniforms set by Renderer::set_volume_uniforms (renderer/gl/renderer.cpp), samplers bound by
// Renderer::draw_volume. Defines (required): INTERP (INTERP_SEABED: bilinear over valid
// neighbours, linear between layers, seabed rule; INTERP_TRILINEAR: the paper's conventional
// baseline, plain weights, no-data cells read as the texture minimum, no seabed test); HAS_DEM 0/1;
// TWEEN 0/1 (1: the value between two time steps, u_volume's and u_volumeNext's, at u_tween);
// BRICKS 0/1 (1: the view's cells as bricks over the floor's, u_pool through u_pages, and not
// u_volume; with TWEEN the next step's in u_poolNext, slot for slot).
#ifndef OCAST_VOLUME_GLSL
#define OCAST_VOLUME_GLSL
#include "defines.glsl"
#if !defined(INTERP) || !defined(HAS_DEM) || !defined(TWEEN) || !defined(BRICKS)
#error "volume.glsl needs INTERP, HAS_DEM, TWEEN and BRICKS"
#endif

// RG16 (unorm), premultiplied: r = valid x (value - min) / span, g = valid, with the step's
// (min, span) in u_volumeScale. A linear-filtered fetch at (x, y, layer k + w) gives the
// valid-weighted sums over the eight cells around the sample: r / g is the valid-renormalized
// trilinear value.
layout(binding = 4) uniform sampler3D u_volume;
#if TWEEN
layout(binding = 8) uniform sampler3D u_volumeNext;  // the next time step, as u_volume
uniform float u_tween;                                // 0: u_volume's step .. 1: u_volumeNext's
#endif
uniform vec4 u_volumeScale;       // min, span of u_volume's values; the same for u_volumeNext
// RGBA32F: the layer L at or above the texel's depth and the depths (m) of L, L + 1 and L + 2
// (past the last layer, one more of the last interval each); texel = depth / resolution.
layout(binding = 5) uniform sampler1D u_depthid;
uniform float u_depthidResolution;
layout(binding = 6) uniform sampler2D u_dem;      // R32F elevation (m), linear filtering
uniform vec4 u_demAxes;           // lon first, lon step, lat first, lat step
uniform vec4 u_gridAxes;          // same for the data grid
uniform ivec3 u_gridSize;         // lon count, lat count, layers
// Bricks (Renderer::update_bricks, renderer/cpu/bricks.hpp): where the volume is drawn as
// blocks, the cells the view sees at the level each place needs, over the floor (a coarse
// level's bricks over the whole scene, the volume texture's blocks where those are a power of
// two). u_pages has a texel per kBrick x kBrick scene cells: 1 + the pool slot of the finest
// brick drawn over them (never 0 with BRICKS: the floor's is there) and its level l (blocks of
// 2^l cells). Slot s holds, as u_volume does, level l's cells from bx kBrick - 1 to
// bx kBrick + kBrick at texel (s % u_poolColumns, s / u_poolColumns) x (kBrick + 2). So a sample
// takes one fetch from the pool alone: llvmpipe runs both sides of a branch, and u_volume's
// fetch beside the brick's, where page 0 drew from u_volume before the floor, cost a sixth of
// the frame on the benchmark's scene capped at 256 (README). Without BRICKS (no brick drawn)
// u_volume alone.
const int kBrick = 32;            // render::kBrick
const int kBrickMacro = 8, kBrickMacros = kBrick / kBrickMacro;  // render::kBrickMacro(s): skipping's macrocells in a brick
layout(binding = 11) uniform sampler3D u_pool;
layout(binding = 12) uniform usampler2D u_pages;
#if TWEEN
layout(binding = 14) uniform sampler3D u_poolNext;
#endif
uniform vec4 u_sceneAxes;         // as u_gridAxes, for the scene's cells
uniform ivec2 u_sceneSize;        // its lon and lat cells
uniform ivec3 u_poolSize;         // texels
uniform int u_poolColumns;
const int kMaxLayers = 256;
uniform float u_depths[kMaxLayers];

uniform float u_gridBlock;        // the volume texture's block side in scene cells (VolumeGrid::lod)

// Scene cell coordinates of (lon, lat): cell i's centre at i.
vec2 scene_coords(vec2 ll) { return (ll - u_sceneAxes.xz) / u_sceneAxes.yw; }
// p: scene cell coordinates of (lon, lat) from the first cell's corner, clamped to the cells.
vec2 scene_cell(vec2 ll) { return clamp(scene_coords(ll), vec2(0.0), vec2(u_sceneSize) - 1.0) + 0.5; }

// The page table's texel over (lon, lat): slot + 1 (0: no brick) and level; (0, 0) without
// BRICKS. The ray caster fetches it once per sample for both block_side and field_sample.
uvec2 brick_page(vec2 ll) {
#if BRICKS
  return texelFetch(u_pages, ivec2(scene_cell(ll)) / kBrick, 0).rg;
#else
  return uvec2(0u);
#endif
}

// The side, in scene cells, of the cells that draw where `page` (brick_page) is: the brick's
// blocks with BRICKS, else the volume texture's (the adaptive step follows it).
float block_side(uvec2 page) {
#if BRICKS
  return float(1 << int(page.g));
#else
  return u_gridBlock;
#endif
}

// Seabed depth (m, positive down) under (lon, lat).
float seabed_depth(vec2 ll) {
#if HAS_DEM
  vec2 uv = (ll - u_demAxes.xz) / u_demAxes.yw;
  uv = (uv + 0.5) / vec2(textureSize(u_dem, 0));
  return -texture(u_dem, uv).r;
#else
  return 1e30;
#endif
}

// The layer at or above `depth` and its bounds: its depth and the next layer's (past the last
// layer, its depth plus the last interval), so the interval is bounds.y - bounds.x. One fetch
// from the depth-identification texture, whose layer is the one at or above the texel's first
// depth: the next one where that starts inside the texel. (A depth above the texel's layer
// only by float rounding takes that layer, at field_sample's clamped weight 0.)
int layer_index(float depth, out vec2 bounds) {
  int t = clamp(int(depth / u_depthidResolution), 0, textureSize(u_depthid, 0) - 1);
  vec4 id = texelFetch(u_depthid, t, 0);
  int k = int(id.r + 0.5);
  bool next = k + 1 < u_gridSize.z && depth >= id.b;
  bounds = next ? id.ba : id.gb;
  return k + int(next);
}

// One step's value at cell coordinates xy of a texture of `size` cells between layers k and
// k + 1 (weight w of k + 1): one linear-filtered fetch, r / g, the trilinear value over the valid
// ones of the eight cells around the sample (ocast-reference's Reference::sample); false where
// none is valid (seabed interpolation): where the valid corners' weight is 1e-7 or less, about
// float's epsilon (the reference's threshold is 1e-9). At 1e-6 a ray running along a cell's
// reach within 1e-4 cells of its edge saw a gap where the reference has water: Levitus TEMP over
// the Arctic under 0-0.3:0.5, 320x180, a pixel 115 levels off (57.21 dB), now 2 levels (65.52);
// Levitus SALT round Antarctica under 0.9-1:1 at sf 64, the shell, 43.24 to 46.18 dB. Near such
// an edge the weight is a few float steps of the texel coordinate, which a brick in another pool
// slot rounds otherwise: at 1e-8 and below, 6 to 8 limb pixels capped at 32 came up to 4 levels
// off the uncapped image (cli.render_globe). scale: the step's min, span.
bool step_value(sampler3D volume, vec3 size, vec2 scale, vec2 xy, int k, float w, out float value) {
  vec2 rg = texture(volume, (vec3(xy, float(k) + w) + 0.5) / size).rg;
  value = scale.x;
#if INTERP == INTERP_SEABED
  if (rg.g <= 1e-7) return false;
  value += scale.y * min(rg.r / rg.g, 1.0);
#else
  value += scale.y * rg.r;  // plain weights: a missing cell counts as the minimum
#endif
  return true;
}

// The depth (m) where the water under (lon, lat) ends: the seabed (with INTERP_SEABED) or the
// last layer, whichever is shallower.
float water_bottom(vec2 ll) {
  float bottom = u_depths[u_gridSize.z - 1];
#if INTERP == INTERP_SEABED
  bottom = min(bottom, seabed_depth(ll));
#endif
  return bottom;
}

#if TWEEN
// The value between the two steps at u_tween, from `now`'s texels and `next`'s at the same place,
// each with its own validity: a cell valid in one step only takes the nearer step's rule.
bool tween_value(sampler3D now, sampler3D next, vec3 size, vec2 xy, int k, float w, out float value) {
  float a, b;
  bool va = step_value(now, size, u_volumeScale.xy, xy, k, w, a), vb = step_value(next, size, u_volumeScale.zw, xy, k, w, b);
  value = 0.0;
  if (va && vb) { value = mix(a, b, u_tween); return true; }
  if (va && u_tween < 0.5) { value = a; return true; }
  if (vb && u_tween >= 0.5) { value = b; return true; }
  return false;
}
#endif

const float kOutside = -3e38;      // field_sample's bottom outside the grid
// Where field_sample takes the scene's cells to end, in scene cell coordinates: a cell's half
// beyond the first centre and the last, and a thousandth (kSceneLo, u_sceneSize + kSceneHi).
const float kSceneLo = -0.501, kSceneHi = -0.499;

// Field value at (lon, lat, depth), with k the layer at or above the depth clamped to the layers
// and its bounds (layer_index's, which the caller also needs for its step) and page
// brick_page(ll); false where the sample must not contribute. bottom: water_bottom(ll) inside
// the grid (negative under land), kOutside outside it; a false return with depth >= bottom >
// kOutside is a sample in the rock, under land or below the last layer.
bool field_sample(vec2 ll, float depth, int k, vec2 bounds, uvec2 page, out float value, out float bottom) {
  value = 0.0;
  bottom = kOutside;
  // Inside the scene's cells, whatever blocks the volume texture holds (a block's tolerance was
  // f times a cell's, and drew water up to 0.002 f degrees past the data's edge: round the pole
  // on the atlas's 2-degree globe capped at 32 texels, 15 pixels up to 4 levels off the uncapped
  // image). Tolerances absorb the rounding of samples taken exactly on the proxy's walls and top.
  vec2 cell = scene_coords(ll);
  if (any(lessThan(cell, vec2(kSceneLo))) || any(greaterThan(cell, vec2(u_sceneSize) + kSceneHi))) return false;
  vec2 xy = (ll - u_gridAxes.xz) / u_gridAxes.yw;
  vec2 size = vec2(u_gridSize.xy);
  bottom = water_bottom(ll);
  if (depth < -0.05 || depth >= bottom) return false;  // no sample below the seabed ever contributes
  depth = max(depth, 0.0);
  xy = clamp(xy, vec2(0.0), size - 1.0);
  float w = 0.0;
  if (k + 1 < u_gridSize.z) w = clamp((depth - bounds.x) / (bounds.y - bounds.x), 0.0, 1.0);
#if BRICKS
  // A level-l cell spans 2^l scene cells.
  vec2 p = scene_cell(ll);
  ivec2 tile = ivec2(p) / kBrick;
  int slot = int(page.r) - 1, level = int(page.g);
  vec2 at = vec2(ivec2(slot % u_poolColumns, slot / u_poolColumns) * (kBrick + 2) - (tile >> level) * kBrick) + p / float(1 << level) + 0.5;
#if TWEEN
  return tween_value(u_pool, u_poolNext, vec3(u_poolSize), at, k, w, value);
#else
  return step_value(u_pool, vec3(u_poolSize), u_volumeScale.xy, at, k, w, value);
#endif
#elif TWEEN
  return tween_value(u_volume, u_volumeNext, vec3(u_gridSize), xy, k, w, value);
#else
  return step_value(u_volume, vec3(u_gridSize), u_volumeScale.xy, xy, k, w, value);
#endif
}

#endif
