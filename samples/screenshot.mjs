// Screenshots of sgv pages in headless Chromium (software WebGL), for the gallery's thumbnails and README's
// pictures. Each job: PAGE.html OUT.png, optionally showing an operation part-way through its animation, or
// the page opened at a link fragment (--hash 'op=...&t=...&view=c', docs/embedding.md), in the dark theme
// (--dark), with the pointer over a fractional point (--hover X,Y,Z: the tooltip).
// Usage: node samples/screenshot.mjs [--size WxH] [--canvas] [--op XYZ|INDEX] [--at FRACTION] [--view V]
//          [--hash FRAGMENT] [--dark] [--hover X,Y,Z] [--full] PAGE OUT ...
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL } from 'node:url';

const require = createRequire(import.meta.url);
const { chromium } = require('playwright-core');
const args = process.argv.slice(2);
const o = { width: 1200, height: 720, canvas: false, op: null, at: 0.5, view: null, hash: '', dark: false, hover: null, full: false, jobs: [] };
for (let i = 0; i < args.length; i++) {
  const a = args[i];
  if (a === '--size') [o.width, o.height] = args[++i].split('x').map(Number);
  else if (a === '--canvas') o.canvas = true;
  else if (a === '--op') o.op = args[++i];
  else if (a === '--at') o.at = Number(args[++i]);
  else if (a === '--view') o.view = args[++i];
  else if (a === '--hash') o.hash = args[++i].replace(/^#/, '');
  else if (a === '--dark') o.dark = true;
  else if (a === '--full') o.full = true;
  else if (a === '--hover') o.hover = args[++i].split(',').map(Number);
  else o.jobs.push(a);
}
if (!o.jobs.length || o.jobs.length % 2) {
  console.error('usage: node screenshot.mjs [--size WxH] [--canvas] [--op XYZ|INDEX] [--at FRACTION] [--view V] PAGE OUT ...');
  process.exit(2);
}
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'sgv-shot-'));
const context = await chromium.launchPersistentContext(dir, {
  executablePath: '/usr/bin/chromium', headless: true, viewport: { width: o.width, height: o.height },
  args: ['--no-sandbox', '--disable-gpu', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'],
});
let status = 0;
try {
  for (let j = 0; j < o.jobs.length; j += 2) {
    const [file, out] = [o.jobs[j], o.jobs[j + 1]];
    const page = await context.newPage();
    try {
      if (o.dark) await page.emulateMedia({ colorScheme: 'dark' });
      await page.goto(pathToFileURL(path.resolve(file)).href + (o.hash ? `#${o.hash}` : ''));
      await page.waitForFunction(() => window.sgv && window.sgv.ready, null, { timeout: 180000 });
      if (o.view) await page.evaluate((v) => window.sgv.view(v), o.view);
      const ops = await page.evaluate(() => window.sgv.ops);
      if (ops.length && !o.hash) {
        // The chosen operation, or the first that is not the identity.
        let key = o.op === null ? ops.findIndex((x) => x.xyz.replace(/\s/g, '') !== 'x,y,z') : (/^\d+$/.test(o.op) ? Number(o.op) : o.op);
        if (key === -1) key = 0;
        await page.evaluate((k) => window.sgv.select(k, { autoplay: false }), key);
        await page.evaluate((f) => window.sgv.setTime(window.sgv.ops[window.sgv.current].duration * f), o.at);
        await page.$eval(`[data-sgv-op][aria-pressed="true"]`, (el) => el.scrollIntoView({ block: 'nearest' }));
      }
      if (o.hover) {
        const [x, y] = await page.evaluate((f) => window.sgv.hover.screenOf(f), o.hover);
        await page.mouse.move(x, y);
        await page.waitForTimeout(300);
      }
      fs.mkdirSync(path.dirname(path.resolve(out)), { recursive: true });
      if (o.canvas) await page.locator('#sgv-canvas').screenshot({ path: out });
      else await page.screenshot({ path: out, fullPage: o.full });
      console.log(`screenshot: ${out}`);
    } catch (e) {
      status = 1;
      console.error(`screenshot: ${file}: ${e.message}`);
    } finally {
      await page.close();
    }
  }
} finally {
  await context.close();
  fs.rmSync(dir, { recursive: true, force: true });
}
process.exit(status);
