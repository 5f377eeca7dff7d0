// Grasp zones on the roadmap (paper section III-B): the store's z(x, g) per arm,
// grasp and vertex (data.roadmap.zones). The panel (top right) chooses what the
// roadmap is coloured by (vertex cost, or the zone of one arm and grasp) and a
// vertex (a click on a vertex point, or its number), and lists the grasps of each
// arm that are feasible there (z > 0) with their zone values. For the chosen vertex
// the object is shown there (a translucent copy) and, when colouring by a zone and
// the data has the robot, the arm's gripper at the grasp's tool frame (object pose
// x grasp pose): dark green when the grasp is feasible there, red when not.
import * as THREE from 'three';
import { linearColor } from './roadmap_layer.js';
import { applyPose } from './poses.js';

export const INFEASIBLE_COLOR = 0xc0392b; // z = 0
export const UNKNOWN_COLOR = 0xd5d9df; // no zone stored for the vertex

function option(doc, value, text) {
  const o = doc.createElement('option');
  o.value = value;
  o.textContent = text;
  return o;
}

export function formatZone(z) {
  return z === null || z === undefined ? '–' : z === 0 ? '0' : z.toPrecision(3);
}

/// Wires the zones card. Returns null without a roadmap; otherwise
/// {group, state(), selectZone(arm, grasp), colourBy(mode), selectVertex(v)}.
export function buildZones({ doc, data, roadmap, robot, movableGeometry, camera, canvas, invalidate, setLegend }) {
  const rm = data.roadmap;
  if (!rm || !roadmap) return null;
  const zones = rm.zones ?? null;
  const n = rm.vertex_count;
  const card = doc.getElementById('zones');
  card.classList.remove('hidden');
  const colourSel = doc.getElementById('colour-by');
  const armSel = doc.getElementById('zone-arm');
  const graspSel = doc.getElementById('zone-grasp');
  const vertexInput = doc.getElementById('vertex');
  const list = doc.getElementById('feasible');
  vertexInput.max = String(n - 1);

  const group = new THREE.Group();
  group.name = 'chosen vertex';
  const markerGeometry = new THREE.BufferGeometry();
  markerGeometry.setAttribute('position', new THREE.Float32BufferAttribute([0, 0, 0], 3));
  const marker = new THREE.Points(markerGeometry, new THREE.PointsMaterial({ size: 11, sizeAttenuation: false, color: 0x111111, depthTest: false }));
  marker.renderOrder = 5;
  group.add(marker);
  const objectAt = new THREE.Group(); // at the vertex's object pose
  group.add(objectAt);
  if (movableGeometry) {
    const ghost = new THREE.Mesh(movableGeometry, new THREE.MeshStandardMaterial({ color: 0xf2c14e, transparent: true, opacity: 0.5, depthWrite: false }));
    ghost.name = 'object at the chosen vertex';
    ghost.renderOrder = 3;
    objectAt.add(ghost);
  }
  const toolAt = new THREE.Group(); // the tool frame: object pose x grasp pose
  objectAt.add(toolAt);
  const grippers = new Map(); // arm name -> Group
  group.visible = false;

  const st = { colourBy: 'cost', arm: null, grasp: null, vertex: null };
  const armEntry = () => zones?.arms.find((a) => a.name === st.arm) ?? null;
  const graspColumn = () => {
    const a = armEntry();
    const k = a ? a.grasp_ids.indexOf(st.grasp) : -1;
    return k >= 0 ? { arm: a, k, values: a.values[k], index: a.grasps[k] } : null;
  };

  const zoneColorOf = (values) => {
    const max = zones.max > 0 ? zones.max : 1;
    const unknown = new THREE.Color(UNKNOWN_COLOR);
    const infeasible = new THREE.Color(INFEASIBLE_COLOR);
    return (v) => {
      const z = values[v];
      if (z === null || z === undefined) return unknown;
      if (!(z > 0)) return infeasible;
      return linearColor(z / max);
    };
  };

  const fillGrasps = () => {
    graspSel.replaceChildren();
    const a = armEntry();
    for (const id of a?.grasp_ids ?? []) graspSel.appendChild(option(doc, id, id));
    if (a && !a.grasp_ids.includes(st.grasp)) st.grasp = a.grasp_ids[0] ?? null;
    graspSel.value = st.grasp ?? '';
  };

  const showGripper = () => {
    toolAt.clear();
    const col = graspColumn();
    if (st.colourBy !== 'zone' || !col || !robot || st.vertex === null || !zones.grasps) return;
    if (!grippers.has(st.arm)) grippers.set(st.arm, robot.gripperAt(st.arm));
    const g = grippers.get(st.arm);
    if (!g) return;
    applyPose(toolAt, zones.grasps[col.index].pose);
    const z = col.values[st.vertex];
    robot.gripperMaterial.color.set(z > 0 ? 0x1e7b45 : INFEASIBLE_COLOR);
    toolAt.add(g);
  };

  const applyColours = () => {
    const col = graspColumn();
    roadmap.points.material.size = st.colourBy === 'zone' && col ? 6 : 4; // zone colours need bigger points
    if (st.colourBy === 'zone' && col) {
      roadmap.recolor(zoneColorOf(col.values));
      const max = zones.max;
      setLegend(`zone z(x, g): ${st.arm} arm, ${st.grasp} [metric]`, 0, max, max > 0 ? null : 'all zero', true);
    } else {
      roadmap.recolor();
      setLegend('learned cost (vertices, edges)', roadmap.range[0], roadmap.range[1], null, false);
    }
    showGripper();
    invalidate();
  };

  const renderList = () => {
    list.replaceChildren();
    const info = doc.getElementById('vertex-info');
    if (st.vertex === null) {
      info.textContent = '';
      if (!zones) list.textContent = 'the store holds no grasp zones';
      return;
    }
    info.textContent = `cost ${formatZone(rm.costs[st.vertex])}`;
    if (!zones) {
      list.textContent = 'the store holds no grasp zones';
      return;
    }
    for (const a of zones.arms) {
      const rows = [];
      let known = 0;
      a.values.forEach((col, k) => {
        const z = col[st.vertex];
        if (z !== null && z !== undefined) ++known;
        if (z > 0) rows.push([a.grasp_ids[k], z]);
      });
      rows.sort((x, y) => y[1] - x[1] || (x[0] < y[0] ? -1 : 1));
      const box = doc.createElement('div');
      box.className = 'arm';
      box.dataset.arm = a.name;
      const head = doc.createElement('div');
      head.className = 'head';
      head.textContent = known === 0 ? `${a.name}: no zones stored for this vertex` : `${a.name}: ${rows.length} of ${a.grasp_ids.length} grasps feasible`;
      box.appendChild(head);
      const ol = doc.createElement('ol');
      for (const [id, z] of rows) {
        const li = doc.createElement('li');
        li.dataset.arm = a.name;
        li.dataset.grasp = id;
        li.dataset.value = String(z);
        li.textContent = `${id} `;
        const span = doc.createElement('span');
        span.textContent = formatZone(z);
        li.appendChild(span);
        li.title = 'colour the roadmap by this grasp';
        li.addEventListener('click', () => api.selectZone(a.name, id));
        if (a.name === st.arm && id === st.grasp && st.colourBy === 'zone') li.classList.add('current');
        ol.appendChild(li);
      }
      box.appendChild(ol);
      list.appendChild(box);
    }
  };

  const api = {
    group,
    state: () => ({ ...st }),
    colourBy(mode) {
      st.colourBy = mode === 'zone' && zones ? 'zone' : 'cost';
      colourSel.value = st.colourBy;
      applyColours();
      renderList();
    },
    selectZone(arm, grasp) {
      if (!zones) return;
      st.arm = arm;
      armSel.value = arm;
      fillGrasps();
      if (grasp !== undefined && armEntry()?.grasp_ids.includes(grasp)) st.grasp = grasp;
      graspSel.value = st.grasp ?? '';
      api.colourBy('zone');
    },
    selectVertex(v) {
      const x = Number(v);
      if (v === null || v === '' || !Number.isInteger(x) || x < 0 || x >= n) {
        st.vertex = null;
        group.visible = false;
        vertexInput.value = '';
      } else {
        st.vertex = x;
        vertexInput.value = String(x);
        const p = rm.positions.slice(3 * x, 3 * x + 3);
        marker.geometry.attributes.position.array.set(p);
        marker.geometry.attributes.position.needsUpdate = true;
        const q = rm.orientations ? rm.orientations.slice(4 * x, 4 * x + 4) : [1, 0, 0, 0];
        applyPose(objectAt, { p, q });
        group.visible = true;
      }
      showGripper();
      renderList();
      invalidate();
    },
  };

  // Controls.
  if (zones) {
    for (const a of zones.arms) armSel.appendChild(option(doc, a.name, a.name));
    st.arm = zones.arms[0]?.name ?? null;
    fillGrasps();
  } else {
    for (const el of doc.querySelectorAll('#zones .zone-only')) el.classList.add('hidden');
  }
  colourSel.addEventListener('change', () => api.colourBy(colourSel.value));
  armSel.addEventListener('change', () => api.selectZone(armSel.value));
  graspSel.addEventListener('change', () => api.selectZone(st.arm, graspSel.value));
  vertexInput.addEventListener('change', () => api.selectVertex(vertexInput.value === '' ? null : vertexInput.value));

  // A click (not a drag) on the canvas picks the nearest vertex point within 10 px.
  let down = null;
  canvas.addEventListener('pointerdown', (e) => {
    down = [e.clientX, e.clientY];
  });
  canvas.addEventListener('pointerup', (e) => {
    if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4 || !roadmap.group.visible) return;
    const rect = canvas.getBoundingClientRect();
    const v3 = new THREE.Vector3();
    let best = null;
    let bestD = 10;
    for (let v = 0; v < n; ++v) {
      v3.set(rm.positions[3 * v], rm.positions[3 * v + 1], rm.positions[3 * v + 2]).project(camera);
      if (v3.z < -1 || v3.z > 1) continue;
      const x = rect.left + ((v3.x + 1) / 2) * rect.width;
      const y = rect.top + ((1 - v3.y) / 2) * rect.height;
      const d = Math.hypot(x - e.clientX, y - e.clientY);
      if (d < bestD) {
        bestD = d;
        best = v;
      }
    }
    if (best !== null) api.selectVertex(best);
  });

  const selected = zones?.selected;
  if (selected) api.selectZone(selected.arm, selected.grasp);
  else api.colourBy('cost');
  renderList();
  return api;
}
