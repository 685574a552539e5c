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

// -> {ok, error, bytes, meshes, ms}
export function parseUsdFile(file) {
  let data;
  try {
    data = new Uint8Array(fs.readFileSync(file));
  } catch (e) {
    return { ok: false, error: `cannot read: ${e.message}`, bytes: 0, meshes: 0, ms: 0 };
  }
  const t = performance.now();
  const usd = new tinyusdz.TinyUSDZLoaderNative();
  const ok = usd.loadFromBinary(data, path.basename(file));
  const result = { ok, error: ok ? '' : `tinyusdz parse error:\n${usd.error()}`, bytes: data.length,
                   meshes: ok ? usd.numMeshes() : 0, ms: performance.now() - t };
  usd.delete?.();
  return result;
}
