#!/usr/bin/env node
// Loads glTF files with three.js's GLTFLoader in Node and checks the sgv animation contract as a web page sees it.
//
//   node tests/js/three_check.mjs [--clips NAME,NAME...] [--print NAME] FILE...
//
// For every file: GLTFLoader parses it (KHR_draco_mesh_compression through DRACOLoader, EXT_mesh_gpu_instancing
// into InstancedMesh); there is one clip per glTF animation, found by its exact name with
// AnimationClip.findByName. For every animation carrying animations[i].extras.sgv (or those named by --clips), the
// clip is played once to its end with an AnimationMixer (LoopOnce, clamped, in 8 steps) and for every node in
// `moving_nodes`: world(end) = G * world(start), with G the operation `xyz` mapped through scenes[0].extras.sgv
// `basis`/`origin` (tests/js/gltf_io.mjs). Wyckoff collapses (extras.sgv.kind "wyckoff", docs/wyckoff.md) instead:
// every moving node keeps its orientation, and their end positions are `multiplicity` distinct points with
// |moving_nodes| / multiplicity copies on each. InstancedMesh objects must not mix instance handedness.
// Animations with `moment_arrows` (docs/magnetic.md): each arrow ends as theta det(W) W m of its start m.
// --print NAME prints start, end and expected matrices of that clip's moving nodes.
// --same-as REF (a file, or a directory with files of the same names): every file draws the same meshes as REF (e.g. the default-profile export of the same scene): the
// multiset of (primitive kind and index count, handedness, world-space bounding box) over all drawn copies, instances included, agrees.
// Exit code: 0 all pass, 1 a check fails, 2 usage or a file that cannot be loaded.
//
// Node has no Web Worker and no file:// fetch: DRACOLoader's decodeGeometry is replaced by the same decoding done
// in this thread with the npm draco3d module (the Draco library three ships as draco_decoder.wasm), and
// its _createGeometry builds the geometry; a .gltf's external .bin is handed over as a data: URI.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/examples/jsm/loaders/DRACOLoader.js';
import { operationMatrix, maxDiff, matMul, matString } from './gltf_io.mjs';

const require = createRequire(import.meta.url);
// FileLoader (used for data: URIs) reports progress with the browser's ProgressEvent.
globalThis.ProgressEvent ??= class ProgressEvent extends Event {
  constructor(type, init = {}) { super(type); Object.assign(this, init); }
};

class NodeDRACOLoader extends DRACOLoader {
  preload() { return this; }
  async decodeGeometry(buffer, taskConfig) {
    if (!this.draco) this.draco = await require('draco3d').createDecoderModule({});
    const draco = this.draco;
    const decoder = new draco.Decoder();
    const array = new Int8Array(buffer);
    const mesh = new draco.Mesh();
    try {
      if (decoder.GetEncodedGeometryType(array) !== draco.TRIANGULAR_MESH) throw new Error('not a Draco triangle mesh');
      const status = decoder.DecodeArrayToMesh(array, array.byteLength, mesh);
      if (!status.ok() || mesh.ptr === 0) throw new Error('Draco decoding failed: ' + status.error_msg());
      const geometry = { index: null, attributes: [] };
      for (const name in taskConfig.attributeIDs) {
        const attribute = decoder.GetAttributeByUniqueId(mesh, taskConfig.attributeIDs[name]);
        const T = globalThis[taskConfig.attributeTypes[name]];
        if (T !== Float32Array) throw new Error(`Draco attribute ${name} requested as ${T.name}`);
        const itemSize = attribute.num_components();
        const n = mesh.num_points() * itemSize;
        const ptr = draco._malloc(n * 4);
        decoder.GetAttributeDataArrayForAllPoints(mesh, attribute, draco.DT_FLOAT32, n * 4, ptr);
        const arr = new Float32Array(draco.HEAPF32.buffer, ptr, n).slice();
        draco._free(ptr);
        geometry.attributes.push({ name, array: arr, itemSize, stride: itemSize });
      }
      const ni = mesh.num_faces() * 3;
      const ptr = draco._malloc(ni * 4);
      decoder.GetTrianglesUInt32Array(mesh, ni * 4, ptr);
      geometry.index = { array: new Uint32Array(draco.HEAPF32.buffer, ptr, ni).slice(), itemSize: 1 };
      draco._free(ptr);
      return this._createGeometry(geometry);
    } finally {
      draco.destroy(mesh);
      draco.destroy(decoder);
    }
  }
}

