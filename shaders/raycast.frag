#version 450 core
// SPDX-License-Identifier: MIT
// Ray casting between the proxy's entry and exit distances, composited over the surface the pixel
// sees (pixel.glsl), on the pixels the proxy pass drew (background.frag draws the rest). Outside
// symbols: volume.glsl (field_sample, layer_index), transfer.glsl (transfer), geo.glsl (lon_lat),
// pixel.glsl (pixel_ray, pixel_surface), defines.glsl. Uniforms set by
// Renderer::set_volume_uniforms (renderer/gl/renderer.cpp). Defines (required): SAMPLING
// (SAMPLING_UNIFORM, _PAPER or _ADAPTIVE); REFINE 0/1 (change-rate refinement, adaptive only);
// OPACITY_CORRECTION 0/1; SKIP 0/1 (step over the macrocells the transfer function hides, and with
// SAMPLING_ADAPTIVE shorten the step where its opacity changes over a macrocell's values: the host
// asks for it where the transfer function is not one constant on [0, 1], and never while tweening);
// PREINT 0/1 (each segment between two samples from the pre-integrated table; the host then leaves
// OPACITY_CORRECTION 0, as the segment's length scales it); TFEDGE 0/1 (adaptive only: halve the
// step where the transfer function's opacity turns about 0 (kShown) or stops being so between two
// samples, as at a gap, and before the rock or the ray's exit; the host asks for it where the
// function is so somewhere on [0, 1] and not everywhere); GLOBE 0/1 (the globe round the region
// under the volume, globe_hit); and volume.glsl's.
#extension GL_ARB_gpu_shader_fp64 : enable
#include "defines.glsl"
#if !defined(SAMPLING) || !defined(REFINE) || !defined(OPACITY_CORRECTION) || !defined(SKIP) || !defined(PREINT) || !defined(TFEDGE) || !defined(GLOBE)
#error "raycast.frag needs SAMPLING, REFINE, OPACITY_CORRECTION, SKIP, PREINT, TFEDGE and GLOBE"
#endif
#include "geo.glsl"
#include "pixel.glsl"
#include "volume.glsl"
#include "transfer.glsl"

// A gap's step ends just past the box of the eight cells it read (box_step), so that water across
// the corner of a cell's reach between two gaps is sampled: with the transfer function's edges,
// and with adaptive sampling where no DEM ends the water (where one does, such corners lie under
// the seabed: Levitus with ETOPO5 over the North Atlantic 0.004 dB, the benchmark's hycom40 the
// same image byte for byte, for 6 to 11% more frame time on llvmpipe, which runs the box's code
// at every sample; without one, Levitus SALT round Antarctica with the default function 57.07 to
// 62.96 dB at sf 4 through the shell, 58.08 to 63.41 through the minimal proxy, for 11 to 17%
// more, where sf 8 without it gives 62.35 for twice the samples).
#define GAP_BOX (TFEDGE || (SAMPLING == SAMPLING_ADAPTIVE && INTERP == INTERP_SEABED && !HAS_DEM))

layout(binding = 0) uniform sampler2D u_entry;         // R32F distance from the eye, 3e38 = none
layout(binding = 1) uniform sampler2D u_exit;          // R32F, -3e38 = none

uniform dvec3 u_originEarthD;
uniform vec3 u_originEarth;
uniform float u_exaggeration;     // render depth = exaggeration * true depth below the surface
uniform float u_west;
uniform vec2 u_valueRange;        // colour-mapping min, max
uniform float u_sf;
uniform float u_step;             // uniform sampling step (render metres)
uniform float u_dsRef;            // reference length of the transfer function's opacities
uniform float u_layerRoot;        // adaptive: > 0, the step's D_n is sqrt(D_n) times it (Renderer::layer_root); 0: D_n
uniform float u_minStep;
uniform int u_maxSamples;
uniform float u_rateThreshold;    // change of V between samples that halves the step
// Early ray termination: what is left behind weighs at most 1 - kOpaque, a fortieth of an 8-bit
// level (at 0.995 a ray stopped up to 1.3 levels short of what lies behind: an opaque warm pool's
// gap to the reference, which grew as the step shrank and each sample overshot 0.995 less).
const float kOpaque = 0.9999;
uniform vec2 u_cellAngle;         // the scene's |lon step|, |lat step| in radians (x block_side: what draws there)
uniform vec3 u_background;

// Transfer-function skipping: RGBA8 per macrocell of u_macro x u_macro cells of one layer interval,
// R 0 where the transfer function hides every value it can produce, else the factor (at most 1)
// its step is scaled by where the opacity changes over those values (Renderer::update_occupancy),
// G the bits of the neighbours hidden in all layers of its hidden run, B and A that run's first
// and last layer (with_hidden_neighbours; hidden_stack reads them).
// Where a brick draws (BRICKS), the same per pool slot, layer and macrocell (mx, my) of the
// brick's kBrickMacros x kBrickMacros at texel ((slot % u_poolColumns) kBrickMacros + mx,
// (slot / u_poolColumns) kBrickMacros + my, layer) of u_brickOccupancy, its box never wider than
// the page-table texel's kBrick x kBrick scene cells (a coarse brick's range does not bound the
// finer ones drawn beside it).
#if SKIP
layout(binding = 9) uniform sampler3D u_occupancy;
uniform int u_macro;
#if BRICKS
layout(binding = 13) uniform sampler3D u_brickOccupancy;
#endif
#endif

layout(location = 0) out vec4 out_color;
layout(location = 1) out vec4 out_aux;  // samples, volume opacity, debug depth, debug s

// The rates of lon and lat (degrees per render metre) along the ray at an Earth-centred point.
vec2 lon_lat_rate(vec3 positionEarth, float r, vec3 dir) {
  float rxy2 = dot(positionEarth.xy, positionEarth.xy);
  vec2 dll = vec2((positionEarth.x * dir.y - positionEarth.y * dir.x) / rxy2,
                  (dir.z - positionEarth.z * dot(positionEarth, dir) / (r * r)) / sqrt(rxy2));
  return dll * kDegrees;
}

