// The moment-flip contract on the page (docs/magnetic.md), checked against the magnetic CIF itself: the test
// reads the mCIF with its own small parser (cell, atom sites, moments, magnetic operations and centrings),
// expands the moments with the file's operations (m' = theta det(W) W m, an axial vector reversed by time
// reversal) and plays operations from the page's magnetic panel by a real click. For each played operation it
// reads what the page draws (window.sgvStats.drawn(): the world matrix of every drawn mesh) and checks every
// moment arrow of the operation's moving copy:
//   - at the start, centred on an atom of the expansion and equal to that atom's moment (0.6 A per mu_B);
//   - at the end, equal to theta det(W) W m of its start (theta from the CIF's own operation list, matched to
//     the page's xyz) and to the moment of the atom it lands on;
//   - half way, of zero length (or not drawn) where theta det(W) = -1, of full length where it is +1 and the
//     operation is proper (an improper operation's motion flattens its whole copy half way).
// `perturb: 'no-reversal'` expects no arrow to reverse (theta det(W) taken as +1): the check must then fail.
import fs from 'node:fs';

export class MomentCheckError extends Error {}
function check(cond, what) { if (!cond) throw new MomentCheckError(what); }

// CIF tokens: quoted strings, ';' text fields, bare words; comments dropped.
function cifTokens(text) {
  const out = [];
  const lines = text.split(/\r?\n/);
  for (let i = 0; i < lines.length; i++) {
    const line = lines[i];
    if (line.startsWith(';')) {
      let j = i + 1;
      while (j < lines.length && !lines[j].startsWith(';')) j++;
      out.push('?'); i = j; continue;
    }
    const re = /'([^']*)'(?=\s|$)|"([^"]*)"(?=\s|$)|(#.*)|(\S+)/g;
    let m;
    while ((m = re.exec(line))) {
      if (m[3] !== undefined) break;
      out.push(m[1] ?? m[2] ?? m[4]);
    }
  }
  return out;
}

// { items: {tag: value}, loops: [{tags, rows}] } of the first data block.
export function parseCif(text) {
  const t = cifTokens(text);
  const items = {}; const loops = [];
  for (let i = 0; i < t.length;) {
    const w = t[i];
    if (w.toLowerCase() === 'loop_') {
      const tags = [];
      i++;
      while (i < t.length && t[i].startsWith('_')) tags.push(t[i++].toLowerCase());
      const vals = [];
      while (i < t.length && !t[i].startsWith('_') && t[i].toLowerCase() !== 'loop_' && !/^data_/i.test(t[i])) vals.push(t[i++]);
      const rows = [];
      for (let k = 0; k + tags.length <= vals.length; k += tags.length) rows.push(vals.slice(k, k + tags.length));
      loops.push({ tags, rows });
    } else if (w.startsWith('_')) { items[w.toLowerCase()] = t[i + 1]; i += 2; }
    else i++;
  }
  return { items, loops };
}

const num = (s) => Number(String(s).replace(/\(\d+\)$/, ''));
const loopWith = (cif, ...names) => cif.loops.find((l) => names.some((n) => l.tags.includes(n)));
const column = (loop, ...names) => { for (const n of names) { const k = loop.tags.indexOf(n); if (k >= 0) return k; } return -1; };

// "x+1/2,-y,z,-1" -> { W (rows), w, theta }.
export function parseXyzt(s) {
  const parts = s.replace(/\s/g, '').split(',');
  check(parts.length === 3 || parts.length === 4, `not a magnetic operation: "${s}"`);
  const W = []; const w = [];
  for (let r = 0; r < 3; r++) {
    const row = [0, 0, 0]; let c = 0;
    for (const term of parts[r].match(/[+-]?[^+-]+/g)) {
      const sign = term.startsWith('-') ? -1 : 1;
      const body = term.replace(/^[+-]/, '');
      const k = 'xyz'.indexOf(body.slice(-1));
      if (k >= 0) {
        const coef = body.length > 1 ? Number(body.slice(0, -1).replace(/\*$/, '')) : 1;
        row[k] += sign * coef;
      } else {
        const [p, q] = body.split('/');
        c += sign * Number(p) / (q ? Number(q) : 1);
      }
    }
    W.push(row); w.push(c);
  }
  const theta = parts.length === 4 ? Number(parts[3]) : 1;
  check(theta === 1 || theta === -1, `bad time reversal in "${s}"`);
  return { W, w, theta };
}

