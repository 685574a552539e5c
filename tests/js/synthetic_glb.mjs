// A small hand-built GLB that follows the scene contract (docs/scene.md) (layers as top-level nodes, scenes[0].extras.sgv,
// one animation per operation with extras.sgv), for testing the HTML page before and apart from the real
// scene exporter. The group is P4 in a 1 x 1 x 1 cell: operations 1, 4+, 2, 4- about the axis 0,0,z, each
// turning a copy of an L-shaped motif about the c axis (scene Y). Usage: node synthetic_glb.mjs OUT.glb
import fs from 'node:fs';
import path from 'node:path';

function box(cx, cy, cz, sx, sy, sz) { // 24 vertices with face normals, 36 indices
  const pos = []; const nrm = []; const idx = [];
  const faces = [[0, 1], [0, -1], [1, 1], [1, -1], [2, 1], [2, -1]];
  for (const [axis, sign] of faces) {
    const u = (axis + 1) % 3; const v = (axis + 2) % 3;
    const base = pos.length / 3;
    for (const [du, dv] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      const p = [0, 0, 0]; p[axis] = sign; p[u] = du; p[v] = dv;
      pos.push(cx + p[0] * sx / 2, cy + p[1] * sy / 2, cz + p[2] * sz / 2);
      const n = [0, 0, 0]; n[axis] = sign; nrm.push(...n);
    }
    if (sign > 0) idx.push(base, base + 1, base + 2, base, base + 2, base + 3);
    else idx.push(base, base + 2, base + 1, base, base + 3, base + 2);
  }
  return { pos, nrm, idx };
}
function merge(parts) {
  const out = { pos: [], nrm: [], idx: [] };
  for (const p of parts) {
    const base = out.pos.length / 3;
    out.pos.push(...p.pos); out.nrm.push(...p.nrm); out.idx.push(...p.idx.map((i) => i + base));
  }
  return out;
}

const chunks = []; let byteLength = 0;
const bufferViews = []; const accessors = [];
function addView(typed, target) {
  const pad = (4 - (byteLength % 4)) % 4;
  if (pad) { chunks.push(new Uint8Array(pad)); byteLength += pad; }
  const bytes = new Uint8Array(typed.buffer, typed.byteOffset, typed.byteLength);
  chunks.push(bytes);
  bufferViews.push({ buffer: 0, byteOffset: byteLength, byteLength: bytes.byteLength, ...(target ? { target } : {}) });
  byteLength += bytes.byteLength;
  return bufferViews.length - 1;
}
function addAccessor(array, type, componentType, target, minmax) {
  const typed = componentType === 5126 ? new Float32Array(array) : new Uint32Array(array);
  const n = { SCALAR: 1, VEC3: 3, VEC4: 4 }[type];
  const acc = { bufferView: addView(typed, target), componentType, count: array.length / n, type };
  if (minmax) {
    acc.min = []; acc.max = [];
    for (let k = 0; k < n; k++) {
      let lo = Infinity; let hi = -Infinity;
      for (let i = k; i < array.length; i += n) { lo = Math.min(lo, array[i]); hi = Math.max(hi, array[i]); }
      acc.min.push(Math.fround(lo)); acc.max.push(Math.fround(hi));
    }
  }
  accessors.push(acc);
  return accessors.length - 1;
}
function addMesh(name, geo, material, mode = 4) {
  const attributes = { POSITION: addAccessor(geo.pos, 'VEC3', 5126, 34962, true) };
  if (geo.nrm.length) attributes.NORMAL = addAccessor(geo.nrm, 'VEC3', 5126, 34962, false);
  const indices = addAccessor(geo.idx, 'SCALAR', 5125, 34963, false);
  meshes.push({ name, primitives: [{ attributes, indices, material, mode }] });
  return meshes.length - 1;
}

const materials = [
  { name: 'motif proper', pbrMetallicRoughness: { baseColorFactor: [0.9, 0.35, 0.05, 1], metallicFactor: 0, roughnessFactor: 0.5 } },
  { name: 'cell edges', pbrMetallicRoughness: { baseColorFactor: [0.1, 0.1, 0.12, 1], metallicFactor: 0, roughnessFactor: 1 } },
  { name: '4-fold axis', pbrMetallicRoughness: { baseColorFactor: [0.05, 0.2, 0.8, 1], metallicFactor: 0, roughnessFactor: 0.5 } },
  { name: 'mirror m', pbrMetallicRoughness: { baseColorFactor: [0.85, 0.1, 0.7, 0.35], metallicFactor: 0, roughnessFactor: 0.6 }, alphaMode: 'BLEND', doubleSided: true },
  { name: 'highlight', pbrMetallicRoughness: { baseColorFactor: [1, 0.8, 0.1, 0.6], metallicFactor: 0, roughnessFactor: 0.5 }, emissiveFactor: [0.6, 0.45, 0], alphaMode: 'BLEND' },
];
const meshes = [];
const A = 4; // cell edge in scene units; a = +X, b = -Z, c = +Y (c up, glTF Y-up)
const motif = merge([box(0.9, 0.5, -0.6, 0.5, 0.3, 0.3), box(0.9, 0.5, -1.0, 0.2, 0.3, 0.5), box(1.2, 0.9, -0.6, 0.2, 0.5, 0.2)]);
const mMotif = addMesh('motif', motif, 0);
const corners = []; for (const x of [0, A]) for (const y of [0, A]) for (const z of [0, -A]) corners.push(x, y, z);
const edges = []; for (let i = 0; i < 8; i++) for (let j = i + 1; j < 8; j++) if ([1, 2, 4].includes(i ^ j)) edges.push(i, j);
const mCell = addMesh('cell edges', { pos: corners, nrm: [], idx: edges }, 1, 1);
const mAxis = addMesh('4-fold axis', box(0, A / 2, 0, 0.12, A, 0.12), 2);
const mHighlight = addMesh('highlight', box(0, A / 2, 0, 0.35, A * 1.02, 0.35), 4);
const mPlane = addMesh('mirror plane', box(A / 2, A / 2, -A / 2, 0.01, A, A), 3);