// How far the ray goes from xy at `rate` (per render metre) before it leaves the box from lo to
// hi, along each axis.
vec2 axis_exits(vec2 xy, vec2 lo, vec2 hi, vec2 rate) {
  return mix((lo - xy) / min(rate, -1e-20), (hi - xy) / max(rate, 1e-20), greaterThan(rate, vec2(0.0)));
}

// How far the ray goes on from (lon, lat) before it leaves the scene's cells as field_sample
// bounds them (a cell's half beyond the outer centres and its thousandth: a sample it finds wet
// never has less than no water ahead), linear from the rates at the point; not across a scene
// that goes all the way round, whose seam is no edge. The last sample's step keeps the water to
// the ray's exit, and that can lie past the data's edge: the shell's walls along parallels
// stand a little outside it, so that their chords cut none of it. Round Antarctica (the
// shell's 50S wall up to 3.8 km north of the data) the rays leaving through the data's edge
// drew the strip as water: at 160x90, 22 pixels 3 to 5 levels brighter than the reference.
// finish_ray ends the last step here, once a ray: none, 56.01 to 56.48 dB, no frame time
// measurable. (At the half exactly, the reference's edge, 2 pixels of the benchmark's hycom10
// went 2-4 levels dark, 75.82 to 75.45 dB: rays grazing the data's west edge, whose float
// position lies 9e-4 cells west of the reference's.)
float data_reach(vec3 positionEarth, float r, vec3 dir, vec2 ll) {
  vec2 cell = scene_coords(ll), rate = lon_lat_rate(positionEarth, r, dir) / u_sceneAxes.yw;
  vec2 t = axis_exits(cell, vec2(kSceneLo), vec2(u_sceneSize) + kSceneHi, rate);
  if (abs(u_sceneAxes.y) * float(u_sceneSize.x) >= 359.999) t.x = 3e38;
  return max(min(t.x, t.y), 0.0);
}

#if SKIP || GAP_BOX
// The two s where the ray is at true depth d (m, below the surface), nearer first, or 3e38 for
// both where it never gets that deep: |P_e + s dir| = R - K d, that is s^2 + 2 b s + c = 0 with
// c = (K d - h_e)(|P_e| + R - K d), in the form without cancellation (h_e, b and |P_e| as in
// main). Depth rises up to s = -b, where the ray passes nearest the centre, and falls after it.
vec2 depth_crossings(float d, float hEntry, float b, float rEntry, float R) {
  float hd = u_exaggeration * d;
  float c = (hd - hEntry) * (rEntry + R - hd);
  float disc = b * b - c;
  if (disc < 0.0) return vec2(3e38);
  float q = -b + (b < 0.0 ? sqrt(disc) : -sqrt(disc));  // -b +- sqrt, the larger in size
  float s1 = q, s2 = q != 0.0 ? c / q : 0.0;
  return vec2(min(s1, s2), max(s1, s2));
}

// Where the ray leaves the box from lo to hi in xy's cells (`unit` degrees a side) between the
// layer bounds, from the sample at s: across the cells (x, y) from the rates of lon and lat along
// the ray at the sample, linear, and to the bounds exactly (z); rate: cells per render metre.
// The sample lies between the bounds (layer_index's k), so the ray leaves through the top where
// it rises back through it (the later crossing, now at the latest: no crossing at all is the
// sample's rounding) and through the bottom only while it sinks (before s = -b) towards it. Told
// apart by the crossings' order, not by where they lie against s: at s of 1e7 render metres (a
// ray through the Earth to the shell's far side) a float root is metres off, and a root that fell
// more than the metre once allowed behind a sample rising through the last layer's top sent the
// ray on as if it never left that layer, across a hidden box whose layers above held water.
vec3 box_exit(vec3 positionEarth, float r, vec3 dir, vec2 xy, vec2 lo, vec2 hi, vec2 unit, int k, vec2 bounds, float s,
              float hEntry, float b, float rEntry, out vec2 rate) {
  rate = lon_lat_rate(positionEarth, r, dir) / unit;
  vec2 t = axis_exits(xy, lo, hi, rate);
  float R = float(u_earthRadius);
  float top = depth_crossings(bounds.x, hEntry, b, rEntry, R).y, sz = top < 3e38 ? max(top, s) : s;
  if (k + 1 < u_gridSize.z && s < -b) sz = min(sz, max(depth_crossings(bounds.y, hEntry, b, rEntry, R).x, s));
  return vec3(t, sz - s);
}

// The step from the sample to just past box_exit's nearest face: a thousandth of a cell past a
// cell's face, a render metre past a layer bound, at least a render metre. (A metre past a
// face, a sample on Levitus's 1-degree cells read x = 96.00000, the face itself, where the
// box's far corners weigh nothing; a float cell coordinate near 4,000 rounds to 2.4e-4.)
float past_exit(vec3 t, vec2 rate) {
  vec2 cells = t.xy + 1e-3 / max(abs(rate), vec2(1e-20));
  return max(min(min(cells.x, cells.y), t.z + 1.0), 1.0);
}
#endif

#if SKIP
// The occupancy texel of a macrocell in layer k: texel.xy in the brick pool's occupancy with
// BRICKS, else in the whole volume's (with_hidden_neighbours in renderer/cpu/bricks.hpp).
vec4 occupancy_texel(ivec2 texel, int k) {
#if BRICKS
  return texelFetch(u_brickOccupancy, ivec3(texel, k), 0);
#else
  return texelFetch(u_occupancy, ivec3(texel, k), 0);
#endif
}

