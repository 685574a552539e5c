#!/usr/bin/env node
// Validates glTF files with the Khronos glTF-Validator and checks what it cannot: Draco and GPU instancing.
//
//   node tests/js/validate.mjs [--source FILE|DIR] [--dir DIR] FILE...
//
// Every file must have 0 errors and 0 warnings (infos and hints are counted, not failed). The validator does not
// decode KHR_draco_mesh_compression nor check EXT_mesh_gpu_instancing (it reports UNSUPPORTED_EXTENSION and
// UNUSED_OBJECT infos): those are listed separately, and checked here:
//  - Draco (npm draco3d): each compressed primitive decodes; its vertex and index counts equal the accessors'
//    and its positions lie in the accessor's min/max. With --source (the same scene exported without Draco: a
//    file, or a directory holding a file of the same name), the same mesh there has the same triangle count,
//    the same bounding box and the same surface area (to the Draco quantisation).
//  - Instancing: TRANSLATION/ROTATION/SCALE accessors of one count; all instances of one node have a
//    transform of the same handedness, positive (three.js cannot mix signs in one InstancedMesh).
// Exit code: 0 all files pass, 1 some file fails, 2 usage or a file that cannot be read.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { readGltf, accessorData } from './gltf_io.mjs';

const require = createRequire(import.meta.url);
const resolveFrom = process.env.NODE_PATH ? [process.env.NODE_PATH] : undefined;
const load = name => require(require.resolve(name, resolveFrom ? { paths: resolveFrom } : undefined));
const validator = load('gltf-validator');

const args = process.argv.slice(2);
let source = null;
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--source') source = args[++i];
  else if (args[i] === '--dir') {
    const d = args[++i];
    for (const f of fs.readdirSync(d).sort()) if (/\.(glb|gltf)$/i.test(f)) files.push(path.join(d, f));
  } else if (args[i].startsWith('--')) { console.error(`validate.mjs: unknown option ${args[i]}`); process.exit(2); }
  else files.push(args[i]);
}
if (!files.length) { console.error('usage: validate.mjs [--source FILE|DIR] [--dir DIR] FILE...'); process.exit(2); }

let draco = null;
async function dracoModule() {
  if (!draco) draco = await load('draco3d').createDecoderModule({});
  return draco;
}

function decodeDraco(D, g, prim) {
  const ext = prim.extensions.KHR_draco_mesh_compression;
  const view = g.json.bufferViews[ext.bufferView];
  const buf = g.buffers[view.buffer];
  const bytes = new Int8Array(buf.buffer, buf.byteOffset + (view.byteOffset || 0), view.byteLength);
  const decoder = new D.Decoder();
  const mesh = new D.Mesh();
  const status = decoder.DecodeArrayToMesh(bytes, bytes.length, mesh);
  if (!status.ok()) throw new Error(`Draco decode failed: ${status.error_msg()}`);
  const out = { vertices: mesh.num_points(), triangles: mesh.num_faces(), attributes: {} };
  for (const [name, id] of Object.entries(ext.attributes)) {
    const att = decoder.GetAttributeByUniqueId(mesh, id);
    if (!att.ptr) throw new Error(`Draco attribute ${name} (id ${id}) missing`);
    const arr = new D.DracoFloat32Array();
    decoder.GetAttributeFloatForAllPoints(mesh, att, arr);
    const n = att.num_components();
    const v = [];
    for (let i = 0; i < out.vertices; ++i) v.push([0, 1, 2, 3].slice(0, n).map(k => arr.GetValue(i * n + k)));
    D.destroy(arr);
    out.attributes[name] = v;
  }
  const idx = new D.DracoUInt32Array();
  const tris = [];
  for (let f = 0; f < out.triangles; ++f) {
    decoder.GetFaceFromMesh(mesh, f, idx);
    tris.push([idx.GetValue(0), idx.GetValue(1), idx.GetValue(2)]);
  }
  out.indices = tris;
  D.destroy(idx); D.destroy(mesh); D.destroy(decoder);
  return out;
}

function bbox(points) {
  const lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (const p of points) for (let k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], p[k]); hi[k] = Math.max(hi[k], p[k]); }
  return { lo, hi };
}
function area(points, tris) {
  let s = 0;
  for (const [a, b, c] of tris) {
    const u = [0, 1, 2].map(k => points[b][k] - points[a][k]), v = [0, 1, 2].map(k => points[c][k] - points[a][k]);
    const n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    s += Math.hypot(...n) / 2;
  }
  return s;
}
function chunk(flat, n) { const r = []; for (let i = 0; i < flat.length; i += n) r.push(flat.slice(i, i + n)); return r; }

