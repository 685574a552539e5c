// Hover and click in the 3D view. Hovering shows a tooltip for what is under the pointer, built from node
// extras (generic: every scalar field of extras.sgv of the node and its parents is shown), with two readings
// of its own:
//   atoms      label (the node name before " [i,j,k]"), element, fractional coordinates (from the world
//              position through scenes[0].extras.sgv basis and origin), occupancy, and the fields of the
//              site with that label in scenes[0].extras.sgv.structure.sites (Wyckoff letter, site symmetry...)
//   elements   ITA symbol and location (extras.sgv.symbol, .location) and the operations of the element
//              (extras.sgv.ita and .operations, xyz): clicking the element plays them, one per click.
// Other modules add lines through registerTooltip (panels.js).
import { Matrix4, MeshStandardMaterial, Raycaster, Vector2, Vector3 } from 'three';
import { tooltipDescribers } from './panels.js';

// "-x+y+1/2" -> [wx, wy, wz, t]; null when not a triplet.
function parseRow(row) {
  const v = [0, 0, 0, 0];
  const re = /([+-])?(\d+(?:\.\d+)?(?:\/\d+)?)?\*?([xyz])?/g;
  let seen = false;
  for (let m = re.exec(row); m && re.lastIndex <= row.length; m = re.exec(row)) {
    if (m[0] === '') { re.lastIndex++; if (re.lastIndex > row.length) break; continue; }
    const sign = m[1] === '-' ? -1 : 1;
    let num = 1;
    if (m[2]) { const [p, q] = m[2].split('/'); num = Number(p) / (q ? Number(q) : 1); }
    if (m[3]) v['xyz'.indexOf(m[3])] += sign * num;
    else if (m[2]) v[3] += sign * num;
    else return null;
    seen = true;
  }
  return seen ? v : null;
}

// "x,-y,z+1/2" -> the rows [wx, wy, wz, t] of (W, w); null when not a triplet.
export function parseOp(xyz) {
  const rows = String(xyz).replace(/\s/g, '').toLowerCase().split(',').map(parseRow);
  return rows.length === 3 && rows.every(Boolean) ? rows : null;
}

// The operation's key modulo lattice translations: W and w mod 1 in 1/24 (exact for crystallographic ops).
export function opKey(xyz) {
  const rows = String(xyz).replace(/\s/g, '').toLowerCase().split(',').map(parseRow);
  if (rows.some((r) => !r)) return null;
  return rows.map((r) => `${r[0]},${r[1]},${r[2]},${(((Math.round(r[3] * 24) % 24) + 24) % 24)}`).join(';');
}

const fmt = (x) => (Math.abs(x) < 5e-5 ? 0 : x).toFixed(4);

// Lights symmetry-element nodes up: every mesh under them is drawn in the colour the scene gives a playing
// operation's element (its "highlight" material; "highlight plane" for translucent planes), in front of
// whatever hides it (no depth test: a centre inside a lattice point still shows), and the nodes lit before are
// put back; highlight([]) clears. Returns the number of meshes lit. The one place where the page changes
// element meshes for a highlight (diagram.js uses it through ctx.highlightElements).
export function elementHighlighter(ctx) {
  let solid = null; let plane = null;
  ctx.root.traverse((o) => {
    if (!o.isMesh) return;
    for (const m of [].concat(o.material)) {
      if (m && m.name === 'highlight') solid = m;
      if (m && m.name === 'highlight plane') plane = m;
    }
  });
  const onTop = (m, opacity) => {
    const c = m.clone();
    c.depthTest = false;
    c.depthWrite = false;
    c.transparent = true;
    c.opacity = opacity;
    return c;
  };
  solid = onTop(solid || new MeshStandardMaterial({ color: 0xffff40, emissive: 0xffff40 }), 0.9);
  plane = plane ? onTop(plane, plane.opacity) : onTop(solid, 0.5);
  const lit = new Map(); // mesh -> its own material and render order
  return function highlight(nodes) {
    for (const [mesh, [m, order]] of lit) { mesh.material = m; mesh.renderOrder = order; }
    lit.clear();
    for (const n of nodes) {
      n.traverse((o) => {
        if (!o.isMesh || lit.has(o)) return;
        lit.set(o, [o.material, o.renderOrder]);
        o.material = [].concat(o.material).some((m) => m && m.transparent) ? plane : solid;
        o.renderOrder = 10;
      });
    }
    ctx.render();
    return lit.size;
  };
}

