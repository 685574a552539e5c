// Panels and tooltip lines that modules add to the page without touching main.js's core: a panel gets a
// <section class="sgv-panel"> in the side column (after the built-in ones, in `order`), a tooltip describer
// adds lines to the hover tooltip of what it recognises. Both receive the page context (main.js: `ctx`).
//   registerPanel({ id, title, order, top, mount(ctx, body) })  body: the section's content element; top: the
//                                                               panel goes above the built-in ones
//   registerTooltip((info, ctx) => [lines] | null)             info: see hover.js (kind, object, extras, ...)
const panels = [];
const describers = [];

export function registerPanel(panel) { panels.push(panel); }
export function registerTooltip(describe) { describers.push(describe); }
export const tooltipDescribers = () => describers;

export function mountPanels(ctx, side) {
  const builtIn = side.firstChild;
  for (const p of [...panels].sort((x, y) => (x.order || 0) - (y.order || 0))) {
    const section = document.createElement('section');
    section.className = 'sgv-panel';
    section.id = `sgv-panel-${p.id}`;
    const h = document.createElement('h2');
    h.textContent = p.title;
    const body = document.createElement('div');
    section.append(h, body);
    if (p.top) side.insertBefore(section, builtIn); else side.append(section);
    if (p.mount(ctx, body) === false) section.hidden = true; // nothing to show for this scene
  }
}

// A tiny event hub for the page context: 'select', 'clip', 'time', 'view', 'layer', 'camera', 'play', 'hover'.
export function events() {
  const on = {};
  return {
    on(name, fn) { (on[name] = on[name] || []).push(fn); },
    emit(name, ...args) { for (const fn of on[name] || []) fn(...args); },
  };
}
