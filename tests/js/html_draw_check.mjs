// What an sgv page draws, checked against the GLB it carries (read here, with the file's own node transforms
// and animation samplers evaluated by this script, not by three.js): Debian's Chromium, headless, software WebGL
// (SwiftShader), driven by npm playwright-core.
//   - the page draws its model in at most --max-calls WebGL draw calls per frame (window.sgvStats.calls, three.js
//     renderer.info), at rest and while an operation plays; `?stats` shows the figures in the view;
//   - the meshes it draws (window.sgvStats.drawn(): glTF node and primitive, world matrix, whether instanced)
//     are exactly the file's mesh primitives that are shown and not at zero scale, with the file's world
//     matrices and handedness (a reflected copy drawn with reflected faces): at rest, part-way through operations chosen by a real click on their buttons, after a real click
//     on a symmetry element in the view (the operation it plays is one of the element's own), with a layer
//     hidden, with a legend entry hidden (every primitive of that material), and with one element highlighted
//     (hover.js's ctx.highlightElements, as the diagram does: drawn on its own, the picture changes, and back);
//   - with --wyckoff: a real click on each Wyckoff row draws only that position's loci in the wyckoff layer and
//     moves what the position's collapse animation moves.
// Timings (first frame, orbiting frame rate) are printed, never asserted: the machine is shared.
// Usage: node html_draw_check.mjs [--max-calls N] [--wyckoff] [--artifacts DIR] PAGE.html
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';
import { accessorData, gltfOfBytes, matMul } from './gltf_io.mjs';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');

const CHROMIUM = '/usr/bin/chromium';
const args = process.argv.slice(2);
const opt = { maxCalls: 300, wyckoff: false, artifacts: 'test-artifacts/html', page: null };
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === '--max-calls') opt.maxCalls = Number(args[++i]);
  else if (a === '--wyckoff') opt.wyckoff = true;
  else if (a === '--artifacts') opt.artifacts = args[++i];
  else if (a.startsWith('--')) { console.error(`html_draw_check: unknown option ${a}`); process.exit(2); }
  else opt.page = a;
}
if (!opt.page) { console.error('usage: node html_draw_check.mjs [--max-calls N] [--wyckoff] [--artifacts DIR] PAGE.html'); process.exit(2); }
if (!fs.existsSync(CHROMIUM)) { console.error(`html_draw_check: ${CHROMIUM} is missing`); process.exit(1); }

class CheckError extends Error {}
function check(cond, what) { if (!cond) throw new CheckError(what); }

// --- the GLB inside the page ---
const html = fs.readFileSync(opt.page, 'utf8');
const b64 = html.match(/<script type="application\/octet-stream" id="sgv-model">([A-Za-z0-9+/=\s]*)<\/script>/);
check(b64, 'the page carries no <script id="sgv-model">');
const g = gltfOfBytes(Buffer.from(b64[1], 'base64'), opt.page);
const { json } = g;
const nodes = json.nodes || [];
const parentOf = new Map();
nodes.forEach((n, i) => (n.children || []).forEach((c) => parentOf.set(c, i)));
const top = (i) => { while (parentOf.has(i)) i = parentOf.get(i); return i; };
const materialName = (m) => (m === undefined ? '' : json.materials[m].name || '');