async function checkDraco(g, problems, notes) {
  const D = await dracoModule();
  let src = null;
  if (source) {
    const s = fs.statSync(source).isDirectory() ? path.join(source, path.basename(g.file)) : source;
    src = readGltf(s);
  }
  let count = 0;
  (g.json.meshes || []).forEach((m, mi) => m.primitives.forEach((p, pi) => {
    if (!p.extensions || !p.extensions.KHR_draco_mesh_compression) return;
    ++count;
    const where = `mesh ${mi} '${m.name || ''}' primitive ${pi}`;
    let d;
    try { d = decodeDraco(D, g, p); } catch (e) { problems.push(`${where}: ${e.message}`); return; }
    const pos = g.json.accessors[p.attributes.POSITION];
    if (pos.count !== d.vertices) problems.push(`${where}: POSITION count ${pos.count}, Draco decodes ${d.vertices}`);
    if (p.indices !== undefined && g.json.accessors[p.indices].count !== 3 * d.triangles)
      problems.push(`${where}: index count ${g.json.accessors[p.indices].count}, Draco decodes ${3 * d.triangles}`);
    for (const name of Object.keys(p.attributes))
      if (!(name in d.attributes)) problems.push(`${where}: attribute ${name} not in the Draco data`);
    const b = bbox(d.attributes.POSITION);
    for (let k = 0; k < 3; ++k)
      if (b.lo[k] < pos.min[k] - 1e-6 || b.hi[k] > pos.max[k] + 1e-6)
        problems.push(`${where}: decoded positions outside the accessor min/max on axis ${k}`);
    if (d.attributes.NORMAL)
      for (const n of d.attributes.NORMAL)
        if (Math.abs(Math.hypot(...n) - 1) > 0.01) { problems.push(`${where}: decoded normal of length ${Math.hypot(...n)}`); break; }
    if (!src) return;
    const sp = src.json.meshes[mi] && src.json.meshes[mi].primitives[pi];
    if (!sp || sp.extensions) { problems.push(`${where}: no uncompressed primitive in the source`); return; }
    const spos = accessorData(src, sp.attributes.POSITION);
    const stris = chunk(accessorData(src, sp.indices).map(v => v[0]), 3);
    if (stris.length !== d.triangles) problems.push(`${where}: ${d.triangles} triangles, source has ${stris.length}`);
    if (spos.length !== d.vertices) notes.push(`${where}: ${d.vertices} vertices, source has ${spos.length}`);
    const sb = bbox(spos);
    const extent = Math.max(...[0, 1, 2].map(k => sb.hi[k] - sb.lo[k]));
    const bits = 14;  // tolerance: a few quantisation steps of the finest profile setting
    const tol = 4 * extent / (2 ** bits) + 1e-6;
    for (let k = 0; k < 3; ++k)
      if (Math.abs(b.lo[k] - sb.lo[k]) > tol || Math.abs(b.hi[k] - sb.hi[k]) > tol)
        problems.push(`${where}: bounding box [${b.lo}]..[${b.hi}] differs from the source's [${sb.lo}]..[${sb.hi}]`);
    const a = area(d.attributes.POSITION, d.indices), sa = area(spos, stris);
    if (Math.abs(a - sa) > 0.01 * sa + 1e-9) problems.push(`${where}: surface area ${a}, source ${sa}`);
  }));
  return count;
}

function checkInstancing(g, problems) {
  let count = 0;
  (g.json.nodes || []).forEach((n, ni) => {
    const ext = n.extensions && n.extensions.EXT_mesh_gpu_instancing;
    if (!ext) return;
    ++count;
    const where = `node ${ni} '${n.name || ''}'`;
    if (n.mesh === undefined) problems.push(`${where}: EXT_mesh_gpu_instancing without a mesh`);
    const a = ext.attributes;
    const t = a.TRANSLATION !== undefined ? accessorData(g, a.TRANSLATION) : null;
    const r = a.ROTATION !== undefined ? accessorData(g, a.ROTATION) : null;
    const s = a.SCALE !== undefined ? accessorData(g, a.SCALE) : null;
    const counts = [t, r, s].filter(x => x).map(x => x.length);
    if (!counts.length || counts.some(c => c !== counts[0])) problems.push(`${where}: instance attribute counts ${counts}`);
    if (r) for (const q of r) if (Math.abs(Math.hypot(...q) - 1) > 1e-3) { problems.push(`${where}: non-unit instance rotation`); break; }
    if (s) {
      const signs = new Set(s.map(v => Math.sign(v[0] * v[1] * v[2])));
      if (signs.size > 1 || signs.has(-1) || signs.has(0)) problems.push(`${where}: instance scales of determinant signs ${[...signs]}`);
    }
  });
  return count;
}

let passed = 0, failed = 0;
for (const file of files) {
  const problems = [], notes = [];
  let g;
  try { g = readGltf(file); } catch (e) { console.error(`FAIL ${file}: ${e.message}`); ++failed; continue; }
  const report = await validator.validateBytes(new Uint8Array(g.bytes), {
    uri: path.basename(file), maxIssues: 0, writeTimestamp: false,
    externalResourceFunction: uri => Promise.resolve(new Uint8Array(fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(uri))))),
  });
  const is = report.issues;
  for (const m of is.messages)
    if (m.severity <= 1) problems.push(`${m.severity === 0 ? 'error' : 'warning'} ${m.code} ${m.pointer || ''}: ${m.message}`);
  const unsupported = is.messages.filter(m => m.code === 'UNSUPPORTED_EXTENSION').map(m => m.message.match(/'(.*)'/)?.[1] || m.message);
  const unused = is.messages.filter(m => m.code === 'UNUSED_OBJECT').length;
  const used = g.json.extensionsUsed || [];
  let extra = '';
  if (used.includes('KHR_draco_mesh_compression')) extra += ` draco primitives: ${await checkDraco(g, problems, notes)};`;
  if (used.includes('EXT_mesh_gpu_instancing')) extra += ` instanced nodes: ${checkInstancing(g, problems)};`;
  const summary = `${is.numErrors} errors, ${is.numWarnings} warnings, ${is.numInfos} infos, ${is.numHints} hints;` +
    ` ${report.info ? report.info.animationCount : 0} animations;${extra}`;
  if (unsupported.length) notes.push(`not checked by the validator (UNSUPPORTED_EXTENSION): ${[...new Set(unsupported)].join(', ')}; ${unused} UNUSED_OBJECT infos`);
  if (problems.length) {
    ++failed;
    console.log(`FAIL ${file}: ${summary}`);
    for (const p of problems) console.log(`  ${p}`);
  } else {
    ++passed;
    if (files.length <= 20) console.log(`ok   ${file}: ${summary}`);
  }
  if (files.length <= 20) for (const n of notes) console.log(`     ${n}`);
}
console.log(`validate: ${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