function loadBytes(file) {
  if (!/\.gltf$/i.test(file)) {
    const b = fs.readFileSync(file);
    return b.buffer.slice(b.byteOffset, b.byteOffset + b.byteLength);
  }
  const json = JSON.parse(fs.readFileSync(file, 'utf8'));
  for (const buf of json.buffers || [])
    if (buf.uri && !buf.uri.startsWith('data:'))
      buf.uri = 'data:application/octet-stream;base64,' +
        fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(buf.uri))).toString('base64');
  return JSON.stringify(json);
}

function parse(file) {
  const loader = new GLTFLoader();
  loader.setDRACOLoader(new NodeDRACOLoader());
  return new Promise((resolve, reject) => loader.parse(loadBytes(file), '', resolve, reject));
}

const args = process.argv.slice(2);
let only = null, printName = null, sameAs = null;
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--clips') only = args[++i].split(',');
  else if (args[i] === '--print') printName = args[++i];
  else if (args[i] === '--same-as') sameAs = args[++i];
  else if (args[i].startsWith('--')) { console.error(`three_check.mjs: unknown option ${args[i]}`); process.exit(2); }
  else files.push(args[i]);
}
if (!files.length) { console.error('usage: three_check.mjs [--clips NAME,...] [--print NAME] FILE...'); process.exit(2); }

// Every drawn copy of every mesh: [mesh kind/index count, sign of det(world), world bounding box].
function drawnCopies(gltf) {
  gltf.scene.updateMatrixWorld(true);
  const out = [];
  const m = new THREE.Matrix4(), w = new THREE.Matrix4(), box = new THREE.Box3();
  gltf.scene.traverse(o => {
    if (!o.isMesh && !o.isLineSegments) return;
    // Identified by kind and index count (Draco keeps the triangles, not always the vertices).
    const mesh = `${o.isLineSegments ? 'lines' : 'triangles'}/${o.geometry.index ? o.geometry.index.count : o.geometry.attributes.position.count}`;
    if (!o.geometry.boundingBox) o.geometry.computeBoundingBox();
    const n = o.isInstancedMesh ? o.count : 1;
    for (let i = 0; i < n; ++i) {
      w.copy(o.matrixWorld);
      if (o.isInstancedMesh) { o.getMatrixAt(i, m); w.multiply(m); }
      box.copy(o.geometry.boundingBox).applyMatrix4(w);
      out.push([mesh, Math.sign(w.determinant()), ...box.min.toArray(), ...box.max.toArray()]);
    }
  });
  return out;
}
function sameCopies(a, b, tol) {
  if (a.length !== b.length) return `${a.length} drawn copies, reference ${b.length}`;
  const key = c => c.slice(0, 2).concat(c.slice(2).map(x => Math.round(x * 10))).join(',');
  const pool = new Map();
  for (const c of b) { const k = c.slice(0, 2).join(','); if (!pool.has(k)) pool.set(k, []); pool.get(k).push(c); }
  for (const c of a) {
    const list = pool.get(c.slice(0, 2).join(',')) || [];
    const i = list.findIndex(r => r.slice(2).every((x, k) => Math.abs(x - c[2 + k]) <= tol));
    if (i < 0) return `copy of mesh ${c[0]} (det sign ${c[1]}) at ${key(c)} not in the reference`;
    list.splice(i, 1);
  }
  return null;
}
// REF may be a directory holding a file of the same name as each checked file.
const referenceFor = async file => {
  if (!sameAs) return null;
  const ref = fs.statSync(sameAs).isDirectory() ? path.join(sameAs, path.basename(file)) : sameAs;
  return drawnCopies(await parse(ref));
};