// --- glTF transforms and animation samplers, evaluated here ---
function compose(t, q, s) {
  const [x, y, z, w] = q;
  const r = [1 - 2 * (y * y + z * z), 2 * (x * y + z * w), 2 * (x * z - y * w),
    2 * (x * y - z * w), 1 - 2 * (x * x + z * z), 2 * (y * z + x * w),
    2 * (x * z + y * w), 2 * (y * z - x * w), 1 - 2 * (x * x + y * y)];
  return [r[0] * s[0], r[1] * s[0], r[2] * s[0], 0, r[3] * s[1], r[4] * s[1], r[5] * s[1], 0,
    r[6] * s[2], r[7] * s[2], r[8] * s[2], 0, t[0], t[1], t[2], 1];
}
function slerp(a, b, u) {
  let d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  const bb = d < 0 ? b.map((x) => -x) : b;
  d = Math.abs(d);
  if (d > 0.9999995) { const q = a.map((x, i) => x + (bb[i] - x) * u); const n = Math.hypot(...q); return q.map((x) => x / n); }
  const th = Math.acos(d); const sn = Math.sin(th);
  const ka = Math.sin((1 - u) * th) / sn; const kb = Math.sin(u * th) / sn;
  return a.map((x, i) => ka * x + kb * bb[i]);
}
const samplerCache = new Map();
function sample(anim, channel, t) {
  const s = anim.samplers[channel.sampler];
  const key = `${s.input}/${s.output}`;
  if (!samplerCache.has(key)) samplerCache.set(key, [accessorData(g, s.input).map((v) => v[0]), accessorData(g, s.output)]);
  const [times, values] = samplerCache.get(key);
  if (t <= times[0]) return values[0];
  if (t >= times[times.length - 1]) return values[values.length - 1];
  let k = 0;
  while (times[k + 1] <= t) k++;
  if (s.interpolation === 'STEP') return values[k];
  check(!s.interpolation || s.interpolation === 'LINEAR', `sampler interpolation ${s.interpolation} is not evaluated by this test`);
  const u = (t - times[k]) / (times[k + 1] - times[k]);
  if (channel.target.path === 'rotation') return slerp(values[k], values[k + 1], u);
  return values[k].map((x, i) => x + (values[k + 1][i] - x) * u);
}
const det3 = (m) => m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) + m[8] * (m[1] * m[6] - m[5] * m[2]);

// The primitives the page should draw: { "node/primitive": world matrix } for the shown layers, without the
// hidden materials and nodes, with animation `anim` (an index into json.animations, or null) at time t.
function expected({ layers, anim = null, t = 0, hiddenMaterials = [], hiddenNodes = [] }) {
  const trs = nodes.map((n) => ({ t: n.translation || [0, 0, 0], r: n.rotation || [0, 0, 0, 1], s: n.scale || [1, 1, 1] }));
  if (anim !== null) {
    const a = json.animations[anim];
    for (const c of a.channels) trs[c.target.node][{ translation: 't', rotation: 'r', scale: 's' }[c.target.path]] = sample(a, c, t);
  }
  const world = new Array(nodes.length);
  const worldOf = (i) => {
    if (world[i]) return world[i];
    const n = nodes[i];
    const local = n.matrix || compose(trs[i].t, trs[i].r, trs[i].s);
    world[i] = parentOf.has(i) ? matMul(worldOf(parentOf.get(i)), local) : local;
    return world[i];
  };
  const hidden = new Set(hiddenNodes);
  const out = new Map();
  nodes.forEach((n, i) => {
    if (n.mesh === undefined || !layers[nodes[top(i)].name]) return;
    for (let p = i; p !== undefined; p = parentOf.get(p)) if (hidden.has(p)) return;
    const m = worldOf(i);
    if (Math.abs(det3(m)) < 1e-12) return;
    json.meshes[n.mesh].primitives.forEach((prim, k) => {
      if (!hiddenMaterials.includes(materialName(prim.material))) out.set(`${i}/${k}`, m);
    });
  });
  return out;
}

function compare(page, want, what) {
  const got = new Map();
  for (const d of page) {
    const key = `${d.node}/${d.primitive}`;
    check(!got.has(key), `${what}: node ${nodes[d.node] && nodes[d.node].name} (${key}) is drawn twice`);
    got.set(key, d);
  }
  const name = (key) => `"${nodes[Number(key.split('/')[0])].name}" (${key})`;
  const missing = [...want.keys()].filter((k) => !got.has(k));
  const extra = [...got.keys()].filter((k) => !want.has(k));
  check(!missing.length, `${what}: ${missing.length} primitives not drawn, e.g. ${missing.slice(0, 3).map(name).join(', ')}`);
  check(!extra.length, `${what}: ${extra.length} primitives drawn that the file hides, e.g. ${extra.slice(0, 3).map(name).join(', ')}`);
  let worst = 0; let where = '';
  for (const [k, m] of want) {
    const e = Math.max(...m.map((x, j) => Math.abs(x - got.get(k).matrix[j])));
    if (e > worst) { worst = e; where = k; }
  }
  check(worst < 1e-4, `${what}: ${name(where)} is drawn ${worst.toExponential(2)} away from its place in the file`);
  // A reflected copy (det < 0) must be drawn with reflected faces, or its inside shows.
  const wrong = [...want].filter(([k, m]) => got.get(k).reflected !== det3(m) < 0).map(([k]) => k);
  check(!wrong.length, `${what}: ${wrong.length} primitives drawn with the wrong handedness, e.g. ${wrong.slice(0, 3).map(name).join(', ')}`);
  return { primitives: got.size, instanced: page.filter((d) => d.batched).length };
}

