// Entry point of the page `regrip view` writes. Reads the embedded data, builds one
// three.js scene from layers, and wires the panel, legend and timeline.
//
// Layers (each a module): scene_layer (objects, ghosts), roadmap_layer, path_layer,
// robot_layer (the robot's collision bodies, posed from C++ forward kinematics) and
// zones_layer (grasp zones as roadmap colours, the feasible grasps of a vertex) and
// plan_layer (a whole two-arm plan: a track for every link and the object, a
// timeline mark per grasp switch and a band per labelled segment).
//
// URL hash: #at=<seconds>|start|goal pauses the timeline at that time (--png --at
// uses it; read at load and on every hash change); without it a path or plan plays.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { readData } from './data.js';
import { cssGradient } from './colormap.js';
import { buildScene, buildMovable } from './scene_layer.js';
import { buildRoadmap } from './roadmap_layer.js';
import { buildPath } from './path_layer.js';
import { buildRobot } from './robot_layer.js';
import { buildPlan, holdersText, SEGMENT_COLORS } from './plan_layer.js';
import { buildZones, INFEASIBLE_COLOR, UNKNOWN_COLOR } from './zones_layer.js';
import { Timeline } from './timeline.js';
import { applyPose } from './poses.js';

function parseHash(hash) {
  const out = {};
  for (const part of hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const [k, v = ''] = part.split('=');
    out[decodeURIComponent(k)] = decodeURIComponent(v);
  }
  return out;
}

function fmt(x, digits = 3) {
  return Number.isFinite(x) ? x.toFixed(digits) : '–';
}

function fillPanel(doc, data, rows) {
  doc.title = `regrip view: ${data.title ?? data.scene?.name ?? ''}`;
  doc.querySelector('#panel h1').textContent = data.title ?? 'regrip view';
  const table = doc.getElementById('info');
  for (const [key, value] of rows) {
    const tr = doc.createElement('tr');
    const a = doc.createElement('td');
    const b = doc.createElement('td');
    a.textContent = key;
    b.textContent = value;
    b.dataset.key = key;
    tr.append(a, b);
    table.appendChild(tr);
  }
}

function addToggle(doc, label, object3d, onChange) {
  if (!object3d) return;
  const l = doc.createElement('label');
  const box = doc.createElement('input');
  box.type = 'checkbox';
  box.checked = true;
  box.dataset.layer = label;
  box.addEventListener('change', () => {
    object3d.visible = box.checked;
    onChange();
  });
  l.append(box, ` ${label}`);
  doc.getElementById('toggles').appendChild(l);
}

/// The colour legend: a title, the ramp from lo to hi; with `zone` also the colours
/// of an infeasible vertex (z = 0) and of one without a stored zone.
function setLegend(doc, title, lo, hi, note, zone) {
  doc.getElementById('legend').classList.remove('hidden');
  doc.getElementById('legend-bar').style.background = cssGradient();
  const ticks = doc.getElementById('legend-ticks');
  ticks.replaceChildren();
  const values = hi > lo ? [lo, (lo + hi) / 2, hi] : [lo];
  for (const v of values) {
    const s = doc.createElement('span');
    s.textContent = Math.abs(v) >= 100 ? v.toFixed(0) : v.toPrecision(3);
    ticks.appendChild(s);
  }
  const equal = !(hi > lo) ? (zone ? ' (all zero)' : ' (all equal)') : '';
  doc.getElementById('legend-title').textContent = `${title}${note && !equal ? ` (${note})` : equal}`;
  const extra = doc.getElementById('legend-extra');
  extra.classList.toggle('hidden', !zone);
  const hex = (c) => `#${c.toString(16).padStart(6, '0')}`;
  doc.getElementById('swatch-infeasible').style.background = hex(INFEASIBLE_COLOR);
  doc.getElementById('swatch-unknown').style.background = hex(UNKNOWN_COLOR);
}

