// The robot: its collision bodies (the very primitives the collision checker uses,
// as picture meshes from C++) on one group per link. Forward kinematics is done in
// C++: the data's `robot.states` hold every link's pose in the card frame at a
// joint configuration, so the page only composes link pose x body pose. With more
// than one state a track poses the links at t (linear position, slerp in between).
//
// gripperAt() builds, for an arm, its gripper links (palm, fingers) placed relative
// to the tool frame, to show a grasp: tool frame = object pose x grasp pose.
import * as THREE from 'three';
import { meshGeometry } from './scene_layer.js';
import { applyInterpolatedPose, applyPose } from './poses.js';
import { segmentAt } from './path_layer.js';

export const ROBOT_COLOR = 0x7d93ad;

function geometryCache(meshes) {
  const cache = new Map();
  return (id) => {
    if (!cache.has(id)) {
      const mesh = meshes[id];
      if (!mesh) throw new Error(`robot body refers to mesh '${id}', which the data does not hold`);
      cache.set(id, meshGeometry(mesh));
    }
    return cache.get(id);
  };
}

/// A group of one link's bodies, each at its pose in the link frame.
function linkGroup(link, geometryOf, material) {
  const g = new THREE.Group();
  g.name = link.name;
  for (const body of link.bodies) {
    const m = new THREE.Mesh(geometryOf(body.mesh), material);
    m.name = `${link.name} ${body.kind}`;
    m.userData.kind = body.kind;
    applyPose(m, body.pose);
    g.add(m);
  }
  return g;
}

/// Returns {group, links (a group per data.robot.links entry), track (null with one state), bodyCount, linkCount, bounds,
/// gripperAt(arm) -> Group | null} or null when the data has no robot.
export function buildRobot(data) {
  const robot = data.robot;
  if (!robot) return null;
  const states = robot.states ?? [];
  if (!Array.isArray(robot.links) || states.length === 0) throw new Error('robot: no links or no states');
  for (const s of states) {
    if (s.poses.length !== robot.links.length) throw new Error(`robot: a state has ${s.poses.length} poses for ${robot.links.length} links`);
  }
  const geometryOf = geometryCache(data.meshes);
  const material = new THREE.MeshStandardMaterial({ color: ROBOT_COLOR, flatShading: true, roughness: 0.7, metalness: 0.1 });
  const group = new THREE.Group();
  group.name = 'robot';
  const links = robot.links.map((link) => {
    const g = linkGroup(link, geometryOf, material);
    group.add(g);
    return g;
  });
  const bodyCount = links.reduce((n, g) => n + g.children.length, 0);

  const pose = (t) => {
    const times = states.map((s) => s.t);
    const [i, s] = segmentAt(times, t);
    links.forEach((g, k) => {
      if (states.length === 1) applyPose(g, states[0].poses[k]);
      else applyInterpolatedPose(g, states[i].poses[k], states[i + 1].poses[k], s);
    });
  };
  pose(0);
  group.updateMatrixWorld(true);
  const bounds = new THREE.Box3().setFromObject(group);
  const track = states.length > 1 ? { duration: states[states.length - 1].t, update: pose } : null;

  const gripperMaterial = new THREE.MeshStandardMaterial({ color: 0x3b4a5c, flatShading: true, roughness: 0.6, transparent: true, opacity: 0.85 });
  const gripperAt = (armName) => {
    const arm = (robot.arms ?? []).find((a) => a.name === armName);
    if (!arm || !arm.gripper?.length) return null;
    const g = new THREE.Group();
    g.name = `${armName} gripper`;
    for (const { link, pose: X_TL } of arm.gripper) {
      const lg = linkGroup(robot.links[link], geometryOf, gripperMaterial);
      applyPose(lg, X_TL);
      g.add(lg);
    }
    return g;
  };
  return { group, links, track, bodyCount, linkCount: links.length, bounds, gripperAt, gripperMaterial };
}
