// ITA's diagrams beside the 3D view (docs/diagrams.md), a side panel (panels.js) above the others: the SVG that
// `sgv export` puts in the page (<script type="image/svg+xml" id="sgv-diagram">; --no-diagram leaves it out),
// linked both ways to the scene:
//   hover a symbol      its element(s) light up in 3D (ctx.highlightElements): the element nodes whose
//                       extras.sgv.ita holds one of the symbol's data-sgv-ops
//   click a symbol      plays its operations, the next one at each click: the animation whose xyz equals one of
//                       the symbol's data-sgv-xyz modulo lattice translations (one animation per coset)
//   click a circle      (general position) plays the operation that maps the general point there
//   an operation plays  the symbols whose data-sgv-ops hold its ITA symbol (and the one clicked to play it) and
//                       its circle are marked (class sgv-playing); an element hovered in 3D marks its symbol
//                       (sgv-hover-3d)
// ITA draws one symbol for coincident elements (a 2-fold under a -4, the centre at h + 1/2 under the one at h):
// the <g> with primitives draws, the others are empty <g>s at the same place, joined to it here.
// What it uses of the page context: root, state.ops, select, typesetOp, highlightElements, on('select', 'clip',
// 'hover'); it sets ctx.diagram for the test hook (window.sgv.diagram).
import { opKey, parseOp } from './hover.js';
import { revealOp } from './link.js';
import { registerPanel } from './panels.js';

const split = (s) => (s ? s.split(' | ').map((x) => x.trim()).filter(Boolean) : []);
const family = (kind) => (kind === 'inversion' ? 'centre' : kind === 'mirror' || kind === 'glide' ? 'plane' : 'axis');
const fraction = (t) => { const [p, q] = String(t).split('/').map(Number); return q ? p / q : p; };

// Where a symbol is drawn: coincident elements share the key (planes parallel to the drawing: one symbol for
// the heights h and h + 1/2).
function placeKey(g) {
  const d = g.dataset;
  if (d.sgvAt !== undefined) return `at ${d.sgvAt} ${family(d.sgvKind)}`;
  if (d.sgvLine !== undefined) return `line ${d.sgvLine} ${family(d.sgvKind)}`;
  if (d.sgvHeight !== undefined) return `height ${d.sgvSymbol} ${(fraction(d.sgvHeight) % 0.5).toFixed(6)}`;
  return null;
}

function button(text, title) {
  const b = document.createElement('button');
  b.type = 'button';
  b.textContent = text;
  b.title = title;
  b.setAttribute('aria-pressed', 'false');
  return b;
}

