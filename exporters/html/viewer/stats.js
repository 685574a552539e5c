// Rendering figures, for readers who wonder why a page is slow and for tests: window.sgvStats (always) and,
// with `?stats` in the page's URL, a corner of the 3D view that shows them.
//   calls, triangles    of the last frame (three.js renderer.info)
//   cpuMs               time spent in the last renderer.render call
//   frameMs, fps        time between frames while the view keeps changing (orbiting, playing), averaged;
//                       after orbit(), its mean
//   firstFrameMs        from navigation start to the first frame with the model, finished on the GPU (a 1-pixel
//                       read waits for it); loadMs, modelMs: the load event and the model read, on the same clock
//   antialias           whether the canvas is multisampled (not on a software renderer, main.js)
//   pixelRatio          of the last frame: a software renderer draws at half of it while the camera moves (main.js)
//   software            whether the renderer is software (SwiftShader, llvmpipe: main.js webglContext)
//   programs            shader programs compiled so far; firstFrameCompiled: how many of them the first frame
//                       had to compile itself (0 on a software renderer: warmup.js compiled them beforehand)
//   batches, batchedMeshes, individually, animatedMeshes: how batch.js draws the model
//   orbit(seconds)      turns the camera about the view's centre for that long; resolves to { frames, fps }
import { Vector3 } from 'three';

export function setupStats(ctx, batch, times) {
  const { renderer, scene } = ctx;
  const st = {
    calls: 0, triangles: 0, cpuMs: 0, pixelRatio: renderer.getPixelRatio(), frameMs: 0, fps: 0, frames: 0,
    firstFrameMs: null, modelMs: times.model, scriptMs: times.script,
    antialias: renderer.getContext().getContextAttributes().antialias,
    software: times.software, programs: renderer.info.programs.length, firstFrameCompiled: null,
  };
  const programsBefore = st.programs;
  let started = 0; let lastEnd = 0;
  const before = scene.onBeforeRender;
  const after = scene.onAfterRender;
  scene.onBeforeRender = (...a) => { started = performance.now(); before.apply(scene, a); };
  scene.onAfterRender = (...a) => {
    after.apply(scene, a);
    const now = performance.now();
    st.calls = renderer.info.render.calls;
    st.triangles = renderer.info.render.triangles;
    st.cpuMs = now - started;
    st.pixelRatio = renderer.getPixelRatio();
    st.programs = renderer.info.programs.length;
    if (st.firstFrameMs === null) {
      st.firstFrameCompiled = st.programs - programsBefore;
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      st.firstFrameMs = performance.now();
    }
    const gap = now - lastEnd;
    if (lastEnd && gap < 5000) { st.frameMs = st.frameMs ? st.frameMs * 0.8 + gap * 0.2 : gap; st.fps = 1000 / st.frameMs; }
    lastEnd = now;
    st.frames++;
    if (panel) show();
  };

  function orbit(seconds = 3) {
    const controls = ctx.controls;
    const target = controls.target.clone();
    const up = ctx.camera.up.clone().normalize();
    const step = (2 * Math.PI) / 240; // a turn in 4 s at 60 frames per second
    const v = new Vector3();
    return new Promise((resolve) => {
      const f0 = st.frames; const t0 = performance.now();
      function turn() {
        const t = performance.now();
        if (t - t0 >= seconds * 1000) {
          const frames = st.frames - f0;
          st.fps = frames / ((t - t0) / 1000);
          st.frameMs = frames ? (t - t0) / frames : 0;
          resolve({ frames, seconds: (t - t0) / 1000, fps: st.fps });
          return;
        }
        v.copy(ctx.camera.position).sub(target).applyAxisAngle(up, step);
        ctx.camera.position.copy(target).add(v);
        ctx.camera.lookAt(target);
        requestAnimationFrame(turn);
      }
      requestAnimationFrame(turn);
    });
  }

  const api = { orbit, drawn: () => batch.drawn() };
  for (const k of Object.keys(st)) Object.defineProperty(api, k, { get: () => st[k], enumerable: true });
  Object.defineProperty(api, 'loadMs', {
    get: () => { const n = performance.getEntriesByType('navigation')[0]; return n && n.loadEventStart ? n.loadEventStart : null; },
    enumerable: true,
  });
  for (const k of ['batches', 'batchedMeshes', 'individually', 'animatedMeshes']) {
    Object.defineProperty(api, k, { get: () => batch[k], enumerable: true });
  }
  window.sgvStats = api;

  let panel = null;
  if (new URLSearchParams(location.search).has('stats')) {
    panel = document.createElement('div');
    panel.id = 'sgv-stats';
    panel.className = 'sgv-stats';
    ctx.viewport.append(panel);
  }
  function show() {
    const ms = (x) => (x === null || x === undefined ? '-' : `${x.toFixed(1)} ms`);
    panel.textContent = `${st.calls} draw calls · ${st.triangles.toLocaleString('en')} triangles\n`
      + `render ${ms(st.cpuMs)} · frame ${ms(st.frameMs)}${st.fps ? ` (${st.fps.toFixed(0)} fps)` : ''}`
      + ` · pixel ratio ${st.pixelRatio}\n`
      + `first frame ${ms(st.firstFrameMs)} · ${batch.batches} batches, ${batch.individually} single meshes`
      + `${st.antialias ? '' : ' · no MSAA'}`;
  }
  return api;
}