// Pixels that differ between two PNG screenshots, decoded by the page.
async function changedPixels(page, a, b) {
  return page.evaluate(async ([x, y]) => {
    const px = async (s) => {
      const img = new Image(); img.src = `data:image/png;base64,${s}`; await img.decode();
      const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
      const gc = c.getContext('2d'); gc.drawImage(img, 0, 0);
      return gc.getImageData(0, 0, img.width, img.height).data;
    };
    const p = await px(x); const q = await px(y); let n = 0;
    for (let i = 0; i < p.length; i += 4) if (Math.abs(p[i] - q[i]) + Math.abs(p[i + 1] - q[i + 1]) + Math.abs(p[i + 2] - q[i + 2]) > 24) n++;
    return n;
  }, [a.toString('base64'), b.toString('base64')]);
}

const opAnims = (json.animations || []).map((a, i) => ({ a, i })).filter(({ a }) => ((a.extras || {}).sgv || {}).kind !== 'wyckoff');
// "-x+y+1/2" -> rows of W and w mod 1 in 1/24, to compare operations modulo lattice translations.
const opKey = (xyz) => xyz.replace(/\s/g, '').split(',').map((r) => {
  const v = [0, 0, 0, 0];
  for (const m of r.matchAll(/([+-]?)(\d+(?:\/\d+)?)?([xyz]?)/g)) {
    if (!m[0]) continue;
    const s = m[1] === '-' ? -1 : 1; let c = 1;
    if (m[2]) { const [p, q] = m[2].split('/'); c = Number(p) / (q ? Number(q) : 1); }
    if (m[3]) v['xyz'.indexOf(m[3])] += s * c; else v[3] += s * c;
  }
  return `${v.slice(0, 3)}|${((Math.round(v[3] * 24) % 24) + 24) % 24}`;
}).join(';');

