// Subperiodic scenes (scenes[0].extras.sgv.periodic: a layer's slab, a rod's cylinder, a frieze's band): the
// views fit the drawn box as seen along the viewing direction rather than the sphere around it, so that a
// thin slab seen edge-on or a long rod seen end-on fills the view; a rod's default view looks at it from the
// side. Other scenes are left to main.js (null).
import { Vector3 } from 'three';

// `sgv` the scene extras, `box` the framed Box3 (the cell layer: cell edges and the slab, cylinder or band).
export function subperiodicFit(sgv, box) {
  if (!sgv || !Array.isArray(sgv.periodic) || box.isEmpty()) return null;
  const corners = [];
  for (let i = 0; i < 8; i++) {
    corners.push(new Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z));
  }
  const center = box.getCenter(new Vector3());
  const rod = sgv.periodic[0] === false && sgv.periodic[1] === false;
  return {
    // The radius main.js fits: the half diagonal of the box's outline on the screen plane.
    radius(dir, up) {
      const right = new Vector3().crossVectors(dir, up).normalize();
      let w = 0; let h = 0;
      for (const p of corners) {
        const d = p.clone().sub(center);
        w = Math.max(w, Math.abs(d.dot(right)));
        h = Math.max(h, Math.abs(d.dot(up)));
      }
      return Math.max(Math.hypot(w, h), 1e-3);
    },
    // The default direction of a rod: from the side, slightly from above (c is up).
    defaultDir(a, b, c) { return rod ? a.clone().addScaledVector(b, 0.38).addScaledVector(c, 0.12).normalize() : null; },
  };
}