// Where the macrocells are read: the occupancy of the macrocell holding the sample in layer k
// (where a brick is drawn, of the brick), 1 outside the cells, as a macrocell's bounds hold only
// the samples inside it. hidden where it is 0, and then box_step steps over it after the sample;
// `macro` its lower corner and side in its cells' units (the volume texture's texels, or with a
// brick the scene's cells from the first one's corner) and the bits of its hidden neighbours
// (with_hidden_neighbours in renderer/cpu/bricks.hpp; with a brick only those in its page texel,
// brick_occupancy_texels). Returns ds, with adaptive sampling shortened by the factor of a
// macrocell whose opacity changes.
float skip_scale(float ds, vec2 ll, int k, uvec2 page, out bool hidden, out vec4 macro, out ivec2 run) {
  vec2 xy = (ll - u_gridAxes.xz) / u_gridAxes.yw;
  ivec3 mc = ivec3(clamp(ivec2(floor(xy)) / u_macro, ivec2(0), textureSize(u_occupancy, 0).xy - 1), k);
  macro = vec4(vec2(mc.xy * u_macro), float(u_macro), 0.0);
  ivec2 texel = mc.xy;
  run = ivec2(k);
  float occupancy = 1.0;
  if (all(greaterThanEqual(xy, vec2(0.0))) && all(lessThan(xy, vec2(u_gridSize.xy)))) {
#if BRICKS
    {  // the brick's macrocell, within the page texel (the texel itself from level 2 on)
      int slot = int(page.r) - 1, level = int(page.g);
      vec2 p = scene_cell(ll);
      float side = float(min(kBrickMacro << level, kBrick));
      ivec2 m = clamp(ivec2(p / float(1 << level)) % kBrick / kBrickMacro, ivec2(0), ivec2(kBrickMacros - 1));
      macro.xyz = vec3(floor(p / side) * side, side);
      texel = ivec2(slot % u_poolColumns, slot / u_poolColumns) * kBrickMacros + m;
    }
#endif
    vec4 o = occupancy_texel(texel, k);
    occupancy = o.r;
    macro.w = round(o.g * 255.0);
    if (u_gridSize.z <= 256 && k + 1 < u_gridSize.z) run = ivec2(round(o.ba * 255.0));  // hidden_stack
  }
  hidden = occupancy == 0.0;
#if SAMPLING == SAMPLING_ADAPTIVE
  if (!hidden) return max(ds * occupancy, u_minStep);
#endif
  return ds;
}
#endif

// The ray's point at s (from the entry) in the Earth-centred frame, its distance r from the
// centre and its true depth below the surface (m; negative above it). |P(s)|^2 = |P_e|^2 +
// 2 s (P_e . d) + s^2, so h(s) = h_e - (2 s b + s^2) / (|P(s)| + |P_e|): no difference of two
// Earth-sized numbers.
float ray_depth(float s, vec3 entryOrigin, vec3 dir, float hEntry, float b, float rEntry, out vec3 positionEarth, out float r) {
  positionEarth = u_originEarth + (entryOrigin + dir * s);
  r = length(positionEarth);
  float h = hEntry - (2.0 * s * b + s * s) / (r + rEntry);
  return h > 0.0 ? h / u_exaggeration : h;
}

// The part of a step `segment` long from `depth` (m) that lies above `bottom` (field_sample's:
// the seabed or the last layer): the last sample above the seabed weighs only the water down to
// it, as the reference's sub-steps stop there (a full step counted rock as water, and brightened
// shallow seas: Yellow/Bohai's sf 20 image lay above the reference nearly everywhere).
float water_length(float segment, float depth, float bottom, vec3 dir, vec3 position, float r) {
  float fall = -dot(dir, position) / (r * u_exaggeration);  // depth (m) per unit of s
  return fall > 0.0 && depth + segment * fall > bottom ? max((bottom - depth) / fall, 0.0) : segment;
}

// The length a sample's point value stands for: trapezoid weights, half the step behind it
// (`behind`, 0 at the ray's entry and after a hidden macrocell) and half the water ahead, so the
// sum is second order in the step. A whole step ahead is first order and drew every scene
// brighter than ocast-reference by an error that shrank only as 1/sf (Yellow/Bohai: +0.26 of an
// 8-bit level on average at sf 4, +0.053 at sf 20). A step that ends the water (the seabed, the
// last layer, the ray's exit, at most the data's edge (data_reach): `whole`) keeps all of it, as
// nothing after it stands for it.
float trapezoid_length(float behind, float water, bool whole) {
  return behind + (whole ? water : 0.5 * water);
}

// The last sample, for settle: in the water (wet) or in the rock, its s and its depth below the
// bottom of the water there (g: negative in the water); in the water its V, the share behind it,
// its step, the water ahead of it to its own seabed (reach), whether that seabed ends the water
// within the step (ended) and whether the step ends the water at all (whole: ended, or the
// step reaches the ray's exit).
struct Edge {
  bool wet, rock, ended, whole;
  float s, g, v, behind, segment, reach;
};

// Composites the last sample (point values; with PREINT, preint_sample does, and this sets its
// front's water) once this sample says how far its water reaches: wet, this sample is in the
// water; rock, below the seabed or the last layer, or under land (where the bottom, the seabed,
// is above the surface: a coast crossed from under land was the trapezoid's half step, however
// near the coast lay to either sample); g, its depth below that bottom. The ray
// crosses the bottom where g, linear between the two samples, is 0, from each sample's own
// seabed, as the reference's sub-steps cut theirs. Into the rock, the last sample's water ends
// at the crossing (at its own seabed, taken for the whole step, it was off by up to the step
// over a sloping seabed, first order in it; a search for the crossing along the ray took six
// DEM reads, which llvmpipe's SIMD lanes made at every sample: four times the frame); out of the
// rock, the water behind this sample starts there; water again after a step that ended at the
// last sample's seabed (the seabed fell away under the step) is the trapezoid's again. Else the
// trapezoid's weights. False where the ray has turned opaque.
bool settle(bool wet, bool rock, float s, float g, inout Edge last, inout float behind, inout vec3 front, inout vec3 color,
            inout float alpha) {
#if INTERP == INTERP_SEABED
  float crossing = last.s + (s - last.s) * clamp(last.g / (last.g - g), 0.0, 1.0);
  if (wet && last.rock) behind = s - crossing;
#endif
  if (last.wet) {
    float ahead = trapezoid_length(0.0, last.reach, last.whole);
#if INTERP == INTERP_SEABED
    if (wet && last.ended) ahead = 0.5 * last.segment;
    if (rock) ahead = crossing - last.s;
#if PREINT
    if (wet && last.ended) front.yz = vec2(last.segment, 0.0);  // joined to this sample's segment
    if (rock) front.yz = vec2(ahead, 1.0);                      // all of it, to the crossing
#endif
#endif
#if !PREINT
    composite_point(last.v, (last.behind + ahead) / u_dsRef, color, alpha);
#endif
  }
  last.wet = false;
  last.rock = rock;
  if (rock) last.s = s;
  if (rock) last.g = g;
  return alpha <= kOpaque;
}