const nodes = [
  { name: 'cell', children: [1] },                                        // 0
  { name: 'cell edges', mesh: mCell },                                    // 1
  { name: 'motif', children: [3, 4] },                                    // 2
  { name: 'motif 1', mesh: mMotif },                                      // 3
  { name: 'moving copy', children: [9], rotation: [0, 0, 0, 1] },         // 4 (animated)
  { name: 'rotations', children: [6] },                                   // 5
  { name: 'rotation 4 0,0,z', mesh: mAxis },                              // 6
  { name: 'mirrors', children: [8] },                                     // 7
  { name: 'mirror m 1/2,y,z', mesh: mPlane },                             // 8
  { name: 'moving copy shape', mesh: mMotif, scale: [0, 0, 0] },          // 9 (shown while an operation plays)
  { name: 'highlight 4 0,0,z', mesh: mHighlight, scale: [0, 0, 0] },           // 10 (shown for 4+, 2, 4-)
];
nodes[5].children.push(10);

const ops = [
  { xyz: 'x,y,z', ita: '1', seitz: '{1|0}', turns: 0 },
  { xyz: '-y,x,z', ita: '4+ 0,0,z', seitz: '{4+001|0}', turns: 0.25 },
  { xyz: '-x,-y,z', ita: '2 0,0,z', seitz: '{2001|0}', turns: 0.5 },
  { xyz: 'y,-x,z', ita: '4- 0,0,z', seitz: '{4-001|0}', turns: -0.25 },
];
const animations = ops.map((op) => {
  const keys = 5; const times = []; const rot = [];
  for (let k = 0; k < keys; k++) {
    const t = (2 * k) / (keys - 1); times.push(t);
    const angle = 2 * Math.PI * op.turns * (k / (keys - 1)); // about +Y (c) in scene coordinates
    rot.push(0, Math.sin(angle / 2), 0, Math.cos(angle / 2));
  }
  const input = addAccessor(times, 'SCALAR', 5126, undefined, true);
  const output = addAccessor(rot, 'VEC4', 5126, undefined, false);
  const shown = addAccessor([1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1], 'VEC3', 5126, undefined, false);
  // Like the scene builder: the copy and the element's highlight appear (STEP scale 1) while the animation plays.
  const channels = [{ sampler: 0, target: { node: 4, path: 'rotation' } }, { sampler: 1, target: { node: 9, path: 'scale' } }];
  if (op.turns) channels.push({ sampler: 1, target: { node: 10, path: 'scale' } });
  return {
    name: op.ita, // named by the ITA symbol, unique
    samplers: [{ input, output, interpolation: 'LINEAR' }, { input, output: shown, interpolation: 'STEP' }],
    channels,
    extras: { sgv: { xyz: op.xyz, ita: op.ita, seitz: op.seitz, moving_nodes: [4] } },
  };
});

const json = {
  asset: { version: '2.0', generator: 'sgv tests/js/synthetic_glb.mjs' },
  scene: 0,
  scenes: [{
    name: 'P4 (synthetic)', nodes: [0, 2, 5, 7],
    extras: { sgv: { basis: [[A, 0, 0], [0, 0, -A], [0, A, 0]], origin: [0, 0, 0], number: 75, hall_number: 349, hm: 'P4', geometric_symbol: '4̄',
      legend: [{ meaning: 'general element', color: '#F0A030', alpha: 1 }, { meaning: '4-fold axis', color: '#2040E0', alpha: 1 }, { meaning: 'mirror plane m', color: '#FF00FF', alpha: 0.35 }] } },
  }],
  nodes, meshes, materials, accessors, bufferViews, animations,
  buffers: [{ byteLength: 0 }],
};
const pad = (4 - (byteLength % 4)) % 4; if (pad) { chunks.push(new Uint8Array(pad)); byteLength += pad; }
json.buffers[0].byteLength = byteLength;
let jsonBytes = Buffer.from(JSON.stringify(json));
jsonBytes = Buffer.concat([jsonBytes, Buffer.alloc((4 - (jsonBytes.length % 4)) % 4, 0x20)]);
const bin = Buffer.concat(chunks.map((c) => Buffer.from(c.buffer, c.byteOffset, c.byteLength)));
const header = Buffer.alloc(12); const jh = Buffer.alloc(8); const bh = Buffer.alloc(8);
const total = 12 + 8 + jsonBytes.length + 8 + bin.length;
header.writeUInt32LE(0x46546c67, 0); header.writeUInt32LE(2, 4); header.writeUInt32LE(total, 8);
jh.writeUInt32LE(jsonBytes.length, 0); jh.writeUInt32LE(0x4e4f534a, 4);
bh.writeUInt32LE(bin.length, 0); bh.writeUInt32LE(0x004e4942, 4);
fs.mkdirSync(path.dirname(path.resolve(process.argv[2])), { recursive: true });
fs.writeFileSync(process.argv[2], Buffer.concat([header, jh, jsonBytes, bh, bin]));
