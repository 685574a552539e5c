// What a reader does with an sgv page, checked in the browser (used by html_check.mjs --reader): the title
// names the structure or group, the legend counts atoms and toggles what it names, hovering an atom or an
// element shows what it is, a click on an element plays it, the URL fragment opens an operation at a moment,
// "Copy link" gives that link, "PNG" saves the view, the keyboard drives the page, and the layout fits a phone.
// Expectations come from the CIF itself (read here by a small reader of its own) or from the command line.
import fs from 'node:fs';
import path from 'node:path';

export class ReaderCheckError extends Error {}
function check(cond, what) { if (!cond) throw new ReaderCheckError(what); }

// --- a small CIF reader: tags, loops, quoted values (enough for the COD files in tests/data/cifs) ---
function cifTokens(text) {
  const out = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    if (line.startsWith(';')) { // text field
      let v = line.slice(1);
      while (++i < lines.length && !lines[i].startsWith(';')) v += `\n${lines[i]}`;
      out.push({ v: v.trim() });
      continue;
    }
    const re = /'([^']*)'(?=\s|$)|"([^"]*)"(?=\s|$)|(#.*$)|(\S+)/g;
    for (let m = re.exec(line); m; m = re.exec(line)) {
      if (m[3]) break;
      out.push({ v: m[1] ?? m[2] ?? m[4], bare: m[4] !== undefined });
    }
  }
  return out;
}
export function readCif(text) {
  const t = cifTokens(text);
  const tags = {}; const loops = []; let block = '';
  for (let i = 0; i < t.length;) {
    const v = t[i].v;
    if (t[i].bare && /^data_/i.test(v)) { block = v.slice(5); i++; continue; }
    if (t[i].bare && v.toLowerCase() === 'loop_') {
      const names = []; i++;
      while (i < t.length && t[i].bare && t[i].v.startsWith('_')) names.push(t[i++].v.toLowerCase());
      const rows = [];
      while (i < t.length && !(t[i].bare && (t[i].v.startsWith('_') || /^(loop_|data_)/i.test(t[i].v)))) {
        const row = {};
        for (const n of names) row[n] = t[i++].v;
        rows.push(row);
      }
      loops.push({ names, rows });
      continue;
    }
    if (t[i].bare && v.startsWith('_')) { tags[v.toLowerCase()] = t[i + 1] ? t[i + 1].v : ''; i += 2; continue; }
    i++;
  }
  const loopOf = (name) => loops.find((l) => l.names.includes(name));
  return { block, tags, loopOf };
}
const num = (s) => Number(String(s).replace(/\(.*\)$/, ''));

// "-x+y+1/2" -> [wx, wy, wz, t]
function row(text) {
  const v = [0, 0, 0, 0];
  for (const m of text.replace(/\s/g, '').toLowerCase().matchAll(/([+-]?)(\d+(?:\/\d+)?|\d*\.\d+)?([xyz]?)/g)) {
    if (!m[0]) continue;
    const s = m[1] === '-' ? -1 : 1;
    let n = 1;
    if (m[2]) { const [p, q] = m[2].split('/'); n = Number(p) / (q ? Number(q) : 1); }
    if (m[3]) v['xyz'.indexOf(m[3])] += s * n; else v[3] += s * n;
  }
  return v;
}
const triplet = (xyz) => xyz.split(',').map(row);
const opKey = (xyz) => triplet(xyz).map((r) => `${r.slice(0, 3)}|${((Math.round(r[3] * 24) % 24) + 24) % 24}`).join(';');
const wrap = (x) => ((x % 1) + 1) % 1;

