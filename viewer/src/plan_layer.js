// A whole two-arm plan (`regrip view --plan`, docs/viewer.md "plan"): one track that
// poses every robot link and the movable object at time t, the timeline's marks at
// the grasp switches and its bands of labelled segments, and the panel's current
// segment and holders.
//
// Forward kinematics is done in C++: the data holds, per plan point, every drawn
// link's pose in the card frame as [x, y, z, qw, qx, qy, qz], or 0 where it equals
// the previous point's (the waiting arm, the base). Between two points the page
// interpolates each pose (linear position, slerp), so at a point's time_from_start
// it shows exactly that point's FK.
import * as THREE from 'three';
import { segmentAt } from './path_layer.js';

/// Colours of the segment bands on the timeline, by label (docs/formats.md, "Plan").
export const SEGMENT_COLORS = {
  transit: '#b8c1cd',
  approach: '#8ecae6',
  grasp: '#57a773',
  transfer: '#f4a259',
  handoff: '#9b72cf',
  release: '#e9c46a',
  retreat: '#8ecae6',
  park: '#d0d5dc',
};

/// Resolves a delta-coded list (each entry an array, or 0: as the previous point).
function resolve(rows, what) {
  const out = new Array(rows.length);
  let last = null;
  rows.forEach((r, i) => {
    if (r === 0) {
      if (!last) throw new Error(`plan: ${what} ${i} repeats a pose before any was given`);
      out[i] = last;
    } else {
      if (!Array.isArray(r) || r.length !== 7) throw new Error(`plan: ${what} ${i} is not a pose of 7 numbers`);
      out[i] = last = r;
    }
  });
  return out;
}

const qa = new THREE.Quaternion();
const qb = new THREE.Quaternion();
function placeAt(object, a, b, s) {
  qa.set(a[4], a[5], a[6], a[3]).normalize();
  if (s > 0 && a !== b) {
    object.position.set(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]));
    qb.set(b[4], b[5], b[6], b[3]).normalize();
    object.quaternion.copy(qa).slerp(qb, s);
  } else {
    object.position.set(a[0], a[1], a[2]);
    object.quaternion.copy(qa);
  }
}

export function holdersText(holding) {
  return holding.length ? holding.map((h) => `${h.arm} (${h.grasp})`).join(', ') : 'nobody';
}

/// Returns {track, stateAt(t), switches, segments, bounds (of the object's origin)} or null when the data has no plan.
/// `links` are the robot layer's link groups (data.robot.links order), `movable` the
/// solid object; `onState({point, segment, holding})` follows the clock.
export function buildPlan(data, links, movable, onState) {
  const plan = data.plan;
  if (!plan) return null;
  const times = plan.times;
  const n = times.length;
  if (n === 0) throw new Error('plan: no points');
  if (plan.poses.length !== n || plan.object.length !== n) throw new Error('plan: times, poses and object differ in length');
  const linkCount = links.length;
  // Per link, its pose at every point (shared arrays where it does not move).
  const perLink = Array.from({ length: linkCount }, () => new Array(n));
  const last = new Array(linkCount).fill(null);
  plan.poses.forEach((row, i) => {
    if (row.length !== linkCount) throw new Error(`plan: point ${i} has ${row.length} link poses for ${linkCount} links`);
    for (let k = 0; k < linkCount; ++k) {
      const r = row[k];
      if (r !== 0) {
        if (!Array.isArray(r) || r.length !== 7) throw new Error(`plan: point ${i}, link ${k} is not a pose of 7 numbers`);
        last[k] = r;
      } else if (!last[k]) {
        throw new Error(`plan: point ${i}, link ${k} repeats a pose before any was given`);
      }
      perLink[k][i] = last[k];
    }
  });
  const object = resolve(plan.object, 'object of point');
  // Who holds at point i: the run of equal holders containing i.
  const holdingAt = new Array(n).fill(null);
  for (const run of plan.holding) for (let i = run.first; i <= run.last; ++i) holdingAt[i] = run.holding;
  if (holdingAt.some((h) => h === null)) throw new Error('plan: the holding runs do not cover every point');

  /// The point at or just before t, and the fraction towards the next one.
  const at = (t) => {
    const [i, s] = segmentAt(times, t);
    if (n === 1) return { i: 0, s: 0, point: 0 };
    return { i, s, point: s >= 1 ? i + 1 : i };
  };
  /// The segments the stretch from the point at t to the next lies in (at the last
  /// point: those ending there); consecutive segments share their boundary point.
  const segmentsAt = (point) => {
    const inside = plan.segments.filter((g) => g.first <= point && point < g.last);
    return inside.length ? inside : plan.segments.filter((g) => g.first <= point && point <= g.last);
  };
  const stateAt = (t) => {
    const { point } = at(t);
    return { point, segments: segmentsAt(point), holding: holdingAt[point] };
  };
  const track = {
    duration: plan.duration,
    update(t) {
      const { i, s } = at(t);
      const j = Math.min(n - 1, i + 1);
      for (let k = 0; k < linkCount; ++k) placeAt(links[k], perLink[k][i], perLink[k][j], s);
      if (movable) placeAt(movable, object[i], object[j], s);
      onState?.(stateAt(t));
    },
  };
  const bounds = new THREE.Box3();
  for (const o of object) bounds.expandByPoint(new THREE.Vector3(o[0], o[1], o[2]));
  return { track, stateAt, switches: plan.switches, segments: plan.segments, bounds };
}
