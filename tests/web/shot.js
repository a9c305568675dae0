// SPDX-License-Identifier: MIT
// node shot.js URL OUT.png [WIDTH HEIGHT FRAMES]: opens URL in Debian's headless Chromium
// (WebGL2 on SwiftShader) through puppeteer-core, waits for the OceanCast viewer's
// window.ocast.ready, saves a screenshot of the page and prints one JSON line: the viewer's
// status, the WebGL renderer, the median frame time of FRAMES frames (0: not timed) and the
// browser console's errors. Exits 1 when the viewer reports an error. With OCAST_SHOT_CLOCK (an
// ISO 8601 time) the page's clock (Date) starts at that time instead of now.
const path = require('path');
const dir = process.env.OCAST_WEB_TEST || '/usr/local/share/oceancast/web-test';
const puppeteer = require(path.join(dir, 'node_modules', 'puppeteer-core'));

async function main() {
  const [url, out, width = '640', height = '360', frames = '0'] = process.argv.slice(2);
  const browser = await puppeteer.launch({
    executablePath: process.env.OCAST_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    protocolTimeout: 600000,
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist',
           '--disable-dev-shm-usage', `--window-size=${width},${height}`],
  });
  const errors = [];
  try {
    const page = await browser.newPage();
    page.on('console', (m) => {
      if (m.type() === 'error') errors.push(m.text());
      if (process.env.OCAST_SHOT_LOG) console.error(`console.${m.type()}: ${m.text()}`);
    });
    page.on('pageerror', (e) => errors.push(String(e)));
    if (process.env.OCAST_SHOT_CLOCK) {
      await page.evaluateOnNewDocument((iso) => {
        const Real = Date, shift = Real.parse(iso) - Real.now();
        if (Number.isNaN(shift)) throw new Error(`OCAST_SHOT_CLOCK: not a time: ${iso}`);
        window.Date = class extends Real {
          constructor(...a) { if (a.length) super(...a); else super(Real.now() + shift); }
          static now() { return Real.now() + shift; }
        };
      }, process.env.OCAST_SHOT_CLOCK);
    }
    await page.setViewport({width: Number(width), height: Number(height), deviceScaleFactor: 1});
    await page.goto(url, {waitUntil: 'load', timeout: 120000});
    const wait = Number(process.env.OCAST_SHOT_TIMEOUT_S || 300) * 1000;
    const status = await page.evaluate((ms) => Promise.race([window.ocast.ready,
      new Promise((r) => setTimeout(() => r(`error: not ready after ${ms / 1000} s`), ms))]), wait);
    let ms = 0, renderer = '';
    if (status === 'ok') {
      renderer = await page.evaluate(() => window.ocast.renderer);
      if (Number(frames) > 0) ms = await page.evaluate((n) => window.ocast.measure(n), Number(frames));
      await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    }
    await page.screenshot({path: out});
    console.log(JSON.stringify({status, renderer, frame_ms: ms, errors}));
    process.exitCode = status === 'ok' ? 0 : 1;
  } finally {
    await browser.close();
  }
}
main().catch((e) => { console.error(`shot.js: ${e}`); process.exit(2); });