// The structure as the CIF states it: name, formula, Z, source, sites and the number of atoms of each element
// in one cell (every site under every operation, duplicates removed).
export function cifExpectations(file) {
  const c = readCif(fs.readFileSync(file, 'utf8'));
  const tag = (n) => { const v = c.tags[n]; return v === undefined || v === '?' || v === '.' ? '' : v; };
  const name = tag('_chemical_name_mineral') || tag('_chemical_name_common') || tag('_chemical_name_systematic') || c.block;
  const ops = (c.loopOf('_symmetry_equiv_pos_as_xyz') || c.loopOf('_space_group_symop_operation_xyz'));
  const opCol = ops.names.find((n) => n.endsWith('_xyz'));
  const atoms = c.loopOf('_atom_site_fract_x');
  const sites = atoms.rows.map((r) => ({
    label: r._atom_site_label,
    element: (r._atom_site_type_symbol || r._atom_site_label).match(/^[A-Z][a-z]?/)[0],
    fract: ['_atom_site_fract_x', '_atom_site_fract_y', '_atom_site_fract_z'].map((k) => num(r[k])),
  }));
  const cell = {};
  for (const s of sites) {
    const seen = [];
    for (const o of ops.rows) {
      const W = triplet(o[opCol]);
      const p = W.map((r) => wrap(r[0] * s.fract[0] + r[1] * s.fract[1] + r[2] * s.fract[2] + r[3]));
      const d = (q) => Math.max(...q.map((x, k) => { const e = Math.abs(x - p[k]); return Math.min(e, 1 - e); }));
      if (!seen.some((q) => d(q) < 1e-3)) seen.push(p);
    }
    cell[s.element] = (cell[s.element] || 0) + seen.length;
  }
  return {
    name, formula: tag('_chemical_formula_sum').replace(/\s/g, ''), z: tag('_cell_formula_units_Z'),
    number: tag('_space_group_it_number') || tag('_symmetry_int_tables_number'),
    source: tag('_cod_database_code') ? `COD ${tag('_cod_database_code')}` : '', sites, cell,
  };
}

// Pixel difference and blankness of PNGs, decoded by the page.
async function pngStats(page, b64, other) {
  return page.evaluate(async ([a, b]) => {
    async function px(s) {
      const img = new Image(); img.src = `data:image/png;base64,${s}`; await img.decode();
      const c = document.createElement('canvas'); c.width = img.width; c.height = img.height;
      const g = c.getContext('2d'); g.drawImage(img, 0, 0);
      return { w: img.width, h: img.height, d: g.getImageData(0, 0, img.width, img.height).data };
    }
    const p = await px(a);
    const colours = new Set(); let transparent = 0; let opaque = 0; let dark = 0;
    for (let i = 0; i < p.d.length; i += 4) {
      colours.add((p.d[i] << 16) | (p.d[i + 1] << 8) | p.d[i + 2]);
      if (p.d[i + 3] < 10) transparent++; else if (p.d[i + 3] > 245) opaque++;
      if (p.d[i] + p.d[i + 1] + p.d[i + 2] < 3 * 60) dark++;
    }
    const out = { width: p.w, height: p.h, pixels: p.d.length / 4, distinct: colours.size, transparent, opaque, dark };
    if (b) {
      const q = await px(b); let changed = 0;
      for (let i = 0; i < p.d.length; i += 4) if (Math.abs(p.d[i] - q.d[i]) + Math.abs(p.d[i + 1] - q.d[i + 1]) + Math.abs(p.d[i + 2] - q.d[i + 2]) > 24) changed++;
      out.changed = changed;
    }
    return out;
  }, [b64, other || null]);
}

async function open(context, url, errors, viewport) {
  const page = await context.newPage();
  if (viewport) await page.setViewportSize(viewport);
  page.setDefaultTimeout(120000);
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`exception: ${e.message}`));
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction(() => window.sgv && window.sgv.ready, null, { timeout: 120000 });
  return page;
}
const canvasShot = async (page) => { await page.evaluate(() => window.sgv.render()); return (await page.locator('#sgv-canvas').screenshot()).toString('base64'); };
const solo = (page, keep) => page.evaluate((k) => { for (const l of Object.keys(window.sgv.layers)) window.sgv.setLayer(l, k.includes(l)); }, keep);