#if PREINT
// One sample's pre-integrated part (v = -1: none, a gap). front: the last sample's V (-1: none),
// its step, and 1 where that step ended the water. Between two samples the segment from the
// table; at a gap's ends the trapezoid's half steps as the sample's point value, as without
// pre-integration (a whole step into the gap from the sample before it, and none from the gap
// into the sample after it, drew every coast and wall first order in the step).
void preint_sample(float v, float water, bool whole, float behind, inout vec3 front, inout vec3 color,
                   inout float alpha) {
  if (v < 0.0) {
    composite_segment(front.x, -1.0, (front.z > 0.0 ? front.y : 0.5 * front.y) / u_dsRef, color, alpha);
    front.x = -1.0;
    return;
  }
  // The front's step ended its water at its seabed, yet this sample (a deeper column) has water:
  // the front keeps all its water and this sample starts afresh, as the trapezoid weighs them
  // (joined as one segment, the front had half its water and this sample half the front's).
  if (front.x >= 0.0 && front.z > 0.0) {
    composite_segment(front.x, -1.0, front.y / u_dsRef, color, alpha);
    front.x = -1.0;
  }
  if (front.x < 0.0) composite_segment(v, v, behind / u_dsRef, color, alpha);
  else composite_segment(front.x, v, front.y / u_dsRef, color, alpha);
  front = vec3(v, water, whole ? 1.0 : 0.0);
}
#endif

// Where a step from the water lands in a gap (no valid cell round the sample: land or the
// seabed in the data's own cells), the water ends somewhere in that step, and the trapezoid gave
// the last sample half of it, an error first order in the step at every coast. With adaptive
// sampling the step is halved towards the gap up to kEdgeSplits times (each half sampled: the
// first wet one goes on halving what is left), so the water's end is found to an eighth of the
// step; start_split does the same where the water starts after a gap. Levitus over the North
// Atlantic without a DEM, the volume alone at 640x360 against sf 64: 60.50 to 64.82 dB at sf 4
// and 50.77 to 53.20 at sf 1 (the water's end), then 66.78 and 54.24 (its start too), for 1.4%
// and 2.3% more samples and 5 to 7% more time a frame at 1280x720 (llvmpipe); with ETOPO5 and
// Natural Earth 10m, where the DEM ends most of the water, 62.51 to 63.13 and 52.25 to 52.46.
// (A gap's step to where the ray leaves the box of cells the gap reads, so that no water between
// two gaps is stepped over, gave another 2.1 and 1.2 dB without the DEM, 0.0 with it, for 8 to
// 10% more time with every transfer function: not kept then. With interval functions alone,
// where such water shows most, it is box_step's.)
const int kEdgeSplits = 3;
// TFEDGE: an opacity per reference length above this is shown (with OPACITY_CORRECTION the table's
// |log2(1 - a)|, about 1.44 a): less draws under 1/255 over 1e3 lengths. Renderer::tf_edges's too.
const float kShown = 1e-6;
const float kSplitFloor = 8.0;  // render metres: a step no longer is not searched

// The last sample's step cut to `segment`: its water and whether the water ends in it follow
// (with PREINT its front's too).
void shorten_step(float segment, inout Edge last, inout vec3 front) {
  last.segment = segment;
  last.reach = min(last.reach, segment);
  last.ended = last.reach < segment;
  last.whole = last.ended;
#if PREINT
  front.yz = vec2(last.reach, last.whole ? 1.0 : 0.0);
#endif
}

// The step while edge_split halves towards a gap met at split.y: at most half the way there,
// all of it once the halvings are spent.
float split_segment(float segment, float s, vec3 split) {
  if (split.y >= 3e38) return segment;
  return min(segment, split.x < float(kEdgeSplits) ? 0.5 * (split.y - s) : split.y - s);
}