const det3 = (A) => A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
  + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
const mulMV = (A, v) => A.map((r) => r[0] * v[0] + r[1] * v[1] + r[2] * v[2]);
const mulMM = (A, B) => A.map((r) => [0, 1, 2].map((j) => r[0] * B[0][j] + r[1] * B[1][j] + r[2] * B[2][j]));
const inv3 = (A) => {
  const d = det3(A);
  const c = (i, j) => { const m = A.filter((_, r) => r !== i).map((r) => r.filter((_, k) => k !== j)); return ((i + j) % 2 ? -1 : 1) * (m[0][0] * m[1][1] - m[0][1] * m[1][0]); };
  return [0, 1, 2].map((i) => [0, 1, 2].map((j) => c(j, i) / d));
};
const frac1 = (x) => { const f = x - Math.floor(x); return f > 1 - 1e-6 ? 0 : f; };
const dist1 = (a, b) => Math.max(...a.map((x, i) => { const d = Math.abs(frac1(x) - frac1(b[i])); return Math.min(d, 1 - d); }));

// The mCIF's cell, magnetic operations (operations x centrings) and the moments of every atom in one cell.
export function expandMcif(text) {
  const cif = parseCif(text);
  const cell = ['a', 'b', 'c', 'alpha', 'beta', 'gamma'].map((k) => num(cif.items[`_cell_${k.length === 1 ? 'length' : 'angle'}_${k}`]));
  const opLoop = loopWith(cif, '_space_group_symop_magn_operation.xyz', '_space_group_symop.magn_operation_xyz', '_space_group_symop_magn_operation_xyz');
  check(opLoop, 'the mCIF has no magnetic operation loop');
  const ops0 = opLoop.rows.map((r) => parseXyzt(r[column(opLoop, '_space_group_symop_magn_operation.xyz', '_space_group_symop.magn_operation_xyz', '_space_group_symop_magn_operation_xyz')]));
  const cenLoop = loopWith(cif, '_space_group_symop_magn_centering.xyz', '_space_group_symop.magn_centering_xyz', '_space_group_symop_magn_centering_xyz');
  const cens = cenLoop ? cenLoop.rows.map((r) => parseXyzt(r[column(cenLoop, '_space_group_symop_magn_centering.xyz', '_space_group_symop.magn_centering_xyz', '_space_group_symop_magn_centering_xyz')])) : [parseXyzt('x,y,z,+1')];
  const ops = [];
  for (const c of cens) for (const o of ops0) {
    ops.push({ W: mulMM(c.W, o.W), w: mulMV(c.W, o.w).map((x, i) => x + c.w[i]), theta: c.theta * o.theta });
  }
  // Cartesian frame of the CIF's cell (a along x, b in the xy plane): the test's own, compared with the scene's
  // basis through lengths and angles only.
  const [a, b, c, al, be, ga] = cell.map((x, i) => (i < 3 ? x : x * Math.PI / 180));
  const cx = c * Math.cos(be); const cy = c * (Math.cos(al) - Math.cos(be) * Math.cos(ga)) / Math.sin(ga);
  const M = [[a, b * Math.cos(ga), cx], [0, b * Math.sin(ga), cy], [0, 0, Math.sqrt(c * c - cx * cx - cy * cy)]];
  const sites = loopWith(cif, '_atom_site_fract_x');
  const ix = ['x', 'y', 'z'].map((k) => column(sites, `_atom_site_fract_${k}`));
  const il = column(sites, '_atom_site_label');
  const momLoop = loopWith(cif, '_atom_site_moment.crystalaxis_x', '_atom_site_moment_crystalaxis_x');
  check(momLoop, 'the mCIF has no moment loop');
  const im = ['x', 'y', 'z'].map((k) => column(momLoop, `_atom_site_moment.crystalaxis_${k}`, `_atom_site_moment_crystalaxis_${k}`));
  const iml = column(momLoop, '_atom_site_moment.label', '_atom_site_moment_label');
  const toCart = (m) => mulMV(M, [m[0] / cell[0], m[1] / cell[1], m[2] / cell[2]]);
  const atoms = [];
  for (const r of momLoop.rows) {
    const label = r[iml];
    const s = sites.rows.find((row) => row[il] === label);
    check(s, `moment of an unknown site ${label}`);
    const x = ix.map((k) => num(s[k]));
    const m = toCart(im.map((k) => num(r[k])));
    for (const o of ops) {
      const p = mulMV(o.W, x).map((v, i) => frac1(v + o.w[i]));
      const Wc = mulMM(mulMM(M, o.W), inv3(M));
      const mm = mulMV(Wc, m).map((v) => o.theta * Math.sign(det3(o.W)) * v);
      if (!atoms.some((q) => dist1(q.frac, p) < 1e-4)) atoms.push({ label, frac: p, moment: mm });
    }
  }
  return { cell, ops, M, atoms };
}

