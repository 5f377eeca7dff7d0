// The object roadmap: one point per vertex at the movable object's origin (the
// ring's centre), one line per edge, coloured by their learned costs on one ramp
// (colormap.js; docs/learning.md): a vertex by its cost, an edge by its own (data
// without edge_costs: an edge shades from one end's vertex cost to the other's).
// Coloured by anything else (recolor(colorOf): the zones), an edge shades from
// one end's colour to the other's.
import * as THREE from 'three';
import { rampColor, normalizer } from './colormap.js';

export function linearColor(u) {
  const [r, g, b] = rampColor(u);
  return new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace);
}

/// Returns {group, range: [lo, hi], bounds, recolor(colorOf), colors, edgeColors}
/// or null when the data has no roadmap. colors: 3 per vertex; edgeColors: 6 per
/// edge (its two ends). recolor(colorOf) sets vertex v and the edge ends at v to
/// colorOf(v), a THREE.Color; recolor() goes back to the cost colours.
export function buildRoadmap(roadmap) {
  if (!roadmap) return null;
  const n = roadmap.vertex_count;
  const positions = roadmap.positions;
  const costs = roadmap.costs;
  if (positions.length !== 3 * n || costs.length !== n) {
    throw new Error(`roadmap: ${n} vertices, but ${positions.length / 3} positions and ${costs.length} costs`);
  }
  const edges = roadmap.edges;
  if (edges.length % 2 !== 0) throw new Error('roadmap: edges must hold pairs of vertex ids');
  for (const v of edges) {
    if (!(v >= 0 && v < n)) throw new Error(`roadmap: edge refers to vertex ${v} of ${n}`);
  }
  const m = edges.length / 2;
  const edgeCosts = roadmap.edge_costs ?? null;
  if (edgeCosts && edgeCosts.length !== m) throw new Error(`roadmap: ${m} edges, but ${edgeCosts.length} edge costs`);
  const all = edgeCosts ? costs.concat(edgeCosts) : costs;
  const lo = roadmap.cost_min ?? all.reduce((a, b) => Math.min(a, b), Infinity);
  const hi = roadmap.cost_max ?? all.reduce((a, b) => Math.max(a, b), -Infinity);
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

  // Edges unindexed (two points each), so an edge can have a colour of its own.
  const edgePositions = new Float32Array(6 * m);
  for (let k = 0; k < 2 * m; ++k) edgePositions.set(positions.slice(3 * edges[k], 3 * edges[k] + 3), 3 * k);
  const edgeColors = new Float32Array(6 * m);
  const setEdgeEnds = (colorOfEnd) => {
    for (let k = 0; k < 2 * m; ++k) {
      const c = colorOfEnd(k);
      edgeColors.set([c.r, c.g, c.b], 3 * k);
    }
  };
  const costEdgeEnds = () =>
    setEdgeEnds(edgeCosts ? (k) => linearColor(norm(edgeCosts[k >> 1])) : (k) => costColor(edges[k]));
  costEdgeEnds();
  const edgeGeometry = new THREE.BufferGeometry();
  edgeGeometry.setAttribute('position', new THREE.BufferAttribute(edgePositions, 3));
  edgeGeometry.setAttribute('color', new THREE.BufferAttribute(edgeColors, 3));
  const lines = new THREE.LineSegments(edgeGeometry, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.45 }));
  lines.name = 'roadmap edges';
  group.add(lines);
  pointGeometry.computeBoundingBox();
  const recolor = (colorOf = null) => {
    for (let v = 0; v < n; ++v) {
      const c = (colorOf ?? costColor)(v);
      colors.set([c.r, c.g, c.b], 3 * v);
    }
    if (colorOf) setEdgeEnds((k) => colorOf(edges[k]));
    else costEdgeEnds();
    pointGeometry.attributes.color.needsUpdate = true;
    edgeGeometry.attributes.color.needsUpdate = true;
  };
  return { group, range: [lo, hi], bounds: pointGeometry.boundingBox, recolor, colors, edgeColors, points };
}