// Whether the ray goes back to the middle of the last step, from this sample at s: a gap (no
// valid cell round it; main passes a sample past the data's edge as one too, as the shell's
// wall stands a little outside the data: round Antarctica under the warm pool rays that left
// the data's north edge as the water turned warm drew the background, 42.07 to 44.38 dB at sf
// 4, and with the default function the water there ended half a step short, at 160x90 19
// pixels 3 to 5 levels darker than the reference, 55.68 to 56.01 dB) after one in the water,
// or with TFEDGE rock after the water (the edge can lie before the seabed or the last layer)
// or water the transfer function hides (opacity kShown or less) after water it shows or the
// other way round, with halvings left. Then s and behind are this sample's new place and
// share. split: the halvings so far (x), where the gap or the
// edge was met (y) and whether the last sample in the water was shown (z); a wet sample while
// splitting is a halving too (its step halves what is left to the gap), and the one at the edge
// ends the search. An interval transfer function's edge is the coast's error again: the sample on its
// shown side stood for half the step, wherever in the step the edge lay (the atlas's January
// North Atlantic under 0.9-1:1, the shell: 41.95 dB at sf 4 against the reference at 256
// sub-steps, 16 pixels round a hole in the warm surface water, whose rays each take one
// sample in a film of warm water a few metres thick).
bool edge_split(bool wet, bool gap, bool rock, float v, inout float s, inout Edge last, inout vec3 front, inout float behind,
                inout vec3 split) {
#if SAMPLING == SAMPLING_ADAPTIVE && INTERP == INTERP_SEABED
  float shown = 0.0;
  bool edge = gap;
#if TFEDGE
  shown = wet && abs(transfer(v).a) > kShown ? 1.0 : 0.0;
  edge = gap || rock || (wet && shown != split.z);
#endif
  if (edge && last.wet && split.x < float(kEdgeSplits) && s - last.s > kSplitFloor) {
    shorten_step(0.5 * (s - last.s), last, front);
    split.xy = vec2(split.x + 1.0, s);
    s = last.s + last.segment;
    behind = 0.5 * last.segment;
    return true;
  }
  // The sample that met the edge, come to again once the halvings are spent, ends the search
  // (within a render metre: the halved steps are longer than that).
  if (!wet || s >= split.y - 1.0) split.xy = vec2(0.0, 3e38);
  else if (split.y < 3e38) split.x += 1.0;
  split.z = shown;
#endif
  return false;
}

// The same into the water: where a sample in the water follows a gap, the water starts
// somewhere in the step between them, and the sample stood for half of it behind. The step is
// halved up to kEdgeSplits times between the last gap and the first water found (st.y and st.z;
// st.x the halvings, st.y < 0 while no search runs, st.z the gap's s meanwhile), each half
// sampled, and the first water goes on with half the gap it found behind it. A macrocell the
// transfer function hides counts as water here: a step from a gap into one can pass over
// water the function shows (on the banded globe from 12,000 km, 141 m of it over the Sunda
// shelf between a gap and a hidden macrocell: one pixel 129 levels off, 35 with the search,
// for 0.4% more samples), and the search finds it. So does rock after a gap, which ends the
// search where no water lies between (Levitus SALT round Antarctica without a DEM, from 1500 km
// at pitch 45: rays under the coast cross a deep column's water in the last tens of metres
// above the last layer, between a gap and the rock below it, and drew the background at sf 4
// where the reference and sf 8 draw the water). True while the ray goes to a probe (s set,
// nothing composited).
bool start_split(bool wet, bool gap, bool hidden, bool rock, inout float s, inout float behind, inout vec3 st) {
#if SAMPLING == SAMPLING_ADAPTIVE && INTERP == INTERP_SEABED
  if (st.y < 0.0) {  // no search: one starts at water, rock or a hidden macrocell right after a gap
    bool starts = (wet || hidden || rock) && st.z >= 0.0 && s - st.z > kSplitFloor;
    if (starts) st = vec3(1.0, st.z, s), s = 0.5 * (st.y + st.z);
    else st.z = gap ? s : -1.0;
    return starts;
  }
  if (wet || hidden || rock) st.z = s;
  else st.y = s;
  if (st.x < float(kEdgeSplits)) {
    st.x += 1.0;
    s = 0.5 * (st.y + st.z);
    return true;
  }
  behind = 0.5 * (st.z - st.y);
  bool again = !wet;  // the last probe was out of the water: on at the first water found
  s = st.z;
  st = vec3(0.0, -1.0, -1.0);
  return again;
#else
  return false;
#endif
}

// The run of hidden layers in a hidden macrocell's column (skip_scale's `run`, the first and
// the last; with_hidden_neighbours), the way the ray goes: while it sinks, bounds.y becomes the
// bottom of the last, which is returned (box_exit's k), and while it rises bounds.x the top of
// the first. Its neighbour bits (`macro`) are those hidden in all of them. Not both ways: a ray
// that turns in the run (its deepest point above the run's bottom) would leave through the
// run's top at the far end of a chord that may be thousands of kilometres long, where the
// lon/lat rates at the sample no longer tell the sides (the atlas globe from 12,000 km under the
// warm pool: a pixel at the limb the background where the reference has (217, 181, 63), 54.09
// to 49.66 dB). (Without it a hidden sample's step ended just past its own layer's bound: on the
// benchmark's 40-layer scene under the warm pool, where ds at sf 1/4 spans several layers, that
// took 12.3 to 24.1 samples per ray for the same image.) A sample at or under the last level
// (k = nz - 1: a ray under the data, through the Earth) keeps its own bounds, skip_scale's run
// being k alone: its box's top is where the ray comes back up through the last level on the far
// side, in another column, of which this one's run says nothing (the run's top there took the
// atlas globe's rays under the shell from 6,000 km past the far side's band: 61.63 to 32.38 dB).
int hidden_stack(ivec2 run, int k, bool sinking, inout vec2 bounds) {
  if (!sinking) {
    if (run.x < k) bounds.x = u_depths[run.x];
    return k;
  }
  int bottom = min(max(run.y, k), u_gridSize.z - 2);
  if (bottom > k) bounds.y = u_depths[bottom + 1];
  return max(bottom, k);
}

