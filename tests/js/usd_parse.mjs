// Parses USD files (.usda, .usdz) with tinyusdz and fails on any parse error.
//   node tests/js/usd_parse.mjs [--min-meshes N] [--verbose] FILE_OR_DIRECTORY...
// A directory stands for the .usda and .usdz files in it. Exit status 0 only if every file loaded and its
// references composed (and, with --min-meshes, tinyusdz found at least N meshes in each; for a .usda also one for
// every Mesh prim outside PointInstancers); prints one line per failure and a summary.
import fs from 'node:fs';
import path from 'node:path';
import { countMeshPrims, parseUsdFile } from './tinyusdz_node.mjs';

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

let failed = 0, bytes = 0, ms = 0;
for (const f of files) {
  const r = parseUsdFile(f);
  bytes += r.bytes;
  ms += r.ms;
  const expected = r.ok && minMeshes > 0 && /\.usda$/i.test(f) ? countMeshPrims(fs.readFileSync(f, 'utf8')) : -1;
  let bad = true;
  if (!r.ok) console.error(`${f}: ${r.error}`);
  else if (r.meshes < minMeshes) console.error(`${f}: tinyusdz found ${r.meshes} meshes, expected at least ${minMeshes}`);
  else if (expected >= 0 && r.meshes !== expected) console.error(`${f}: tinyusdz found ${r.meshes} meshes, the layer has ${expected} Mesh prims`);
  else bad = false;
  if (!bad && verbose) console.log(`${f}: ${r.bytes} bytes, ${r.meshes} meshes, ${r.ms.toFixed(1)} ms`);
  if (bad) ++failed;
}
console.log(`usd_parse: ${files.length - failed}/${files.length} files parsed by tinyusdz, ` +
            `${(bytes / 1e6).toFixed(2)} MB in ${(ms / 1000).toFixed(2)} s`);
process.exit(failed ? 1 : 0);
