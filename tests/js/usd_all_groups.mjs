// Every one of the 230 space groups exports to .usda and .usdz (`sgv export N -o DIR/N.usd?`), and
// tinyusdz parses each file and composes its references without error. One process for all.
//   node tests/js/usd_all_groups.mjs SGV_BINARY DIR [--groups 1-230|14,62,227] [--render] [-- EXTRA EXPORT ARGS...]
// --render: also tinyusdz's render scene of each composed stage, which must hold one mesh per Mesh prim of the
// layer outside PointInstancers (so every referencing prim got its prototype's mesh). It is the slow part of
// tinyusdz (~3 ms a mesh: Fd-3m's 2360 meshes take ~8 s), so the all-groups run leaves it to a spread.
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { countMeshPrims, parseUsdFile } from './tinyusdz_node.mjs';

const argv = process.argv.slice(2);
const dashdash = argv.indexOf('--');
const extra = dashdash >= 0 ? argv.slice(dashdash + 1) : [];
const args = dashdash >= 0 ? argv.slice(0, dashdash) : argv;
const [sgv, dir] = args;
let groups = Array.from({ length: 230 }, (_, i) => i + 1);
const gi = args.indexOf('--groups');
if (gi >= 0) {
  const spec = args[gi + 1] ?? '';
  const m = spec.match(/^(\d+)-(\d+)$/);
  groups = m ? Array.from({ length: +m[2] - +m[1] + 1 }, (_, i) => +m[1] + i) : spec.split(',').map(Number);
}
const render = args.includes('--render');
if (!sgv || !dir) {
  console.error('usage: node usd_all_groups.mjs SGV_BINARY DIR');
  process.exit(2);
}
fs.rmSync(dir, { recursive: true, force: true });
fs.mkdirSync(dir, { recursive: true });

let failed = 0, bytes = { usda: 0, usdz: 0 }, exportMs = 0, parseMs = 0, largest = { bytes: 0 }, meshes = 0;
for (const n of groups) {
  let expected = -1;  // Mesh prims of the group's .usda; the .usdz packages the same layer
  for (const ext of ['usda', 'usdz']) {
    const file = path.join(dir, `${n}.${ext}`);
    const t = performance.now();
    try {
      execFileSync(sgv, ['export', String(n), ...extra, '-o', file], { stdio: ['ignore', 'ignore', 'pipe'] });
    } catch (e) {
      console.error(`group ${n}: sgv export -o ${file} failed: ${e.stderr?.toString().trim() || e.message}`);
      ++failed;
      continue;
    }
    exportMs += performance.now() - t;
    if (ext === 'usda') expected = countMeshPrims(fs.readFileSync(file, 'utf8'));
    const r = parseUsdFile(file, { render });
    parseMs += r.ms;
    bytes[ext] += r.bytes;
    if (r.bytes > largest.bytes) largest = { bytes: r.bytes, file };
    if (!r.ok) {
      console.error(`group ${n}: ${file}: ${r.error}`);
      ++failed;
    } else if (expected < 1) {
      console.error(`group ${n}: ${file}: no Mesh prim in the layer`);
      ++failed;
    } else if (render && r.meshes !== expected) {
      console.error(`group ${n}: ${file}: tinyusdz's composed stage has ${r.meshes} meshes, the layer ${expected} Mesh prims`);
      ++failed;
    }
    if (render && r.ok) meshes += r.meshes;
    fs.rmSync(file);  // keep the disk footprint small
  }
}
const total = 2 * groups.length;
console.log(`usd_all_groups: ${total - failed}/${total} files exported and parsed; ` +
            `usda ${(bytes.usda / 1e6).toFixed(1)} MB, usdz ${(bytes.usdz / 1e6).toFixed(1)} MB in total, ` +
            `largest ${(largest.bytes / 1e6).toFixed(2)} MB (${path.basename(largest.file ?? '')}); ` +
            (render ? `${meshes} meshes in tinyusdz's render scenes; ` : '') +
            `export ${(exportMs / 1000).toFixed(1)} s, tinyusdz parse + compose${render ? ' + render' : ''} ` +
            `${(parseMs / 1000).toFixed(1)} s`);
process.exit(failed ? 1 : 0);
