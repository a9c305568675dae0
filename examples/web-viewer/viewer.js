// SPDX-License-Identifier: MIT
// OceanCast web viewer: loads an ocast-tiles folder (?tiles=URL, default tiles/) into CesiumJS
// and colours its voxels as ocast-render does, from the folder's ocast-tiles.json: the same
// colormap, colour range, nonlinear factor L (V' = (L^V - 1)/(L - 1)), interval opacity with
// the same opacity correction per step, the valid water only, over ocast-render's background.
//
// URL parameters: tiles (folder URL), globe (on|off, default on: a plain globe, translucent so
// the sea below it shows), surface (on|off: the seabed tile, default on), proxy (on|off, default
// off), legend (on|off), opacity ("A-B:ALPHA,..." replacing the descriptor's), camera
// (LON,LAT,RANGE_KM,HEADING,PITCH), step (Cesium's step size factor, default 1).
// window.ocast.ready resolves once every tile is drawn; window.ocast.measure(n) times n frames.
'use strict';

const params = new URLSearchParams(window.location.search);
const flag = (name, fallback) => (params.get(name) || fallback) === 'on';
const base = new URL(params.get('tiles') || 'tiles/', window.location.href);
const status = document.getElementById('status');

// The opacity of v in [0, 1] as GLSL: the last interval holding v wins (ocast's opacity_at).
function opacityGlsl(intervals) {
  return intervals.map((iv) => `if (v >= ${iv.from.toFixed(9)} && v <= ${iv.to.toFixed(9)}) a = ${iv.alpha.toFixed(9)};`).join('\n    ');
}

function parseOpacity(text) {
  return text.split(',').map((part) => {
    const m = part.match(/^\s*([0-9.]+)-([0-9.]+):([0-9.]+)\s*$/);
    if (!m) throw new Error(`opacity: "${part}" is not A-B:ALPHA`);
    return {from: Number(m[1]), to: Number(m[2]), alpha: Number(m[3])};
  });
}

function voxelShader(d, intervals) {
  const rgba = new Uint8Array(256 * 4);
  d.colormap.rgb.forEach((c, i) => rgba.set([c[0], c[1], c[2], 255], 4 * i));
  const prop = d.variable.property, water = d.variable.water_property;
  const correct = d.opacity_correction ? 'a = 1.0 - pow(1.0 - min(a, 0.9999), fsInput.voxel.travelDistance / u_dsRef);' : '';
  return new Cesium.CustomShader({
    uniforms: {
      u_colormap: {type: Cesium.UniformType.SAMPLER_2D,
        value: new Cesium.TextureUniform({typedArray: rgba, width: 256, height: 1, repeat: false,
          minificationFilter: Cesium.TextureMinificationFilter.LINEAR,
          magnificationFilter: Cesium.TextureMagnificationFilter.LINEAR})},
      u_range: {type: Cesium.UniformType.VEC2, value: new Cesium.Cartesian2(d.range.min, d.range.max)},
      u_L: {type: Cesium.UniformType.FLOAT, value: d.nonlinear_L},
      u_dsRef: {type: Cesium.UniformType.FLOAT, value: d.opacity_reference_m},
    },
    fragmentShaderText: `
void fragmentMain(FragmentInput fsInput, inout czm_modelMaterial material) {
    float water = fsInput.metadata.${water};
    material.diffuse = vec3(0.0);
    material.alpha = 0.0;
    if (water < 0.5) return;
    float v = clamp((fsInput.metadata.${prop} - u_range.x) / (u_range.y - u_range.x), 0.0, 1.0);
    float c = abs(log(u_L)) < 1e-12 ? v : (pow(u_L, v) - 1.0) / (u_L - 1.0);
    float a = 0.0;
    ${opacityGlsl(intervals)}
    ${correct}
    material.diffuse = texture(u_colormap, vec2((clamp(c, 0.0, 1.0) * 255.0 + 0.5) / 256.0, 0.5)).rgb;
    material.alpha = a;
}`,
  });
}