// opt: { cif: expectations or null, title: expected <title> or null, dir: artifacts, json: the GLB's JSON }
export async function checkReader(context, url, opt) {
  const errors = [];
  const report = {};
  const json = opt.json;
  fs.mkdirSync(opt.dir, { recursive: true });
  // The operations as the page lists them (the wyckoff layer's collapses, appended after them, are not operations).
  const anims = (json.animations || []).filter((a) => a.extras.sgv.kind !== 'wyckoff')
    .map((a, i) => ({ i, xyz: a.extras.sgv.xyz, ita: a.extras.sgv.ita }));
  // The atoms' Wyckoff positions as the GLB's atom nodes carry them (extras.sgv.sites, label -> position).
  const atomSites = {};
  for (const n of json.nodes || []) Object.assign(atomSites, (n.extras && n.extras.sgv && n.extras.sgv.sites) || {});
  let page = await open(context, url, errors);
  try {
    // 1. It names itself.
    const title = await page.title();
    const h1 = await page.$eval('.sgv-group h1', (e) => e.textContent);
    if (opt.title) check(title === opt.title, `<title> is "${title}", expected "${opt.title}"`);
    if (opt.cif) {
      const e = opt.cif;
      check(h1 === e.name, `the heading is "${h1}", the CIF names the structure "${e.name}"`);
      const formula = await page.$eval('.sgv-formula', (el) => el.textContent);
      check(formula === e.formula, `the formula shows "${formula}", the CIF says "${e.formula}"`);
      for (const part of [e.name, `${e.formula}, Z = ${e.z}`, `(No. ${e.number})`, e.source]) {
        check(title.includes(part), `<title> "${title}" does not say "${part}"`);
      }
      check((await page.$eval('.sgv-group', (el) => el.textContent)).includes(e.source), `the header does not name the source ${e.source}`);
    }
    report.title = title;

    // 2. Legend: counts per element, every entry toggles what it names.
    const entries = await page.$$eval('[data-sgv-legend]', (els) => els.map((e) => ({ m: e.dataset.sgvLegend, text: e.textContent, pressed: e.getAttribute('aria-pressed') })));
    check(entries.length > 0 && entries.every((e) => e.pressed === 'true'), 'legend entries are not toggles shown as pressed');
    if (opt.cif) {
      for (const [el, n] of Object.entries(opt.cif.cell)) {
        const e = entries.find((x) => x.text.startsWith(`atoms of ${el}`));
        check(e, `no legend entry for ${el}`);
        check(e.text.includes(`${n} in the cell`), `legend "${e.text}": the CIF gives ${n} atoms of ${el} in the cell`);
      }
    }
    for (const e of entries) {
      const btn = page.locator(`[data-sgv-legend="${e.m}"]`);
      await btn.scrollIntoViewIfNeeded();
      await btn.click();
      const hidden = await page.evaluate((m) => {
        let all = 0; let off = 0;
        window.sgv.ctx.root.traverse((o) => { if (o.isMesh && [].concat(o.material).some((x) => x && x.name === m)) { all++; if (!o.visible) off++; } });
        return { all, off };
      }, e.m);
      check(hidden.off === hidden.all, `legend "${e.text}": ${hidden.all - hidden.off} of ${hidden.all} meshes still shown`);
      check(await btn.getAttribute('aria-pressed') === 'false', `legend "${e.text}" not marked hidden`);
      await btn.click();
      check(await btn.getAttribute('aria-pressed') === 'true', `legend "${e.text}" not shown again`);
    }
    if (opt.cif) { // the picture changes with an element hidden
      const el = Object.keys(opt.cif.cell)[0];
      const m = entries.find((x) => x.text.startsWith(`atoms of ${el}`)).m;
      const before = await canvasShot(page);
      await page.click(`[data-sgv-legend="${m}"]`);
      const after = await canvasShot(page);
      await page.click(`[data-sgv-legend="${m}"]`);
      const st = await pngStats(page, before, after);
      check(st.changed >= 40, `hiding ${el} in the legend did not change the picture (${st.changed} pixels)`);
    }
    report.legend = entries.length;

    // 3. Hover an atom at its projected position: label, element, coordinates, occupancy.
    const layers = await page.evaluate(() => window.sgv.layers);
    if (opt.cif && 'atoms' in layers) {
      await solo(page, ['atoms']);
      report.hovered = [];
      report.wyckoffSites = Object.keys(atomSites).length;
      for (const s of opt.cif.sites) {
        const f = s.fract.map(wrap);
        const [x, y] = await page.evaluate((p) => window.sgv.hover.screenOf(p), f);
        await page.mouse.move(x, y);
        await page.waitForFunction(() => !document.querySelector('#sgv-tooltip').hidden);
        const tip = await page.$eval('#sgv-tooltip', (e) => e.innerText);
        check(tip.includes(s.label) && tip.includes(s.element), `hovering ${s.label} at (${x.toFixed(0)}, ${y.toFixed(0)}) shows "${tip}"`);
        check(tip.includes(`x, y, z = ${f.map((v) => v.toFixed(4)).join(', ')}`), `the tooltip of ${s.label} gives other coordinates: "${tip}"`);
        check(/occupancy 1\b/.test(tip), `the tooltip of ${s.label} gives no occupancy: "${tip}"`);
        const w = atomSites[s.label];
        if (w) {
          const line = `Wyckoff ${w.multiplicity}${w.wyckoff}, site symmetry ${w.site_symmetry}`;
          check(tip.includes(line), `the tooltip of ${s.label} does not say "${line}" (its node's extras.sgv.sites): "${tip}"`);
        }
        report.hovered.push(tip.split('\n')[0]);
      }
      await page.mouse.move(1, 1);
      await solo(page, Object.keys(layers).filter((l) => layers[l]));
    }

    // 4. Hover a symmetry element: its ITA symbol and location; a click plays its operation.
    const elLayers = ['screws', 'rotations', 'rotoinversions', 'mirrors', 'glides'].filter((l) => l in layers);
    let done = false;
    for (const elLayer of elLayers) {
      if (done) break;
      await solo(page, [elLayer]);
      const targets = await page.evaluate((layer) => {
        const out = [];
        const root = window.sgv.ctx.root.children.find((o) => (o.userData.name || o.name) === layer);
        root.traverse((o) => { if (o.userData.sgv && o.userData.sgv.symbol && out.length < 6) out.push(o.userData.name || o.name); });
        return out;
      }, elLayer);
      for (const nodeName of targets) {
        const [x, y] = await page.evaluate((n) => {
          let node = null; window.sgv.ctx.root.traverse((o) => { if (!node && (o.userData.name || o.name) === n) node = o; });
          let mesh = null; node.traverse((o) => { if (!mesh && o.isMesh) mesh = o; });
          mesh.geometry.computeBoundingBox();
          const p = mesh.geometry.boundingBox.getCenter(mesh.position.clone()).applyMatrix4(mesh.matrixWorld);
          const v = p.project(window.sgv.ctx.camera);
          const r = document.querySelector('#sgv-canvas').getBoundingClientRect();
          return [r.left + ((v.x + 1) / 2) * r.width, r.top + ((1 - v.y) / 2) * r.height];
        }, nodeName);
        await page.mouse.move(x, y);
        // the page picks on the next animation frame (seconds apart in software WebGL)
        await page.waitForFunction(() => { const h = window.sgv.ctx.hovered; return h && h.kind === 'element'; }, null, { timeout: 8000 }).catch(() => {});
        const info = await page.evaluate(() => { const h = window.sgv.ctx.hovered; return h && h.kind === 'element' ? { name: h.node.userData.name || h.node.name, ops: h.ops } : null; });
        if (!info) continue;
        const node = json.nodes.find((n) => n.name === info.name);
        check(node && node.extras && node.extras.sgv, `the hovered element ${info.name} has no extras in the GLB`);
        const tip = await page.$eval('#sgv-tooltip', (e) => e.innerText);
        const bare = (t) => t.replace(/[\s_\u2212-]/g, '');
        check(bare(tip.split('\n')[0]) === bare(`${node.extras.sgv.symbol}${node.extras.sgv.location}`),
          `hovering ${info.name} shows "${tip.split('\n')[0]}", its extras say ${node.extras.sgv.symbol} ${node.extras.sgv.location}`);
        const keys = new Set(node.extras.sgv.operations.map(opKey));
        const playable = anims.filter((a) => keys.has(opKey(a.xyz)));
        check(playable.length > 0, `no animation plays the operations of ${info.name}`);
        await page.mouse.click(x, y);
        const cur = await page.evaluate(() => window.sgv.current);
        check(keys.has(opKey(anims[cur].xyz)), `clicking ${info.name} chose ${anims[cur].xyz}, not one of its operations`);
        for (const xyz of node.extras.sgv.operations) check(tip.includes(xyz), `the tooltip of ${info.name} does not list its operation ${xyz}: "${tip}"`);
        for (const ita of node.extras.sgv.ita) check(bare(tip).includes(bare(ita)), `the tooltip of ${info.name} does not give its ITA symbol ${ita}: "${tip}"`);
        report.element = { node: info.name, played: anims[cur].xyz };
        done = true;
        break;
      }
      await page.mouse.move(1, 1);
      await solo(page, Object.keys(layers).filter((l) => layers[l]));
    }
    check(done || !elLayers.length, `hovering the elements of ${elLayers} never showed an element tooltip`);

    // A pointer that leaves the view before the frame its move asked for raises nothing (the console errors are
    // checked at the end).
    await page.evaluate(() => new Promise((resolve) => {
      const c = window.sgv.ctx.renderer.domElement;
      const r = c.getBoundingClientRect();
      c.dispatchEvent(new PointerEvent('pointermove', { clientX: r.left + r.width / 2, clientY: r.top + r.height / 2 }));
      c.dispatchEvent(new PointerEvent('pointerleave'));
      requestAnimationFrame(() => requestAnimationFrame(resolve));
    }));

    // 5. Keyboard and accessible names.
    await page.evaluate(() => { document.activeElement && document.activeElement.blur(); window.sgv.select(0, { autoplay: false }); });
    await page.keyboard.press('ArrowRight');
    check(await page.evaluate(() => window.sgv.current) === 1 % anims.length, 'ArrowRight did not step to the next operation');
    await page.keyboard.press('ArrowLeft');
    check(await page.evaluate(() => window.sgv.current) === 0, 'ArrowLeft did not step back');
    await page.evaluate(() => window.sgv.setTime(0));
    await page.keyboard.press('Space');
    check(await page.evaluate(() => document.querySelector('#sgv-play').getAttribute('aria-pressed')) === 'true', 'space did not play');
    await page.keyboard.press('Space');
    check(await page.evaluate(() => document.querySelector('#sgv-play').getAttribute('aria-pressed')) === 'false', 'space did not pause');
    const firstLayer = await page.$eval('[data-sgv-layer]', (e) => e.dataset.sgvLayer);
    const was = layers[firstLayer];
    await page.keyboard.press('1');
    check(await page.evaluate((l) => window.sgv.layers[l], firstLayer) === !was, `key 1 did not toggle the layer ${firstLayer}`);
    await page.keyboard.press('1');
    const unnamed = await page.$$eval('button, select, input', (els) => els.filter((e) => !e.hidden && !(e.getAttribute('aria-label') || e.textContent.trim() || e.closest('label'))).map((e) => e.outerHTML.slice(0, 80)));
    check(unnamed.length === 0, `controls without an accessible name: ${unnamed.join(' | ')}`);
    // The view fills its frame: the canvas is the viewport's size.
    const fit = await page.evaluate(() => { const v = document.querySelector('#sgv-viewport').getBoundingClientRect(); const c = document.querySelector('#sgv-canvas').getBoundingClientRect(); return { v: [v.width, v.height], c: [c.width, c.height], win: [innerWidth, innerHeight] }; });
    check(Math.abs(fit.v[0] - fit.c[0]) <= 2 && Math.abs(fit.v[1] - fit.c[1]) <= 2 && fit.v[0] >= 0.6 * fit.win[0], `the view does not fill its space: ${JSON.stringify(fit)}`);

    // 6. A link to a moment: #op=...&t=...&view=c opens that operation at that moment, seen along c.
    const pick = anims.find((a) => /^3\+|^4\+|^6\+/.test(a.ita)) || anims[Math.floor(anims.length / 2)];
    const base = url.split('#')[0];
    for (const [key, t] of [[pick.xyz, 0.5], [pick.ita, 0.25]]) {
      await page.close();
      page = await open(context, `${base}#op=${encodeURIComponent(key)}&t=${t}&view=c`, errors);
      const st = await page.evaluate(() => ({ cur: window.sgv.current, view: window.sgv.currentView, v: Number(document.querySelector('#sgv-scrub').value), max: Number(document.querySelector('#sgv-scrub').max) }));
      check(st.cur === pick.i, `#op=${key}: operation ${st.cur} chosen, expected ${pick.i} (${pick.xyz})`);
      check(await page.$eval(`[data-sgv-op][data-index="${pick.i}"]`, (e) => e.getAttribute('aria-pressed')) === 'true', `#op=${key}: its button is not highlighted`);
      check(Math.abs(st.v / st.max - t) < 0.01, `#op=${key}&t=${t}: the slider is at ${(st.v / st.max).toFixed(3)}`);
      check(st.view === 'c', `#op=${key}&view=c: the view is ${st.view}`);
    }
    fs.writeFileSync(path.join(opt.dir, 'reader-link.png'), await page.screenshot());

    // 7. Copy link: the link says this operation, moment, layers and view; opened, it shows the same.
    await page.evaluate(() => window.sgv.setTime(window.sgv.ops[window.sgv.current].duration * 0.5));
    await page.click('#sgv-copy-link');
    await page.waitForFunction(() => document.querySelector('#sgv-copy-link').dataset.link);
    const link = await page.$eval('#sgv-copy-link', (e) => e.dataset.link);
    const shown = Object.entries(await page.evaluate(() => window.sgv.layers)).filter(([, v]) => v).map(([k]) => k);
    const frag = Object.fromEntries(link.split('#')[1].split('&').map((p) => { const i = p.indexOf('='); return [p.slice(0, i), decodeURIComponent(p.slice(i + 1))]; }));
    check(link.startsWith(`${base}#`), `copied link "${link}" is not this page`);
    check(frag.op === pick.xyz && Number(frag.t) === 0.5 && frag.view === 'c' && frag.layers === shown.join(','),
      `copied link "${link}": expected op=${pick.xyz}, t=0.5, view=c, layers=${shown.join(',')}`);
    report.link = link.slice(base.length);
    await page.close();
    page = await open(context, link, errors);
    const again = await page.evaluate(() => ({ cur: window.sgv.current, view: window.sgv.currentView }));
    check(again.cur === pick.i && again.view === 'c', `the copied link opens ${JSON.stringify(again)}`);

    // 8. PNG: twice the canvas resolution, white or transparent, named after the structure and operation.
    const dims = await page.evaluate(() => [document.querySelector('#sgv-canvas').width, document.querySelector('#sgv-canvas').height]);
    for (const bg of ['white', 'transparent']) {
      await page.selectOption('#sgv-png-bg', bg);
      const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#sgv-png')]);
      const file = path.join(opt.dir, `reader-${bg}.png`);
      await dl.saveAs(file);
      const png = fs.readFileSync(file);
      check(png.subarray(1, 4).toString() === 'PNG', `the ${bg} download is not a PNG`);
      const w = png.readUInt32BE(16); const h = png.readUInt32BE(20);
      check(w === 2 * dims[0] && h === 2 * dims[1], `the ${bg} PNG is ${w}x${h}, the canvas ${dims[0]}x${dims[1]}`);
      const st = await pngStats(page, png.toString('base64'));
      check(st.distinct >= 50, `the ${bg} PNG looks blank (${st.distinct} colours)`);
      if (bg === 'transparent') check(st.transparent > st.pixels * 0.2 && st.opaque > st.pixels * 0.005, `the transparent PNG: ${st.transparent} transparent, ${st.opaque} opaque of ${st.pixels}`);
      else check(st.opaque === st.pixels, `the white PNG has ${st.pixels - st.opaque} non-opaque pixels`);
      const name = dl.suggestedFilename();
      const who = opt.cif ? opt.cif.name.replace(/\s+/g, '-') : json.scenes[0].extras.sgv.hm.replace(/\s/g, '');
      check(name.startsWith(who) && name.endsWith(`_${pick.xyz.replace(/\//g, '_')}.png`), `the PNG is named "${name}", expected ${who}..._${pick.xyz}`);
      report[`png_${bg}`] = { name, w, h, colours: st.distinct };
    }

    // 9. Dark theme follows the system.
    await page.emulateMedia({ colorScheme: 'dark' });
    await page.waitForTimeout(100);
    const darkShot = await canvasShot(page);
    const ds = await pngStats(page, darkShot);
    const bodyBg = await page.evaluate(() => getComputedStyle(document.body).backgroundColor);
    const lum = bodyBg.match(/\d+/g).slice(0, 3).map(Number).reduce((a, b) => a + b, 0) / 3;
    check(lum < 60 && ds.dark > ds.pixels * 0.5, `dark theme: page background ${bodyBg}, ${ds.dark} of ${ds.pixels} dark canvas pixels`);
    fs.writeFileSync(path.join(opt.dir, 'reader-dark.png'), await page.screenshot());
    await page.emulateMedia({ colorScheme: 'light' });
    await page.close();

    // 10. Narrow screens: the view first, across the screen, the panels below it.
    page = await open(context, url, errors, { width: 390, height: 844 });
    const lay = await page.evaluate(() => {
      const v = document.querySelector('#sgv-viewport').getBoundingClientRect();
      const s = document.querySelector('.sgv-side').getBoundingClientRect();
      return { vw: v.width, vh: v.height, vb: v.bottom, st: s.top, sw: s.width, win: innerWidth };
    });
    check(lay.st >= lay.vb - 1 && lay.vw >= lay.win - 40 && lay.sw >= lay.win - 40 && lay.vh >= 240,
      `narrow layout: ${JSON.stringify(lay)}`);
    const ns = await pngStats(page, await canvasShot(page));
    check(ns.distinct >= 50, 'the narrow view looks blank');
    fs.writeFileSync(path.join(opt.dir, 'reader-narrow.png'), await page.screenshot({ fullPage: true }));
    report.narrow = lay;
    check(errors.length === 0, `console errors: ${errors.slice(0, 5).join(' | ')}`);
    return report;
  } finally {
    await page.close();
  }
}
