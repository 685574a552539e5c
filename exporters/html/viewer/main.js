// sgv's page viewer: three.js (GLTFLoader, OrbitControls, DRACOLoader) reading the GLB that the page carries
// inline. Bundled at build time by esbuild into one minified file (exporters/html/viewer.cmake) and inlined
// into every page by to_html (exporters/html/html.cpp). No request leaves the page: the model, the code and
// the Draco decoder all come from the page itself (base64 in <script type="application/octet-stream">).
//
// What it reads (the scene contract, docs/scene.md and docs/embedding.md):
//   scenes[0].extras.sgv      basis (a, b, c in scene coordinates), origin, legend (optional)
//   animations[i].extras.sgv  xyz, ita, seitz (the operation's symmetry element is highlighted by the animation
//                             itself: the scene keys a highlight node's scale)
//   top-level nodes           the layers (cell, atoms, mirrors, ...), one toggle each
//   scenes[0].extras.sgv.wyckoff and animations with extras.sgv.kind "wyckoff": the Wyckoff table (wyckoff.js)
//
// Test hook: window.sgv (ready, ops, select, setTime, play, pause, setLayer, view, render, legend, hover,
// link, png, diagram, stats), used by tests/js/html_check.mjs to drive the page deterministically.
//
// Page modules (each its own file, given the page context `ctx` once the model is loaded): legend.js (legend
// toggles), hover.js (tooltips, click an element to play it, element highlights), link.js (state in the URL
// fragment), png.js (picture), keys.js (keyboard); panels.js lets further modules add side panels and tooltip
// lines (wyckoff.js, diagram.js). batch.js draws the model in few draw calls: pick through
// ctx.intersect(raycaster) (the batched meshes are on a layer the camera does not draw); a module that hides,
// moves or swaps the material of a single object needs nothing else. stats.js: window.sgvStats and ?stats.
import {
  AmbientLight, AnimationMixer, Box3, Color, DirectionalLight, HemisphereLight, LoopOnce, LoopRepeat,
  Object3D, OrthographicCamera, PerspectiveCamera, Scene, SRGBColorSpace, Vector3, WebGLRenderer,
} from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { DRACOLoader } from 'three/examples/jsm/loaders/DRACOLoader.js';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { elementHighlighter, setupHover } from './hover.js';
import { setupKeys } from './keys.js';
import { mountLegend } from './legend.js';
import { setupLink } from './link.js';
import { events, mountPanels } from './panels.js';
import { setupPng } from './png.js';
import { setupBatching } from './batch.js';
import { setupStats } from './stats.js';
import { warmUpPrograms } from './warmup.js';
import { subperiodicFit } from './subperiodic.js';
import './wyckoff.js'; // registers the Wyckoff panel and tooltip line
import './magnetic.js'; // registers the magnetic panel (primes, moments)
import './diagram.js'; // registers the ITA diagram panel (the page's <script id="sgv-diagram">)

const $ = (id) => document.getElementById(id);

function bytesFromBase64(text) {
  const s = atob(text.replace(/\s+/g, ''));
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out;
}

// The decoder comes from the page (to_html embeds it when the GLB uses KHR_draco_mesh_compression), never
// from a decoder path: DRACOLoader asks _loadLibrary for its two files, and gets them from <script> blocks.
class InlineDracoLoader extends DRACOLoader {
  _loadLibrary(url) {
    const wrapper = $('sgv-draco-wrapper');
    const wasm = $('sgv-draco-wasm');
    if (!wrapper || !wasm) return Promise.reject(new Error('this page carries no Draco decoder'));
    if (url.endsWith('.js')) return Promise.resolve(new TextDecoder().decode(bytesFromBase64(wrapper.textContent)));
    return Promise.resolve(bytesFromBase64(wasm.textContent).buffer);
  }
}

// Layer order and labels as the scene writes them (--layers); unknown layers keep their own name.
const LAYER_ORDER = ['cell', 'atoms', 'bonds', 'motif', 'cluster', 'vectors', 'mirrors', 'glides', 'rotations',
  'screws', 'inversions', 'rotoinversions', 'wyckoff'];