// ocast-render's camera (renderer/cpu/geo.cpp camera_frame) on WGS84: a target on the surface,
// heading clockwise from north, pitch from the vertical, the range back along the view.
function setCamera(viewer, cam) {
  const C = Cesium.Cartesian3;
  const lo = Cesium.Math.toRadians(cam.lon), la = Cesium.Math.toRadians(cam.lat);
  const target = C.fromDegrees(cam.lon, cam.lat, 0);
  const vertical = new C(Math.cos(la) * Math.cos(lo), Math.cos(la) * Math.sin(lo), Math.sin(la));
  const east = new C(-Math.sin(lo), Math.cos(lo), 0);
  const north = C.cross(vertical, east, new C());
  const h = Cesium.Math.toRadians(cam.heading), p = Cesium.Math.toRadians(cam.pitch);
  const fwd = C.add(C.multiplyByScalar(north, Math.cos(h), new C()), C.multiplyByScalar(east, Math.sin(h), new C()), new C());
  const view = C.add(C.multiplyByScalar(vertical, -Math.cos(p), new C()), C.multiplyByScalar(fwd, Math.sin(p), new C()), new C());
  const up = C.normalize(C.add(C.multiplyByScalar(vertical, Math.sin(p), new C()), C.multiplyByScalar(fwd, Math.cos(p), new C()), new C()), new C());
  const eye = C.subtract(target, C.multiplyByScalar(view, cam.range_km * 1000, new C()), new C());
  viewer.camera.setView({destination: eye, orientation: {direction: view, up}});
  // Cesium's fov is the wider side's; ocast-render's fov_y_deg is the vertical one.
  const canvas = viewer.scene.canvas;
  const aspect = canvas.clientWidth / canvas.clientHeight;
  const tanY = Math.tan(Cesium.Math.toRadians(cam.fov_y_deg) / 2);
  viewer.camera.frustum.fov = aspect >= 1 ? 2 * Math.atan(tanY * aspect) : 2 * Math.atan(tanY);
}

// ocast-render's light (Renderer::light_direction): from above the region's centre, turned with
// the camera (0.8 up, 0.4 back, 0.35 left, 0.35 up the screen), set before every frame. Cesium's
// default is the sun at the clock's time, so the seabed's shading hung on the hour the page opened.
function setLight(viewer, region) {
  const C = Cesium.Cartesian3, cam = viewer.camera;
  const east = region.east < region.west ? region.east + 360 : region.east;
  const towards = C.normalize(C.fromDegrees((region.west + east) / 2, (region.south + region.north) / 2), new C());
  C.multiplyByScalar(towards, 0.8, towards);
  C.add(towards, C.multiplyByScalar(cam.direction, -0.4, new C()), towards);
  C.add(towards, C.multiplyByScalar(cam.right, -0.35, new C()), towards);
  C.add(towards, C.multiplyByScalar(cam.up, 0.35, new C()), towards);
  const direction = C.normalize(C.negate(towards, towards), new C());  // the way the light travels
  if (viewer.scene.light instanceof Cesium.DirectionalLight) viewer.scene.light.direction = direction;
  else viewer.scene.light = new Cesium.DirectionalLight({direction});
}

function drawLegend(d) {
  document.getElementById('legend').classList.remove('hidden');
  const units = d.variable.units ? ` (${d.variable.units})` : '';
  document.getElementById('legend-title').textContent = (d.variable.long_name || d.variable.name) + units +
    (d.time ? `, ${d.time}` : '') + (Math.abs(Math.log(d.nonlinear_L)) > 1e-12 ? `, L = ${d.nonlinear_L.toFixed(3)}` : '');
  const ctx = document.getElementById('legend-bar').getContext('2d');
  for (let x = 0; x < 256; ++x) {
    // The bar is linear in the value; its colour follows the nonlinear mapping.
    const v = x / 255, L = d.nonlinear_L;
    const c = Math.abs(Math.log(L)) < 1e-12 ? v : (Math.pow(L, v) - 1) / (L - 1);
    const rgb = d.colormap.rgb[Math.min(255, Math.round(c * 255))];
    ctx.fillStyle = `rgb(${rgb[0]},${rgb[1]},${rgb[2]})`;
    ctx.fillRect(x, 0, 1, 14);
  }
  const fmt = (x) => Number(x.toPrecision(4)).toString();
  document.getElementById('tick-min').textContent = fmt(d.range.min);
  document.getElementById('tick-mid').textContent = fmt((d.range.min + d.range.max) / 2);
  document.getElementById('tick-max').textContent = fmt(d.range.max);
}

