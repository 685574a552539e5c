// Links to any moment: the page's state in the URL fragment, kept up to date as the reader moves and restored
// on load:
//   #op=<xyz or ITA symbol>&t=<0..1>&layers=<comma list of the shown layers>&view=<3d|a|b|c|itc>
//    &cam=<px,py,pz,tx,ty,tz,zoom> (only once the camera was orbited away from the view)
// `op` is written as the operation's xyz triplet; on reading, the xyz (any spacing), the exact ITA symbol, the
// animation's name or the symbol's type part ("3+", "2_1") when that names one operation are accepted.
const VIEW_OUT = { default: '3d' };
const VIEW_IN = { '3d': 'default', default: 'default', a: 'a', b: 'b', c: 'c', itc: 'itc' };

// encodeURIComponent, keeping the characters of a triplet readable (",", "/", "+": no '+'-as-space here).
const enc = (s) => encodeURIComponent(s).replace(/%2C/g, ',').replace(/%2F/g, '/').replace(/%2B/g, '+');

// Scrolls the operation list (not the page) to show operation i's button.
export function revealOp(i) {
  const btn = document.querySelector(`[data-sgv-op][data-index="${i}"]`);
  const list = btn && btn.parentElement;
  if (!list || list.scrollHeight <= list.clientHeight) return;
  const top = btn.offsetTop - list.offsetTop;
  if (top < list.scrollTop || top + btn.offsetHeight > list.scrollTop + list.clientHeight) {
    list.scrollTop = top - (list.clientHeight - btn.offsetHeight) / 2;
  }
}

export function parseFragment(hash) {
  const out = {};
  for (const part of hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const eq = part.indexOf('=');
    const k = eq < 0 ? part : part.slice(0, eq);
    let v = eq < 0 ? '' : part.slice(eq + 1);
    try { v = decodeURIComponent(v); } catch { /* keep it raw */ }
    out[k] = v;
  }
  return out;
}

export function findOp(ops, key) {
  const bare = (s) => String(s).replace(/\s/g, '').toLowerCase();
  const k = bare(key);
  let i = ops.findIndex((o) => bare(o.xyz) === k || o.ita === key || o.name === key || bare(o.ita) === k);
  if (i >= 0) return i;
  const typed = ops.map((o, j) => [j, bare(o.ita.split(/[ (]/)[0])]).filter(([, t]) => t === k);
  return typed.length === 1 ? typed[0][0] : -1;
}

export function setupLink(ctx) {
  const n = (x, d = 4) => Number(x.toFixed(d));
  function fragment() {
    const s = ctx.state;
    const parts = [];
    if (s.current >= 0) {
      const op = s.ops[s.current];
      const d = op.clip.duration || 1;
      parts.push(`op=${enc(op.xyz)}`);
      parts.push(`t=${n(Math.min(1, Math.max(0, (s.action ? s.action.time : 0) / d)), 3)}`);
    }
    parts.push(`layers=${Object.keys(s.layers).filter((l) => s.layers[l]).map(enc).join(',')}`);
    parts.push(`view=${VIEW_OUT[s.view] || s.view}`);
    if (s.orbited && ctx.controls) {
      const p = ctx.camera.position; const t = ctx.controls.target;
      parts.push(`cam=${[p.x, p.y, p.z, t.x, t.y, t.z].map((x) => n(x)).join(',')},${n(ctx.camera.zoom, 3)}`);
    }
    return `#${parts.join('&')}`;
  }
  const link = () => location.href.split('#')[0] + fragment();

  // Keep the address bar current (replaceState: no history entry per frame), at most a few times a second.
  let timer = null;
  function update() {
    if (timer) return;
    timer = setTimeout(() => {
      timer = null;
      try { history.replaceState(null, '', fragment()); } catch { /* file:// in some browsers */ }
    }, 250);
  }
  for (const e of ['select', 'time', 'view', 'layer', 'camera', 'pause']) ctx.on(e, update);

  function restore(hash) {
    const f = parseFragment(hash);
    if (f.layers !== undefined) {
      const want = new Set(f.layers.split(',').filter(Boolean));
      for (const l of Object.keys(ctx.state.layers)) ctx.setLayer(l, want.has(l));
    }
    if (f.view && VIEW_IN[f.view]) ctx.view(VIEW_IN[f.view]);
    if (f.cam) {
      const v = f.cam.split(',').map(Number);
      if (v.length >= 6 && v.every(Number.isFinite) && ctx.controls) {
        ctx.camera.position.set(v[0], v[1], v[2]);
        ctx.controls.target.set(v[3], v[4], v[5]);
        if (v[6] > 0) { ctx.camera.zoom = v[6]; ctx.camera.updateProjectionMatrix(); }
        ctx.camera.lookAt(ctx.controls.target);
        ctx.controls.update();
        ctx.state.orbited = true;
      }
    }
    if (f.op !== undefined && ctx.state.ops.length) {
      const i = findOp(ctx.state.ops, f.op);
      if (i >= 0) {
        const t = f.t !== undefined ? Math.min(1, Math.max(0, Number(f.t) || 0)) : null;
        ctx.select(i, { autoplay: t === null });
        if (t !== null) ctx.setTime(t * ctx.state.ops[i].clip.duration);
        revealOp(i);
      } else {
        console.warn(`sgv: the link names no operation of this scene: ${f.op}`);
      }
    }
    ctx.render();
  }

  const copyBtn = document.getElementById('sgv-copy-link');
  const note = document.getElementById('sgv-copy-note');
  if (copyBtn) {
    copyBtn.addEventListener('click', async () => {
      const text = link();
      copyBtn.dataset.link = text;
      let ok = false;
      try { await navigator.clipboard.writeText(text); ok = true; } catch { /* no clipboard permission */ }
      if (!ok) { // select it in a field for copying by hand
        const field = document.getElementById('sgv-link-field');
        if (field) { field.hidden = false; field.value = text; field.select(); }
      }
      if (note) { note.textContent = ok ? 'link copied' : 'copy the link below'; setTimeout(() => { note.textContent = ''; }, 2500); }
    });
  }
  window.addEventListener('hashchange', () => { if (location.hash !== fragment()) restore(location.hash); });
  return { fragment, link, restore };
}
