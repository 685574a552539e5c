// Opens sgv's HTML pages in a real browser (Debian's Chromium, headless, software WebGL through SwiftShader,
// driven by npm playwright-core) and checks what a reader needs of them:
//   - no request leaves the page: every request is recorded; only the page's own file:// URL, data: and blob:
//     are allowed (with --http, the page is also served from a local static server: only the page's URL);
//   - no console error and no uncaught exception;
//   - the canvas is not blank (distinct colours and non-background pixels of a screenshot);
//   - every operation is offered: one [data-sgv-op] per animation of the GLB inside the page, in order, carrying
//     the animation's extras.sgv.xyz (and, with --expect-ops N, N of them: the group's order);
//   - choosing an operation (a real click) selects it, and its animation changes the picture (time set to the
//     start and to the end through the page's test hook window.sgv); play advances the time; the scrubber seeks;
//   - one toggle per top-level layer node, and hiding a layer changes the picture, showing it restores it;
//   - the views along a, b, c and the ITA projection render;
//   - with the wyckoff layer (animations with extras.sgv.kind "wyckoff", not operations): one row of the Wyckoff
//     table per entry of scenes[0].extras.sgv.wyckoff, in order, labelled "8a" with its site symmetry (and with
//     --expect-wyckoff N, N rows); a real click on a row marks it, hides the other positions and plays the
//     position's collapse, which changes the picture.
// With --reader, also what a reader does with the page (tests/js/reader_checks.mjs): title and formula (from
// --cif FILE, read independently, and/or --expect-title TEXT), legend counts and toggles, tooltips on hover,
// fragment links, copy link, PNG download, keyboard, dark theme, narrow layout.
// With --diagram, also the ITA diagram beside the view (tests/js/diagram_checks.mjs: hover a symbol lights its
// element, a click plays its operation, playing an operation marks its symbols); --expect-no-diagram: the page
// has none (sgv export --no-diagram).
// Screenshots go to --artifacts DIR (one folder per page). Exit status 1 on the first failed page.
//   - a magnetic scene: the magnetic panel lists every operation, primed ones with a prime (--expect-primed N);
//     with --mcif FILE, every operation played from the panel draws its moment arrows as the test expands them
//     from the mCIF itself (tests/js/moment_checks.mjs); --perturb-moments no-reversal expects no reversal (fails).
// Usage: node html_check.mjs [--artifacts DIR] [--expect-ops N] [--expect-wyckoff N] [--expect-draco] [--http]
//          [--reader|--reader-only [--cif FILE] [--expect-title TEXT]] [--diagram|--expect-no-diagram] PAGE.html ...
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { checkDiagram, DiagramCheckError, diagramOfPage } from './diagram_checks.mjs';
import { checkMoments, MomentCheckError } from './moment_checks.mjs';
import { checkReader, cifExpectations, ReaderCheckError } from './reader_checks.mjs';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');

const CHROMIUM = '/usr/bin/chromium';
const args = process.argv.slice(2);
const opt = { artifacts: 'test-artifacts/html', expectOps: null, expectWyckoff: null, expectPrimed: null, expectDraco: false, http: false, reader: false, cif: null, title: null, pages: [] };
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === '--artifacts') opt.artifacts = args[++i];
  else if (a === '--expect-ops') opt.expectOps = Number(args[++i]);
  else if (a === '--expect-draco') opt.expectDraco = true;
  else if (a === '--expect-wyckoff') opt.expectWyckoff = Number(args[++i]);
  else if (a === '--expect-primed') opt.expectPrimed = Number(args[++i]);
  else if (a === '--mcif') opt.mcif = args[++i];
  else if (a === '--perturb-moments') opt.perturbMoments = args[++i];
  else if (a === '--moments-only') opt.momentsOnly = true;
  else if (a === '--http') opt.http = true;
  else if (a === '--reader') opt.reader = true;
  else if (a === '--reader-only') { opt.reader = true; opt.readerOnly = true; }
  else if (a === '--cif') opt.cif = args[++i];
  else if (a === '--expect-title') opt.title = args[++i];
  else if (a === '--diagram') opt.diagram = true;
  else if (a === '--expect-no-diagram') opt.noDiagram = true;
  else if (a.startsWith('--')) { console.error(`html_check: unknown option ${a}`); process.exit(2); }
  else opt.pages.push(a);
}
if (!opt.pages.length) { console.error('usage: node html_check.mjs [--artifacts DIR] [--expect-ops N] [--expect-draco] [--http] PAGE.html ...'); process.exit(2); }
if (!fs.existsSync(CHROMIUM)) { console.error(`html_check: ${CHROMIUM} is missing (scripts/install-deps.sh installs Debian's chromium)`); process.exit(1); }