async function main() {
  const descriptor = new URL('ocast-tiles.json', base);
  const response = await fetch(descriptor);
  if (!response.ok) throw new Error(`${descriptor.pathname}: HTTP ${response.status} (not an ocast-tiles folder?)`);
  const d = await response.json();
  const bg = new Cesium.Color(d.background[0], d.background[1], d.background[2], 1);
  const viewer = new Cesium.Viewer('globe', {
    baseLayer: false, baseLayerPicker: false, geocoder: false, homeButton: false, sceneModePicker: false,
    navigationHelpButton: false, animation: false, timeline: false, fullscreenButton: false, infoBox: false,
    selectionIndicator: false, skyBox: false, skyAtmosphere: false, scene3DOnly: true, msaaSamples: 1,
    contextOptions: {webgl: {preserveDrawingBuffer: true, alpha: false}},
  });
  const scene = viewer.scene;
  scene.backgroundColor = bg;
  scene.highDynamicRange = false;
  scene.postProcessStages.fxaa.enabled = false;
  scene.fog.enabled = false;
  if (scene.sun) scene.sun.show = false;
  if (scene.moon) scene.moon.show = false;
  scene.globe.show = flag('globe', 'on');
  scene.globe.baseColor = Cesium.Color.fromCssColorString('#2b3440');
  scene.globe.showGroundAtmosphere = false;
  scene.globe.enableLighting = false;
  // The sea below the surface shows through the globe over the scene's region only.
  const r = d.grid.data_region;
  scene.globe.translucency.enabled = true;
  scene.globe.translucency.frontFaceAlpha = 0.0;
  scene.globe.translucency.backFaceAlpha = 0.0;
  scene.globe.translucency.rectangle = Cesium.Rectangle.fromDegrees(r.west, r.south, r.east > 180 ? r.east - 360 : r.east, r.north);
  viewer.cesiumWidget.creditContainer.style.display = 'none';

  const intervals = params.get('opacity') ? parseOpacity(params.get('opacity')) : d.opacity;
  const provider = await Cesium.Cesium3DTilesVoxelProvider.fromUrl(new URL(d.files.voxels, base).href);
  const voxels = new Cesium.VoxelPrimitive({provider, customShader: voxelShader(d, intervals), calculateStatistics: true});
  voxels.stepSize = Number(params.get('step') || 1);
  scene.primitives.add(voxels);
  const tilesets = [];
  for (const [name, fallback] of [['seabed', 'on'], ['proxy', 'off']]) {
    if (!d.files[name] || !flag(name === 'seabed' ? 'surface' : 'proxy', fallback)) continue;
    const ts = await Cesium.Cesium3DTileset.fromUrl(new URL(d.files[name], base).href);
    scene.primitives.add(ts);
    tilesets.push(ts);
  }
  let cam = d.camera;
  if (params.get('camera')) {
    const [lon, lat, range_km, heading, pitch] = params.get('camera').split(',').map(Number);
    cam = {lon, lat, range_km, heading, pitch, fov_y_deg: d.camera.fov_y_deg};
  }
  setCamera(viewer, cam);
  setLight(viewer, d.grid.region);
  scene.preRender.addEventListener(() => setLight(viewer, d.grid.region));
  if (flag('legend', 'on')) drawLegend(d);
  // Cesium asks for the tiles the subtree marks unavailable (ocast-tiles writes no empty tiles)
  // and counts them as failed; the rest draw.
  window.ocast.failedTiles = 0;
  voxels.tileFailed.addEventListener(() => ++window.ocast.failedTiles);
  // Loaded: the voxels' tiles ready with nothing pending, every tileset's tiles loaded, for
  // five checks in a row (Cesium's allTilesLoaded events fire only on a change of progress).
  await new Promise((resolve) => {
    let calm = 0;
    const check = () => {
      const st = voxels.statistics;
      const done = st.numberOfTilesWithContentReady > 0 && st.numberOfPendingRequests === 0 &&
                   st.numberOfTilesProcessing === 0 && tilesets.every((t) => t.tilesLoaded);
      calm = done ? calm + 1 : 0;
      if (calm >= 5) resolve();
      else setTimeout(check, 200);
    };
    check();
  });
  // A few more frames so that what was loaded last is drawn.
  for (let i = 0; i < 3; ++i) scene.render();
  status.textContent = '';
  return {viewer, descriptor: d};
}

window.ocast = {};
window.ocast.ready = main().then((r) => {
  window.ocast.viewer = r.viewer;
  const gl = r.viewer.scene.context._gl;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  window.ocast.renderer = gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER);
  // Median milliseconds of n frames, each finished by a one-pixel read.
  window.ocast.measure = (n) => {
    const px = new Uint8Array(4), t = [];
    for (let i = 0; i < n; ++i) {
      const t0 = performance.now();
      r.viewer.scene.render();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px);
      t.push(performance.now() - t0);
    }
    t.sort((a, b) => a - b);
    return t[Math.floor(n / 2)];
  };
  return 'ok';
}).catch((e) => {
  status.textContent = `error: ${e.message || e}`;
  console.error(e);
  return `error: ${e.message || e}`;
});
