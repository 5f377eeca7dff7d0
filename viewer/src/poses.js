// Rigid poses as in regrip: {p: [x, y, z] (m), q: [w, x, y, z]} in the card's frame.
// Interpolation is the same as regrip's core/interpolation.hpp: linear in position,
// slerp (shorter arc) in orientation.
import * as THREE from 'three';

export function toVector(p) {
  return new THREE.Vector3(p[0], p[1], p[2]);
}

/// three.js stores quaternions as (x, y, z, w); regrip writes [w, x, y, z].
export function toQuaternion(q) {
  return new THREE.Quaternion(q[1], q[2], q[3], q[0]).normalize();
}

export function applyPose(object, pose) {
  object.position.copy(toVector(pose.p));
  object.quaternion.copy(toQuaternion(pose.q));
}

/// Sets `object` to the pose a + s (b - a) (slerp for the rotation), s in [0, 1].
export function applyInterpolatedPose(object, a, b, s) {
  object.position.copy(toVector(a.p)).lerp(toVector(b.p), s);
  object.quaternion.copy(toQuaternion(a.q)).slerp(toQuaternion(b.q), s);
}
