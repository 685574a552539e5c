// Checks the <model-viewer> example (samples/embed/, docs/embedding.md) in Debian's Chromium: served from a
// local static server, it loads the .glb, offers every animation by its exact name in the file's order, plays the
// one chosen, takes the Draco decoder (for Draco models) from the site itself, and sends no request elsewhere
// (no CDN). Usage: node embed_check.mjs [--artifacts DIR] SITE_DIR MODEL.glb ...   (models inside SITE_DIR)
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');
const args = process.argv.slice(2);
let artifacts = 'test-artifacts/embed';
if (args[0] === '--artifacts') { artifacts = args[1]; args.splice(0, 2); }
const [site, ...models] = args;
if (!site || !models.length) { console.error('usage: node embed_check.mjs [--artifacts DIR] SITE_DIR MODEL.glb ...'); process.exit(2); }
if (!fs.existsSync('/usr/bin/chromium')) { console.error('embed_check: /usr/bin/chromium is missing'); process.exit(1); }

const types = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.wasm': 'application/wasm', '.glb': 'model/gltf-binary' };
const root = path.resolve(site);
const server = http.createServer((req, res) => {
  const file = path.join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname));
  if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) { res.writeHead(404); res.end(); return; }
  res.writeHead(200, { 'content-type': types[path.extname(file)] || 'application/octet-stream' });
  res.end(fs.readFileSync(file));
});
await new Promise((r) => server.listen(0, '127.0.0.1', r));
const origin = `http://127.0.0.1:${server.address().port}`;

function glbJson(file) {
  const b = fs.readFileSync(file);
  return JSON.parse(b.subarray(20, 20 + b.readUInt32LE(12)).toString('utf8'));
}

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgv-embed-check-'));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1200, height: 800 },
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
// Nothing may leave the machine: requests elsewhere are recorded and refused.
const requests = [];
await context.route('**/*', (route) => {
  const u = route.request().url();
  return u.startsWith(origin) || u.startsWith('data:') || u.startsWith('blob:') ? route.continue() : route.abort();
});
context.on('request', (r) => requests.push(r.url()));
let status = 0;
try {
  fs.mkdirSync(artifacts, { recursive: true });
  for (const model of models) {
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
    page.on('pageerror', (e) => errors.push(e.message));
    const first = requests.length;
    try {
      const json = glbJson(path.join(root, model));
      const names = (json.animations || []).map((a) => a.name);
      const draco = (json.extensionsUsed || []).includes('KHR_draco_mesh_compression');
      await page.goto(`${origin}/index.html?model=${encodeURIComponent(model)}`);
      await page.waitForFunction((n) => document.querySelectorAll('#ops button').length === n && n > 0, names.length, { timeout: 120000 });
      const offered = await page.$$eval('#ops button', (bs) => bs.map((b) => b.dataset.name));
      if (JSON.stringify(offered) !== JSON.stringify(names)) throw new Error(`offered [${offered}] but the file has [${names}]`);
      const pick = names[names.length - 1];
      await page.click(`#ops button[data-name="${pick.replace(/"/g, '\\"')}"]`);
      const chosen = await page.$eval('#mv', (mv) => mv.animationName);
      if (chosen !== pick) throw new Error(`clicked "${pick}" but model-viewer plays "${chosen}"`);
      await page.waitForFunction(() => { const mv = document.querySelector('#mv'); return !mv.paused && mv.currentTime > 0; }, null, { timeout: 60000 });
      await page.screenshot({ path: path.join(artifacts, `${path.basename(model, '.glb')}.png`) });
      const mine = requests.slice(first);
      const foreign = mine.filter((u) => !u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:'));
      if (foreign.length) throw new Error(`requests left the site: ${[...new Set(foreign)].join(', ')}`);
      if (draco && !mine.some((u) => u.startsWith(`${origin}/vendor/draco/draco_decoder.wasm`)))
        throw new Error('a Draco model, but the decoder was not taken from vendor/draco/');
      if (errors.length) throw new Error(`console errors: ${errors.slice(0, 5).join(' | ')}`);
      console.log(`ok   ${model}: ${names.length} animations offered by name, "${pick}" plays, ${mine.length} requests, all to ${origin}${draco ? ' (Draco decoder local)' : ''}`);
    } catch (e) {
      status = 1;
      console.log(`FAIL ${model}: ${e.message}`);
    } finally {
      await page.close();
    }
  }
} finally {
  await context.close();
  server.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(status);