export function setupHover(ctx) {
  const { canvas, viewport } = ctx;
  const tip = document.createElement('div');
  tip.id = 'sgv-tooltip';
  tip.className = 'sgv-tooltip';
  tip.setAttribute('role', 'status');
  tip.hidden = true;
  viewport.append(tip);

  const sx = ctx.sceneExtras;
  const basis = ctx.basis;
  const origin = new Vector3(...(Array.isArray(sx.origin) ? sx.origin : [0, 0, 0]));
  const toFract = new Matrix4().makeBasis(basis[0], basis[1], basis[2]).invert();
  const sites = new Map();
  for (const s of (sx.structure && sx.structure.sites) || []) if (s && s.label) sites.set(s.label, s);
  const opsByKey = new Map();
  ctx.state.ops.forEach((o, i) => { const k = opKey(o.xyz); if (k && !opsByKey.has(k)) opsByKey.set(k, i); });

  const raycaster = new Raycaster();
  const ndc = new Vector2();
  const visible = (o) => { for (let p = o; p; p = p.parent) if (!p.visible) return false; return true; };

  // What is under the client point (x, y): the nearest visible mesh with something to say.
  function pick(x, y) {
    const r = canvas.getBoundingClientRect();
    ndc.set(((x - r.left) / r.width) * 2 - 1, -((y - r.top) / r.height) * 2 + 1);
    raycaster.setFromCamera(ndc, ctx.camera);
    for (const hit of ctx.intersect(raycaster)) {
      if (!visible(hit.object)) continue;
      const info = describe(hit);
      if (info) return info;
    }
    return null;
  }

  function describe(hit) {
    const extras = {};
    let element = null; let layer = null; let atomNode = null;
    for (let p = hit.object; p && p !== ctx.root; p = p.parent) {
      const x = p.userData && p.userData.sgv;
      if (x && typeof x === 'object') {
        for (const [k, v] of Object.entries(x)) if (!(k in extras)) extras[k] = v;
        if (!element && typeof x.symbol === 'string' && typeof x.location === 'string') element = p;
      }
      const name = (p.userData && p.userData.name) || p.name || '';
      if (p.parent === ctx.root) layer = name;
      if (!atomNode && / \[-?\d+,-?\d+,-?\d+\]$/.test(name)) atomNode = name;
    }
    const info = { kind: 'other', object: hit.object, layer, extras, lines: [] };
    if (layer === 'atoms') {
      info.kind = 'atom';
      const world = new Vector3();
      if (hit.object.isInstancedMesh && hit.instanceId !== undefined) {
        const m = new Matrix4();
        hit.object.getMatrixAt(hit.instanceId, m);
        world.setFromMatrixPosition(m.premultiply(hit.object.matrixWorld));
      } else {
        hit.object.getWorldPosition(world);
      }
      const f = world.sub(origin).applyMatrix4(toFract);
      info.fract = [f.x, f.y, f.z];
      const label = atomNode ? atomNode.replace(/ \[[^\]]*\]$/, '') : '';
      const site = sites.get(label) || {};
      info.label = label;
      info.site = site;
      const up = hit.object.parent;
      const parentName = (up && ((up.userData && up.userData.name) || up.name)) || '';
      info.element = site.element || extras.element || (parentName.match(/^atoms (\S+)/) || [])[1] || '';
      info.occupancy = site.occupancy !== undefined ? site.occupancy : (extras.occupancy !== undefined ? extras.occupancy : 1);
      info.lines.push({ strong: [label, info.element].filter(Boolean).join('  ·  ') || 'atom' });
      info.lines.push(`x, y, z = ${info.fract.map(fmt).join(', ')}`);
      info.lines.push(`occupancy ${Number(info.occupancy).toFixed(3).replace(/\.?0+$/, '') || '0'}`);
      const wy = site.wyckoff || extras.wyckoff;
      if (wy) {
        const mult = site.multiplicity || extras.multiplicity || '';
        const ss = site.site_symmetry || extras.site_symmetry;
        info.lines.push(`Wyckoff ${mult}${wy}${ss ? `, site symmetry ${ss}` : ''}`);
      }
      for (const [k, v] of Object.entries(site)) {
        if (['label', 'element', 'fract', 'occupancy', 'wyckoff', 'multiplicity', 'site_symmetry'].includes(k)) continue;
        if (typeof v !== 'object') info.lines.push(`${k.replace(/_/g, ' ')} ${v}`);
      }
    } else if (element) {
      info.kind = 'element';
      const x = element.userData.sgv;
      info.symbol = x.symbol;
      info.location = x.location;
      info.node = element;
      info.ops = [...new Set((Array.isArray(x.operations) ? x.operations : []).map((xyz) => opsByKey.get(opKey(xyz)))
        .filter((i) => i !== undefined))];
      info.lines.push({ strong: `${x.symbol}  ${x.location}`, sym: x.symbol });
      const itas = Array.isArray(x.ita) ? x.ita : [];
      (Array.isArray(x.operations) ? x.operations : []).forEach((xyz, k) => {
        info.lines.push(itas[k] ? { sym: true, text: itas[k], after: `   ${xyz}` } : xyz);
      });
      // The page animates one operation per coset (the group's list): a click plays that one, equal to the
      // element's modulo a lattice translation.
      if (info.ops.length) info.lines.push({ muted: `click to play ${info.ops.map((i) => ctx.state.ops[i].xyz).join(' / ')}` });
    } else {
      const scalars = Object.entries(extras).filter(([, v]) => typeof v !== 'object');
      if (!scalars.length) return null;
      info.lines.push({ strong: hit.object.name || layer || '' });
      for (const [k, v] of scalars) info.lines.push(`${k.replace(/_/g, ' ')} ${v}`);
    }
    for (const d of tooltipDescribers()) {
      const more = d(info, ctx);
      if (more) info.lines.push(...more);
    }
    return info;
  }

  function show(info, x, y) {
    if (ctx.hovered !== info) ctx.emit('hover', info);
    if (!info) { tip.hidden = true; ctx.hovered = null; return; }
    ctx.hovered = info;
    tip.replaceChildren();
    for (const l of info.lines) {
      const div = document.createElement('div');
      if (typeof l === 'string') div.textContent = l;
      else if (l.strong !== undefined) { div.className = 'sgv-tip-head'; div.append(l.sym ? ctx.typesetOp(l.strong) : l.strong); }
      else if (l.text !== undefined) { div.append(ctx.typesetOp(l.text), l.after || ''); }
      else if (l.muted !== undefined) { div.className = 'sgv-tip-muted'; div.textContent = l.muted; }
      tip.append(div);
    }
    tip.dataset.kind = info.kind;
    tip.hidden = false;
    const r = viewport.getBoundingClientRect();
    const left = Math.min(x - r.left + 14, r.width - tip.offsetWidth - 6);
    const top = y - r.top + 16 + tip.offsetHeight > r.height ? y - r.top - tip.offsetHeight - 10 : y - r.top + 16;
    tip.style.left = `${Math.max(4, left)}px`;
    tip.style.top = `${Math.max(4, top)}px`;
    canvas.style.cursor = info.kind === 'element' && info.ops.length ? 'pointer' : '';
  }

  let pending = null;
  canvas.addEventListener('pointermove', (ev) => {
    if (ev.buttons) { tip.hidden = true; return; } // orbiting
    const first = !pending;
    pending = [ev.clientX, ev.clientY];
    if (first) {
      requestAnimationFrame(() => {
        if (!pending) return; // the pointer left before this frame (pointerleave hid the tooltip)
        const [x, y] = pending;
        pending = null;
        show(pick(x, y), x, y);
      });
    }
  });
  canvas.addEventListener('pointerleave', () => { pending = null; show(null); });

  // A click (not a drag) on an element plays its operations, the next one at each click on the same element.
  let down = null; let lastNode = null; let turn = 0;
  canvas.addEventListener('pointerdown', (ev) => { down = [ev.clientX, ev.clientY]; });
  canvas.addEventListener('pointerup', (ev) => {
    if (!down || Math.hypot(ev.clientX - down[0], ev.clientY - down[1]) > 5) return;
    const info = pick(ev.clientX, ev.clientY);
    if (!info || info.kind !== 'element' || !info.ops.length) return;
    turn = info.node === lastNode ? (turn + 1) % info.ops.length : 0;
    lastNode = info.node;
    ctx.select(info.ops[turn]);
  });

  return {
    pick,
    // A point's position on the screen (client coordinates), for tests: the centre of a fractional point.
    screenOf(fract) {
      const p = new Vector3().addScaledVector(basis[0], fract[0]).addScaledVector(basis[1], fract[1])
        .addScaledVector(basis[2], fract[2]).add(origin).project(ctx.camera);
      const r = canvas.getBoundingClientRect();
      return [r.left + ((p.x + 1) / 2) * r.width, r.top + ((1 - p.y) / 2) * r.height];
    },
  };
}
