// Starts the work of the model's shader programs early, so that the GPU process does it while the page goes
// on reading the model. A software renderer (SwiftShader) spends most of a first frame on the GPU side: linking
// the two programs the model needs (ANGLE does it when a program is first asked about) and building the
// pipelines of their first draws. Once the materials are read (before the nodes), one degenerate triangle per
// material, drawn as the model's instanced meshes are drawn (batch.js), links the programs and leaves the
// pipelines' building queued to the GPU process while the main thread builds the scene; the first frame then
// finds both ready (docs/performance.md).
import { BufferGeometry, Float32BufferAttribute, Group, InstancedMesh } from 'three';
import { drawnInTwoPasses } from './batch.js';

function warmUp(renderer, scene, camera, materials) {
  const geometry = new BufferGeometry(); // one triangle with no area: nothing is drawn
  geometry.setAttribute('position', new Float32BufferAttribute(new Float32Array(9), 3));
  geometry.setAttribute('normal', new Float32BufferAttribute([0, 0, 1, 0, 0, 1, 0, 0, 1], 3));
  const stage = new Group();
  for (const m of materials) {
    if (!m || !m.isMaterial) continue;
    const look = m.clone(); // the same program and draw state, without touching the model's material
    if (drawnInTwoPasses(look)) look.forceSinglePass = true; // as batch.js draws the planes
    const mesh = new InstancedMesh(geometry, look, 1);
    mesh.frustumCulled = false;
    stage.add(mesh);
  }
  scene.add(stage); // with the scene's lights (the cameras carry two), as the model will be drawn
  renderer.render(scene, camera);
  scene.remove(stage);
  geometry.dispose(); // (not the looks: a program whose last material is disposed is deleted)
}

// A GLTFLoader plugin: runs warmUp once the materials are read, before the loader reads the scene's nodes.
export function warmUpPrograms(renderer, scene, camera) {
  return (parser) => ({
    name: 'sgv_warm_up',
    beforeRoot() {
      return parser.getDependencies('material').then((materials) => warmUp(renderer, scene, camera, materials));
    },
  });
}
