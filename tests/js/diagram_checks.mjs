// The ITA diagram on a page (exporters/html/viewer/diagram.js, docs/diagrams.md), checked in the browser against
// what the page file carries, read here independently of the page's code: the SVG in
// <script type="image/svg+xml" id="sgv-diagram"> (its data-sgv-* attributes) and the GLB's element nodes
// (extras.sgv ita and operations) and animations (extras.sgv xyz and ita).
//   - the SVG's data-sgv-xyz agree with the scene: every ITA symbol of the diagram is an element node's, with the
//     same xyz triplet;
//   - the diagram is in the page, beside the 3D view (right of it; below it on a narrow screen), with every
//     symbol of the SVG;
//   - hovering a symbol (a real pointer over a point where the symbol is the topmost element) lights up element
//     nodes in 3D that carry its ITA symbols (and only elements drawn at its place), and the 3D picture changes;
//   - clicking it plays an animation whose operation equals one of the symbol's data-sgv-xyz modulo lattice
//     translations, and marks the symbol;
//   - choosing each operation in the operation list marks exactly the symbols whose data-sgv-ops contain its ITA
//     symbol (with the elements drawn with them) and the one general-position circle of that operation;
//   - hovering an element in 3D marks its symbol; a click on a general-position circle plays its operation.
// Exported for html_check.mjs (--diagram); throws DiagramCheckError.
import fs from 'node:fs';
import path from 'node:path';

export class DiagramCheckError extends Error {}
function check(cond, what) { if (!cond) throw new DiagramCheckError(what); }

// "-x+y+1/2,..." -> { W: [[...]], w: [...] } (rows of integers, translations as numbers).
function parseTriplet(text) {
  const rows = String(text).replace(/\s/g, '').toLowerCase().split(',');
  if (rows.length !== 3) return null;
  const W = []; const w = [];
  for (const row of rows) {
    const r = [0, 0, 0]; let t = 0;
    const terms = row.match(/[+-]?[^+-]+/g) || [];
    for (const term of terms) {
      const m = term.match(/^([+-]?)(\d+(?:\/\d+)?)?\*?([xyz])?$/);
      if (!m || (!m[2] && !m[3])) return null;
      const sign = m[1] === '-' ? -1 : 1;
      let v = 1;
      if (m[2]) { const [p, q] = m[2].split('/').map(Number); v = p / (q || 1); }
      if (m[3]) r['xyz'.indexOf(m[3])] += sign * v; else t += sign * v;
    }
    W.push(r); w.push(t);
  }
  return { W, w };
}
// Equal modulo lattice translations: the same W, translations differing by integers.
function sameCoset(a, b) {
  const p = parseTriplet(a); const q = parseTriplet(b);
  if (!p || !q) return false;
  for (let i = 0; i < 3; i++) {
    for (let j = 0; j < 3; j++) if (p.W[i][j] !== q.W[i][j]) return false;
    const d = p.w[i] - q.w[i];
    if (Math.abs(d - Math.round(d)) > 1e-9) return false;
  }
  return true;
}

const attr = (tag, name) => {
  const m = tag.match(new RegExp(`\\s${name}="([^"]*)"`));
  return m ? m[1].replace(/&amp;/g, '&').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"') : undefined;
};
const split = (s) => (s ? s.split(' | ').map((x) => x.trim()).filter(Boolean) : []);

// The same element moved by a lattice translation t: (W, w) and (W, w + t - W t) for an integer t (searched in
// -2..2, enough for the box the scene draws).
function sameUpToTranslate(a, b) {
  const p = parseTriplet(a); const q = parseTriplet(b);
  if (!p || !q) return false;
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) if (p.W[i][j] !== q.W[i][j]) return false;
  for (let t0 = -2; t0 <= 2; t0++) for (let t1 = -2; t1 <= 2; t1++) for (let t2 = -2; t2 <= 2; t2++) {
    const t = [t0, t1, t2];
    let ok = true;
    for (let i = 0; ok && i < 3; i++) {
      const shift = t[i] - (p.W[i][0] * t0 + p.W[i][1] * t1 + p.W[i][2] * t2);
      ok = Math.abs(p.w[i] + shift - q.w[i]) < 1e-9;
    }
    if (ok) return true;
  }
  return false;
}