class CheckError extends Error {}
function check(cond, what) { if (!cond) throw new CheckError(what); }

// The GLB inside the page, read here independently of the page's own code.
function glbOfPage(html) {
  const m = html.match(/<script type="application\/octet-stream" id="sgv-model">([A-Za-z0-9+/=\s]*)<\/script>/);
  check(m, 'the page carries no <script id="sgv-model"> with base64 data');
  const glb = Buffer.from(m[1], 'base64');
  check(glb.readUInt32LE(0) === 0x46546c67 && glb.readUInt32LE(4) === 2, 'the embedded model is not a GLB 2.0');
  check(glb.readUInt32LE(8) === glb.length, 'the embedded GLB length field does not match its size');
  const jsonLength = glb.readUInt32LE(12);
  return { bytes: glb.length, json: JSON.parse(glb.subarray(20, 20 + jsonLength).toString('utf8')) };
}

// Pixel statistics of a PNG, decoded by the browser itself (a data: URL, which the page allows).
async function pixelStats(page, png, other) {
  return page.evaluate(async ([a, b]) => {
    async function pixels(b64) {
      const img = new Image();
      img.src = `data:image/png;base64,${b64}`;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width; c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height).data;
    }
    const p = await pixels(a);
    const counts = new Map();
    for (let i = 0; i < p.length; i += 4) {
      const k = (p[i] << 16) | (p[i + 1] << 8) | p[i + 2];
      counts.set(k, (counts.get(k) || 0) + 1);
    }
    let bg = 0; let bgCount = -1;
    for (const [k, n] of counts) if (n > bgCount) { bg = k; bgCount = n; }
    const br = bg >> 16; const bgG = (bg >> 8) & 255; const bb = bg & 255;
    let foreground = 0;
    for (let i = 0; i < p.length; i += 4) {
      if (Math.abs(p[i] - br) + Math.abs(p[i + 1] - bgG) + Math.abs(p[i + 2] - bb) > 24) foreground++;
    }
    const out = { pixels: p.length / 4, distinct: counts.size, foreground };
    if (b) {
      const q = await pixels(b);
      let changed = 0;
      if (q.length !== p.length) changed = -1;
      else for (let i = 0; i < p.length; i += 4) {
        if (Math.abs(p[i] - q[i]) + Math.abs(p[i + 1] - q[i + 1]) + Math.abs(p[i + 2] - q[i + 2]) > 24) changed++;
      }
      out.changed = changed;
    }
    return out;
  }, [png.toString('base64'), other ? other.toString('base64') : null]);
}