const dir = path.join(opt.artifacts, `${path.basename(opt.page, '.html')}-draw`);
fs.mkdirSync(dir, { recursive: true });
const userDataDir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgv-draw-check-'));
const context = await chromium.launchPersistentContext(userDataDir, {
  executablePath: CHROMIUM, headless: true, viewport: { width: 1280, height: 800 },
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
    '--disable-default-apps', '--disable-extensions'],
});
let status = 0;
const report = { page: opt.page, nodes: nodes.length };
try {
  const page = await context.newPage();
  page.setDefaultTimeout(300000);
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(e.message));
  const t0 = Date.now();
  await page.goto(`${pathToFileURL(path.resolve(opt.page)).href}?stats`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.sgv && window.sgv.ready && window.sgvStats && window.sgvStats.firstFrameMs !== null);
  report.readyWallMs = Date.now() - t0;
  const stats = () => page.evaluate(() => { window.sgv.render(); const s = window.sgvStats; return { calls: s.calls, triangles: s.triangles, drawn: s.drawn() }; });
  const layerState = () => page.evaluate(() => window.sgv.layers);
  const canvas = page.locator('#sgv-canvas');
  const shot = async (label) => { await page.evaluate(() => window.sgv.render()); const png = await canvas.screenshot(); fs.writeFileSync(path.join(dir, `${label}.png`), png); return png; };

  // The figures, in window.sgvStats and in the view.
  const first = await page.evaluate(() => ({ ...window.sgvStats }));
  for (const k of ['calls', 'triangles', 'cpuMs', 'firstFrameMs', 'batches', 'batchedMeshes']) {
    check(typeof first[k] === 'number' && first[k] >= 0, `window.sgvStats.${k} is ${first[k]}`);
  }
  check(first.calls > 0 && first.triangles > 0, `window.sgvStats: ${first.calls} calls, ${first.triangles} triangles`);
  // A software renderer's first frame finds its shader programs compiled (warmup.js): the materials' look-alikes
  // drawn before the nodes are read have the same programs as the model's meshes.
  check(typeof first.programs === 'number' && first.programs > 0, `window.sgvStats.programs is ${first.programs}`);
  if (first.software) check(first.firstFrameCompiled === 0, `the first frame compiled ${first.firstFrameCompiled} shader programs the warm-up had not`);
  Object.assign(report, { firstFrameMs: first.firstFrameMs, modelMs: first.modelMs, scriptMs: first.scriptMs, loadMs: first.loadMs, batches: first.batches, batchedMeshes: first.batchedMeshes, software: first.software, programs: first.programs, firstFrameCompiled: first.firstFrameCompiled });

  // At rest.
  let s = await stats();
  const panel = await page.$eval('#sgv-stats', (e) => e.textContent).catch(() => null);
  check(panel && panel.includes(`${s.calls} draw calls`), `?stats: the view shows "${panel}", not ${s.calls} draw calls`);
  check(s.calls <= opt.maxCalls, `at rest the page makes ${s.calls} draw calls, more than ${opt.maxCalls}`);
  report.rest = { calls: s.calls, triangles: s.triangles, ...compare(s.drawn, expected({ layers: await layerState() }), 'at rest') };
  check(report.rest.instanced > 0, 'nothing is drawn instanced');

  // Operations chosen by a click on their buttons, part-way through their animation.
  const moving = opAnims.filter(({ a }) => a.extras.sgv.xyz.replace(/\s/g, '') !== 'x,y,z');
  const pick = [...new Set([moving[0], moving[Math.floor(moving.length / 2)], moving[moving.length - 1]].filter(Boolean))];
  report.ops = [];
  for (const { a, i } of pick) {
    const button = page.locator(`[data-sgv-op="${a.extras.sgv.xyz}"]`);
    await button.scrollIntoViewIfNeeded();
    await button.click();
    const duration = await page.evaluate(() => window.sgv.ops[window.sgv.current].duration);
    const t = duration * 0.37;
    await page.evaluate((x) => window.sgv.setTime(x), t);
    s = await stats();
    check(s.calls <= opt.maxCalls, `operation ${a.extras.sgv.xyz} playing: ${s.calls} draw calls, more than ${opt.maxCalls}`);
    const r = compare(s.drawn, expected({ layers: await layerState(), anim: i, t }), `operation ${a.extras.sgv.xyz} at t=${t.toFixed(3)}`);
    const restKeys = expected({ layers: await layerState() });
    const movedByFile = [...expected({ layers: await layerState(), anim: i, t })].filter(([k, m]) => !restKeys.has(k) || Math.max(...m.map((x, j) => Math.abs(x - restKeys.get(k)[j]))) > 1e-6).length;
    check(movedByFile > 0, `operation ${a.extras.sgv.xyz}: the file moves nothing at t=${t.toFixed(3)} (the test would prove nothing)`);
    report.ops.push({ xyz: a.extras.sgv.xyz, calls: s.calls, moved: movedByFile, ...r });
  }

  // A click on a symmetry element in the view plays one of its operations (picking through the instanced meshes).
  const layers0 = await layerState();
  const elementLayers = ['rotations', 'screws', 'rotoinversions', 'mirrors', 'glides', 'inversions'].filter((l) => l in layers0);
  let clicked = null;
  for (const layer of elementLayers) {
    await page.evaluate((k) => { for (const l of Object.keys(window.sgv.layers)) window.sgv.setLayer(l, l === k); }, layer);
    const targets = await page.evaluate((k) => {
      const out = [];
      const root = window.sgv.ctx.layerNodes[k];
      root.traverse((o) => {
        const x = o.userData.sgv;
        if (!x || !x.symbol || out.length >= 8) return;
        let mesh = null;
        o.traverse((m) => { if (!mesh && m.isMesh) mesh = m; });
        if (!mesh) return;
        mesh.geometry.computeBoundingSphere();
        const c = mesh.geometry.boundingSphere.center.clone().applyMatrix4(mesh.matrixWorld).project(window.sgv.ctx.camera);
        const r = window.sgv.ctx.canvas.getBoundingClientRect();
        out.push({ name: o.userData.name || o.name, ops: x.operations || [], x: r.left + ((c.x + 1) / 2) * r.width, y: r.top + ((1 - c.y) / 2) * r.height });
      });
      return out;
    }, layer);
    for (const e of targets) {
      await page.mouse.move(e.x, e.y);
      const tip = await page.waitForFunction(() => !document.querySelector('#sgv-tooltip').hidden && document.querySelector('#sgv-tooltip').dataset.kind, null, { timeout: 5000 }).then((h) => h.jsonValue()).catch(() => null);
      if (tip !== 'element') continue;
      const before = await page.evaluate(() => window.sgv.current);
      await page.mouse.down(); await page.mouse.up();
      const now = await page.evaluate(() => window.sgv.current);
      if (now < 0 || now === before) continue;
      const xyz = opAnims[now].a.extras.sgv.xyz;
      const hovered = await page.evaluate(() => window.sgv.ctx.hovered && window.sgv.ctx.hovered.node && (window.sgv.ctx.hovered.node.userData.name || window.sgv.ctx.hovered.node.name));
      const own = await page.evaluate((n) => { let x = null; window.sgv.ctx.root.traverse((o) => { if ((o.userData.name || o.name) === n && o.userData.sgv) x = o.userData.sgv.operations; }); return x; }, hovered);
      check(own && own.some((o) => opKey(o) === opKey(xyz)), `clicking element "${hovered}" played ${xyz}, not one of its operations ${JSON.stringify(own)}`);
      await page.mouse.move(1, 1);
      await page.evaluate((ls) => { for (const [l, v] of Object.entries(ls)) window.sgv.setLayer(l, v); }, layers0);
      const duration = await page.evaluate(() => window.sgv.ops[window.sgv.current].duration);
      await page.evaluate((x) => window.sgv.setTime(x), duration * 0.37);
      s = await stats();
      clicked = { layer, element: hovered, xyz, calls: s.calls, ...compare(s.drawn, expected({ layers: await layerState(), anim: opAnims[now].i, t: duration * 0.37 }), `after clicking element "${hovered}"`) };
      break;
    }
    if (clicked) break;
  }
  check(clicked, `no symmetry element in [${elementLayers}] could be hovered and clicked to play an operation`);
  report.clicked = clicked;
  await page.mouse.move(1, 1);
  await page.evaluate((ls) => { for (const [l, v] of Object.entries(ls)) window.sgv.setLayer(l, v); }, layers0);
  await page.evaluate(() => window.sgv.setTime(0));

  // A layer hidden with its checkbox; a legend entry hidden with its button.
  const current = opAnims[await page.evaluate(() => window.sgv.current)].i;
  const hideLayer = ['screws', 'rotations', 'mirrors', 'cell'].find((l) => layers0[l]);
  if (hideLayer) {
    await page.click(`[data-sgv-layer="${hideLayer}"] input`);
    s = await stats();
    report.layerHidden = { layer: hideLayer, ...compare(s.drawn, expected({ layers: await layerState(), anim: current, t: 0 }), `layer ${hideLayer} hidden`) };
    await page.click(`[data-sgv-layer="${hideLayer}"] input`);
  }
  const entry = await page.$$eval('[data-sgv-legend]', (els) => els.map((e) => e.dataset.sgvLegend)).then((l) => l.find((m) => /axis|screw|mirror|glide|motif/.test(m)) || l[0]);
  if (entry) {
    const btn = page.locator(`[data-sgv-legend="${entry}"]`);
    await btn.scrollIntoViewIfNeeded();
    await btn.click();
    s = await stats();
    report.legendHidden = { material: entry, ...compare(s.drawn, expected({ layers: await layerState(), anim: current, t: 0, hiddenMaterials: [entry] }), `legend "${entry}" hidden`) };
    await btn.click();
  }

  // One element highlighted: drawn on its own (not instanced), in place, and the picture changes.
  const hl = await page.evaluate(() => {
    window.sgvTestNode = (n) => { let x = null; window.sgv.ctx.root.traverse((o) => { if (!x && (o.userData.name || o.name) === n) x = o; }); return x; };
    let node = null;
    window.sgv.ctx.root.traverse((o) => { if (!node && o.userData.sgv && o.userData.sgv.symbol && o.children.length) node = o; });
    return node && (node.userData.name || node.name);
  });
  if (hl) {
    await page.$eval('#sgv-stats', (e) => { e.style.visibility = 'hidden'; }); // its figures change
    const plain = await shot('highlight-off');
    await page.evaluate((n) => window.sgv.ctx.highlightElements([window.sgvTestNode(n)]), hl);
    const lit = await shot('highlight-on');
    s = await stats();
    const want = expected({ layers: await layerState(), anim: current, t: 0 });
    compare(s.drawn, want, `element "${hl}" highlighted`);
    const single = s.drawn.filter((d) => !d.batched).length;
    check(single > 0, `element "${hl}" highlighted: nothing drawn on its own`);
    check(s.calls <= opt.maxCalls, `element "${hl}" highlighted: ${s.calls} draw calls`);
    const changed = await changedPixels(page, plain, lit);
    check(changed >= 20, `highlighting "${hl}" changed ${changed} pixels`);
    await page.evaluate(() => window.sgv.ctx.highlightElements([]));
    const back = await changedPixels(page, plain, await shot('highlight-back'));
    check(back === 0, `the picture differs in ${back} pixels after the highlight of "${hl}" is taken off`);
    report.highlight = { element: hl, single, changed };
  }

  // Wyckoff rows: only the chosen position's loci, and its collapse moving what the file says.
  if (opt.wyckoff) {
    const list = ((json.scenes[json.scene || 0].extras || {}).sgv || {}).wyckoff || [];
    check(list.length > 0, 'no Wyckoff positions in the scene');
    const wyckoffLayer = (json.scenes[json.scene || 0].nodes || []).find((i) => nodes[i].name === 'wyckoff');
    report.wyckoff = [];
    for (const w of list) {
      const row = page.locator(`[data-sgv-wyckoff="${w.multiplicity}${w.letter}"]`);
      await row.scrollIntoViewIfNeeded();
      await row.click();
      const anim = json.animations.findIndex((a) => a.name === w.animation);
      const duration = await page.evaluate(() => window.sgv.ctx.state.action.getClip().duration);
      await page.evaluate((x) => window.sgv.setTime(x), duration * 0.37);
      s = await stats();
      const others = (nodes[wyckoffLayer].children || []).filter((c) => nodes[c].name !== w.animation);
      report.wyckoff.push({ position: `${w.multiplicity}${w.letter}`, calls: s.calls, ...compare(s.drawn, expected({ layers: await layerState(), anim, t: duration * 0.37, hiddenNodes: others }), `Wyckoff ${w.multiplicity}${w.letter}`) });
    }
  }

  // Orbiting (printed only).
  await page.evaluate(() => window.sgv.view('default'));
  report.orbit = await page.evaluate(() => window.sgvStats.orbit(3));
  report.frameMs = await page.evaluate(() => window.sgvStats.frameMs);
  check(errors.length === 0, `console errors: ${errors.slice(0, 5).join(' | ')}`);
  console.log(`ok   ${opt.page}: ${JSON.stringify(report)}`);
} catch (e) {
  status = 1;
  console.log(`FAIL ${opt.page}: ${e instanceof CheckError ? e.message : e.stack}`);
} finally {
  await context.close();
  fs.rmSync(userDataDir, { recursive: true, force: true });
}
process.exit(status);
