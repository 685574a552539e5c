// The page's figures for bench/compare.sh, side by side with <model-viewer> showing the same scene's .glb in the
// same browser and run: draw calls, triangles, first frame after navigation, orbiting frame rate. Headless Debian
// Chromium with SwiftShader (software WebGL), a 1280x800 window, pages served from a local static server.
// CPU is user + sys of all of Chromium's processes of this run (/proc), from navigation to the figure.
//   node bench/page.mjs DIR NAME.html:NAME.glb ...   (files in DIR; samples/embed/assemble.sh DIR puts the viewer
//   there); prints one JSON object per pair on stdout
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');
const [dir, ...pairs] = process.argv.slice(2);
if (!dir || !pairs.length) { console.error('usage: node bench/page.mjs DIR NAME.html:NAME.glb ...'); process.exit(2); }
const root = path.resolve(dir);
const types = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.wasm': 'application/wasm', '.glb': 'model/gltf-binary' };
const server = http.createServer((req, res) => {
  const file = path.join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname));
  if (!file.startsWith(root + path.sep) || !fs.existsSync(file)) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream', 'cache-control': 'no-store' });
  res.end(fs.readFileSync(file));
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const origin = `http://127.0.0.1:${server.address().port}`;

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgv-page-bench-'));
const ticks = 100; // USER_HZ
function chromiumCpuMs() {
  // the browser process (its command line names this run's profile) and all its descendants
  const procs = [];
  for (const pid of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(pid)) continue;
    try {
      const f = fs.readFileSync(`/proc/${pid}/stat`, 'utf8').split(') ')[1].split(' ');
      const ours = fs.readFileSync(`/proc/${pid}/cmdline`, 'utf8').includes(userDataDir);
      procs.push({ pid: +pid, ppid: +f[1], ms: (+f[11] + +f[12]) * 1000 / ticks, ours }); // utime, stime
    } catch { /* the process ended */ }
  }
  const inRun = new Set(procs.filter((p) => p.ours).map((p) => p.pid));
  for (let grew = true; grew;) {
    grew = false;
    for (const p of procs) if (!inRun.has(p.pid) && inRun.has(p.ppid)) { inRun.add(p.pid); grew = true; }
  }
  return procs.filter((p) => inRun.has(p.pid)).reduce((a, p) => a + p.ms, 0);
}

const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1280, height: 800 },
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--no-first-run'],
});
await context.route('**/*', (route) => (route.request().url().startsWith(origin) ? route.continue() : route.abort()));
try {
  for (const pair of pairs) {
    const [html, glb] = pair.split(':');
    const row = { page: html };
    // sgv's page: window.sgvStats (exporters/html/viewer/stats.js)
    {
      const page = await context.newPage();
      const cpu0 = chromiumCpuMs();
      await page.goto(`${origin}/${html}?stats`);
      await page.waitForFunction(() => window.sgvStats && window.sgvStats.firstFrameMs !== null, null, { timeout: 600000 });
      const cpuFirst = chromiumCpuMs() - cpu0;
      const s = await page.evaluate(() => ({ calls: sgvStats.calls, triangles: sgvStats.triangles,
        firstFrameMs: sgvStats.firstFrameMs, modelMs: sgvStats.modelMs, scriptMs: sgvStats.scriptMs, loadMs: sgvStats.loadMs,
        domInteractiveMs: performance.getEntriesByType("navigation")[0].domInteractive }));
      const cpu1 = chromiumCpuMs();
      const o = await page.evaluate(() => sgvStats.orbit(3));
      const cpuOrbit = chromiumCpuMs() - cpu1;
      Object.assign(row, s, { firstFrameCpuMs: Math.round(cpuFirst), orbitFps: +o.fps.toFixed(1), orbitFrames: o.frames,
        orbitCpuMsPerFrame: o.frames ? Math.round(cpuOrbit / o.frames) : null });
      await page.close();
    }
    // the peer: <model-viewer> (samples/embed/index.html) with the same scene's .glb; its first frame is the
    // second animation frame after its load event, finished on the GPU (as for sgv: a 1-pixel read)
    if (glb) {
      const page = await context.newPage();
      await page.addInitScript(() => {
        document.addEventListener('load', (e) => {
          if (e.target.tagName !== 'MODEL-VIEWER' || window.mvFirst) return;
          requestAnimationFrame(() => requestAnimationFrame(() => {
            const c = document.createElement('canvas').getContext('webgl2');
            if (c) c.readPixels(0, 0, 1, 1, c.RGBA, c.UNSIGNED_BYTE, new Uint8Array(4));
            window.mvFirst = performance.now();
          }));
        }, true);
      });
      const cpu0 = chromiumCpuMs();
      await page.goto(`${origin}/index.html?model=${encodeURIComponent(glb)}`);
      await page.waitForFunction(() => window.mvFirst, null, { timeout: 600000 });
      row.modelViewerFirstFrameCpuMs = Math.round(chromiumCpuMs() - cpu0);
      row.modelViewerFirstFrameMs = await page.evaluate(() => window.mvFirst);
      // its frame rate while the camera turns, as sgvStats.orbit does (one step per animation frame, 3 s)
      row.modelViewerOrbitFps = await page.evaluate(() => new Promise((resolve) => {
        const mv = document.querySelector('#mv');
        let frames = 0; let theta = 0; const t0 = performance.now();
        function turn() {
          const t = performance.now();
          if (t - t0 >= 3000) { resolve(+(frames / ((t - t0) / 1000)).toFixed(1)); return; }
          theta += 1.5; mv.cameraOrbit = `${theta}deg 75deg auto`; mv.jumpCameraToGoal(); frames++;
          requestAnimationFrame(turn);
        }
        requestAnimationFrame(turn);
      }));
      await page.close();
    }
    row.firstFrameMs = Math.round(row.firstFrameMs);
    if (row.modelViewerFirstFrameMs) row.modelViewerFirstFrameMs = Math.round(row.modelViewerFirstFrameMs);
    console.log(JSON.stringify(row));
  }
} finally {
  await context.close();
  server.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