async function checkPage(context, file, serverUrl) {
  const html = fs.readFileSync(file, 'utf8');
  const { bytes, json } = glbOfPage(html);
  const isCollapse = (a) => ((a.extras && a.extras.sgv) || {}).kind === 'wyckoff';
  const animations = (json.animations || []).filter((a) => !isCollapse(a));
  const collapses = (json.animations || []).filter(isCollapse);
  const scene0 = (json.scenes || [])[json.scene || 0] || {};
  const wyckoffList = ((scene0.extras || {}).sgv || {}).wyckoff || [];
  const topNames = (scene0.nodes || []).map((i) => json.nodes[i].name).filter(Boolean);
  const usesDraco = (json.extensionsUsed || []).includes('KHR_draco_mesh_compression');
  if (opt.expectDraco) check(usesDraco, 'expected a model with KHR_draco_mesh_compression');
  if (usesDraco) check(html.includes('id="sgv-draco-wasm"'), 'the model uses Draco but the page carries no decoder');

  const name = path.basename(file, '.html');
  const dir = path.join(opt.artifacts, name + (serverUrl ? '-http' : ''));
  fs.mkdirSync(dir, { recursive: true });
  const url = serverUrl || pathToFileURL(path.resolve(file)).href;
  const page = await context.newPage();
  page.setDefaultTimeout(120000); // software WebGL draws a large scene in seconds per frame
  const requests = []; const errors = [];
  page.on('request', (r) => requests.push(r.url()));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`exception: ${e.message}`));
  page.on('worker', (w) => w.on('console', (m) => { if (m.type() === 'error') errors.push(`worker console: ${m.text()}`); }));
  const report = { page: file, url, glbBytes: bytes, pageBytes: fs.statSync(file).size, operations: animations.length };
  try {
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => (window.sgv && window.sgv.ready) || document.querySelector('.sgv-error'), null, { timeout: 120000 });
    const failed = await page.$eval('#sgv-status', (el) => (el.classList.contains('sgv-error') ? el.textContent : ''));
    check(!failed, `the page could not show its model: ${failed}`);
    if (opt.mcif) {
      const mr = await checkMoments(page, { json, mcif: opt.mcif, perturb: opt.perturbMoments || null });
      console.log(`moments: ${mr.arrows} arrows checked at start, half way and end of ${mr.played.length} operations ` +
        `(max deviation ${mr.worst.toExponential(2)} A): ${JSON.stringify(mr.played)}`);
      if (opt.momentsOnly) return null;
    }
    const canvas = page.locator('#sgv-canvas');
    const shot = async (label) => {
      await page.evaluate(() => window.sgv.render());
      const png = await canvas.screenshot();
      fs.writeFileSync(path.join(dir, `${label}.png`), png);
      return png;
    };
    await page.screenshot({ path: path.join(dir, 'page.png') });

    // Not blank.
    const first = await shot('default');
    const st = await pixelStats(page, first);
    check(st.distinct >= 50 && st.foreground >= st.pixels * 0.01,
      `the canvas looks blank: ${st.distinct} distinct colours, ${st.foreground} of ${st.pixels} pixels off the background`);
    report.defaultView = st;

    // Every operation offered, in the file's order, with its xyz.
    const offered = await page.$$eval('[data-sgv-op]', (els) => els.map((e) => ({ xyz: e.dataset.sgvOp, text: e.textContent, label: e.getAttribute('aria-label') })));
    check(offered.length === animations.length, `${offered.length} [data-sgv-op] elements for ${animations.length} animations`);
    if (opt.expectOps !== null) check(offered.length === opt.expectOps, `${offered.length} operations offered, expected ${opt.expectOps}`);
    animations.forEach((a, i) => {
      const x = (a.extras && a.extras.sgv) || {};
      if (x.xyz) check(offered[i].xyz === x.xyz, `operation ${i}: data-sgv-op="${offered[i].xyz}", the GLB says ${x.xyz}`);
      // The visible label is typeset (bars, sub- and superscripts): compare it without '-', '_' and spaces; the
      // accessible name carries the symbol exactly.
      const label = x.ita || a.name;
      const bare = (t) => t.replace(/[\s_\u2212-]/g, '');
      check(bare(offered[i].text).includes(bare(label)), `operation ${i} is not labelled with "${label}": "${offered[i].text}"`);
      check(offered[i].label === `${label} (${offered[i].xyz})`, `operation ${i}: aria-label "${offered[i].label}", expected "${label} (${offered[i].xyz})"`);
    });
    check(new Set(offered.map((o) => o.xyz)).size === offered.length, 'two operations carry the same data-sgv-op');

    // Choosing an operation changes the picture: up to three non-identity ones, chosen by a real click. The
    // picture part-way through the animation differs from the picture before the choice and from its own start.
    // (The end may look like the start: the copy lands on a copy of the drawn orbit.)
    const moving = animations.map((a, i) => ({ i, xyz: ((a.extras && a.extras.sgv) || {}).xyz || a.name }))
      .filter((o) => o.xyz.replace(/\s/g, '') !== 'x,y,z');
    const pick = [...new Set([moving[0], moving[Math.floor(moving.length / 2)], moving[moving.length - 1]].filter(Boolean))];
    report.opsChecked = [];
    // With many layers the moving copy can hide behind symbols and planes: watch it with the general element's
    // layer alone (where the scene puts the moving copies and their highlights), as a user would.
    const allLayers = await page.evaluate(() => window.sgv.layers);
    const solo = 'motif' in allLayers;
    if (solo) await page.evaluate((ls) => { for (const l of Object.keys(ls)) window.sgv.setLayer(l, l === 'motif'); }, allLayers);
    // What choosing shows a user is the moving copy and its element lit up. A copy that moves little (a general
    // point near an inversion centre shrinks almost in place) shows the choice mostly by the lit element: the
    // choice is also watched with the layer that holds the operation's highlight shown (read from the GLB: the
    // top-level node above each animated "highlight" node). The motion is watched on the moving copy alone (the
    // motif layer with its resting copies hidden): where it starts it covers the drawn general element, and where
    // it goes it may cover the drawn orbit, so beside them a copy that moves a little changes few pixels.
    const parentOf = new Map();
    (json.nodes || []).forEach((n, i) => (n.children || []).forEach((c) => parentOf.set(c, i)));
    const topName = (i) => { while (parentOf.has(i)) i = parentOf.get(i); return json.nodes[i].name; };
    const highlightLayers = (a) => [...new Set(a.channels.map((c) => c.target.node)
      .filter((n) => n !== undefined && (json.nodes[n].name || '').startsWith('highlight')).map(topName))]
      .filter((l) => l in allLayers && l !== 'motif');
    // The motif's resting copies (the drawn orbit), shown or hidden; the operations' moving copies stay.
    const resting = (on) => page.evaluate((v) => {
      for (const n of ['motif proper copies', 'motif improper copies']) {
        const o = window.sgv.ctx.scene.getObjectByName(n.replace(/ /g, '_'));
        if (o) o.visible = v;
      }
    }, on);
    const light = async (ls, on) => { for (const l of ls) await page.evaluate(([n, v]) => window.sgv.setLayer(n, v), [l, on]); };
    for (const o of pick) {
      const lit = solo ? highlightLayers(animations[o.i]) : [];
      const unchosen = await shot(`op${o.i}-before`);
      await light(lit, true);
      const unchosenLit = lit.length ? await shot(`op${o.i}-before-lit`) : null;
      await light(lit, false);
      const el = page.locator(`[data-sgv-op="${o.xyz.replace(/"/g, '\\"')}"]`);
      await el.scrollIntoViewIfNeeded();
      await el.click();
      check(await page.evaluate(() => window.sgv.current) === o.i, `clicking ${o.xyz} did not select operation ${o.i}`);
      check(await el.getAttribute('aria-pressed') === 'true', `clicking ${o.xyz} did not mark it as chosen`);
      const duration = await page.evaluate(() => window.sgv.ops[window.sgv.current].duration);
      check(duration > 0, `operation ${o.xyz}: its animation has no duration`);
      await page.evaluate(() => window.sgv.setTime(0));
      await shot(`op${o.i}-start`);
      await resting(false);
      const s0 = await shot(`op${o.i}-start-alone`);
      await resting(true);
      // Several moments: a copy shrinking through an inversion centre is small at some of them.
      const dChoice = { changed: 0 }; const dMotion = { changed: 0 };
      for (const f of [0.15, 0.4, 0.85]) {
        await page.evaluate((t) => window.sgv.setTime(t), duration * f);
        const s = await shot(`op${o.i}-at${f}`);
        dChoice.changed = Math.max(dChoice.changed, (await pixelStats(page, unchosen, s)).changed);
        await resting(false);
        const alone = await shot(`op${o.i}-at${f}-alone`);
        dMotion.changed = Math.max(dMotion.changed, (await pixelStats(page, s0, alone)).changed);
        await resting(true);
        if (unchosenLit) {
          await light(lit, true);
          const sLit = await shot(`op${o.i}-at${f}-lit`);
          dChoice.changed = Math.max(dChoice.changed, (await pixelStats(page, unchosenLit, sLit)).changed);
          await light(lit, false);
        }
      }
      await page.evaluate((t) => window.sgv.setTime(t), duration);
      await shot(`op${o.i}-end`);
      // Rendering is deterministic (an unchanged scene gives 0 changed pixels), so a few dozen pixels are a change.
      check(dChoice.changed >= 40, `operation ${o.xyz}: choosing it did not change the picture (${dChoice.changed} pixels)`);
      check(dMotion.changed >= 40, `operation ${o.xyz}: its animation does not move anything (${dMotion.changed} pixels changed)`);
      report.opsChecked.push({ xyz: o.xyz, changedByChoice: dChoice.changed, changedByMotion: dMotion.changed, lit });
    }
    if (moving.length) {
      // Scrubber seeks, play advances, pause stops.
      await page.$eval('#sgv-scrub', (s) => { s.value = String(Number(s.max) / 2); s.dispatchEvent(new Event('input')); });
      const half = await page.$eval('#sgv-time', (e) => e.textContent);
      check(/^\s*[0-9.]+ \//.test(half) && Number(half.split('/')[0]) > 0, `the scrubber did not seek: time shows "${half}"`);
      await page.evaluate(() => window.sgv.setTime(0));
      await page.click('#sgv-play');
      await page.waitForFunction(() => Number(document.querySelector('#sgv-scrub').value) > 0);
      await page.click('#sgv-play');
      check(await page.$eval('#sgv-play', (b) => b.getAttribute('aria-pressed')) === 'false', 'pause did not stop the animation');
      await page.evaluate(() => window.sgv.setTime(0));
    }

    if (solo) await page.evaluate((ls) => { for (const [l, v] of Object.entries(ls)) window.sgv.setLayer(l, v); }, allLayers);

    // The magnetic panel (docs/magnetic.md): one row per operation, in the scene's order, a prime on exactly the
    // animations with extras.sgv.primed (with --expect-primed N, N of them); the legend explains the prime.
    const magnetic = ((scene0.extras || {}).sgv || {}).magnetic;
    const magRows = await page.$$eval('[data-sgv-magnetic-op]', (els) => els.map((e) => ({ name: e.dataset.sgvMagneticOp, primed: e.dataset.primed === 'true', text: e.textContent })));
    if (magnetic || opt.expectPrimed !== null) {
      check(magRows.length === animations.length, `${magRows.length} magnetic panel rows for ${animations.length} operations`);
      const primedAnims = animations.filter((a) => ((a.extras && a.extras.sgv) || {}).primed === true);
      animations.forEach((a, i) => {
        const want = ((a.extras && a.extras.sgv) || {}).primed === true;
        const r = magRows[i] || {};
        check(r.name === a.name && r.primed === want && /['\u2032]/.test(r.text || '') === want,
          `magnetic panel row ${i} "${r.text}" (primed ${r.primed}) for animation '${a.name}' (primed ${want})`);
      });
      if (opt.expectPrimed !== null) check(primedAnims.length === opt.expectPrimed && magRows.filter((r) => r.primed).length === opt.expectPrimed,
        `${magRows.filter((r) => r.primed).length} primed operations listed, expected ${opt.expectPrimed}`);
      const legend = await page.$eval('.sgv-magnetic-legend', (e) => e.textContent).catch(() => '');
      check(/time reversal/.test(legend), `the magnetic panel does not explain the prime: "${legend}"`);
      report.magneticRows = magRows.length;
    }

    // The Wyckoff table: one row per special position, in the scene's order; a click plays its collapse.
    const rows = await page.$$eval('[data-sgv-wyckoff]', (els) => els.map((e) => ({ key: e.dataset.sgvWyckoff, text: e.textContent })));
    check(rows.length === wyckoffList.length, `${rows.length} Wyckoff rows for ${wyckoffList.length} positions in the scene`);
    check(collapses.length === wyckoffList.length, `${collapses.length} collapse animations for ${wyckoffList.length} positions`);
    if (opt.expectWyckoff !== null) check(rows.length === opt.expectWyckoff, `${rows.length} Wyckoff positions offered, expected ${opt.expectWyckoff}`);
    wyckoffList.forEach((w, i) => {
      const key = `${w.multiplicity}${w.letter}`;
      check(rows[i].key === key, `Wyckoff row ${i}: ${rows[i].key}, the scene says ${key}`);
      const bare = (s) => s.replace(/[\s_\u2212-]/g, '');
      check(bare(rows[i].text).includes(bare(key + w.site_symmetry)), `Wyckoff row ${key} does not show "${w.site_symmetry}": "${rows[i].text}"`);
    });
    report.wyckoffChecked = [];
    if (rows.length) {
      const ls = await page.evaluate(() => window.sgv.layers);
      await page.evaluate((l) => { for (const k of Object.keys(l)) window.sgv.setLayer(k, k === 'wyckoff'); }, ls);
      for (const i of [...new Set([0, rows.length - 1])]) {
        const key = rows[i].key;
        const before = await shot(`wyckoff-${key}-before`);
        const row = page.locator(`[data-sgv-wyckoff="${key}"]`);
        await row.scrollIntoViewIfNeeded();
        await row.click();
        check(await row.getAttribute('aria-pressed') === 'true', `clicking Wyckoff ${key} did not mark it as chosen`);
        const w = await page.evaluate((k) => window.sgv.wyckoff.find((p) => `${p.multiplicity}${p.letter}` === k), key);
        check(w && w.duration > 0, `Wyckoff ${key}: no collapse animation`);
        await page.evaluate(() => window.sgv.setTime(0));
        const s0 = await shot(`wyckoff-${key}-start`);
        await page.evaluate((t) => window.sgv.setTime(t), w.duration * 0.6);
        const s1 = await shot(`wyckoff-${key}-at0.6`);
        await page.evaluate((t) => window.sgv.setTime(t), w.duration);
        await shot(`wyckoff-${key}-end`);
        const dChoice = (await pixelStats(page, before, s1)).changed;
        const dMotion = (await pixelStats(page, s0, s1)).changed;
        check(dChoice >= 40, `Wyckoff ${key}: choosing it did not change the picture (${dChoice} pixels)`);
        check(dMotion >= 40, `Wyckoff ${key}: its collapse does not move anything (${dMotion} pixels changed)`);
        report.wyckoffChecked.push({ key, changedByChoice: dChoice, changedByMotion: dMotion });
      }
      await page.evaluate((l) => { for (const [k, v] of Object.entries(l)) window.sgv.setLayer(k, v); }, ls);
      await page.click('[data-sgv-op]');  // choosing an operation shows every position again
    }

    // Layers: one toggle per top-level node; hiding one changes the picture, showing it again restores it.
    const layers = await page.$$eval('[data-sgv-layer]', (els) => els.map((e) => e.dataset.sgvLayer));
    check(layers.length === new Set(topNames).size && topNames.every((n) => layers.includes(n)),
      `layer toggles [${layers}] do not match the top-level nodes [${topNames}]`);
    await page.evaluate(() => { window.sgv.view('default'); });
    const before = await shot('layers-all');
    report.layersChecked = [];
    for (const layer of layers) {
      const box = page.locator(`[data-sgv-layer="${layer}"] input`);
      await box.scrollIntoViewIfNeeded();
      await box.click();
      check(await page.evaluate((l) => window.sgv.layers[l], layer) === false, `unchecking ${layer} did not hide it`);
      const hidden = await shot(`layer-${layer}-hidden`);
      await box.click();
      const again = await shot(`layer-${layer}-shown`);
      const dh = await pixelStats(page, before, hidden);
      const da = await pixelStats(page, before, again);
      report.layersChecked.push({ layer, changedPixels: dh.changed });
      // A layer may be invisible from this view (e.g. empty); the first layer with content must show a change.
      check(da.changed <= da.pixels * 0.0005, `showing ${layer} again did not restore the picture (${da.changed} pixels differ)`);
    }
    check(report.layersChecked.length === 0 || report.layersChecked.some((l) => l.changedPixels > 0),
      'hiding a layer never changed the picture');

    // Views.
    for (const v of ['a', 'b', 'c', 'itc']) {
      await page.click(`[data-sgv-view="${v}"]`);
      check(await page.evaluate(() => window.sgv.currentView) === v, `the view button ${v} did not switch the view`);
      const s = await pixelStats(page, await shot(`view-${v}`));
      check(s.foreground >= s.pixels * 0.005, `the view ${v} looks blank`);
    }

    // Requests: only the page itself, data: and blob:.
    const pageUrl = url.split('#')[0];
    const foreign = requests.filter((r) => r !== pageUrl && !r.startsWith('data:') && !r.startsWith('blob:'));
    check(foreign.length === 0, `requests left the page: ${[...new Set(foreign)].slice(0, 5).join(', ')}`);
    report.requests = requests.length;
    check(errors.length === 0, `console errors: ${errors.slice(0, 5).join(' | ')}`);
    return report;
  } finally {
    await page.close();
  }
}

