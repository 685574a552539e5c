// The page's Wyckoff table (docs/wyckoff.md), a side panel (panels.js): for a scene exported with the wyckoff
// layer, one row per special position (letter, multiplicity, ITA's oriented site symmetry, its first
// coordinates). A click shows only that position's loci in the wyckoff layer and plays its collapse, the
// animation named like the position's node ("wyckoff 8a"), in which the general element's orbit moves onto the
// position. For a CIF, the atoms' positions (the atom nodes' extras.sgv.sites) are listed under the table, and
// the atom tooltips gain a line "Wyckoff 4e, site symmetry 1" (registerTooltip).
//
// What it reads: scenes[0].extras.sgv.wyckoff ({letter, multiplicity, site_symmetry, coordinates, animation}),
// animations with extras.sgv.kind "wyckoff", the wyckoff layer's children (one node per position, named like
// its animation) and the atom nodes' extras.sgv.sites ({label: {wyckoff, multiplicity, site_symmetry}}).
// What it uses of the page context: json, clips, layerNodes, typeset, render, playClip, on('select'); it sets
// ctx.wyckoff (positions, sites, select, showAll, atomSite) for the test hook.
import { registerPanel, registerTooltip } from './panels.js';

const nameOf = (o) => (o.userData && o.userData.name) || o.name;

function cell(row, text, className) {
  const td = document.createElement('td');
  if (className) td.className = className;
  if (text instanceof Node) td.append(text); else td.textContent = text;
  row.append(td);
  return td;
}

function atomSites(root) {
  const out = [];
  if (!root) return out;
  root.traverse((o) => {
    const sites = o.userData && o.userData.sgv && o.userData.sgv.sites;
    if (sites && typeof sites === 'object') for (const [label, s] of Object.entries(sites)) out.push({ label, ...s });
  });
  return out;
}

function mountWyckoff(ctx, body) {
  const { json, layerNodes, render, typeset } = ctx;
  const list = Array.isArray(ctx.sceneExtras.wyckoff) ? ctx.sceneExtras.wyckoff : [];
  const layer = layerNodes.wyckoff || null;
  const clips = {};
  (json.animations || []).forEach((a, i) => {
    const x = (a.extras && a.extras.sgv) || {};
    if (x.kind === 'wyckoff') clips[a.name] = ctx.clips[i];
  });
  const nodes = {};
  if (layer) for (const o of layer.children) nodes[nameOf(o)] = o;
  const positions = list.map((w) => ({
    letter: w.letter, multiplicity: w.multiplicity, site_symmetry: w.site_symmetry,
    coordinates: w.coordinates || [], name: w.animation, clip: clips[w.animation] || null,
  }));
  const sites = atomSites(layerNodes.atoms);
  if (!positions.length && !sites.length) return false;

  const panel = body;
  panel.classList.add('sgv-wyckoff-panel');
  const h = body.parentNode.querySelector('h2');
  const count = document.createElement('span');
  count.className = 'sgv-count';
  count.textContent = String(positions.length);
  h.append(' ', count);
  const rows = [];
  if (positions.length) {
    const table = document.createElement('table');
    table.className = 'sgv-wyckoff';
    const head = document.createElement('tr');
    for (const t of ['', 'site symmetry', 'coordinates']) {
      const th = document.createElement('th');
      th.textContent = t;
      head.append(th);
    }
    table.append(head);
    positions.forEach((p, i) => {
      const tr = document.createElement('tr');
      tr.dataset.sgvWyckoff = `${p.multiplicity}${p.letter}`;
      tr.dataset.index = String(i);
      tr.tabIndex = 0;
      tr.setAttribute('role', 'button');
      tr.setAttribute('aria-pressed', 'false');
      tr.title = `${p.multiplicity}${p.letter}: ${p.coordinates.join('  ')}`;
      cell(tr, `${p.multiplicity}${p.letter}`, 'sgv-wyckoff-letter');
      cell(tr, typeset(p.site_symmetry), 'sgv-wyckoff-site');
      cell(tr, p.coordinates.slice(0, 2).join('  ') + (p.coordinates.length > 2 ? '  \u2026' : ''), 'sgv-wyckoff-xyz');
      tr.addEventListener('click', () => select(i));
      tr.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); select(i); } });
      rows.push(tr);
      table.append(tr);
    });
    panel.append(table);
  }
  if (sites.length) {
    const ul = document.createElement('ul');
    ul.className = 'sgv-wyckoff-atoms';
    for (const s of sites) {
      const li = document.createElement('li');
      li.append(`${s.label}: ${s.multiplicity}${s.wyckoff}  `, typeset(s.site_symmetry || ''));
      ul.append(li);
    }
    panel.append(ul);
  }

  function showOnly(name) {
    for (const [n, o] of Object.entries(nodes)) o.visible = name === null || n === name;
  }
  function showAll() {
    showOnly(null);
    for (const r of rows) r.setAttribute('aria-pressed', 'false');
  }
  function select(key) {
    const i = typeof key === 'number' ? key
      : positions.findIndex((p) => p.name === key || `${p.multiplicity}${p.letter}` === key || p.letter === key);
    if (i < 0 || i >= positions.length) throw new Error(`no Wyckoff position ${key}`);
    const p = positions[i];
    if (!p.clip) throw new Error(`Wyckoff position ${key} has no animation`);
    if (layer) layer.visible = true;
    const box = document.querySelector('[data-sgv-layer="wyckoff"] input');
    if (box) box.checked = true;
    showOnly(p.name);
    const title = document.createDocumentFragment();
    title.append(`Wyckoff ${p.multiplicity}${p.letter}  \u00b7  `, typeset(p.site_symmetry), `  \u00b7  ${p.coordinates[0] || ''}`);
    ctx.playClip(p.clip, title);
    rows.forEach((r, k) => r.setAttribute('aria-pressed', String(k === i)));
    render();
  }
  // The Wyckoff position of an atom object: its own name "C1 [0,0,0]" (or the label) looked up in the sites
  // of the node it belongs to; null for anything else.
  function atomSite(object) {
    for (let o = object; o; o = o.parent) {
      const s = o.userData && o.userData.sgv && o.userData.sgv.sites;
      if (!s) continue;
      const label = String(nameOf(object)).split(' [')[0];
      return s[label] ? { label, ...s[label] } : null;
    }
    return null;
  }
  ctx.on('select', showAll); // an operation chosen: every position's loci again
  ctx.wyckoff = {
    positions: positions.map((p) => ({
      letter: p.letter, multiplicity: p.multiplicity, site_symmetry: p.site_symmetry, name: p.name,
      coordinates: p.coordinates, duration: p.clip ? p.clip.duration : 0,
    })),
    sites,
    select,
    showAll,
    atomSite,
  };
  return true;
}

registerPanel({ id: 'wyckoff', title: 'Wyckoff positions', order: 10, mount: mountWyckoff });

// An atom's Wyckoff position from its node's extras.sgv.sites, unless hover.js already said it (the structure's
// sites carry no letter).
registerTooltip((info) => {
  if (info.kind !== 'atom' || (info.site && info.site.wyckoff) || info.extras.wyckoff) return null;
  const sites = info.extras.sites;
  const s = sites && typeof sites === 'object' ? sites[info.label] : null;
  if (!s || !s.wyckoff) return null;
  return [`Wyckoff ${s.multiplicity || ''}${s.wyckoff}${s.site_symmetry ? `, site symmetry ${s.site_symmetry}` : ''}`];
});