// The step from a hidden sample or a gap, from one box_exit, which a SIMD group runs when any of
// its rays needs it (one call for each cost about 1% more frame time on llvmpipe, within noise):
// - over a hidden macrocell (skip_scale's `macro`) to where the ray leaves it: across the cells
//   from the rates of lon and lat along the ray (98% of the way), down or up to the layer
//   interval's bounds exactly, since the depth along the ray is not linear (over a macrocell the
//   Earth's curve moves it by more than the thinnest layers), the layers above and below that
//   are hidden in the same column included (hidden_stack); never less than ds, but never
//   further than just past the stack's bound (a render metre, or a thousandth of ds where that
//   is more, so that a ray grazing the bound, its depth the same to rounding a metre on, moves
//   on): the layer beyond is not hidden in this column. (A jump to the bound exactly left the
//   sample within rounding of it, still in the hidden layer, whose box then ended where it
//   stood, and ds, that layer's whole step, took it over the next layer unsampled: the Levitus
//   globe over the South Indian Ocean under 0.5-0.8:0.3, minimal proxy, 320x180 against 256
//   sub-steps, 43.17 to 57.98 dB at sf 1 and 53.20 to 65.21 at sf 4, for 10% and 7% fewer
//   samples with the run; the bound's cap alone, 58.01 and 65.20, took 3.3% and 1.2% more.)
//   With TFEDGE
//   the last step through a side, where that comes before the layer's bound, into a macrocell
//   not hidden too goes just past the side, not a whole ds into the next. (Past a bound, a
//   sample a centimetre of depth from it jumped on over the next layer, unsampled: the globe
//   seen through the Earth under 0.85-1:1, 59.63 to 39.74 dB. In a hidden neighbour a sample
//   would only jump on: the benchmark's grazing view under the warm pool at sf 1/8 took 37%
//   more samples for the same image.) Where the bound follows the side by less than
//   past_exit's thousandth of a cell, halfway between them: a ray nearly along the side
//   crosses the neighbour in less (Levitus SALT round Antarctica under 0.9-1:1 from 1500 km at
//   pitch 45, the side 20 m of depth above the last layer's bound: 2 pixels drew the
//   background where the reference has the warm pool; at 320x180, the shell 43.88 to 47.08
//   dB and the minimal proxy 41.88 to 43.62 against 1024 sub-steps, for no more samples).
// - with GAP_BOX, a gap's no further than just past the box of the eight cells it read (the
//   volume texture's, or where a brick is drawn its level's), so that a box the ray only clips
//   is sampled.
// Where a ray clips the corner of a cell's reach the water lay between two gaps (or a hidden
// sample and a gap) a step apart, from which no search starts: Levitus SALT round Antarctica
// under 0.9-1:1 (the shell, from 1500 km at pitch 45), a curve of pixels drew the background
// where the reference has warm water 10 m deep across a reach's corner. Measured at 320x180
// against the reference at 64 sub-steps, sf 4: Antarctica 32.19 to 42.36 dB (the minimal proxy
// 32.68 to 42.61), Levitus TEMP's Arctic under 0.5-0.8:0.3 59.16 to 75.79, the South Indian
// Ocean under 0-0.3:0.5 56.81 to 65.32 (the shell 61.05 to 64.79), for 0 to 3.1% more samples.
float box_step(float segment, float ds, bool hidden, bool gap, vec4 macro, ivec2 run, vec3 positionEarth, float r, vec3 dir,
               vec2 ll, uvec2 page, int k, vec2 bounds, float s, float sEnd, vec3 split, float hEntry, float b, float rEntry) {
#if SKIP || GAP_BOX
#if !GAP_BOX
  gap = false;
#endif
  if (!hidden && !gap) return segment;
  vec2 xy = (ll - u_gridAxes.xz) / u_gridAxes.yw, unit = u_gridAxes.yw;
  vec2 lo = hidden ? macro.xy : floor(xy);
  float side = hidden ? macro.z : 1.0;
#if BRICKS
  {  // the brick's cells, or a gap's level l's, 2^l scene cells a side, centred where the pool holds them
    float f = float(1 << int(page.g));
    xy = hidden ? scene_coords(ll) + 0.5 : scene_cell(ll);
    unit = u_sceneAxes.yw;
    if (!hidden) {
      lo = (floor(xy / f + 0.5) - 0.5) * f;
      side = f;
    }
  }
#endif
  if (hidden) k = hidden_stack(run, k, s < -b, bounds);
  vec2 rate;
  vec3 t = box_exit(positionEarth, r, dir, xy, lo, lo + side, unit, k, bounds, s, hEntry, b, rEntry, rate);
  if (!hidden) return min(segment, past_exit(t, rate));
  float face = min(t.x, t.y), jump = min(0.98 * face, t.z), past = 3e38;
#if TFEDGE
  float beyond = past_exit(vec3(t.xy, 3e38), rate);
  if (t.z - face > 2.0) beyond = min(beyond, 0.5 * (face + t.z));  // a slab thinner than the thousandth: halfway
  if (beyond < t.z) {  // the neighbour just past the side: (dx, dy) in -1..1, bit b as with_hidden_neighbours counts
    ivec2 d = clamp(ivec2(floor((xy + rate * beyond - lo) / side)), ivec2(-1), ivec2(1));
    int bit = (d.y + 1) * 3 + d.x + 1;
    past = bit != 4 && (uint(macro.w) >> uint(bit < 4 ? bit : bit - 1) & 1u) != 0u ? 3e38 : beyond;
  }
#endif
  float pastBound = t.z + max(1.0, 1e-3 * ds);  // just past the box's bound (its run's)
  return split_segment(min(max(jump, min(min(ds, past), pastBound)), sEnd - s), s, split);
#else
  return segment;
#endif
}

// Whether the ray's exit (at sEnd) lies in the water: with a DEM, where the seabed there lies
// below the ray (the ray leaves through a wall or the top, not at the shell's bottom, whose
// last layer ends the water). Then a sample in the rock whose step reaches the exit is probed
// as a gap's (exit_probe). Once a ray, before the loop: in it, llvmpipe ran the DEM fetch and
// the lon/lat at every sample, 22% more frame time on the benchmark's scene at 1280x720; here
// the frame took 11-13% less than before it (the same image; not traced).
bool water_at_exit(float sEnd, vec3 entryOrigin, vec3 dir, float hEntry, float b, float rEntry) {
#if HAS_DEM
  vec3 positionEarth;
  float r;
  float depth = ray_depth(sEnd, entryOrigin, dir, hEntry, b, rEntry, positionEarth, r);
  return depth < water_bottom(lon_lat(positionEarth, u_west));
#else
  return false;
#endif
}