const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgv-html-check-'));
let server = null;
let status = 0;
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: CHROMIUM,
  headless: true,
  viewport: { width: 1280, height: 800 },
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
    '--disable-default-apps', '--disable-extensions'],
});
try {
  for (const file of opt.pages) {
    const runs = [null];
    if (opt.http) {
      const body = fs.readFileSync(file);
      server = http.createServer((req, res) => {
        if (req.url === '/page.html') { res.writeHead(200, { 'content-type': 'text/html; charset=utf-8' }); res.end(body); }
        else { res.writeHead(404); res.end(); }
      });
      await new Promise((r) => server.listen(0, '127.0.0.1', r));
      runs.push(`http://127.0.0.1:${server.address().port}/page.html`);
    }
    for (const serverUrl of runs) {
      try {
        const r = opt.readerOnly ? null : await checkPage(context, file, serverUrl);
        if (opt.momentsOnly) { console.log(`ok   ${file}: moments`); continue; }
        if (r) console.log(`ok   ${file}${serverUrl ? ' (http)' : ''}: ${r.operations} operations, page ${r.pageBytes} B (GLB ${r.glbBytes} B), ` +
          `${r.defaultView.distinct} colours, ${r.requests} requests (page/data/blob only), ops ${JSON.stringify(r.opsChecked)}, wyckoff ${JSON.stringify(r.wyckoffChecked)}, layers ${JSON.stringify(r.layersChecked)}`);
        if (opt.diagram && !serverUrl) {
          const dir = path.join(opt.artifacts, path.basename(file, '.html'));
          const html = fs.readFileSync(file, 'utf8');
          const dr = await checkDiagram(context, pathToFileURL(path.resolve(file)).href, {
            html, json: glbOfPage(html).json, dir, pngStats: pixelStats,
          });
          console.log(`ok   ${file} (diagram): ${JSON.stringify(dr)}`);
        }
        if (opt.noDiagram && !serverUrl) {
          check(!diagramOfPage(fs.readFileSync(file, 'utf8')), 'the page carries a diagram');
          const p = await context.newPage();
          await p.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: 'load' });
          await p.waitForFunction(() => window.sgv && window.sgv.ready, null, { timeout: 120000 });
          const shown = await p.evaluate(() => { const s = document.querySelector('#sgv-panel-diagram'); return Boolean(s && !s.hidden); });
          await p.close();
          check(!shown, 'a page without a diagram shows a diagram panel');
          console.log(`ok   ${file}: no diagram`);
        }
        if (opt.reader && !serverUrl) {
          const dir = path.join(opt.artifacts, path.basename(file, '.html'));
          const rr = await checkReader(context, pathToFileURL(path.resolve(file)).href, {
            cif: opt.cif ? cifExpectations(opt.cif) : null, title: opt.title, dir, json: glbOfPage(fs.readFileSync(file, 'utf8')).json,
          });
          console.log(`ok   ${file} (reader): ${JSON.stringify(rr)}`);
        }
      } catch (e) {
        status = 1;
        console.log(`FAIL ${file}${serverUrl ? ' (http)' : ''}: ${e instanceof CheckError || e instanceof MomentCheckError || e instanceof ReaderCheckError || e instanceof DiagramCheckError ? e.message : e.stack}`);
      }
    }
    if (server) { server.close(); server = null; }
  }
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(status);
