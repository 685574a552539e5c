// Saves the current view as a PNG at twice the canvas's resolution, on a white or a transparent background,
// named after the structure (or group) and the chosen operation: "Si-O2_3+_-y,x-y,z+1_3.png" (a slash
// becomes "_", a space "-").
const safe = (s) => String(s).trim().replace(/\//g, '_').replace(/\s+/g, '-').replace(/[^A-Za-z0-9,+._-]/g, '');

export function pngName(ctx) {
  const sx = ctx.sceneExtras;
  const base = (sx.structure && sx.structure.name) || (sx.hm ? sx.hm.replace(/\s/g, '') : '') || 'sgv';
  const op = ctx.state.current >= 0 ? ctx.state.ops[ctx.state.current] : null;
  const parts = [safe(base)];
  if (op) parts.push(safe(op.ita.split(/[ (]/)[0]), safe(op.xyz));
  return `${parts.filter(Boolean).join('_')}.png`;
}

// Draws the scene into the canvas at `scale` times its drawing-buffer size and returns a PNG data URL.
export function renderPng(ctx, { scale = 2, background = 'white' } = {}) {
  const { renderer, scene } = ctx;
  const canvas = renderer.domElement;
  const w = canvas.width; const h = canvas.height;
  const ratio = renderer.getPixelRatio();
  const bg = scene.background;
  scene.background = null;
  if (background === 'transparent') renderer.setClearColor(0x000000, 0);
  else renderer.setClearColor(0xffffff, 1);
  renderer.setPixelRatio(1);
  renderer.setSize(w * scale, h * scale, false);
  renderer.render(scene, ctx.camera);
  const url = canvas.toDataURL('image/png');
  scene.background = bg;
  renderer.setClearColor(0x000000, 0);
  renderer.setPixelRatio(ratio);
  renderer.setSize(w / ratio, h / ratio, false);
  ctx.render();
  return { url, width: w * scale, height: h * scale };
}

export function setupPng(ctx) {
  const btn = document.getElementById('sgv-png');
  const bgBox = document.getElementById('sgv-png-bg');
  if (!btn) return;
  btn.addEventListener('click', () => {
    const { url } = renderPng(ctx, { background: bgBox && bgBox.value === 'transparent' ? 'transparent' : 'white' });
    const a = document.createElement('a');
    a.href = url;
    a.download = pngName(ctx);
    document.body.append(a);
    a.click();
    a.remove();
  });
}
