// Issue 6: every one of the 230 space groups exports to .usda and .usdz (`sgv export N -o DIR/N.usd?`), and
// tinyusdz parses each file without error (and finds its meshes). One process for all.
//   node tests/js/usd_all_groups.mjs SGV_BINARY DIR
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { parseUsdFile } from './tinyusdz_node.mjs';

const [sgv, dir] = process.argv.slice(2);
if (!sgv || !dir) {
  console.error('usage: node usd_all_groups.mjs SGV_BINARY DIR');
  process.exit(2);
}
fs.rmSync(dir, { recursive: true, force: true });
fs.mkdirSync(dir, { recursive: true });

let failed = 0, bytes = { usda: 0, usdz: 0 }, exportMs = 0, parseMs = 0, largest = { bytes: 0 };
for (let n = 1; n <= 230; ++n) {
  for (const ext of ['usda', 'usdz']) {
    const file = path.join(dir, `${n}.${ext}`);
    const t = performance.now();
    try {
      execFileSync(sgv, ['export', String(n), '-o', file], { stdio: ['ignore', 'ignore', 'pipe'] });
    } catch (e) {
      console.error(`group ${n}: sgv export -o ${file} failed: ${e.stderr?.toString().trim() || e.message}`);
      ++failed;
      continue;
    }
    exportMs += performance.now() - t;
    const r = parseUsdFile(file);
    parseMs += r.ms;
    bytes[ext] += r.bytes;
    if (r.bytes > largest.bytes) largest = { bytes: r.bytes, file };
    if (!r.ok) {
      console.error(`group ${n}: ${file}: ${r.error}`);
      ++failed;
    } else if (r.meshes < 1) {
      console.error(`group ${n}: ${file}: tinyusdz found no mesh`);
      ++failed;
    }
    fs.rmSync(file);  // keep the disk footprint small
  }
}
console.log(`usd_all_groups: ${460 - failed}/460 files exported and parsed; ` +
            `usda ${(bytes.usda / 1e6).toFixed(1)} MB, usdz ${(bytes.usdz / 1e6).toFixed(1)} MB in total, ` +
            `largest ${(largest.bytes / 1e6).toFixed(2)} MB (${path.basename(largest.file ?? '')}); ` +
            `export ${(exportMs / 1000).toFixed(1)} s, tinyusdz parse ${(parseMs / 1000).toFixed(1)} s`);
process.exit(failed ? 1 : 0);