let passed = 0, failed = 0, broken = false;
for (const file of files) {
  const problems = [];
  let gltf;
  try { gltf = await parse(file); } catch (e) {
    console.log(`FAIL ${file}: GLTFLoader: ${e && e.message ? e.message : e}`);
    ++failed; broken = true; continue;
  }
  const json = gltf.parser.json;
  const root = gltf.scene;
  const byNode = new Map();
  root.traverse(o => {
    const a = gltf.parser.associations.get(o);
    if (a && a.nodes !== undefined && !byNode.has(a.nodes)) byNode.set(a.nodes, o);
  });
  let instanced = 0;
  root.traverse(o => {
    if (!o.isInstancedMesh) return;
    ++instanced;
    const m = new THREE.Matrix4(), signs = new Set();
    for (let i = 0; i < o.count; ++i) { o.getMatrixAt(i, m); signs.add(Math.sign(m.determinant())); }
    if (signs.size > 1) problems.push(`InstancedMesh '${o.name}' mixes instance handedness`);
  });
  const reference = await referenceFor(file);
  if (reference) {
    const diff = sameCopies(drawnCopies(gltf), reference, 1e-3);
    if (diff) problems.push(`not the same drawing as ${sameAs}: ${diff}`);
  }
  const anims = json.animations || [];
  if (gltf.animations.length !== anims.length) problems.push(`${gltf.animations.length} clips for ${anims.length} animations`);
  for (const a of anims)
    if (!THREE.AnimationClip.findByName(gltf.animations, a.name)) problems.push(`no clip named '${a.name}'`);
  const sceneSgv = json.scenes && json.scenes[0].extras && json.scenes[0].extras.sgv;
  // Rest pose, restored before each clip.
  const rest = [];
  root.traverse(o => rest.push([o, o.position.clone(), o.quaternion.clone(), o.scale.clone()]));
  const restore = () => { for (const [o, p, q, s] of rest) { o.position.copy(p); o.quaternion.copy(q); o.scale.copy(s); } };
  let checks = 0, worst = 0, momentChecks = 0;
  for (const a of anims) {
    const sgv = a.extras && a.extras.sgv;
    if (only ? !only.includes(a.name) : !sgv) continue;
    if (!sgv || !sceneSgv) { problems.push(`animation '${a.name}' has no sgv contract`); continue; }
    const clip = THREE.AnimationClip.findByName(gltf.animations, a.name);
    if (!clip) continue;
    const collapse = sgv.kind === 'wyckoff';
    let G;
    if (!collapse) {
      try { G = operationMatrix(sceneSgv, sgv.xyz); } catch (e) { problems.push(`'${a.name}': ${e.message}`); continue; }
    }
    restore();
    const mixer = new THREE.AnimationMixer(root);
    const action = mixer.clipAction(clip);
    action.setLoop(THREE.LoopOnce, 1);
    action.clampWhenFinished = true;
    action.play();
    mixer.update(0);
    root.updateMatrixWorld(true);
    const moving = sgv.moving_nodes || [];
    if (!moving.length) problems.push(`'${a.name}': moving_nodes is empty`);
    const start = moving.map(n => byNode.get(n) ? byNode.get(n).matrixWorld.toArray() : null);
    // Moment arrows (docs/magnetic.md): the vector tail -> tip of each arrow's mesh child, in scene units.
    const arrows = sgv.moment_arrows || [];
    const arrowVector = n => {
      const mesh = byNode.get(n) && byNode.get(n).children.find(c => c.isMesh || c.children.some(d => d.isMesh));
      const m = mesh && (mesh.isMesh ? mesh : mesh.children.find(d => d.isMesh));
      if (!m) return null;
      if (!m.geometry.boundingBox) m.geometry.computeBoundingBox();
      const tail = new THREE.Vector3(0, 0, 0).applyMatrix4(m.matrixWorld);
      const tip = new THREE.Vector3(0, m.geometry.boundingBox.max.y, 0).applyMatrix4(m.matrixWorld);
      return tip.sub(tail).toArray();
    };
    const arrowStart = arrows.map(arrowVector);
    for (let k = 0; k < 8; ++k) mixer.update(clip.duration / 8);
    root.updateMatrixWorld(true);
    if (!action.paused && action.isRunning()) problems.push(`'${a.name}': clip still running after its duration`);
    if (collapse) {
      const ends = [];
      moving.forEach((n, k) => {
        const o = byNode.get(n);
        if (!o) { problems.push(`'${a.name}': moving node ${n} not in the three.js scene`); return; }
        const end = o.matrixWorld.toArray();
        const rot = (m) => [0, 1, 2, 4, 5, 6, 8, 9, 10].map(i => m[i]);
        const d = Math.max(...rot(end).map((x, i) => Math.abs(x - rot(start[k])[i])));
        if (d > 1e-4) problems.push(`'${a.name}' node ${n}: the copy turns while it collapses (${d})`);
        ends.push([end[12], end[13], end[14]]);
        ++checks;
      });
      const points = [];
      for (const e of ends) {
        const p = points.find(q => Math.max(...q.at.map((x, i) => Math.abs(x - e[i]))) < 1e-4);
        if (p) ++p.count; else points.push({ at: e, count: 1 });
      }
      if (points.length !== sgv.multiplicity) problems.push(`'${a.name}': the copies end on ${points.length} points, not ${sgv.multiplicity}`);
      for (const p of points)
        if (p.count * sgv.multiplicity !== moving.length) problems.push(`'${a.name}': ${p.count} copies meet at one point, not ${moving.length / sgv.multiplicity}`);
      mixer.stopAllAction();
      mixer.uncacheRoot(root);
      continue;
    }
    // the flip contract: an arrow ends as theta det(W) W m, W the operation's linear part (from its xyz) and
    // theta its time reversal (-1 for a primed operation)
    if (arrows.length) {
      const theta = sgv.time_reversal === undefined ? 1 : sgv.time_reversal;
      const det = G[0] * (G[5] * G[10] - G[9] * G[6]) - G[4] * (G[1] * G[10] - G[9] * G[2]) + G[8] * (G[1] * G[6] - G[5] * G[2]);
      const sign = theta * Math.sign(det);
      arrows.forEach((n, k) => {
        const v0 = arrowStart[k], v1 = arrowVector(n);
        if (!v0 || !v1) { problems.push(`'${a.name}': moment arrow ${n} has no mesh in the three.js scene`); return; }
        const want = [0, 1, 2].map(i => sign * (G[i] * v0[0] + G[4 + i] * v0[1] + G[8 + i] * v0[2]));
        const d = Math.max(...want.map((x, i) => Math.abs(x - v1[i])));
        ++momentChecks;
        if (d > 1e-4 * Math.max(1, ...want.map(Math.abs)))
          problems.push(`'${a.name}' (${sgv.xyz}) moment arrow ${n} '${json.nodes[n].name}': ends at ${v1}, not theta det(W) W m = ${want}`);
      });
    }
    moving.forEach((n, k) => {
      const o = byNode.get(n);
      if (!o) { problems.push(`'${a.name}': moving node ${n} not in the three.js scene`); return; }
      const end = o.matrixWorld.toArray();
      const expect = matMul(G, start[k]);
      const d = maxDiff(end, expect);
      const scale = Math.max(1, ...expect.map(Math.abs));
      worst = Math.max(worst, d / scale);
      ++checks;
      if (d > 1e-4 * scale) problems.push(`'${a.name}' (${sgv.xyz}) node ${n} '${json.nodes[n].name}': world(end) differs from G*world(start) by ${d}`);
      if (a.name === printName || d > 1e-4 * scale)
        console.log(`  clip '${a.name}' (${sgv.xyz}) node ${n} '${json.nodes[n].name}'\n  start:\n${matString(start[k])}\n  end:\n${matString(end)}\n  expected G*start:\n${matString(expect)}`);
    });
    mixer.stopAllAction();
    mixer.uncacheRoot(root);
  }
  restore();
  if (!checks && !only) problems.push('no animation with an sgv contract was checked');
  const summary = `${gltf.animations.length} clips found by name, ${checks} moving-node checks (max relative deviation ${worst.toExponential(2)}), ${momentChecks} moment-arrow checks, ${instanced} InstancedMesh`;
  if (problems.length) { ++failed; console.log(`FAIL ${file}: ${summary}`); for (const p of problems) console.log(`  ${p}`); }
  else { ++passed; console.log(`ok   ${file}: ${summary}`); }
}
console.log(`three_check: ${passed} passed, ${failed} failed`);
process.exit(broken ? 2 : failed ? 1 : 0);
