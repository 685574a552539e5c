// Reading glTF files in Node without a viewer: the JSON, the buffers (GLB BIN chunk or external .bin), typed
// accessor data, and the sgv contract's operation G (scenes[0].extras.sgv basis/origin, animations[i].extras.sgv
// xyz) as a 4x4 column-major matrix in scene coordinates. Shared by validate.mjs and three_check.mjs.
import fs from 'node:fs';
import path from 'node:path';

export function readGltf(file) {
  return gltfOfBytes(fs.readFileSync(file), file);
}

// A glTF from its bytes (GLB or JSON); `file` names it in errors and resolves external buffers.
export function gltfOfBytes(bytes, file = 'glTF') {
  let json, bin = null;
  if (bytes.readUInt32LE(0) === 0x46546c67) {  // "glTF"
    if (bytes.readUInt32LE(4) !== 2) throw new Error(`${file}: GLB version ${bytes.readUInt32LE(4)}`);
    if (bytes.readUInt32LE(8) !== bytes.length) throw new Error(`${file}: GLB length field != file size`);
    const jlen = bytes.readUInt32LE(12);
    json = JSON.parse(bytes.subarray(20, 20 + jlen).toString('utf8'));
    const at = 20 + jlen;
    if (at < bytes.length) bin = bytes.subarray(at + 8, at + 8 + bytes.readUInt32LE(at));
  } else {
    json = JSON.parse(bytes.toString('utf8'));
  }
  const buffers = (json.buffers || []).map((b, i) => {
    if (b.uri === undefined) {
      if (i !== 0 || !bin) throw new Error(`${file}: buffer ${i} has no uri and no BIN chunk`);
      return bin;
    }
    if (b.uri.startsWith('data:')) return Buffer.from(b.uri.split(',')[1], 'base64');
    return fs.readFileSync(path.resolve(path.dirname(file), decodeURIComponent(b.uri)));
  });
  return { file, json, buffers, bytes };
}

const COMPONENTS = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4, MAT2: 4, MAT3: 9, MAT4: 16 };
const ARRAYS = { 5120: Int8Array, 5121: Uint8Array, 5122: Int16Array, 5123: Uint16Array, 5125: Uint32Array, 5126: Float32Array };
const NORM = { 5120: v => Math.max(v / 127, -1), 5121: v => v / 255, 5122: v => Math.max(v / 32767, -1), 5123: v => v / 65535 };

// The accessor's elements as an array of arrays of numbers (normalized integers dequantised).
export function accessorData(g, index) {
  const a = g.json.accessors[index];
  const n = COMPONENTS[a.type];
  if (a.bufferView === undefined) throw new Error(`accessor ${index} has no bufferView`);
  const view = g.json.bufferViews[a.bufferView];
  const T = ARRAYS[a.componentType];
  const buf = g.buffers[view.buffer];
  const stride = view.byteStride || n * T.BYTES_PER_ELEMENT;
  const base = buf.byteOffset + (view.byteOffset || 0) + (a.byteOffset || 0);
  const out = [];
  for (let i = 0; i < a.count; ++i) {
    const start = base + i * stride;
    const copy = new Uint8Array(buf.buffer.slice(start, start + n * T.BYTES_PER_ELEMENT));
    let v = Array.from(new T(copy.buffer));
    if (a.normalized) v = v.map(NORM[a.componentType]);
    out.push(v);
  }
  return out;
}

// ---- 4x4 matrices, column-major like glTF and three.js ----
export function matMul(a, b) {
  const r = new Array(16).fill(0);
  for (let i = 0; i < 4; ++i)
    for (let j = 0; j < 4; ++j)
      for (let k = 0; k < 4; ++k) r[j * 4 + i] += a[k * 4 + i] * b[j * 4 + k];
  return r;
}
export function maxDiff(a, b) { return Math.max(...a.map((x, i) => Math.abs(x - b[i]))); }
export function matString(m) {
  const rows = [];
  for (let i = 0; i < 4; ++i) rows.push([0, 1, 2, 3].map(j => m[j * 4 + i].toFixed(5).padStart(10)).join(' '));
  return rows.join('\n');
}

// Parses an ITA coordinate triplet such as "-x+1/2,y,-z+3/4" or "x-y,x,z+1/6" into W (3x3, rows) and w.
export function parseXyz(xyz) {
  const parts = xyz.replace(/\s+/g, '').split(',');
  if (parts.length !== 3) throw new Error(`bad xyz '${xyz}'`);
  const W = [], w = [];
  for (const p of parts) {
    const row = [0, 0, 0];
    let t = 0;
    const terms = p.match(/[+-]?[^+-]+/g);
    if (!terms) throw new Error(`bad xyz '${xyz}'`);
    for (const term of terms) {
      const m = term.match(/^([+-]?)(\d*(?:\.\d+)?(?:\/\d+)?)\*?([xyz]?)$/);
      if (!m || (m[2] === '' && m[3] === '')) throw new Error(`bad term '${term}' in xyz '${xyz}'`);
      const sign = m[1] === '-' ? -1 : 1;
      let c = 1;
      if (m[2] !== '') {
        const [num, den] = m[2].split('/');
        c = Number(num) / (den ? Number(den) : 1);
      }
      if (m[3]) row['xyz'.indexOf(m[3])] += sign * c;
      else t += sign * c;
    }
    W.push(row);
    w.push(t);
  }
  return { W, w };
}

// G in scene coordinates: p -> O + B (W B^-1 (p - O) + w), with B's columns the cell vectors a, b, c.
export function operationMatrix(sceneSgv, xyz) {
  const { W, w } = parseXyz(xyz);
  const B = [0, 1, 2].map(i => [0, 1, 2].map(j => sceneSgv.basis[j][i]));  // B[i][j] = (column j)_i
  const det = B[0][0] * (B[1][1] * B[2][2] - B[1][2] * B[2][1]) - B[0][1] * (B[1][0] * B[2][2] - B[1][2] * B[2][0]) +
              B[0][2] * (B[1][0] * B[2][1] - B[1][1] * B[2][0]);
  const inv = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
  for (let i = 0; i < 3; ++i)
    for (let j = 0; j < 3; ++j) {
      const a = B[(j + 1) % 3][(i + 1) % 3] * B[(j + 2) % 3][(i + 2) % 3] -
                B[(j + 1) % 3][(i + 2) % 3] * B[(j + 2) % 3][(i + 1) % 3];
      inv[i][j] = a / det;
    }
  const mul = (X, Y) => X.map((r, i) => [0, 1, 2].map(j => r[0] * Y[0][j] + r[1] * Y[1][j] + r[2] * Y[2][j]));
  const A = mul(mul(B, W), inv);  // linear part in scene coordinates
  const O = sceneSgv.origin;
  const Bw = [0, 1, 2].map(i => B[i][0] * w[0] + B[i][1] * w[1] + B[i][2] * w[2]);
  const t = [0, 1, 2].map(i => O[i] + Bw[i] - (A[i][0] * O[0] + A[i][1] * O[1] + A[i][2] * O[2]));
  return [A[0][0], A[1][0], A[2][0], 0, A[0][1], A[1][1], A[2][1], 0, A[0][2], A[1][2], A[2][2], 0, t[0], t[1], t[2], 1];
}
