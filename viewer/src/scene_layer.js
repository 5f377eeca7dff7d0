// The scene: fixed objects and obstacles (the collision checker's own meshes),
// the problem's start and goal as translucent ghosts of the movable object.
import * as THREE from 'three';
import { applyPose } from './poses.js';

const ROLE_STYLE = {
  fixed: { color: 0xb4bfcc, edges: 0x4a5666 },
  obstacle: { color: 0xc0504d, edges: 0x6e2b29 },
};
export const MOVABLE_COLOR = 0xe8891c;
export const START_COLOR = 0x2e9b4f;
export const GOAL_COLOR = 0x2f6fd6;

/// BufferGeometry of a mesh of the data ({vertices: flat xyz, triangles: flat ijk}).
export function meshGeometry(mesh) {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(mesh.vertices, 3));
  g.setIndex(mesh.triangles);
  g.computeVertexNormals();
  g.computeBoundingBox();
  return g;
}

/// Builds the scene layer. Returns {group, movableGeometry, ghosts, bounds}.
export function buildScene(data) {
  const group = new THREE.Group();
  group.name = 'scene';
  const geometries = new Map();
  const geometryOf = (id) => {
    if (!geometries.has(id)) {
      const mesh = data.meshes[id];
      if (!mesh) throw new Error(`object refers to mesh '${id}', which the data does not hold`);
      geometries.set(id, meshGeometry(mesh));
    }
    return geometries.get(id);
  };
  const bounds = new THREE.Box3();

  for (const obj of data.objects) {
    const style = ROLE_STYLE[obj.role] ?? ROLE_STYLE.fixed;
    const geometry = geometryOf(obj.mesh);
    // Flat shading: boxes and the card share vertices between faces.
    const material = new THREE.MeshStandardMaterial({ color: style.color, flatShading: true, roughness: 0.75, metalness: 0.05 });
    const m = new THREE.Mesh(geometry, material);
    m.name = obj.name;
    m.add(new THREE.LineSegments(new THREE.EdgesGeometry(geometry, 25), new THREE.LineBasicMaterial({ color: style.edges })));
    applyPose(m, obj.pose);
    group.add(m);
    m.updateMatrixWorld(true);
    bounds.union(geometry.boundingBox.clone().applyMatrix4(m.matrixWorld));
  }

  const movableGeometry = data.movable ? geometryOf(data.movable.mesh) : null;
  const ghosts = new THREE.Group();
  ghosts.name = 'ghosts';
  const problem = data.problem;
  if (problem && movableGeometry) {
    for (const [which, color] of [['start', START_COLOR], ['goal', GOAL_COLOR]]) {
      const material = new THREE.MeshStandardMaterial({ color, transparent: true, opacity: 0.35, depthWrite: false, roughness: 0.6 });
      const ghost = new THREE.Mesh(movableGeometry, material);
      ghost.name = `${which} ghost`;
      ghost.renderOrder = 2;
      applyPose(ghost, problem[which]);
      ghosts.add(ghost);
      ghost.updateMatrixWorld(true);
      bounds.union(movableGeometry.boundingBox.clone().applyMatrix4(ghost.matrixWorld));
    }
  }
  group.add(ghosts);
  return { group, movableGeometry, ghosts, bounds };
}

/// The movable object, solid (placed by the timeline's tracks).
export function buildMovable(geometry, name) {
  const material = new THREE.MeshStandardMaterial({ color: MOVABLE_COLOR, roughness: 0.45, metalness: 0.1 });
  const m = new THREE.Mesh(geometry, material);
  m.name = name ?? 'movable';
  return m;
}