// A gap's step that would end the ray is halved, up to kEdgeSplits times, to sample the rest of
// the way to the exit, where water can lie that no sample reached, so that no search began (the
// same Antarctic rays through the minimal proxy, whose bottom ends them above the rock). Where
// a probe is wet, start_split searches back to the gap before it.
// - So is a step from the rock where there is water at the exit (water_at_exit): Levitus with
//   ETOPO5 over the North Atlantic, the volume alone under 0-0.3:0.5, rays come out of the rock
//   under Cuba's coast into deep water in the last step before the data's west edge (320x180,
//   sf 4, against 256 sub-steps: 48.77 to 51.06 dB through the minimal proxy and 49.65 to
//   51.69 through the shell; the default function against 64 sub-steps 62.58 to 62.69 and
//   62.80 to 62.86; the samples per ray the same to 0.01%). A wet probe there counts its water
//   from where the seabed meets the ray (settle). Every step from the rock that ends the ray,
//   probed, drew the same there for 0.3 to 5% more samples on the benchmark's scenes at sf 4
//   (rays that end in the rock at the shell's bottom): the default function's adaptive/uniform
//   at 45 dB went from 0.67-0.81 to 0.76-0.85.
// - With TFEDGE a wet sample's step that would end the ray is halved too (the last sample's
//   step with it), as the transfer function's edge can lie before the exit: Levitus TEMP over
//   the South Indian Ocean without a DEM under 0-0.3:0.5, the shell, 160x90 at sf 1, 38.58 to
//   52.86 dB against the reference with this and edge_split's step into the rock, for 0.2% more
//   samples. So is one whose water ends in that step, at the bottom: no sample follows in the
//   rock for edge_split to search back from. The World Ocean Atlas without a DEM under
//   0-0.3:0.5, the water turning cold in the last metres above the 1000 m layer, 320x180 at
//   sf 4 against 256 sub-steps: the Arabian Sea 50.39 to 58.45 dB (minimal proxy) and 50.28 to
//   60.29 (shell), the North Atlantic 51.97 to 63.61 and 59.51 to 63.41, for 0.6 to 1.2% more
//   samples (the benchmark's scenes at sf 4: 0.004%).
// The halvings stop at an eighth of the first probed step or of ds, whichever is shorter (`stop`,
// -1 until a probe starts, then set once a ray). At an eighth of ds alone, a last step already
// shorter than that was never probed: Levitus SALT round Antarctica under 0.9-1:1 from 1500 km
// at pitch 45, through the minimal proxy, whose wall along 50S is the data's edge, rays whose
// last step of 1.6 km (ds over 13 km) held the warm water in its last 0.9 km drew the
// background (320x180, sf 4, against 256 sub-steps 43.30 to 44.97 dB, the shell's 46.51 the
// same; the ROMS benchmark scene's warm pool at the default camera 61.79 to 63.58; the other
// 54 A/B images within 0.06 dB, their samples up to 1% more).
float exit_probe(float segment, float ds, float s, float sEnd, bool dry, bool wet, inout Edge last, inout vec3 front,
                 inout float stop) {
#if SAMPLING == SAMPLING_ADAPTIVE && INTERP == INTERP_SEABED
  bool probe = dry;  // a gap, or the rock with water at the exit (main)
#if TFEDGE
  probe = probe || wet;
#endif
  bool ends = probe && s + segment >= sEnd;  // a step to probe that would end the ray
  if (ends && stop < 0.0) stop = max(kSplitFloor, min(ds, segment) / float(1 << kEdgeSplits));
  if (ends && segment > stop) {
    if (wet) shorten_step(0.5 * segment, last, front);
    return 0.5 * segment;
  }
#endif
  return segment;
}

// The step from a sample at positionEarth (|positionEarth| = r) in the layer interval `bounds`:
// --sampling uniform's, else the paper's formula (2) with adaptive's root interval
// (--layer-step), clamp by the cell and refinement level.
float sample_step(vec3 dir, vec3 positionEarth, float r, vec2 bounds, uvec2 page, int level) {
  float ds;
#if SAMPLING == SAMPLING_UNIFORM
  ds = u_step;
#else
  float cosA = abs(dot(dir, positionEarth / r));
  float interval = bounds.y - bounds.x;
#if SAMPLING == SAMPLING_ADAPTIVE
  if (u_layerRoot > 0.0) interval = sqrt(interval) * u_layerRoot;  // --layer-step root
#endif
  ds = u_exaggeration * interval / (max(cosA, 1e-4) * u_sf);  // the paper's formula (2): D_n / (cos a sf)
#if SAMPLING == SAMPLING_ADAPTIVE
  // Clamp by the horizontal cell extent along the ray's horizontal component.
  float sinA = sqrt(max(1.0 - cosA * cosA, 0.0));
  float cell = min(u_cellAngle.x * length(positionEarth.xy), u_cellAngle.y * r) * block_side(page);  // r cos(lat) = |xy|
  ds = min(ds, cell / (u_sf * max(sinA, 1e-6)));
#if REFINE
  ds /= float(1 << level);
#endif
#endif
#endif
  return max(ds, u_minStep);
}

// Composites what the loop left: the last sample, whose step reached the ray's exit (or the
// samples ran out), with its water ended at the data's edge where the exit lies past it
// (data_reach), or with PREINT the segment from it.
void finish_ray(Edge last, vec3 front, vec3 entryOrigin, vec3 dir, float hEntry, float b, float rEntry, inout vec3 color,
                inout float alpha) {
  if (last.wet) {
    vec3 positionEarth;
    float r;
    ray_depth(last.s, entryOrigin, dir, hEntry, b, rEntry, positionEarth, r);
    last.reach = min(last.reach, data_reach(positionEarth, r, dir, lon_lat(positionEarth, u_west)));
    front.y = min(front.y, last.reach);
  }
#if PREINT
  if (alpha <= kOpaque) preint_sample(-1.0, 0.0, false, 0.0, front, color, alpha);
#else
  if (last.wet) composite_point(last.v, trapezoid_length(last.behind, last.reach, last.whole) / u_dsRef, color, alpha);
#endif
}

