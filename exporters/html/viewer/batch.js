// Draws the model in few WebGL draw calls: the meshes that no animation moves are drawn by one InstancedMesh per
// (geometry, material), the animated ones one by one and only while their scale is not zero (the scene keeps
// an operation's copy and highlight at scale 0 at rest, docs/scene.md). The model's own objects stay where they
// are and keep their meaning: names, extras, `visible`, `material` and transforms are read from them before
// every frame (Scene.onBeforeRender), so the layers, the legend, the Wyckoff panel and any module that hides,
// moves or recolours an object keep working; a mesh whose material or geometry is swapped (highlight) is drawn
// on its own until it gets its own back (hover.js's element highlights do that).
// A batched mesh moves to PICK_LAYER: not drawn by the cameras (layer 0), still found by a raycaster that
// enables the layer (ctx.intersect does). A mesh at zero scale goes to HIDDEN_LAYER: neither drawn nor picked.
import { DoubleSide, Group, InstancedMesh, Matrix4 } from 'three';

export const PICK_LAYER = 31;
const HIDDEN_LAYER = 30;

const isPlainMesh = (o) => o.isMesh && !o.isInstancedMesh && !o.isSkinnedMesh && !Array.isArray(o.material)
  && !o.morphTargetInfluences;

// The objects an animation clip moves: the targets of its tracks, found by name as the mixer finds them.
function animatedObjects(root, clips) {
  const out = new Set();
  for (const clip of clips) {
    for (const t of clip.tracks) {
      const name = t.name.slice(0, t.name.lastIndexOf('.'));
      const o = root.getObjectByName(name) || root.getObjectByProperty('uuid', name);
      if (o) out.add(o);
    }
  }
  return out;
}

// A flat mesh: all its normals the same (a plane's quad, a polygon).
function flat(geometry) {
  const n = geometry.getAttribute('normal');
  if (!n || geometry.morphAttributes.position) return false;
  for (let i = 1; i < n.count; ++i) {
    if (Math.abs(n.getX(i) - n.getX(0)) + Math.abs(n.getY(i) - n.getY(0)) + Math.abs(n.getZ(i) - n.getZ(0)) > 1e-6) return false;
  }
  return true;
}

// three.js draws a transparent double-sided material in two passes, back faces first, so that a closed surface
// shows its far side behind its near one. A flat mesh never shows both sides at once, so a material that only
// flat meshes use (the planes of mirrors and glides) is drawn in one pass: half the draw calls of the planes
// and one shader program less to compile.
// (three.js draws such a material in two passes unless told otherwise)
export const drawnInTwoPasses = (m) => m.transparent && m.side === DoubleSide;
function drawFlatInOnePass(root) {
  const onlyFlat = new Map(); // material -> whether every mesh that uses it is flat
  root.traverse((o) => {
    if (!o.isMesh || Array.isArray(o.material)) return;
    const m = o.material;
    if (drawnInTwoPasses(m)) onlyFlat.set(m, onlyFlat.get(m) !== false && flat(o.geometry));
  });
  for (const [m, yes] of onlyFlat) if (yes) m.forceSinglePass = true;
}