function start(doc, win) {
  const t0 = win.performance.now();
  const data = readData(doc);
  const container = doc.getElementById('view');
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(win.devicePixelRatio || 1);
  renderer.setSize(win.innerWidth, win.innerHeight);
  renderer.setClearColor(0xeef1f5, 1);
  container.appendChild(renderer.domElement);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
  const sun = new THREE.DirectionalLight(0xffffff, 1.8);
  sun.position.set(0.4, -1.0, 1.2);
  scene.add(sun);

  const built = buildScene(data);
  scene.add(built.group);
  const bounds = built.bounds.clone();

  let movable = null;
  if (built.movableGeometry) {
    movable = buildMovable(built.movableGeometry, data.movable.name);
    movable.visible = false;
    scene.add(movable);
  }

  const roadmap = buildRoadmap(data.roadmap);
  if (roadmap) scene.add(roadmap.group);

  const path = movable ? buildPath(data.path, movable) : null;
  if (path) {
    scene.add(path.group);
    bounds.union(path.bounds);
  }

  // The camera frames the scene and the path (or the plan's object); with data.view.frame = "roadmap"
  // (`regrip view --frame roadmap`) also the roadmap, with "all" also the robot.
  const robot = buildRobot(data);
  if (robot) scene.add(robot.group);
  // A plan moves the robot's links and the object (plan_layer.js); the panel's
  // segment and holding rows follow the clock.
  if (data.plan && !robot) throw new Error('plan: the data has no robot to move');
  const showPlanState = (state) => {
    const set = (key, text) => {
      const td = doc.querySelector(`td[data-key="${key}"]`);
      if (td) td.textContent = text;
    };
    set('segment', state.segments.length ? state.segments.map((g) => `${g.label} (${g.arm})`).join(' + ') : '–');
    set('holding', holdersText(state.holding));
  };
  const plan = buildPlan(data, robot?.links ?? [], movable, showPlanState);
  if (plan) bounds.union(plan.bounds);
  const frame = data.view?.frame ?? 'scene';
  if ((frame === 'roadmap' || frame === 'all') && roadmap?.bounds) bounds.union(roadmap.bounds);
  if (frame === 'all' && robot) bounds.union(robot.bounds);

  // Camera: z up, looking at the scene from the front (-y), a little right and above.
  const camera = new THREE.PerspectiveCamera(40, win.innerWidth / win.innerHeight, 0.001, 50);
  camera.up.set(0, 0, 1);
  const centre = bounds.isEmpty() ? new THREE.Vector3() : bounds.getCenter(new THREE.Vector3());
  const radius = bounds.isEmpty() ? 0.2 : Math.max(0.05, bounds.getSize(new THREE.Vector3()).length() / 2);
  const viewDir = new THREE.Vector3(0.35, -1.0, 0.45).normalize();
  let distance = (1.15 * radius) / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2));
  if (frame !== 'scene' && !bounds.isEmpty()) {
    // Fit the box's corners as seen along viewDir (tighter than its bounding sphere).
    const right = new THREE.Vector3().crossVectors(viewDir, camera.up).normalize();
    const up = new THREE.Vector3().crossVectors(right, viewDir).normalize();
    const tanV = Math.tan(THREE.MathUtils.degToRad(camera.fov / 2));
    const tanH = tanV * (win.innerWidth / win.innerHeight);
    distance = 0;
    for (let k = 0; k < 8; ++k) {
      const c = new THREE.Vector3(k & 1 ? bounds.max.x : bounds.min.x, k & 2 ? bounds.max.y : bounds.min.y, k & 4 ? bounds.max.z : bounds.min.z).sub(centre);
      const depth = c.dot(viewDir);
      distance = Math.max(distance, depth + Math.abs(c.dot(right)) / tanH, depth + Math.abs(c.dot(up)) / tanV);
    }
    distance *= 1.05;
  }
  camera.position.copy(centre).addScaledVector(viewDir, distance);
  camera.lookAt(centre);

  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(centre);
  controls.enableDamping = false;
  controls.update();

  let dirty = true;
  const render = () => {
    renderer.render(scene, camera);
    dirty = false;
  };
  // A ghost where the solid object stands would tint it: hide that ghost meanwhile.
  const hideCoincidentGhosts = () => {
    for (const ghost of built.ghosts.children) {
      const same = movable?.visible && ghost.position.distanceTo(movable.position) < 1e-6 && Math.abs(ghost.quaternion.dot(movable.quaternion)) > 1 - 1e-9;
      ghost.visible = !same;
    }
  };
  const invalidate = () => {
    hideCoincidentGhosts();
    dirty = true;
  };
  controls.addEventListener('change', invalidate);

  const timeline = new Timeline(
    {
      root: doc.getElementById('timeline'),
      play: doc.getElementById('play'),
      slider: doc.getElementById('time'),
      speed: doc.getElementById('speed'),
      clock: doc.getElementById('clock'),
      markers: doc.getElementById('markers'),
      bands: doc.getElementById('bands'),
    },
    invalidate,
  );

  if (robot?.track && !plan) timeline.addTrack(robot.track);
  if (plan) {
    if (movable) movable.visible = true;
    timeline.addTrack(plan.track);
    // After the track, so the marks and bands are placed on the plan's duration.
    for (const g of plan.segments) timeline.addBand(g.t0, g.t1, g.label, SEGMENT_COLORS[g.label] ?? '#cccccc', `${g.label} (${g.arm}): ${g.t0.toFixed(2)}–${g.t1.toFixed(2)} s`);
    for (const w of plan.switches) timeline.addMarker(w.t, `grasp switch at ${w.t.toFixed(2)} s: ${w.arm} takes ${w.grasp}`);
  } else if (path) {
    movable.visible = true;
    timeline.addTrack(path.track);
  } else if (movable && data.problem) {
    movable.visible = true;
  }
  // #at=<seconds>|start|goal: pause there. Without a path the object stands at the
  // start or the goal. Read at load and whenever the hash changes.
  const goTo = (at) => {
    if (!path && !plan && movable && data.problem) applyPose(movable, at === 'goal' ? data.problem.goal : data.problem.start);
    timeline.pause();
    timeline.setTime(at === 'goal' ? timeline.duration : at === 'start' ? 0 : Number(at));
    invalidate();
  };
  const initialAt = parseHash(win.location.hash).at;
  if (initialAt !== undefined) goTo(initialAt);
  else if (path || plan) timeline.play();
  else goTo('start');
  win.addEventListener('hashchange', () => {
    const at = parseHash(win.location.hash).at;
    if (at !== undefined) goTo(at);
  });

  const rows = [['scene', data.scene?.name ?? '–']];
  rows.push(['problem', data.problem ? data.problem.name : 'none']);
  if (data.plan) {
    const p = data.plan;
    const sm = p.summary ?? {};
    const secs = (x) => `${fmt(x, 2)} s`;
    rows.push(['plan', `${p.point_count} points, ${secs(p.duration)}`]);
    rows.push(['plan status', sm.status ?? '–']);
    rows.push(['stage times', `puzzle ${secs(sm.puzzle_plan_s)} · grasps ${secs(sm.grasp_selection_s)} · extraction ${secs(sm.plan_extraction_s)}`]);
    rows.push(['grasp switches', String(sm.grasp_switches)]);
    rows.push(['object paths tried', String(sm.object_paths_tried)]);
    rows.push(['dead ends', String(sm.dead_ends)]);
    rows.push(['grasps tested', String(sm.grasps_tested)]);
    rows.push(['segment', '–']);
    rows.push(['holding', '–']);
  } else if (data.path) {
    rows.push(['path length', `${fmt(data.path.length)} (metric)`]);
    rows.push(['waypoints', String(data.path.waypoints.length)]);
    if (data.path.status) rows.push(['path status', data.path.status]);
  } else {
    rows.push(['path', 'none']);
  }
  if (data.roadmap) {
    rows.push(['vertices', String(data.roadmap.vertex_count)]);
    rows.push(['edges', String(data.roadmap.edges.length / 2)]);
    const z = data.roadmap.zones;
    rows.push(['zones', z ? `${z.feasible} of ${z.records} feasible` : 'none']);
  } else {
    rows.push(['roadmap', 'none']);
  }
  rows.push(['robot', robot ? `${data.robot.name} (${robot.bodyCount} bodies)` : 'none']);
  fillPanel(doc, data, rows);
  if (plan) showPlanState(plan.stateAt(timeline.t)); // the rows exist now
  addToggle(doc, 'ghosts', data.problem ? built.ghosts : null, invalidate);
  addToggle(doc, 'roadmap', roadmap?.group, invalidate);
  addToggle(doc, 'path', path?.group, invalidate);
  addToggle(doc, 'robot', robot?.group, invalidate);
  const zones = buildZones({
    doc,
    data,
    roadmap,
    robot,
    movableGeometry: built.movableGeometry,
    camera,
    canvas: renderer.domElement,
    invalidate,
    setLegend: (...args) => setLegend(doc, ...args),
  });
  if (zones) {
    scene.add(zones.group);
    if (Number.isInteger(data.view?.vertex)) zones.selectVertex(data.view.vertex);
  }

  const resize = () => {
    camera.aspect = win.innerWidth / win.innerHeight;
    camera.updateProjectionMatrix();
    renderer.setSize(win.innerWidth, win.innerHeight);
    path?.lineMaterial.resolution.set(win.innerWidth, win.innerHeight);
    invalidate();
  };
  win.addEventListener('resize', resize);
  resize();
  const tBuilt = win.performance.now();
  render(); // draw once now, so a screenshot taken at load shows the scene
  const tDrawn = win.performance.now();

  let last = null;
  const loop = (now) => {
    if (last !== null) timeline.tick(Math.min(0.1, (now - last) / 1000));
    last = now;
    if (dirty) render();
    win.requestAnimationFrame(loop);
  };
  win.requestAnimationFrame(loop);

  // For tests and scripts (test/viewer/): read-only views and the clock.
  win.regripViewer = {
    data,
    timeline,
    setTime: (t) => {
      timeline.pause();
      timeline.setTime(t);
      render();
    },
    render,
    /// The solid movable object's pose {p, q: [w, x, y, z]}, or null when hidden.
    movablePose: () =>
      movable?.visible
        ? { p: movable.position.toArray(), q: [movable.quaternion.w, movable.quaternion.x, movable.quaternion.y, movable.quaternion.z] }
        : null,
    /// Every drawn robot link's pose as placed {name, p, q: [w, x, y, z]} (data.robot.links order).
    linkPoses: () =>
      (robot?.links ?? []).map((g) => ({ name: g.name, p: g.position.toArray(), q: [g.quaternion.w, g.quaternion.x, g.quaternion.y, g.quaternion.z] })),
    /// The plan at the clock: {point, segments, holding}, or null without a plan.
    planState: () => (plan ? plan.stateAt(timeline.t) : null),
    counts: () => ({
      objects: data.objects.length,
      roadmapPoints: roadmap ? roadmap.group.children[0].geometry.attributes.position.count : 0,
      roadmapEdges: roadmap ? roadmap.group.children[1].geometry.attributes.position.count / 2 : 0,
      pathWaypoints: data.path ? data.path.waypoints.length : 0,
      planPoints: data.plan ? data.plan.times.length : 0,
      robotLinks: robot ? robot.linkCount : 0,
      robotBodies: robot ? robot.bodyCount : 0,
    }),
    /// Zones: {colourBy: 'cost' | 'zone', arm, grasp, vertex} and the controls.
    zoneState: () => zones?.state() ?? null,
    selectZone: (arm, grasp) => zones?.selectZone(arm, grasp),
    colourBy: (mode) => zones?.colourBy(mode),
    selectVertex: (v) => zones?.selectVertex(v),
    /// Where vertex v is drawn, in client (CSS pixel) coordinates.
    screenOf: (v) => {
      const p = data.roadmap.positions;
      const w = new THREE.Vector3(p[3 * v], p[3 * v + 1], p[3 * v + 2]).project(camera);
      const r = renderer.domElement.getBoundingClientRect();
      return { x: r.left + ((w.x + 1) / 2) * r.width, y: r.top + ((1 - w.y) / 2) * r.height };
    },
    /// The roadmap's vertex colours (linear RGB, flat), as drawn.
    vertexColors: () => (roadmap ? Array.from(roadmap.colors) : []),
    /// The roadmap's edge colours (linear RGB, flat, both ends of each edge), as drawn.
    edgeColors: () => (roadmap ? Array.from(roadmap.edgeColors) : []),
    /// Milliseconds spent building the scene and drawing the first frame (for profiling).
    startup: { build: tBuilt - t0, firstFrame: tDrawn - tBuilt },
    ready: true,
  };
}

try {
  start(document, window);
} catch (e) {
  const box = document.getElementById('error');
  box.textContent = `regrip view: ${e.message}`;
  box.style.display = 'block';
  console.error('regrip view:', e);
}
