// The page's magnetic panel (docs/magnetic.md), a side panel (panels.js): for a magnetic group or a magnetic
// CIF, what a prime means, the grey group's note said once, the moment arrows' scale and flip rule, and the
// operations with their primes (a click plays the operation, as the operation list does).
//
// What it reads: scenes[0].extras.sgv.magnetic ({bns_symbol, uni_number, type, grey, note} or {source}),
// scenes[0].extras.sgv.moments ({arrows, angstrom_per_bohr_magneton}) and the animations' extras.sgv
// (primed, time_reversal, moment_reversal). What it uses of the page context: json, clips, sceneExtras,
// typeset, playClip; it sets ctx.magnetic (operations, primed, moments) for the test hook.
import { registerPanel } from './panels.js';

function mountMagnetic(ctx, body) {
  const m = ctx.sceneExtras.magnetic;
  if (!m) return false;
  const moments = ctx.sceneExtras.moments || null;
  const ops = [];
  (ctx.json.animations || []).forEach((a, i) => {
    const x = (a.extras && a.extras.sgv) || {};
    if (!x.xyz || x.kind === 'wyckoff') return;
    ops.push({ name: a.name, xyz: x.xyz, primed: !!x.primed, moment_reversal: x.moment_reversal, clip: ctx.clips[i] });
  });
  const p = (text) => { const e = document.createElement('p'); e.textContent = text; body.append(e); return e; };
  const title = m.bns_symbol ? `${m.bns_symbol} (BNS ${m.bns_number}, UNI ${m.uni_number}, type ${m.type})` : 'magnetic structure';
  p(title).className = 'sgv-magnetic-title';
  const legend = p('\u2032 (primed): the operation is combined with time reversal 1\u2032, which reverses magnetic ' +
    'moments; primed symmetry elements are drawn in a darker shade of their colour.');
  legend.className = 'sgv-magnetic-legend';
  if (m.grey) p(m.note || 'grey group: every operation also occurs combined with time reversal 1\u2032');
  if (moments)
    p(`Moments: ${moments.arrows} arrows centred on their atoms, ${moments.angstrom_per_bohr_magneton} \u00c5 per ` +
      '\u03bcB, one colour per site. An operation maps a moment m to \u03b8 det(W) W m: where that reverses the ' +
      'arrow it shrinks through zero and regrows reversed while the operation plays.');
  const ul = document.createElement('ul');
  ul.className = 'sgv-magnetic-ops';
  for (const o of ops) {
    const li = document.createElement('li');
    li.dataset.sgvMagneticOp = o.name;
    li.dataset.primed = String(o.primed);
    li.tabIndex = 0;
    li.setAttribute('role', 'button');
    li.append(ctx.typeset ? ctx.typeset(o.name) : o.name);
    if (o.moment_reversal === -1) li.title = 'reverses the moments it carries';
    const play = () => { if (o.clip) ctx.playClip(o.clip, o.name); };
    li.addEventListener('click', play);
    li.addEventListener('keydown', (e) => { if (e.key === 'Enter' || e.key === ' ') { e.preventDefault(); play(); } });
    ul.append(li);
  }
  body.append(ul);
  ctx.magnetic = {
    operations: ops.map((o) => ({ name: o.name, xyz: o.xyz, primed: o.primed, moment_reversal: o.moment_reversal })),
    primed: ops.filter((o) => o.primed).length,
    moments: moments ? moments.arrows : 0,
    legend: legend.textContent,
  };
  return true;
}

registerPanel({ id: 'magnetic', title: 'Magnetic symmetry', order: 30, mount: mountMagnetic });
