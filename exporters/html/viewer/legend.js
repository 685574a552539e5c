// The legend: one entry per colour of the scene (scenes[0].extras.sgv.legend), each a toggle button that hides
// or shows every mesh drawn with its material (an element, an element kind, the cell), and for atoms their
// number in one cell (`count`).
export function mountLegend(ctx, list) {
  const byMaterial = new Map();
  ctx.root.traverse((o) => {
    if (!o.isMesh) return;
    for (const m of [].concat(o.material)) {
      if (!m || !m.name) continue;
      if (!byMaterial.has(m.name)) byMaterial.set(m.name, []);
      byMaterial.get(m.name).push(o);
    }
  });
  const shown = {};
  function setEntry(material, visible) {
    shown[material] = visible;
    for (const o of byMaterial.get(material) || []) o.visible = visible;
    const btn = list.querySelector(`[data-sgv-legend="${CSS.escape(material)}"]`);
    if (btn) btn.setAttribute('aria-pressed', String(visible));
    ctx.render();
    ctx.emit('legend', material, visible);
  }
  for (const e of ctx.legendEntries) {
    const li = document.createElement('li');
    const btn = document.createElement('button');
    btn.type = 'button';
    btn.className = 'sgv-legend-entry';
    const sw = document.createElement('span');
    sw.className = 'sgv-swatch';
    sw.style.background = ctx.cssColor(e.color);
    if (typeof e.alpha === 'number' && e.alpha < 1) sw.style.opacity = String(Math.max(e.alpha, 0.35) + 0.25);
    const text = document.createElement('span');
    text.className = 'sgv-legend-text';
    text.textContent = e.symbol ? `${e.symbol}  ${e.label}` : e.label;
    btn.append(sw, text);
    if (typeof e.count === 'number') {
      const n = document.createElement('span');
      n.className = 'sgv-legend-count';
      n.textContent = `${e.count} in the cell`;
      btn.append(n);
    }
    if (e.material) {
      btn.dataset.sgvLegend = e.material;
      btn.setAttribute('aria-pressed', 'true');
      btn.title = `show or hide ${e.label}`;
      shown[e.material] = true;
      btn.addEventListener('click', () => setEntry(e.material, !shown[e.material]));
    } else {
      btn.disabled = true;
    }
    li.append(btn);
    list.append(li);
  }
  return { setEntry, get shown() { return { ...shown }; } };
}
