// tinyusdz (npm `tinyusdz`, WebAssembly) loaded in Node, and a parse check of one USD file (.usda or .usdz).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

// The package is built for browsers (-sENVIRONMENT=web): present Node as a browser-like "renderer" process and
// hand the module its .wasm bytes directly, so that it needs neither fetch nor file URLs.
process.type = 'renderer';
globalThis.window ??= globalThis;
const pkgDir = path.dirname(fileURLToPath(import.meta.resolve('tinyusdz')));
const init = (await import(path.join(pkgDir, 'tinyusdz.js'))).default;
const tinyusdz = await init({ wasmBinary: fs.readFileSync(path.join(pkgDir, 'tinyusdz.wasm')) });

// Parses the file as a layer and composes its references (sgv writes each shared mesh once, under a `class`
// scope, and references it: see docs/usd.md); a syntax error or a reference that does not resolve fails.
// With render: also tinyusdz's render scene of the composed stage, and the number of meshes in it (tinyusdz
// draws `class` prims too, and no PointInstancer).
// -> {ok, error, bytes, meshes (-1 without render), ms}
export function parseUsdFile(file, { render = true } = {}) {
  let data;
  try {
    data = new Uint8Array(fs.readFileSync(file));
  } catch (e) {
    return { ok: false, error: `cannot read: ${e.message}`, bytes: 0, meshes: -1, ms: 0 };
  }
  const t = performance.now();
  const usd = new tinyusdz.TinyUSDZLoaderNative();
  let ok = usd.loadAsLayerFromBinary(data, path.basename(file)), error = '';
  if (!ok) error = `tinyusdz parse error:\n${usd.error()}`;
  // One round composes every internal reference (none of sgv's prototypes references another); a second round
  // would mean that composition left references behind.
  for (let round = 0; ok && usd.hasReferences(); ++round) {
    if (round > 0) {
      ok = false;
      error = 'tinyusdz: references left after composing';
    } else if (!usd.composeReferences()) {
      ok = false;
      error = `tinyusdz composition error (references):\n${usd.error()}`;
    }
  }
  if (ok && render && !usd.layerToRenderScene()) {
    ok = false;
    error = `tinyusdz render scene error:\n${usd.error()}`;
  }
  const result = { ok, error, bytes: data.length, meshes: ok && render ? usd.numMeshes() : -1, ms: performance.now() - t };
  usd.delete?.();
  return result;
}

// Mesh prims of a .usda text outside PointInstancers (what tinyusdz's render scene holds once every reference is
// composed), by the writer's layout: "def Mesh" lines, less those under a PointInstancer's Prototypes scope.
export function countMeshPrims(text) {
  let meshes = 0, instancerDepth = -1;
  for (const line of text.split('\n')) {
    const m = line.match(/^( *)(def|class|over) (\w+ )?"/);
    if (!m) continue;
    const depth = m[1].length;
    if (instancerDepth >= 0 && depth <= instancerDepth) instancerDepth = -1;
    if (m[3] === 'PointInstancer ' && instancerDepth < 0) instancerDepth = depth;
    else if (m[3] === 'Mesh ' && instancerDepth < 0) ++meshes;
  }
  return meshes;
}