// The SVG's symbols, in document order: the element <g>s of the symmetry-element panel and the circles of the
// general-position panel.
export function diagramOfPage(html) {
  const m = html.match(/<script type="image\/svg\+xml" id="sgv-diagram">([\s\S]*?)<\/script>/);
  if (!m) return null;
  const svg = m[1];
  const elements = []; const circles = [];
  let panel = '';
  for (const g of svg.matchAll(/<g\b([^>]*)>(<\/g>)?/g)) {
    const tag = g[1];
    const p = attr(tag, 'data-sgv-panel');
    if (p) { panel = p; continue; }
    const e = {
      kind: attr(tag, 'data-sgv-kind'), symbol: attr(tag, 'data-sgv-symbol'), ops: split(attr(tag, 'data-sgv-ops')),
      xyz: split(attr(tag, 'data-sgv-xyz')), at: attr(tag, 'data-sgv-at'), line: attr(tag, 'data-sgv-line'),
      height: attr(tag, 'data-sgv-height'), point: attr(tag, 'data-sgv-point'), empty: Boolean(g[2]),
    };
    if (panel === 'symmetry-elements' && e.kind) elements.push(e);
    if (panel === 'general-position' && e.point && e.xyz.length) circles.push(e);
  }
  return { svg, elements, circles, viewBox: attr(svg.match(/<svg\b[^>]*>/)[0], 'viewBox') };
}

// The place key of an element of the diagram as the test reads it: where its symbol is drawn.
const place = (e) => (e.at !== undefined ? `at ${e.at}` : e.line !== undefined ? `line ${e.line}` : `height ${e.symbol}`);

export async function checkDiagram(context, url, { html, json, dir, pngStats }) {
  try {
    return await diagramChecks(context, url, { html, json, dir, pngStats });
  } catch (e) {
    if (e instanceof DiagramCheckError) throw e;
    throw new DiagramCheckError(`${step}: ${e.message.split('\n')[0]}`);
  }
}

let step = 'start'; // what the check was doing, for a timeout's message