const LAYER_LABEL = {
  cell: 'Cell', atoms: 'Atoms', bonds: 'Bonds', motif: 'General element', cluster: 'Point-group cluster',
  vectors: 'Characteristic vectors', mirrors: 'Mirror planes', glides: 'Glide planes', rotations: 'Rotation axes',
  screws: 'Screw axes', inversions: 'Inversion centres', rotoinversions: 'Rotoinversion axes',
  wyckoff: 'Wyckoff positions',
};

// Typesets a symbol as the International Tables print it: "-3" gets an overbar, "2_1" a subscript and, with
// `senses`, the rotation sense of "4+" or "-3-" a superscript.
function typeset(text, senses = false) {
  const frag = document.createDocumentFragment();
  const re = senses ? /(-?)(\d)(?:_(\d))?([+-]?)/g : /(-?)(\d)(?:_(\d))?()/g;
  let at = 0;
  for (let m = re.exec(text); m; m = re.exec(text)) {
    frag.append(text.slice(at, m.index));
    const [, bar, digit, sub, sense] = m;
    if (bar) {
      const b = document.createElement('span');
      b.className = 'bar';
      b.textContent = digit;
      frag.append(b);
    } else {
      frag.append(digit);
    }
    if (sub) { const e = document.createElement('sub'); e.textContent = sub; frag.append(e); }
    if (sense) { const e = document.createElement('sup'); e.textContent = sense === '-' ? '\u2212' : sense; frag.append(e); }
    at = m.index + m[0].length;
  }
  frag.append(text.slice(at));
  return frag;
}