void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  dvec3 dirD = pixel_ray();
  vec4 surface;
  vec2 hit;
  pixel_surface(pixel, dirD, surface, hit);
  vec3 under = surface.a > 0.0 ? surface.rgb : u_background;
  float tEntry = texelFetch(u_entry, pixel, 0).r;
  float tExit = texelFetch(u_exit, pixel, 0).r;
  out_aux = vec4(0.0, 0.0, 0.0, -1.0);
#if INTERP == INTERP_SEABED
  if (surface.a > 0.0) tExit = min(tExit, hit.r);  // composited by depth with the seabed and land
#endif
  if (!(tEntry < tExit)) { out_color = vec4(under, 1.0); return; }

  dvec3 entryD = u_eyeEarth + dirD * double(tEntry);
  double rEntryD = length(entryD);
  double hEntryD = u_earthRadius - rEntryD;  // render depth of the entry, exact to double
  // Start at the sea surface when the ray enters above it: nothing above the surface has data.
  double b = dot(entryD, dirD);
  float sStart = 0.0;
  if (hEntryD < 0.0) {
    double disc = b * b + hEntryD * (rEntryD + u_earthRadius);
    if (disc < 0.0) { out_color = vec4(under, 1.0); return; }
    sStart = float(-b - sqrt(disc));
  }
  float sEnd = tExit - tEntry;
  float hEntry = float(hEntryD), bf = float(b), rEntry = float(rEntryD);
  vec3 dir = vec3(dirD);
  vec3 entryOrigin = vec3(entryD - u_originEarthD);

  vec3 color = vec3(0.0);
  float alpha = 0.0;
  int samples = 0, level = 0;
  float s = max(sStart, 0.0), lastDepth = 0.0, lastS = -1.0, previous = -1.0;
  vec3 front = vec3(-1.0, 0.0, 0.0);  // PREINT: the last sample (preint_sample)
  float behind = 0.0;  // half the step before this sample (its share of the trapezoid), 0 at the entry
  Edge last = Edge(false, false, false, false, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
  vec3 split = vec3(0.0, 3e38, 0.0);  // edge_split's: halvings into the present gap or edge, where met, shown
  vec3 start = vec3(0.0, -1.0, -1.0);  // start_split's: halvings, the gap and the water it lies between
  bool exitWater = water_at_exit(sEnd, entryOrigin, dir, hEntry, bf, rEntry);
  float probeStop = -1.0;  // exit_probe's
  while (s < sEnd && samples < u_maxSamples) {
    vec3 positionEarth;
    float r;
    float depth = ray_depth(s, entryOrigin, dir, hEntry, bf, rEntry, positionEarth, r);
    vec2 ll = lon_lat(positionEarth, u_west);
    uvec2 page = brick_page(ll);
    ++samples;

    vec2 bounds;
    int k = layer_index(clamp(depth, 0.0, u_depths[u_gridSize.z - 1]), bounds);
    float ds = sample_step(dir, positionEarth, r, bounds, page, level);

    // In a macrocell the transfer function hides nothing is sampled: box_step goes on past it.
    bool hidden = false;
    vec4 macro = vec4(0.0);
    ivec2 run = ivec2(0);
#if SKIP
    if (depth >= 0.0) ds = skip_scale(ds, ll, k, page, hidden, macro, run);
#endif
    float segment = split_segment(min(ds, sEnd - s), s, split);

    float value, bottom;
    bool wet = !hidden && field_sample(ll, depth, k, bounds, page, value, bottom);
    bool rock = !wet && !hidden && bottom > kOutside && depth >= bottom;  // in the rock or under land
    bool gap = !wet && !hidden && !rock && bottom > kOutside && depth >= 0.0;
    float v = clamp((value - u_valueRange.x) / (u_valueRange.y - u_valueRange.x), 0.0, 1.0);
    if (start_split(wet, gap, hidden, rock, s, behind, start) || edge_split(wet, gap || (!hidden && bottom == kOutside), rock, v, s, last, front, behind, split)) continue;
    if (!settle(wet, rock, s, depth - bottom, last, behind, front, color, alpha)) break;  // early ray termination
    if (wet) {
      float water = water_length(segment, depth, bottom, dir, positionEarth, r);
      bool whole = water < segment || s + segment >= sEnd;  // this step ends the water
      last = Edge(true, false, water < segment, whole, s, depth - bottom, v, behind, segment, water);
#if PREINT
      preint_sample(v, water, whole, behind, front, color, alpha);
      if (alpha > kOpaque) break;  // early ray termination
#endif
#if SAMPLING == SAMPLING_ADAPTIVE && REFINE
      if (previous >= 0.0) {
        float change = abs(v - previous);
        if (change > u_rateThreshold) level = min(level + 1, 2);
        else if (change < 0.25 * u_rateThreshold) level = max(level - 1, 0);
      }
      previous = v;
#endif
      lastDepth = depth;
      lastS = s;
    } else {
#if PREINT
      preint_sample(-1.0, 0.0, false, behind, front, color, alpha);
#endif
    }
    segment = box_step(segment, ds, hidden, gap, macro, run, positionEarth, r, dir, ll, page, k, bounds, s, sEnd, split, hEntry, bf, rEntry);
    segment = exit_probe(segment, ds, s, sEnd, gap || (rock && exitWater), wet, last, front, probeStop);
    behind = hidden ? 0.0 : 0.5 * segment;  // after a jump over a hidden macrocell: nothing behind
    s += segment;
  }
  finish_ray(last, front, entryOrigin, dir, hEntry, bf, rEntry, color, alpha);
  out_color = vec4(color + (1.0 - alpha) * under, 1.0);
  // The depth computed for the last contributing sample and its s, for the precision check.
  out_aux = vec4(float(samples), alpha, lastDepth, lastS);
}