export function setupBatching(ctx, { root, clips, parser }) {
  const { scene } = ctx;
  const moving = animatedObjects(root, clips);
  const batches = new Map(); // "geometry material" -> { geometry, material, proxies: [], mesh }
  const dynamic = []; // meshes under an animated object (or not instanceable): drawn one by one
  const proxyOf = new Map(); // mesh -> its batch
  (function walk(o, animated) {
    const a = animated || moving.has(o);
    if (o.isMesh) {
      if (!a && isPlainMesh(o)) {
        const key = `${o.geometry.uuid} ${o.material.uuid}`;
        if (!batches.has(key)) batches.set(key, { geometry: o.geometry, material: o.material, proxies: [], mesh: null });
        const b = batches.get(key);
        b.proxies.push(o);
        proxyOf.set(o, b);
      } else {
        dynamic.push(o);
      }
    }
    for (const c of o.children) walk(c, a);
  }(root, false));
  drawFlatInOnePass(root);

  // Two instanced meshes per batch: one for the instances that keep handedness and one, itself a reflection, for
  // those that reverse it (the improper copies): three.js picks the front face from the object's determinant,
  // so a mirrored instance in the first would show its inside.
  const group = new Group();
  group.name = 'sgv batches';
  const mirror = new Matrix4().makeScale(-1, 1, 1);
  for (const b of batches.values()) {
    b.halves = [false, true].map((reflected) => {
      const mesh = new InstancedMesh(b.geometry, b.material, b.proxies.length);
      mesh.name = `batch ${b.material.name || ''}${reflected ? ' reflected' : ''}`;
      mesh.count = 0;
      mesh.visible = false;
      mesh.raycast = () => {}; // picking goes through the model's own meshes
      if (reflected) { mesh.matrixAutoUpdate = false; mesh.matrix.copy(mirror); }
      group.add(mesh);
      return { mesh, reflected, scratch: new Float32Array(b.proxies.length * 16), drawn: [] };
    });
  }
  scene.add(group);

  // Effective visibility: the object and all its parents up to the scene.
  const shown = new Map();
  function visibility(o, parentShown) {
    const v = parentShown && o.visible;
    shown.set(o, v);
    for (const c of o.children) visibility(c, v);
  }
  const flat = (d) => Math.abs(d) < 1e-12;
  let individually = 0;

  // Writes a half's instances (world matrices; mirrored back for the reflected half) where they changed.
  function fill(h) {
    const n = h.drawn.length;
    const target = h.mesh.instanceMatrix.array;
    h.drawn.forEach((o, i) => {
      o.matrixWorld.toArray(h.scratch, i * 16);
      if (h.reflected) for (const k of [0, 4, 8, 12]) h.scratch[i * 16 + k] = -h.scratch[i * 16 + k];
    });
    let same = n === h.mesh.count;
    for (let i = 0; same && i < n * 16; i++) same = target[i] === h.scratch[i];
    if (!same) {
      target.set(h.scratch.subarray(0, n * 16));
      h.mesh.count = n;
      h.mesh.instanceMatrix.needsUpdate = true;
      h.mesh.instanceMatrix.clearUpdateRanges();
      h.mesh.instanceMatrix.addUpdateRange(0, n * 16);
      if (n) h.mesh.computeBoundingSphere();
    }
    h.mesh.visible = n > 0;
  }

  function sync() {
    let up = true;
    for (let p = root.parent; p; p = p.parent) up = up && p.visible;
    visibility(root, up);
    individually = 0;
    for (const b of batches.values()) {
      for (const h of b.halves) h.drawn.length = 0;
      for (const o of b.proxies) {
        if (!shown.get(o)) continue;
        const d = o.matrixWorld.determinant();
        if (flat(d)) { o.layers.set(HIDDEN_LAYER); continue; }
        if (o.material !== b.material || o.geometry !== b.geometry) { o.layers.set(0); individually++; continue; }
        o.layers.set(PICK_LAYER);
        b.halves[d < 0 ? 1 : 0].drawn.push(o);
      }
      for (const h of b.halves) fill(h);
    }
    for (const o of dynamic) {
      if (!shown.get(o)) continue;
      const f = flat(o.matrixWorld.determinant());
      o.layers.set(f ? HIDDEN_LAYER : 0);
      if (!f) individually++;
    }
  }
  const before = scene.onBeforeRender;
  scene.onBeforeRender = (...args) => { before.apply(scene, args); sync(); };

  // What the renderer draws, as glTF node and primitive indices with their world matrices (column-major) and
  // whether their faces are drawn reflected (front faces clockwise), for tests that compare it with the file.
  const gltfRef = (o) => {
    const a = parser.associations.get(o) || {};
    const node = a.nodes !== undefined ? a.nodes : (parser.associations.get(o.parent) || {}).nodes;
    return { node, primitive: a.primitives || 0 };
  };
  const world = new Matrix4();
  const inst = new Matrix4();
  function drawn() {
    sync();
    group.updateMatrixWorld(true);
    const out = [];
    for (const b of batches.values()) {
      for (const h of b.halves) {
        h.drawn.forEach((o, i) => {
          world.multiplyMatrices(h.mesh.matrixWorld, inst.fromArray(h.mesh.instanceMatrix.array, i * 16));
          out.push({ ...gltfRef(o), batched: true, reflected: h.mesh.matrixWorld.determinant() < 0, matrix: world.toArray() });
        });
      }
    }
    const single = (o) => ({ ...gltfRef(o), batched: false, reflected: o.matrixWorld.determinant() < 0, matrix: o.matrixWorld.toArray() });
    for (const b of batches.values()) for (const o of b.proxies) if (shown.get(o) && o.layers.isEnabled(0)) out.push(single(o));
    for (const o of dynamic) if (shown.get(o) && o.layers.isEnabled(0)) out.push(single(o));
    return out;
  }

  return {
    drawn,
    // Raycasts the model (its batched meshes included): what a pick should use.
    intersect(raycaster, object = root) {
      raycaster.layers.enable(PICK_LAYER);
      return raycaster.intersectObject(object, true);
    },
    get batches() { return batches.size; }, // (geometry, material) pairs
    get batchedMeshes() { return proxyOf.size; },
    get individually() { return individually; },
    get animatedMeshes() { return dynamic.length; },
    sync,
  };
}
