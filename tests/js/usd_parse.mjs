// Parses USD files (.usda, .usdz) with tinyusdz (npm `tinyusdz`, WebAssembly) and fails on any parse error.
//   node tests/js/usd_parse.mjs [--min-meshes N] [--verbose] FILE_OR_DIRECTORY...
// A directory stands for the .usda and .usdz files in it. Exit status 0 only if every file loaded (and, with
// --min-meshes, tinyusdz found at least N meshes in each); prints one line per failure and a summary.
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

let minMeshes = 0, verbose = false;
const files = [];
const args = process.argv.slice(2);
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--min-meshes') minMeshes = Number(args[++i]);
  else if (args[i] === '--verbose') verbose = true;
  else if (fs.existsSync(args[i]) && fs.statSync(args[i]).isDirectory())
    files.push(...fs.readdirSync(args[i]).filter((f) => /\.usd[az]$/i.test(f)).sort().map((f) => path.join(args[i], f)));
  else files.push(args[i]);
}
if (files.length === 0) {
  console.error('usd_parse: no files given');
  process.exit(2);
}

let failed = 0, bytes = 0;
const t0 = performance.now();
for (const f of files) {
  let data;
  try {
    data = new Uint8Array(fs.readFileSync(f));
  } catch (e) {
    console.error(`${f}: cannot read: ${e.message}`);
    ++failed;
    continue;
  }
  bytes += data.length;
  const t = performance.now();
  const usd = new tinyusdz.TinyUSDZLoaderNative();
  const ok = usd.loadFromBinary(data, path.basename(f));
  const ms = performance.now() - t;
  if (!ok) {
    console.error(`${f}: tinyusdz parse error:\n${usd.error()}`);
    ++failed;
  } else if (usd.numMeshes() < minMeshes) {
    console.error(`${f}: tinyusdz found ${usd.numMeshes()} meshes, expected at least ${minMeshes}`);
    ++failed;
  } else if (verbose) {
    console.log(`${f}: ${data.length} bytes, ${usd.numMeshes()} meshes, ${ms.toFixed(1)} ms`);
  }
  usd.delete?.();
}
const total = performance.now() - t0;
console.log(`usd_parse: ${files.length - failed}/${files.length} files parsed by tinyusdz, ` +
            `${(bytes / 1e6).toFixed(2)} MB in ${(total / 1000).toFixed(2)} s`);
process.exit(failed ? 1 : 0);
