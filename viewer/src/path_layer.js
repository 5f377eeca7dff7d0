// An object path (from `regrip plan object --json`): the curve traced by the
// movable object's origin (the ring's centre) and a track that moves the solid
// movable object along the path. Between waypoints the motion is the straight
// SE(3) motion regrip checks (linear position, slerp), so the curve is a polyline.
import * as THREE from 'three';
import { Line2 } from 'three/examples/jsm/lines/Line2.js';
import { LineGeometry } from 'three/examples/jsm/lines/LineGeometry.js';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { applyInterpolatedPose, applyPose } from './poses.js';

export const PATH_COLOR = 0xc2185b;

/// Index i and fraction s with times[i] <= t <= times[i + 1] (binary search).
export function segmentAt(times, t) {
  const last = times.length - 1;
  if (last <= 0 || t <= times[0]) return [0, 0];
  if (t >= times[last]) return [Math.max(0, last - 1), last > 0 ? 1 : 0];
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const span = times[lo + 1] - times[lo];
  return [lo, span > 0 ? (t - times[lo]) / span : 0];
}

/// Returns {group, track, bounds, lineMaterial} for the path, or null without one.
export function buildPath(path, movable) {
  if (!path || !Array.isArray(path.waypoints) || path.waypoints.length === 0) return null;
  const wps = path.waypoints;
  const times = path.times;
  if (!Array.isArray(times) || times.length !== wps.length) throw new Error('path: times and waypoints differ in length');

  const group = new THREE.Group();
  group.name = 'path';
  const flat = [];
  for (const w of wps) flat.push(w.p[0], w.p[1], w.p[2]);
  if (wps.length === 1) flat.push(...wps[0].p);
  const geometry = new LineGeometry();
  geometry.setPositions(flat);
  const lineMaterial = new LineMaterial({ color: PATH_COLOR, linewidth: 3, worldUnits: false });
  const curve = new Line2(geometry, lineMaterial);
  curve.computeLineDistances();
  curve.name = 'path curve';
  group.add(curve);

  const bounds = new THREE.Box3().setFromArray(flat);
  const track = {
    duration: times[times.length - 1],
    update(t) {
      const [i, s] = segmentAt(times, t);
      if (wps.length === 1) applyPose(movable, wps[0]);
      else applyInterpolatedPose(movable, wps[i], wps[i + 1], s);
    },
  };
  return { group, track, bounds, lineMaterial };
}
