// PNG renderings of sgv's .svg diagrams in headless Chromium, for docs/diagrams.md and the README.
// Usage: node samples/svg_to_png.mjs [--scale S] [--dark] IN.svg OUT.png ...
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');
const args = process.argv.slice(2);
let scale = 1, dark = false;
const jobs = [];
for (let i = 0; i < args.length; i++) {
  if (args[i] === '--scale') scale = Number(args[++i]);
  else if (args[i] === '--dark') dark = true;
  else jobs.push(args[i]);
}
if (!jobs.length || jobs.length % 2) {
  console.error('usage: node svg_to_png.mjs [--scale S] [--dark] IN.svg OUT.png ...');
  process.exit(2);
}
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgv-svg-'));
const context = await chromium.launchPersistentContext(dir, {
  executablePath: '/usr/bin/chromium', headless: true, deviceScaleFactor: scale, colorScheme: dark ? 'dark' : 'light',
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
    '--disable-sync', '--no-first-run'],
});
try {
  for (let j = 0; j < jobs.length; j += 2) {
    const page = await context.newPage();
    await page.goto(pathToFileURL(path.resolve(jobs[j])).href);
    const box = await page.$eval('svg', (s) => [s.viewBox.baseVal.width, s.viewBox.baseVal.height]);
    await page.setViewportSize({ width: Math.ceil(box[0]), height: Math.ceil(box[1]) });
    await page.locator('svg').screenshot({ path: jobs[j + 1] });
    await page.close();
  }
} finally {
  await context.close();
  fs.rmSync(dir, { recursive: true, force: true });
}