// An operation's ITA symbol: the type (before the first space or parenthesis) typeset, the location as written.
function typesetOp(text) {
  const cut = text.search(/[ (]/);
  const frag = typeset(cut < 0 ? text : text.slice(0, cut), true);
  if (cut >= 0) frag.append(text.slice(cut));
  return frag;
}

const originalName = (o) => (o.userData && o.userData.name) || o.name;

function cssColor(c) {
  if (typeof c === 'string') return c;
  if (Array.isArray(c) && c.length >= 3) {
    // Linear RGB (glTF) -> sRGB for CSS.
    const col = new Color().setRGB(c[0], c[1], c[2], 'srgb-linear');
    const alpha = c.length > 3 ? c[3] : 1;
    return `rgba(${Math.round(col.r * 255)},${Math.round(col.g * 255)},${Math.round(col.b * 255)},${alpha})`;
  }
  return '#888';
}

function legendEntries(sceneExtras, json) {
  const legend = sceneExtras && sceneExtras.legend;
  const entries = [];
  if (Array.isArray(legend)) {
    for (const e of legend) {
      if (!e || typeof e !== 'object') continue;
      entries.push({
        label: e.meaning || e.label || e.name || e.material || '', color: e.color, alpha: e.alpha, symbol: e.symbol || '',
        material: e.material, count: e.count, element: e.element,
      });
    }
  } else if (legend && typeof legend === 'object') {
    for (const [k, v] of Object.entries(legend)) {
      if (v && typeof v === 'object' && !Array.isArray(v)) entries.push({ label: v.label || k, color: v.color, symbol: v.symbol || '' });
      else entries.push({ label: k, color: v, symbol: '' });
    }
  } else {
    // No legend in the file: the named materials are the next best thing.
    for (const m of json.materials || []) {
      if (!m.name) continue;
      const f = (m.pbrMetallicRoughness && m.pbrMetallicRoughness.baseColorFactor) || [1, 1, 1, 1];
      entries.push({ label: m.name, color: f, symbol: '', material: m.name });
    }
  }
  return entries;
}

// The view's WebGL context. A software implementation (SwiftShader, llvmpipe, WARP: it draws on the CPU) is told
// by the renderer string of the canvas's own context, made without multisampling, and keeps it; a GPU gets a fresh
// canvas, multisampled by three.js (a throwaway context to ask would cost a second context start-up).
function webglContext(canvas) {
  const gl = canvas.getContext('webgl2', { alpha: true, depth: true, stencil: false, antialias: false,
    premultipliedAlpha: true, preserveDrawingBuffer: false, powerPreference: 'default' });
  if (!gl) return { canvas, context: null, software: false };
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
  if (/swiftshader|llvmpipe|softpipe|software|basic render/i.test(name)) return { canvas, context: gl, software: true };
  const lose = gl.getExtension('WEBGL_lose_context');
  if (lose) lose.loseContext();
  const fresh = canvas.cloneNode(false);
  canvas.replaceWith(fresh);
  return { canvas: fresh, context: null, software: false };
}

function main() {
  const times = { script: performance.now(), model: null, software: false };
  for (const el of document.querySelectorAll('.sgv-sym')) el.replaceChildren(typeset(el.textContent));
  const viewport = $('sgv-viewport');
  const { canvas, context, software } = webglContext($('sgv-canvas'));
  times.software = software;
  const status = $('sgv-status');
  // alpha: transparent PNGs. No multisampling on a software renderer: it shades every sample on the CPU, and a
  // frame costs 2.5x the CPU time with it (docs/performance.md).
  const renderer = new WebGLRenderer({ canvas, context, antialias: !software, alpha: true });
  const fullRatio = Math.min(window.devicePixelRatio || 1, 2);
  renderer.setPixelRatio(fullRatio);
  renderer.outputColorSpace = SRGBColorSpace;

  const scene = new Scene();
  // The view's background follows the page's theme (style.css: --view-bg, dark with prefers-color-scheme).
  const themeBackground = () => {
    const c = getComputedStyle(document.documentElement).getPropertyValue('--view-bg').trim();
    scene.background = new Color(c || '#f6f7f9');
    needsRender = true;
  };
  const ev = events();
  // Plain lights (an environment map costs seconds of shader work in software WebGL): a sky/ground fill, a
  // soft ambient, a key light over the viewer's shoulder (it follows the camera) and a rim light.
  scene.add(new HemisphereLight(0xffffff, 0xb8bcc6, 1.6));
  scene.add(new AmbientLight(0xffffff, 0.35));
  const key = new DirectionalLight(0xffffff, 2.2);
  const rim = new DirectionalLight(0xffffff, 0.8);
  const lightTarget = new Object3D();
  scene.add(lightTarget);
  key.target = lightTarget;
  rim.target = lightTarget;

  const persp = new PerspectiveCamera(35, 1, 0.01, 1000);
  const ortho = new OrthographicCamera(-1, 1, 1, -1, -1000, 1000);
  scene.add(persp, ortho); // so that the lights they carry take part
  persp.add(key, rim); // from the start (view() moves them to the camera in use): programs compiled early count them
  let camera = persp;
  let controls = null;
  let needsRender = true;
  let cameraMoved = false; // since the last frame
  themeBackground();
  if (window.matchMedia) window.matchMedia('(prefers-color-scheme: dark)').addEventListener('change', themeBackground);
  let halfHeight = 1; // of the orthographic frustum, set by fit()
  const center = new Vector3();
  let sphereRadius = 1;
  let fit = null; // subperiodic scenes: the views fit the slab or rod (subperiodic.js)

  function resize() {
    const w = Math.max(1, viewport.clientWidth);
    const h = Math.max(1, viewport.clientHeight);
    renderer.setSize(w, h, false);
    needsRender = true;
    persp.aspect = w / h;
    persp.updateProjectionMatrix();
    const aspect = w / h;
    ortho.left = -halfHeight * aspect;
    ortho.right = halfHeight * aspect;
    ortho.top = halfHeight;
    ortho.bottom = -halfHeight;
    ortho.updateProjectionMatrix();
  }
  new ResizeObserver(resize).observe(viewport);

  const mixer = new AnimationMixer(scene);
  const state = {
    ready: false, ops: [], current: -1, action: null, playing: false, view: 'default', layers: {}, orbited: false,
  };
  let basis = [new Vector3(1, 0, 0), new Vector3(0, 0, -1), new Vector3(0, 1, 0)];

  function setControls(up) {
    if (controls) controls.dispose();
    camera.up.copy(up);
    controls = new OrbitControls(camera, canvas);
    controls.enableDamping = true;
    controls.dampingFactor = 0.12;
    controls.target.copy(center);
    controls.update();
    controls.addEventListener('change', () => { needsRender = true; cameraMoved = true; ev.emit('camera'); });
    controls.addEventListener('start', () => { state.orbited = true; });
  }

  // Views: the default oblique view, along a, b, c (perspective) and the ITA projection along c
  // (orthographic, a pointing down and b to the right as in the International Tables' diagrams).
  function view(name) {
    const [a, b, c] = basis.map((v) => v.clone().normalize());
    let dir; let up; let useOrtho = false;
    switch (name) {
      case 'a': dir = a.clone(); up = c.clone(); break;
      case 'b': dir = b.clone(); up = c.clone(); break;
      case 'c': dir = c.clone(); up = a.clone().negate(); break;
      case 'itc': dir = c.clone(); up = a.clone().negate(); useOrtho = true; break;
      default:
        name = 'default';
        dir = (fit && fit.defaultDir(a, b, c)) || a.clone().multiplyScalar(1.0).addScaledVector(b, 0.38).addScaledVector(c, 0.42).normalize();
        up = c.clone();
    }
    // Keep `up` perpendicular to the viewing direction (oblique cells).
    up.addScaledVector(dir, -up.dot(dir)).normalize();
    const radius = fit ? fit.radius(dir, up) : sphereRadius; // a slab or rod: its outline (subperiodic.js)
    camera = useOrtho ? ortho : persp;
    // Fit the cell's sphere in the narrower of the two fields of view (portrait screens: the horizontal one).
    const aspect = Math.max(1e-3, viewport.clientWidth / Math.max(1, viewport.clientHeight));
    const vfov = (persp.fov * Math.PI) / 180;
    const fov = Math.min(vfov, 2 * Math.atan(Math.tan(vfov / 2) * aspect));
    const dist = radius / Math.sin(fov / 2) * 1.05;
    camera.position.copy(center).addScaledVector(dir, useOrtho ? radius * 4 : dist);
    camera.zoom = 1;
    halfHeight = (radius * 1.05) / Math.min(1, aspect);
    persp.near = Math.max(dist / 100, 0.001);
    persp.far = dist * 10 + radius * 10;
    ortho.near = -radius * 20; ortho.far = radius * 20;
    resize();
    camera.lookAt(center);
    camera.add(key, rim); // in camera space: key light above right of the viewer, rim light from behind
    key.position.set(radius, radius * 1.4, 0);
    rim.position.set(-radius, radius * 0.6, -radius * 5);
    lightTarget.position.copy(center);
    setControls(up);
    state.view = name;
    state.orbited = false;
    for (const el of document.querySelectorAll('[data-sgv-view]')) el.setAttribute('aria-pressed', String(el.dataset.sgvView === name));
    render();
    ev.emit('view', name);
  }

  function render() { // now (the test hook relies on it), and again on the next frame
    renderer.render(scene, camera);
    needsRender = true;
  }

  // --- operations ---
  const playBtn = $('sgv-play');
  const scrub = $('sgv-scrub');
  const timeLabel = $('sgv-time');
  const loopBox = $('sgv-loop');
  const opTitle = $('sgv-op-title');
  function updateTimeUi() {
    const a = state.action;
    const d = a ? a.getClip().duration : 0;
    const t = a ? Math.min(a.time, d) : 0;
    scrub.max = String(d || 1);
    scrub.value = String(t);
    timeLabel.textContent = `${t.toFixed(2)} / ${d.toFixed(2)} s`;
    playBtn.textContent = state.playing ? 'Pause' : 'Play';
    playBtn.setAttribute('aria-pressed', String(state.playing));
  }

  // Starts one animation clip (an operation's or a Wyckoff collapse) from its beginning.
  function startClip(clip, autoplay) {
    mixer.stopAllAction();
    const action = mixer.clipAction(clip);
    action.reset();
    action.setLoop(loopBox.checked ? LoopRepeat : LoopOnce, Infinity);
    action.clampWhenFinished = true;
    action.play();
    state.action = action;
    state.current = -1;
    state.playing = autoplay;
    action.paused = !autoplay;
    mixer.update(0);
    for (const el of document.querySelectorAll('[data-sgv-op], [data-sgv-wyckoff]')) el.setAttribute('aria-pressed', 'false');
  }

  function select(key, { autoplay = true } = {}) {
    const i = typeof key === 'number' ? key : state.ops.findIndex((o) => o.xyz === key || o.name === key);
    if (i < 0 || i >= state.ops.length) throw new Error(`no operation ${key}`);
    const op = state.ops[i];
    startClip(op.clip, autoplay);
    state.current = i;
    for (const el of document.querySelectorAll('[data-sgv-op]')) el.setAttribute('aria-pressed', String(Number(el.dataset.index) === i));
    opTitle.textContent = '';
    const ita = document.createElement('span');
    ita.className = 'sgv-op-ita';
    ita.append(typesetOp(op.ita));
    opTitle.append(ita, `  ·  ${op.xyz}`);
    updateTimeUi();
    render();
    ev.emit('select', i);
  }

  // Plays a clip that is not one of the operations (wyckoff.js: a Wyckoff collapse) under its own title.
  function playClip(clip, title) {
    startClip(clip, true);
    opTitle.textContent = '';
    opTitle.append(title);
    updateTimeUi();
    render();
    ev.emit('clip', clip);
  }

  function setTime(t) {
    if (!state.action) throw new Error('no operation chosen');
    // Seeking plays once (a repeating action would wrap t = duration round to the start); play() sets it back.
    state.action.setLoop(LoopOnce, Infinity);
    state.action.enabled = true;
    state.action.paused = false;
    state.action.time = Math.max(0, Math.min(t, state.action.getClip().duration));
    mixer.update(0);
    state.action.paused = true;
    state.playing = false;
    updateTimeUi();
    render();
    ev.emit('time', state.action.time);
  }

  function play() {
    if (!state.action) { if (state.ops.length) select(0); return; }
    const a = state.action;
    a.setLoop(loopBox.checked ? LoopRepeat : LoopOnce, Infinity);
    if (a.time >= a.getClip().duration - 1e-6) { a.reset(); a.play(); }
    a.paused = false;
    a.enabled = true;
    state.playing = true;
    updateTimeUi();
    ev.emit('play');
  }
  function pause() {
    if (state.action) state.action.paused = true;
    state.playing = false;
    updateTimeUi();
    ev.emit('pause');
  }

  playBtn.addEventListener('click', () => (state.playing ? pause() : play()));
  scrub.addEventListener('input', () => { if (state.action) setTime(Number(scrub.value)); });
  loopBox.addEventListener('change', () => { if (state.action) state.action.setLoop(loopBox.checked ? LoopRepeat : LoopOnce, Infinity); });
  mixer.addEventListener('finished', () => { state.playing = false; updateTimeUi(); ev.emit('pause'); });

  // --- layers ---
  const layerNodes = {};
  function setLayer(name, visible) {
    const obj = layerNodes[name];
    if (!obj) throw new Error(`no layer ${name}`);
    obj.visible = visible;
    state.layers[name] = visible;
    const box = document.querySelector(`[data-sgv-layer="${CSS.escape(name)}"] input`);
    if (box) box.checked = visible;
    render();
    ev.emit('layer', name, visible);
  }

  for (const el of document.querySelectorAll('[data-sgv-view]')) el.addEventListener('click', () => view(el.dataset.sgvView));

  // --- load the model carried by the page ---
  const modelEl = $('sgv-model');
  const loader = new GLTFLoader();
  loader.setDRACOLoader(new InlineDracoLoader());
  if (software) loader.register(warmUpPrograms(renderer, scene, persp));
  const bytes = bytesFromBase64(modelEl.textContent);
  loader.parse(bytes.buffer, '', (gltf) => {
    const json = gltf.parser.json;
    const sceneExtras = ((json.scenes && json.scenes[json.scene || 0] || {}).extras || {}).sgv || {};
    if (Array.isArray(sceneExtras.basis) && sceneExtras.basis.length === 3) {
      basis = sceneExtras.basis.map((v) => new Vector3(v[0], v[1], v[2]));
    }
    times.model = performance.now();
    const root = gltf.scene;
    scene.add(root);
    // Few draw calls: static meshes instanced per geometry and material (batch.js); figures in stats.js.
    const batch = setupBatching(ctx, { root, clips: gltf.animations, parser: gltf.parser });
    ctx.intersect = batch.intersect;
    modules.stats = setupStats(ctx, batch, times);

    // Layers: the scene's top-level nodes.
    const layerList = $('sgv-layers');
    const tops = [...root.children].sort((x, y) => {
      const ix = LAYER_ORDER.indexOf(originalName(x)); const iy = LAYER_ORDER.indexOf(originalName(y));
      return (ix < 0 ? 99 : ix) - (iy < 0 ? 99 : iy);
    });
    for (const o of tops) {
      const name = originalName(o);
      if (!name || layerNodes[name]) continue;
      layerNodes[name] = o;
      state.layers[name] = o.visible;
      const label = document.createElement('label');
      label.className = 'sgv-layer';
      label.dataset.sgvLayer = name;
      const box = document.createElement('input');
      box.type = 'checkbox';
      box.checked = o.visible;
      box.addEventListener('change', () => setLayer(name, box.checked));
      const span = document.createElement('span');
      span.textContent = LAYER_LABEL[name] || name;
      label.append(box, span);
      layerList.append(label);
    }
    if (!tops.length) layerList.textContent = 'No layers.';

    ctx.json = json;
    ctx.sceneExtras = sceneExtras;
    ctx.root = root;
    ctx.basis = basis;
    ctx.legendEntries = legendEntries(sceneExtras, json);

    // Operations: one animation each, in the file's order.
    const opList = $('sgv-ops');
    (json.animations || []).forEach((a, n) => {
      const x = (a.extras && a.extras.sgv) || {};
      if (x.kind === 'wyckoff') return; // listed in the Wyckoff table
      const i = state.ops.length;
      const clip = gltf.animations[n];
      const op = {
        index: i, name: clip.name, clip, xyz: x.xyz || clip.name, ita: x.ita || clip.name, seitz: x.seitz || '',
      };
      state.ops.push(op);
      const btn = document.createElement('button');
      btn.type = 'button';
      btn.className = 'sgv-op';
      btn.dataset.sgvOp = op.xyz;
      btn.dataset.index = String(i);
      btn.setAttribute('aria-pressed', 'false');
      btn.title = `${op.ita}\n${op.xyz}${op.seitz ? `\n${op.seitz}` : ''}`;
      btn.setAttribute('aria-label', `${op.ita} (${op.xyz})`); // the exact symbol; the visible one is typeset
      const sym = document.createElement('span');
      sym.className = 'sgv-op-ita';
      sym.append(typesetOp(op.ita));
      const xyz = document.createElement('span');
      xyz.className = 'sgv-op-xyz';
      xyz.textContent = op.xyz;
      btn.append(sym, xyz);
      btn.addEventListener('click', () => select(i));
      opList.append(btn);
    });
    $('sgv-op-count').textContent = String(state.ops.length);
    ctx.clips = gltf.animations;
    ctx.layerNodes = layerNodes;
    if (!state.ops.length) { opList.textContent = 'This scene has no animations.'; $('sgv-player').hidden = true; }

    const filter = $('sgv-filter');
    filter.addEventListener('input', () => {
      const q = filter.value.trim().toLowerCase();
      for (const el of opList.querySelectorAll('[data-sgv-op]')) {
        el.hidden = q !== '' && !el.textContent.toLowerCase().includes(q) && !el.dataset.sgvOp.toLowerCase().includes(q);
      }
    });

    // Frame the cells (the cell layer) when there is one: symbols and arrows may reach far out of them.
    const box = new Box3().setFromObject(layerNodes.cell || root);
    if (box.isEmpty()) box.setFromObject(root);
    if (box.isEmpty()) box.set(new Vector3(-1, -1, -1), new Vector3(1, 1, 1));
    box.getCenter(center);
    sphereRadius = Math.max(box.getSize(new Vector3()).length() / 2, 1e-3);
    fit = subperiodicFit(sceneExtras, box);
    view('default');

    // The page modules.
    modules.legend = mountLegend(ctx, $('sgv-legend'));
    if (!ctx.legendEntries.length) $('sgv-legend-box').hidden = true;
    modules.hover = setupHover(ctx);
    ctx.highlightElements = elementHighlighter(ctx);
    modules.link = setupLink(ctx);
    setupPng(ctx);
    setupKeys(ctx);
    mountPanels(ctx, document.querySelector('.sgv-side'));
    if (location.hash) modules.link.restore(location.hash);

    status.hidden = true;
    state.ready = true;
    document.body.dataset.sgvReady = 'true';
  }, (err) => {
    status.textContent = `Could not read the model: ${err && err.message ? err.message : err}`;
    status.classList.add('sgv-error');
    console.error(err);
  });

  // Draw only when something changed (playing, the camera moving, a toggle): an idle page costs nothing.
  // A software renderer shades every pixel on the CPU, so while the camera keeps moving (a second frame in a row)
  // it draws at half the resolution, a quarter of the pixels, and once the camera has rested for 150 ms one frame
  // at full resolution again (docs/performance.md).
  let last = performance.now();
  let movingFrames = 0; let lastMove = -Infinity;
  renderer.setAnimationLoop((now) => {
    const dt = Math.min((now - last) / 1000, 0.1);
    last = now;
    let dirty = needsRender;
    if (state.playing) { mixer.update(dt); updateTimeUi(); dirty = true; }
    if (controls && controls.update()) dirty = true;
    if (software) {
      if (cameraMoved) { movingFrames++; lastMove = now; } else if (now - lastMove > 150) movingFrames = 0;
      cameraMoved = false;
      const ratio = movingFrames >= 2 ? fullRatio / 2 : fullRatio;
      if (ratio !== renderer.getPixelRatio()) { renderer.setPixelRatio(ratio); dirty = true; }
    }
    if (dirty) { needsRender = false; renderer.render(scene, camera); }
  });

  const modules = {};
  // The page context the modules share (hover.js, link.js, png.js, keys.js, legend.js, panels.js).
  const ctx = {
    state, scene, renderer, canvas, viewport, typeset, typesetOp, cssColor,
    get camera() { return camera; },
    get controls() { return controls; },
    on: ev.on, emit: ev.emit,
    select: (key, opts) => select(key, opts), playClip, setTime, play, pause, setLayer, view, render,
  };

  window.sgv = {
    get ready() { return state.ready; },
    get ops() { return state.ops.map((o) => ({ name: o.name, xyz: o.xyz, ita: o.ita, duration: o.clip.duration })); },
    get layers() { return { ...state.layers }; },
    get current() { return state.current; },
    get currentView() { return state.view; },
    select: (key, opts) => select(key, opts), setTime, play, pause, setLayer, view, render,
    get legend() { return modules.legend; },
    get hover() { return modules.hover; },
    get link() { return modules.link; },
    get diagram() { return ctx.diagram || null; },
    get stats() { return modules.stats; },
    ctx,
    get wyckoff() { return ctx.wyckoff ? ctx.wyckoff.positions : []; },
    selectWyckoff: (key) => { if (!ctx.wyckoff) throw new Error('this scene has no Wyckoff positions'); ctx.wyckoff.select(key); },
    atomSite: (object) => (ctx.wyckoff ? ctx.wyckoff.atomSite(object) : null),
    get magnetic() { return ctx.magnetic || null; },
  };
}

main();
