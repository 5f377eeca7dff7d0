// The object roadmap: one point per vertex at the movable object's origin (the
// ring's centre), one line per edge, both coloured by vertex cost on the ramp of
// colormap.js (an edge shades from the cost of one end to the other's).
import * as THREE from 'three';
import { rampColor, normalizer } from './colormap.js';

export function linearColor(u) {
  const [r, g, b] = rampColor(u);
  return new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace);
}

/// Returns {group, range: [lo, hi], bounds, recolor(colorOf), colors} or null when
/// the data has no roadmap. recolor(colorOf) sets vertex v (and its edges' ends)
/// to colorOf(v), a THREE.Color; recolor() goes back to the cost colours.
export function buildRoadmap(roadmap) {
  if (!roadmap) return null;
  const n = roadmap.vertex_count;
  const positions = roadmap.positions;
  const costs = roadmap.costs;
  if (positions.length !== 3 * n || costs.length !== n) {
    throw new Error(`roadmap: ${n} vertices, but ${positions.length / 3} positions and ${costs.length} costs`);
  }
  const lo = roadmap.cost_min ?? costs.reduce((a, b) => Math.min(a, b), Infinity);
  const hi = roadmap.cost_max ?? costs.reduce((a, b) => Math.max(a, b), -Infinity);
  const norm = normalizer(lo, hi);
  const colors = new Float32Array(3 * n);
  const costColor = (v) => linearColor(norm(costs[v]));
  for (let v = 0; v < n; ++v) {
    const c = costColor(v);
    colors.set([c.r, c.g, c.b], 3 * v);
  }

  const group = new THREE.Group();
  group.name = 'roadmap';
  const pointGeometry = new THREE.BufferGeometry();
  pointGeometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  pointGeometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  const points = new THREE.Points(pointGeometry, new THREE.PointsMaterial({ size: 4, sizeAttenuation: false, vertexColors: true }));
  points.name = 'roadmap vertices';
  group.add(points);

  const edges = roadmap.edges;
  if (edges.length % 2 !== 0) throw new Error('roadmap: edges must hold pairs of vertex ids');
  for (const v of edges) {
    if (!(v >= 0 && v < n)) throw new Error(`roadmap: edge refers to vertex ${v} of ${n}`);
  }
  const edgeGeometry = new THREE.BufferGeometry();
  edgeGeometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  edgeGeometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  edgeGeometry.setIndex(edges);
  const lines = new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.45 }));
  lines.name = 'roadmap edges';
  group.add(lines);
  pointGeometry.computeBoundingBox();
  const recolor = (colorOf = costColor) => {
    for (let v = 0; v < n; ++v) {
      const c = colorOf(v);
      colors.set([c.r, c.g, c.b], 3 * v);
    }
    pointGeometry.attributes.color.needsUpdate = true;
    edgeGeometry.attributes.color.needsUpdate = true;
  };
  return { group, range: [lo, hi], bounds: pointGeometry.boundingBox, recolor, colors, points };
}
