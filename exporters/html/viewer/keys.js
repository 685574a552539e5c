// Keyboard: space plays or pauses, left/right arrows step to the previous/next operation (and play it), the
// digits 1-9 toggle the layers in the order of the layer list. Ignored while typing in a field.
import { revealOp } from './link.js';

export function setupKeys(ctx) {
  document.addEventListener('keydown', (ev) => {
    if (ev.ctrlKey || ev.metaKey || ev.altKey) return;
    const t = ev.target;
    if (t && (t.tagName === 'INPUT' && t.type !== 'checkbox' && t.type !== 'range' || t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' || t.isContentEditable)) return;
    const s = ctx.state;
    if (ev.key === ' ' || ev.code === 'Space') {
      if (!s.ops.length || (t && t.tagName === 'BUTTON')) return; // a focused button takes its own space
      ev.preventDefault();
      if (s.playing) ctx.pause(); else ctx.play();
    } else if (ev.key === 'ArrowRight' || ev.key === 'ArrowLeft') {
      if (!s.ops.length) return;
      ev.preventDefault();
      const step = ev.key === 'ArrowRight' ? 1 : -1;
      const i = s.current < 0 ? (step > 0 ? 0 : s.ops.length - 1) : (s.current + step + s.ops.length) % s.ops.length;
      ctx.select(i);
      revealOp(i);
    } else if (/^[1-9]$/.test(ev.key)) {
      const names = [...document.querySelectorAll('[data-sgv-layer]')].map((e) => e.dataset.sgvLayer);
      const name = names[Number(ev.key) - 1];
      if (name === undefined) return;
      ev.preventDefault();
      ctx.setLayer(name, !s.layers[name]);
    }
  });
}