function mountDiagram(ctx, body) {
  const source = document.getElementById('sgv-diagram');
  if (!source) return false;
  const doc = new DOMParser().parseFromString(source.textContent.trim(), 'image/svg+xml');
  if (doc.documentElement.localName !== 'svg' || doc.getElementsByTagName('parsererror').length) {
    console.warn('sgv: the page carries a diagram that is not SVG');
    return false;
  }
  const svg = document.importNode(doc.documentElement, true);
  svg.removeAttribute('width');
  svg.removeAttribute('height');
  svg.setAttribute('role', 'group');
  svg.setAttribute('aria-label', (svg.querySelector('title') || {}).textContent || 'ITA diagrams');
  const bar = document.createElement('div');
  bar.className = 'sgv-diagram-bar';
  const info = document.createElement('div');
  info.className = 'sgv-diagram-info';
  info.setAttribute('aria-live', 'polite');
  const hint = 'Hover a symbol to find its element in 3D, click it to play its operation.';
  info.textContent = hint;
  body.classList.add('sgv-diagram-panel');
  body.append(bar, svg, info);

  // --- the two panels: one at a time in the side column, or both ---
  const whole = svg.getAttribute('viewBox');
  const panelBox = {};
  for (const p of svg.querySelectorAll('[data-sgv-panel]')) {
    const b = p.getBBox();
    const m = 8;
    panelBox[p.dataset.sgvPanel] = `${b.x - m} ${b.y - m} ${b.width + 2 * m} ${b.height + 2 * m}`;
  }
  const shows = [['symmetry-elements', 'Elements', 'the symmetry-element diagram'],
    ['general-position', 'General position', 'the general-position diagram'], ['both', 'Both', 'both diagrams']];
  const showButtons = {};
  function show(which) {
    svg.setAttribute('viewBox', which === 'both' || !panelBox[which] ? whole : panelBox[which]);
    for (const [k, b] of Object.entries(showButtons)) b.setAttribute('aria-pressed', String(k === which));
    ctx.diagram.shown = which;
  }
  for (const [k, label, what] of shows) {
    const b = button(label, `show ${what}`);
    b.dataset.sgvDiagramShow = k;
    b.addEventListener('click', () => show(k));
    showButtons[k] = b;
    bar.append(b);
  }
  const wide = button('Wider', 'a wider side column for the diagram');
  wide.addEventListener('click', () => {
    const on = !document.body.classList.contains('sgv-diagram-wide');
    document.body.classList.toggle('sgv-diagram-wide', on);
    wide.setAttribute('aria-pressed', String(on));
  });
  bar.append(wide);

  // --- symbols, their elements in the scene and their operations on the page ---
  const ops = ctx.state.ops;
  const opIndex = new Map();
  ops.forEach((o, i) => { const k = opKey(o.xyz); if (k && !opIndex.has(k)) opIndex.set(k, i); });
  const nodesByIta = new Map();
  ctx.root.traverse((o) => {
    const x = o.userData && o.userData.sgv;
    if (!x || typeof x.symbol !== 'string' || typeof x.location !== 'string' || !Array.isArray(x.ita)) return;
    for (const s of x.ita) { if (!nodesByIta.has(s)) nodesByIta.set(s, []); nodesByIta.get(s).push(o); }
  });
  const item = (g) => {
    const xyz = split(g.dataset.sgvXyz);
    return { g, ops: split(g.dataset.sgvOps), xyz, keys: xyz.map(opKey).filter(Boolean) };
  };
  const elements = [...svg.querySelectorAll('[data-sgv-panel="symmetry-elements"] g[data-sgv-kind]')].map(item);
  const symbols = []; // the drawn ones, each with the elements it stands for
  const byPlace = new Map();
  for (const e of elements) {
    if (!e.g.childElementCount) continue;
    const s = { g: e.g, members: [e], circle: false };
    symbols.push(s);
    const k = placeKey(e.g);
    if (k) { if (!byPlace.has(k)) byPlace.set(k, []); byPlace.get(k).push(s); }
  }
  for (const e of elements) {
    if (e.g.childElementCount) continue;
    const at = byPlace.get(placeKey(e.g)) || [];
    const owner = at.find((s) => s.g.dataset.sgvSymbol === e.g.dataset.sgvSymbol) || at[0];
    if (owner) owner.members.push(e);
  }
  const circles = [...svg.querySelectorAll('[data-sgv-panel="general-position"] g[data-sgv-xyz]')].map((g) => {
    const e = item(g);
    return { g, members: [e], circle: true };
  });
  const symbolOf = new Map();
  for (const s of [...symbols, ...circles]) {
    s.ops = [...new Set(s.members.flatMap((e) => e.ops))];
    s.keys = new Set(s.members.flatMap((e) => e.keys));
    s.plays = [...new Set([...s.keys].map((k) => opIndex.get(k)).filter((i) => i !== undefined))];
    s.nodes = [...new Set(s.ops.flatMap((o) => nodesByIta.get(o) || []))];
    symbolOf.set(s.g, s);
    s.g.classList.add('sgv-linked');
    s.g.setAttribute('tabindex', '0');
    s.g.setAttribute('role', 'button');
    s.g.setAttribute('aria-label', s.circle ? `general position ${s.members[0].xyz[0] || ''}` : s.ops.join('; '));
    // thin strokes are hard to point at: a wide transparent copy of each line takes the pointer
    for (const line of [...s.g.querySelectorAll('polyline')]) {
      const hit = line.cloneNode(false);
      hit.setAttribute('class', 'sgv-hit');
      s.g.append(hit);
    }
  }

  // --- hover, click, marks ---
  let hovered = null;
  let litNodes = [];
  function describe(s) {
    info.replaceChildren();
    if (!s) { info.textContent = hint; return; }
    const lines = s.circle ? [`general position ${s.members[0].xyz[0] || ''}`] : s.ops;
    lines.forEach((t) => {
      const div = document.createElement('div');
      div.append(s.circle ? t : ctx.typesetOp(t));
      info.append(div);
    });
    if (s.plays.length) {
      const m = document.createElement('div');
      m.className = 'sgv-diagram-muted';
      m.textContent = `click to play ${s.plays.map((i) => ops[i].xyz).join(' / ')}`;
      info.append(m);
    }
  }
  function hover(s) {
    if (s === hovered) return;
    if (hovered) hovered.g.classList.remove('sgv-hover');
    hovered = s;
    if (s) s.g.classList.add('sgv-hover');
    litNodes = s ? s.nodes : [];
    ctx.highlightElements(litNodes);
    describe(s);
  }
  let lastPlayed = null; let turn = 0;
  function play(s) {
    if (!s || !s.plays.length) return;
    turn = s === lastPlayed ? (turn + 1) % s.plays.length : 0;
    lastPlayed = s;
    clicked = s;
    ctx.select(s.plays[turn]);
    revealOp(s.plays[turn]);
  }
  const target = (el) => {
    for (let g = el && el.closest && el.closest('g.sgv-linked'); g; g = g.parentElement && g.parentElement.closest('g.sgv-linked')) {
      if (symbolOf.has(g)) return symbolOf.get(g);
    }
    return null;
  };
  svg.addEventListener('pointerover', (ev) => hover(target(ev.target)));
  svg.addEventListener('pointerleave', () => hover(null));
  svg.addEventListener('focusin', (ev) => hover(target(ev.target)));
  svg.addEventListener('focusout', () => hover(null));
  svg.addEventListener('click', (ev) => play(target(ev.target)));
  svg.addEventListener('keydown', (ev) => {
    if (ev.key !== 'Enter' && ev.key !== ' ') return;
    const s = target(ev.target);
    if (s) { ev.preventDefault(); ev.stopPropagation(); play(s); }
  });

  const mark = (cls, pred) => {
    for (const s of [...symbols, ...circles]) {
      const on = pred(s);
      s.g.classList.toggle(cls, on);
      for (const e of s.members) if (e.g !== s.g) e.g.classList.toggle(cls, on);
    }
  };
  // The symbols of operation i: those whose data-sgv-ops hold its ITA symbol (the element the animation turns
  // about), and the symbol clicked to play it (an element equal to it modulo a lattice translation); circles
  // by their operation modulo lattice translations.
  let clicked = null;
  function marksFor(i) {
    const op = i >= 0 && i < ops.length ? ops[i] : null;
    const k = op ? opKey(op.xyz) : null;
    const from = clicked && clicked.plays.includes(i) ? clicked : null;
    clicked = null;
    mark('sgv-playing', (s) => op !== null && (s.circle ? s.keys.has(k) : s === from || s.ops.includes(op.ita)));
  }
  ctx.on('select', marksFor);
  ctx.on('clip', () => marksFor(-1));
  // An element of the 3D scene drawn by a symbol: one of its ITA symbols is the symbol's, or it is one of the
  // symbol's elements moved by n cells along the projection direction (ITA draws heights modulo 1): the same W,
  // w' - w = n (I - W) e_along.
  const along = 'abc'.indexOf(svg.dataset.sgvAlong || 'c');
  const shifted = (xyz, other) => {
    const p = parseOp(xyz); const q = parseOp(other);
    if (!p || !q || along < 0) return false;
    let n = null;
    for (let i = 0; i < 3; i++) {
      for (let j = 0; j < 3; j++) if (p[i][j] !== q[i][j]) return false;
      const c = (i === along ? 1 : 0) - p[i][along];
      const d = q[i][3] - p[i][3];
      if (c === 0) { if (Math.abs(d) > 1e-9) return false; continue; }
      const m = d / c;
      if (Math.abs(m - Math.round(m)) > 1e-9 || (n !== null && Math.abs(m - n) > 1e-9)) return false;
      n = m;
    }
    return true;
  };
  let hovered3d = null;
  ctx.on('hover', (hit) => {
    const node = hit && hit.kind === 'element' ? hit.node : null;
    if (node === hovered3d) return;
    hovered3d = node;
    const x = node ? node.userData.sgv : {};
    const itas = new Set(x.ita || []);
    const xyzs = x.operations || [];
    let found = symbols.filter((s) => s.ops.some((o) => itas.has(o)));
    if (node && !found.length) {
      found = symbols.filter((s) => s.members.some((e) => e.xyz.some((a) => xyzs.some((b) => shifted(a, b)))));
    }
    mark('sgv-hover-3d', (s) => found.includes(s));
  });

  const index = (s) => symbols.indexOf(s);
  ctx.diagram = {
    svg,
    shown: 'symmetry-elements',
    show,
    get symbols() {
      return symbols.map((s) => ({ ops: s.ops, keys: [...s.keys], plays: s.plays, nodes: s.nodes.length }));
    },
    get hovered() { return hovered ? index(hovered) : -1; },
    get lit() { return litNodes.map((n) => ({ name: n.name, ita: (n.userData.sgv && n.userData.sgv.ita) || [] })); },
    get playing() { return symbols.filter((s) => s.g.classList.contains('sgv-playing')).map(index); },
  };
  show('symmetry-elements');
  if (ctx.state.current >= 0) marksFor(ctx.state.current);
  return true;
}

registerPanel({ id: 'diagram', title: 'ITA diagram', order: 0, top: true, mount: mountDiagram });