async function diagramChecks(context, url, { html, json, dir, pngStats }) {
  const d = diagramOfPage(html);
  check(d, 'the page carries no <script id="sgv-diagram">');
  check(d.elements.length > 0 && d.circles.length > 0, 'the diagram has no symbols or no general-position circles');
  check(/^[\d.\s-]+$/.test(d.viewBox || ''), 'the diagram has no viewBox');
  const report = { symbols: d.elements.length, circles: d.circles.length };

  // The SVG's xyz against the scene's element nodes (a separate path: elements_layer.cpp).
  const nodeXyz = new Map();
  for (const n of json.nodes || []) {
    const x = n.extras && n.extras.sgv;
    if (!x || !Array.isArray(x.ita) || !Array.isArray(x.operations)) continue;
    x.ita.forEach((s, k) => nodeXyz.set(s, x.operations[k]));
  }
  let agreed = 0; let dataOnly = 0;
  for (const e of d.elements) {
    check(e.ops.length === e.xyz.length && e.ops.length > 0, `symbol ${e.symbol} ${e.ops}: ${e.ops.length} ops, ${e.xyz.length} xyz`);
    // An empty <g> is data only (an inclined element that meets the cell where its h = 0 point is not drawn, e.g. at
    // a corner): nothing to point at, and the 3D scene need not have that translate.
    if (e.empty) { dataOnly++; continue; }
    e.ops.forEach((s, k) => {
      check(nodeXyz.has(s), `the diagram's "${s}" is no element of the 3D scene`);
      check(nodeXyz.get(s) === e.xyz[k], `"${s}": data-sgv-xyz ${e.xyz[k]}, the scene's element says ${nodeXyz.get(s)}`);
      agreed++;
    });
  }
  report.opsAgreeingWithScene = agreed;
  report.dataOnly = dataOnly;
  const anims = (json.animations || []).filter((a) => ((a.extras && a.extras.sgv) || {}).kind !== 'wyckoff')
    .map((a) => ({ xyz: a.extras.sgv.xyz, ita: a.extras.sgv.ita }));

  const page = await context.newPage();
  page.setDefaultTimeout(120000);
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`exception: ${e.message}`));
  try {
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.sgv && window.sgv.ready, null, { timeout: 120000 });
    const canvas = page.locator('#sgv-canvas');
    const shot = async () => { await page.evaluate(() => window.sgv.render()); return canvas.screenshot(); };

    // In the page, beside the view, every symbol there.
    const lay = await page.evaluate(() => {
      const p = document.querySelector('#sgv-panel-diagram');
      const svg = p && p.querySelector('svg');
      const v = document.querySelector('#sgv-viewport').getBoundingClientRect();
      if (!svg) return null;
      const r = svg.getBoundingClientRect();
      return {
        elements: svg.querySelectorAll('[data-sgv-panel="symmetry-elements"] g[data-sgv-kind]').length,
        circles: svg.querySelectorAll('[data-sgv-panel="general-position"] g[data-sgv-point]').length,
        left: r.left, width: r.width, height: r.height, viewRight: v.right, hidden: p.hidden,
      };
    });
    check(lay && !lay.hidden, 'the page shows no diagram panel');
    check(lay.elements === d.elements.length, `the page shows ${lay.elements} element symbols, its SVG has ${d.elements.length}`);
    check(lay.circles >= d.circles.length, `the page shows ${lay.circles} circles, its SVG has ${d.circles.length}`);
    check(lay.left >= lay.viewRight - 1 && lay.width >= 200 && lay.height >= 150, `the diagram is not beside the view: ${JSON.stringify(lay)}`);
    report.layout = { width: Math.round(lay.width), height: Math.round(lay.height) };
    await page.screenshot({ path: path.join(dir, 'diagram-page.png') });

    // Points where a drawn symbol is the topmost thing under the pointer (document.elementFromPoint).
    const spots = await page.evaluate(() => {
      const svg = document.querySelector('#sgv-panel-diagram svg');
      const all = [...svg.querySelectorAll('[data-sgv-panel="symmetry-elements"] g[data-sgv-kind]')];
      const out = [];
      all.forEach((g, index) => {
        if (!g.childElementCount) return;
        const tries = [];
        for (const c of g.children) {
          const r = c.getBoundingClientRect();
          tries.push([r.left + r.width / 2, r.top + r.height / 2]);
          if (c.localName === 'polyline') {
            const m = c.getScreenCTM();
            const pts = c.getAttribute('points').trim().split(/\s+/).map((p) => p.split(',').map(Number));
            for (let k = 0; k + 1 < pts.length; k++) {
              for (const f of [0.3, 0.5, 0.7, 0.15, 0.85]) {
                const x = pts[k][0] + f * (pts[k + 1][0] - pts[k][0]); const y = pts[k][1] + f * (pts[k + 1][1] - pts[k][1]);
                tries.push([m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f]);
              }
            }
          }
        }
        const hit = tries.find(([x, y]) => { const e = document.elementFromPoint(x, y); return e && e.closest('g[data-sgv-kind]') === g; });
        if (hit) out.push({ index, x: hit[0], y: hit[1], kind: g.dataset.sgvKind, symbol: g.dataset.sgvSymbol });
      });
      return out;
    });
    const drawn = d.elements.filter((e) => !e.empty).length;
    check(spots.length >= Math.min(drawn, 3), `only ${spots.length} of ${drawn} drawn symbols can be pointed at`);
    // One symbol of each kind and symbol first, then others, at most 8.
    const seen = new Set(); const sample = [];
    for (const s of spots) if (!seen.has(`${s.kind} ${s.symbol}`)) { seen.add(`${s.kind} ${s.symbol}`); sample.push(s); }
    for (const s of spots) if (sample.length < 8 && !sample.includes(s)) sample.push(s);
    sample.splice(8);

    const byPlace = new Map();
    for (const e of d.elements) { const k = place(e); if (!byPlace.has(k)) byPlace.set(k, new Set()); for (const o of e.ops) byPlace.get(k).add(o); }
    report.hovered = [];
    await page.mouse.move(2, 2);
    for (const s of sample) {
      const e = d.elements[s.index];
      const what = `${e.symbol} ${e.ops[0]}`;
      step = `hovering ${what} at ${Math.round(s.x)},${Math.round(s.y)}`;
      await page.mouse.move(2, 2);
      await page.waitForFunction(() => window.sgv.diagram.hovered < 0);
      await page.evaluate(() => window.sgv.pause());
      const before = await shot();
      await page.mouse.move(s.x, s.y);
      await page.waitForFunction(() => window.sgv.diagram.hovered >= 0);
      const lit = await page.evaluate(() => window.sgv.diagram.lit);
      const after = await shot();
      const changed = (await pngStats(page, before, after)).changed;
      check(lit.length > 0, `hovering ${what} lit no element in 3D`);
      check(lit.some((n) => n.ita.some((x) => e.ops.includes(x))), `hovering ${what} lit ${lit.map((n) => n.name)}, none of them carries its operations`);
      const here = byPlace.get(place(e));
      check(lit.every((n) => n.ita.some((x) => here.has(x))), `hovering ${what} lit ${lit.map((n) => n.name)}: not all of them are drawn at its place`);
      check(changed >= 10, `hovering ${what} did not change the 3D picture (${changed} pixels)`);

      // Click: plays one of its operations (modulo lattice translations) and marks the symbol.
      await page.mouse.click(s.x, s.y);
      const st = await page.evaluate((i) => ({ cur: window.sgv.current, playing: document.querySelector('#sgv-play').getAttribute('aria-pressed'),
        marked: window.sgv.diagram.svg.querySelectorAll('[data-sgv-panel="symmetry-elements"] g[data-sgv-kind]')[i].classList.contains('sgv-playing') }), s.index);
      check(st.cur >= 0, `clicking ${what} played nothing`);
      const played = anims[st.cur];
      check(e.xyz.some((x) => sameCoset(x, played.xyz)), `clicking ${what} played ${played.ita} (${played.xyz}), none of its operations ${e.xyz.join(' | ')}`);
      check(st.playing === 'true', `clicking ${what}: the animation does not play`);
      check(st.marked, `clicking ${what}: the symbol is not marked as playing`);
      report.hovered.push({ symbol: e.symbol, ops: e.ops.join(' | '), lit: lit.length, changed, played: played.ita, exact: e.ops.includes(played.ita) });
    }
    await page.mouse.move(2, 2);
    await page.waitForFunction(() => window.sgv.diagram.hovered < 0);
    check((await page.evaluate(() => window.sgv.diagram.lit)).length === 0, 'leaving the diagram left elements lit');

    step = 'the operation list';
    // Every operation chosen in the list marks the symbols whose data-sgv-ops contain it, and its circle.
    let withSymbols = 0;
    const drawnPlaces = new Set(d.elements.filter((e) => !e.empty).map(place));
    const svgShot = page.locator('#sgv-panel-diagram svg');
    let visibleChange = -1;
    let plain = null; // the diagram while an operation without symbols plays (the identity)
    for (let i = 0; i < anims.length; i++) {
      const a = anims[i];
      const btn = page.locator(`[data-sgv-op][data-index="${i}"]`);
      await btn.scrollIntoViewIfNeeded();
      await btn.click();
      const got = await page.evaluate(() => {
        const svg = window.sgv.diagram.svg;
        const els = [...svg.querySelectorAll('[data-sgv-panel="symmetry-elements"] g[data-sgv-kind]')];
        const cs = [...svg.querySelectorAll('[data-sgv-panel="general-position"] g[data-sgv-xyz]')];
        return { els: els.map((g, k) => (g.classList.contains('sgv-playing') ? k : -1)).filter((k) => k >= 0),
          circles: cs.map((g) => (g.classList.contains('sgv-playing') ? g.dataset.sgvXyz : null)).filter(Boolean) };
      });
      // A data-only element (an empty <g>) is marked with the drawn symbol at its place, if there is one.
      const want = d.elements.map((e, k) => (e.ops.includes(a.ita) && (!e.empty || drawnPlaces.has(place(e))) ? k : -1))
        .filter((k) => k >= 0);
      for (const k of want) check(got.els.includes(k), `playing ${a.ita}: the symbol ${d.elements[k].symbol} ${d.elements[k].ops.join(' | ')} is not marked`);
      const places = new Set(want.map((k) => place(d.elements[k])));
      for (const k of got.els) check(places.has(place(d.elements[k])), `playing ${a.ita}: ${d.elements[k].symbol} ${d.elements[k].ops.join(' | ')} is marked, not drawn with its element`);
      if (want.length) {
        withSymbols++;
        check(got.els.some((k) => !d.elements[k].empty), `playing ${a.ita}: no drawn symbol is marked`);
        if (visibleChange < 0 && plain) visibleChange = (await pngStats(page, plain, await svgShot.screenshot())).changed;
      } else if (!plain) {
        plain = await svgShot.screenshot();
      }
      check(got.circles.length === 1 && sameCoset(got.circles[0], a.xyz), `playing ${a.ita} (${a.xyz}) marks the circles [${got.circles}]`);
    }
    check(withSymbols >= 1, 'no operation of the list has a symbol in the diagram');
    check(visibleChange > 0, `marking a symbol does not change the diagram's pixels (${visibleChange})`);
    report.opsWithSymbols = `${withSymbols} of ${anims.length}`;
    report.markChangedPixels = visibleChange;

    step = 'hovering in 3D';
    // An element hovered in 3D marks its symbol.
    const hits3d = await page.evaluate(() => {
      window.sgv.view('default');
      const r = document.querySelector('#sgv-canvas').getBoundingClientRect();
      const out = [];
      for (let j = 1; j < 30; j++) {
        for (let i = 1; i < 30; i++) {
          const x = r.left + (r.width * i) / 30; const y = r.top + (r.height * j) / 30;
          const h = window.sgv.hover.pick(x, y);
          if (h && h.kind === 'element') out.push({ x, y, ita: h.node.userData.sgv.ita, xyz: h.node.userData.sgv.operations || [] });
        }
      }
      return out;
    });
    const inDiagram = new Set(d.elements.flatMap((e) => e.ops));
    const hit3d = hits3d.find((h) => h.ita.some((o) => inDiagram.has(o)));
    check(hit3d, `none of the ${hits3d.length} symmetry elements found under the pointer in 3D is in the diagram`);
    await page.mouse.move(hit3d.x, hit3d.y);
    await page.waitForFunction(() => window.sgv.diagram.svg.querySelector('.sgv-hover-3d'));
    const marked3d = await page.evaluate(() => [...window.sgv.diagram.svg.querySelectorAll('.sgv-hover-3d')]
      .map((g) => ({ ops: (g.dataset.sgvOps || '').split(' | '), xyz: (g.dataset.sgvXyz || '').split(' | ') })));
    // The symbol of the element itself, or of its translate that the diagram draws (an element at height 1 is drawn
    // by the symbol at 0; a cubic axis is drawn where its translate meets h = 0 in the cell).
    check(marked3d.some((m) => m.ops.some((o) => hit3d.ita.includes(o))
      || m.xyz.some((a) => hit3d.xyz.some((b) => sameUpToTranslate(b, a)))),
    `hovering ${hit3d.ita} in 3D marked ${JSON.stringify(marked3d.map((m) => m.ops))}`);
    report.hover3d = hit3d.ita[0];

    step = 'the general position';
    // The general position: shown on its button; a click on a circle plays its operation.
    await page.click('[data-sgv-diagram-show="general-position"]');
    const circle = await page.evaluate(() => {
      for (const g of window.sgv.diagram.svg.querySelectorAll('[data-sgv-panel="general-position"] g[data-sgv-xyz]')) {
        const c = g.querySelector('circle, polygon');
        if (!c) continue;
        const r = c.getBoundingClientRect();
        const x = r.left + r.width / 2; const y = r.top + r.height / 2;
        const e = document.elementFromPoint(x, y);
        if (e && e.closest('g[data-sgv-xyz]') === g && g.dataset.sgvXyz.replace(/\s/g, '') !== 'x,y,z') return { x, y, xyz: g.dataset.sgvXyz };
      }
      return null;
    });
    check(circle, 'no general-position circle can be pointed at');
    await page.mouse.click(circle.x, circle.y);
    const cur = await page.evaluate(() => window.sgv.current);
    check(cur >= 0 && sameCoset(anims[cur].xyz, circle.xyz), `clicking the circle of ${circle.xyz} played ${cur >= 0 ? anims[cur].xyz : 'nothing'}`);
    report.circleClicked = circle.xyz;
    await page.screenshot({ path: path.join(dir, 'diagram-general-position.png') });
    check(errors.length === 0, `console errors: ${errors.slice(0, 5).join(' | ')}`);
  } finally {
    await page.close();
  }

  // Narrow screens: the diagram below the view, across the screen.
  const narrow = await context.newPage();
  try {
    await narrow.setViewportSize({ width: 390, height: 844 });
    await narrow.goto(url, { waitUntil: 'load' });
    await narrow.waitForFunction(() => window.sgv && window.sgv.ready, null, { timeout: 120000 });
    const n = await narrow.evaluate(() => {
      const v = document.querySelector('#sgv-viewport').getBoundingClientRect();
      const s = document.querySelector('#sgv-panel-diagram svg').getBoundingClientRect();
      return { vb: v.bottom, st: s.top, sw: s.width, win: innerWidth };
    });
    check(n.st >= n.vb - 1 && n.sw >= n.win - 80, `narrow layout: the diagram is not below the view across the screen: ${JSON.stringify(n)}`);
    report.narrow = n;
    fs.writeFileSync(path.join(dir, 'diagram-narrow.png'), await narrow.screenshot({ fullPage: true }));
  } finally {
    await narrow.close();
  }
  return report;
}