const len = (v) => Math.hypot(...v);
const sub = (a, b) => a.map((x, i) => x - b[i]);
const close = (a, b, tol) => Math.max(...a.map((x, i) => Math.abs(x - b[i]))) <= tol;

// Checks the page (already loaded, window.sgv.ready) against the mCIF. `json` is the GLB's JSON, read by the
// caller from the page independently of the page's code. Returns a summary.
export async function checkMoments(page, { json, mcif, perturb = null }) {
  const ex = expandMcif(fs.readFileSync(mcif, 'utf8'));
  const scene0 = (json.scenes || [])[json.scene || 0] || {};
  const sgv = (scene0.extras || {}).sgv || {};
  check(sgv.moments, 'the page\'s scene has no moments');
  check(Math.abs(sgv.moments.angstrom_per_bohr_magneton - 0.6) < 1e-12, `${sgv.moments.angstrom_per_bohr_magneton} A per mu_B, docs/magnetic.md says 0.6`);
  const scale = 0.6;
  // The scene's cell must be the CIF's (lengths and angles); fractional -> scene is basis columns + origin.
  const B = sgv.basis; const O = sgv.origin;
  check(B && O, 'the scene has no basis/origin');
  const lens = B.map(len);
  const ang = (u, v) => Math.acos((u[0] * v[0] + u[1] * v[1] + u[2] * v[2]) / (len(u) * len(v))) * 180 / Math.PI;
  const angles = [ang(B[1], B[2]), ang(B[0], B[2]), ang(B[0], B[1])];
  [...lens, ...angles].forEach((x, i) => check(Math.abs(x - ex.cell[i]) < 1e-3 * Math.max(1, ex.cell[i]), `scene cell ${[...lens, ...angles]} is not the CIF's ${ex.cell}`));
  const S = [0, 1, 2].map((r) => [B[0][r], B[1][r], B[2][r]]); // fractional -> scene (columns a, b, c)
  const Sinv = inv3(S);
  // The scene's frame is the test's frame turned: R = S M^-1 takes the test's Cartesian moments to the scene.
  const R = mulMM(S, inv3(ex.M));
  const sceneMoment = (m) => mulMV(R, m).map((v) => v * scale);
  const fracOf = (p) => mulMV(Sinv, sub(p, O));
  const atomAt = (p) => ex.atoms.find((q) => dist1(q.frac, fracOf(p)) < 1e-3);

  // The arrow mesh of each moment arrow node: tail at its origin, tip at +Y (its POSITION accessor's max y).
  const tipY = (meshNode) => {
    const mesh = json.meshes[json.nodes[meshNode].mesh];
    return Math.max(...mesh.primitives.map((p) => json.accessors[p.attributes.POSITION].max[1]));
  };
  const rows = await page.$$eval('[data-sgv-magnetic-op]', (els) => els.map((e) => ({ name: e.dataset.sgvMagneticOp, primed: e.dataset.primed === 'true' })));
  const pageOps = await page.evaluate(() => window.sgv.ops);
  check(rows.length === pageOps.length, `${rows.length} magnetic panel rows for ${pageOps.length} operations`);
  const summary = { played: [], arrows: 0, worst: 0 };
  for (let i = 0; i < rows.length; i++) {
    const anim = (json.animations || []).find((a) => a.name === rows[i].name);
    check(anim, `panel row '${rows[i].name}' has no animation`);
    check(pageOps[i].name === rows[i].name, `panel row ${i} '${rows[i].name}' is operation '${pageOps[i].name}' of the page's list`);
    const arrowNodes = ((anim.extras || {}).sgv || {}).moment_arrows || [];
    const op = parseXyzt(pageOps[i].xyz);
    const match = ex.ops.filter((o) => o.W.every((r, k) => r.every((x, j) => x === op.W[k][j])) && dist1(o.w, op.w) < 1e-6);
    check(match.length === 1, `operation ${pageOps[i].xyz} matches ${match.length} of the mCIF's operations`);
    const theta = match[0].theta;
    check(rows[i].primed === (theta === -1), `panel row ${rows[i].name}: primed ${rows[i].primed}, the mCIF's time reversal ${theta}`);
    let sign = theta * Math.sign(det3(op.W));
    if (perturb === 'no-reversal') sign = 1;
    if (pageOps[i].xyz.replace(/\s/g, '') === 'x,y,z') continue;
    check(arrowNodes.length > 0, `operation ${pageOps[i].xyz} carries no moment arrows`);
    const el = page.locator(`[data-sgv-magnetic-op="${rows[i].name.replace(/"/g, '\\"')}"]`);
    await el.scrollIntoViewIfNeeded();
    await el.click();
    const playing = await page.evaluate(() => { const a = window.sgv.ctx.state.action; return a ? a.getClip().name : null; });
    check(playing === rows[i].name, `clicking '${rows[i].name}' plays '${playing}'`);
    const duration = pageOps[i].duration;
    const arrowsAt = async (t) => {
      const drawn = await page.evaluate((tt) => { window.sgv.pause(); window.sgv.setTime(tt); return window.sgvStats.drawn(); }, t);
      return arrowNodes.map((n) => {
        const child = (json.nodes[n].children || []).find((c) => json.nodes[c].mesh !== undefined);
        check(child !== undefined, `moment arrow node ${n} has no mesh child`);
        const d = drawn.find((e) => e.node === child);
        if (!d) return null;
        const m = d.matrix; const L = tipY(child);
        const tail = [m[12], m[13], m[14]];
        const v = [m[4] * L, m[5] * L, m[6] * L];
        return { v, centre: tail.map((x, k) => x + v[k] / 2) };
      });
    };
    const start = await arrowsAt(0);
    const half = await arrowsAt(duration / 2);
    const end = await arrowsAt(duration);
    const Wc = mulMM(mulMM(S, op.W), Sinv);
    let reversed = 0;
    start.forEach((a, k) => {
      const what = `operation ${rows[i].name} (${pageOps[i].xyz}), arrow ${json.nodes[arrowNodes[k]].name}`;
      check(a, `${what}: not drawn at the start`);
      const at = atomAt(a.centre);
      check(at, `${what}: starts at ${a.centre}, on no atom of the mCIF's expansion`);
      const want0 = sceneMoment(at.moment);
      check(close(a.v, want0, 1e-4), `${what}: starts as ${a.v}, the mCIF's moment of ${at.label} at ${at.frac} is ${want0}`);
      const want1 = mulMV(Wc, a.v).map((x) => sign * x);
      const e = end[k];
      check(e, `${what}: not drawn at the end`);
      const d1 = Math.max(...e.v.map((x, j) => Math.abs(x - want1[j])));
      summary.worst = Math.max(summary.worst, d1);
      check(d1 <= 1e-4, `FAIL moment arrow: ${what}: ends as ${e.v}, theta det(W) W m = ${want1}`);
      const land = atomAt(e.centre);
      check(land && close(e.v, sceneMoment(land.moment), 1e-4), `FAIL moment arrow: ${what}: ends as ${e.v} at ${e.centre}, not the moment of the atom there`);
      const h = half[k];
      if (sign === -1) {
        ++reversed;
        check(!h || len(h.v) < 1e-6, `FAIL moment arrow: ${what}: half way it is ${h && len(h.v)} A long, not 0 (reversed)`);
      } else if (det3(op.W) > 0) {
        // a proper operation moves its copy rigidly (a rotation or screw): an arrow it does not reverse keeps
        // its length (an improper one flattens the copy through its mirror or centre half way: not checked)
        check(h && Math.abs(len(h.v) - len(a.v)) < 1e-4, `FAIL moment arrow: ${what}: half way it is ${h && len(h.v)} A long, not ${len(a.v)}`);
      }
      summary.arrows++;
    });
    summary.played.push({ name: rows[i].name, xyz: pageOps[i].xyz, theta, det: Math.sign(det3(op.W)), arrows: start.length, reversed });
  }
  const primedPlayed = summary.played.filter((p) => p.theta === -1).length;
  check(primedPlayed > 0 && summary.played.length > primedPlayed, `played ${primedPlayed} primed of ${summary.played.length}: need both kinds`);
  await page.evaluate(() => window.sgv.setTime(0));
  return summary;
}
