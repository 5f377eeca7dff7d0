// CTest fixture of the viewer tests (viewer.fixtures): a real roadmap store grown
// from the bundled operator queries, with its grasp zones (`regrip zones build`),
// the object path `regrip plan object --json` finds for `change` on it, a small
// hand-made two-arm plan (no planner: section 5 below), and the pages `regrip view`
// writes from them, in $REGRIP_VIEWER_FIXTURES; fixtures.json lists them for the tests.
import { spawnSync } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { env, pageData, poseInv, poseMul, regripOk, requireEnv } from './lib.mjs';

requireEnv();
const out = env.fixtures;
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });

// 1. A real store, written by regrip itself; then varied vertex and edge costs (as
//    learning leaves them), so the colour scale has a range to show. Edge e costs
//    (e % 3) * 0.5 (edge 0 costs 0, like vertex 0: both at the bottom of the ramp).
const store = join(out, 'roadmap.db');
regripOk(['roadmap', 'build', '--seed', '1', '--store', store]);
// Store format 3 (docs/formats.md): learned costs in their own table, a missing row = 0.
const sql = spawnSync(
  'sqlite3',
  [store, "insert or replace into costs(kind, id, cost) select 'vertex', id, (id % 7) * 0.25 + id * 0.01 from vertices where id > 0; " +
      "insert or replace into costs(kind, id, cost) select 'edge', id, (id % 3) * 0.5 from edges where id % 3 > 0"],
  { encoding: 'utf8' },
);
if (sql.status !== 0) throw new Error(`sqlite3: ${sql.stderr}`);

// 2. The path: planned, so what the page animates is a real, collision-free plan.
const pathFile = join(out, 'change_path.json');
const planned = regripOk(['plan', 'object', '--store', store, '--problem', 'change', '--json']);
const plan = JSON.parse(planned.stdout);
if (plan.status !== 'solved' || !Array.isArray(plan.path) || plan.path.length < 2)
  throw new Error(`plan object did not solve change: ${planned.stdout}`);
writeFileSync(pathFile, planned.stdout);
const pathSource = 'plan object';

// 3. Grasp zones of every vertex (the robot and grasps of the bundled puzzle).
regripOk(['zones', 'build', '--store', store], { timeout: 170000 });

// 4. Pages (the puzzle has a robot.yaml: every page shows the robot by default).
const pages = [];
const full = join(out, 'change_full.html');
regripOk(['view', '--store', store, '--path', pathFile, '-o', full]);
pages.push({ name: 'change_full', html: full, problem: 'change', store, path: pathFile });
for (const problem of ['change', 'flip', 'dhook', 'change_obstacle']) {
  const html = join(out, `${problem}.html`);
  regripOk(['view', '--problem', problem, '-o', html]);
  pages.push({ name: problem, html, problem });
}
const noRobot = join(out, 'change_no_robot.html');
regripOk(['view', '--store', store, '--path', pathFile, '--no-robot', '-o', noRobot]);
pages.push({ name: 'change_no_robot', html: noRobot, problem: 'change', store, path: pathFile });

// 5. A two-arm plan for `change`, made by hand (regrip-plan/2, docs/formats.md): the
//    left arm moves from home and takes the ring, carries it, the right arm comes,
//    both hold (the hand-off), the left lets go and retreats, the right carries it on.
//    The object pose while an arm holds is that arm's tool pose · grasp⁻¹, the tool
//    pose from `regrip view --joints` pages (FK in C++), the grasp pose from the
//    store's grasp set; the right arm keeps the object where the left left it (its
//    grasp id is a label: the plan is well formed, not valid for `plan validate`).
//    What it was made with (robot, placement, grasps, problem) is copied from
//    `regrip plan identity`, as a program writing plans for regrip would.
const home = pageData(join(out, 'change.html'));
const robot = home.robot;
const armOf = (name) => robot.arms.find((a) => a.name === name);
const fingerOf = (arm) => robot.joint_names.indexOf(`${arm[0]}_gripper_l_finger_joint`);
const toolPose = (q) => {
  const page = join(out, 'plan_tool.html');
  regripOk(['view', '--problem', 'change', ...robot.joint_names.map((n, k) => `--joints=${n}=${q[k]}`), '-o', page]);
  const d = pageData(page);
  rmSync(page);
  return Object.fromEntries(d.robot.arms.map((a) => [a.name, a.tool_pose]));
};
const q0 = robot.states[0].q.slice();
const withArm = (q, arm, values, finger) => {
  const r = q.slice();
  armOf(arm).variables.forEach((v, k) => (r[v] = values[k]));
  if (finger !== undefined) r[fingerOf(arm)] = finger;
  return r;
};
const zones = pageData(full).roadmap.zones;
const graspIds = (arm) => zones.arms.find((a) => a.name === arm).grasp_ids;
const gL = graspIds('left')[0];
const gR = graspIds('right')[graspIds('right').length - 1];
const graspPose = (id) => zones.grasps.find((g) => g.id === id).pose;
const identity = JSON.parse(regripOk(['plan', 'identity', '--problem', 'change']).stdout);
const planGrasp = (arm, id) => identity.grasps.find((g) => g.arm === arm && g.id === id);
const qL1 = withArm(q0, 'left', [0.6, 0.1, 0, -1.2, 0, -0.8, 0], 0.04);
const qL2 = withArm(qL1, 'left', [0.3, 0.3, 0.2, -1.0, 0.3, -0.6, 0.4], 0.0);
const qR1 = withArm(qL2, 'right', [-0.5, 0.2, 0, -1.1, 0, -0.7, 0], 0.04);
const qR1c = withArm(qR1, 'right', [-0.5, 0.2, 0, -1.1, 0, -0.7, 0], 0.0);
const qL3 = withArm(qR1c, 'left', [1.0, -0.2, 0, -0.8, 0, -0.5, 0], 0.03);
const qR2 = withArm(qL3, 'right', [-0.9, 0.0, -0.2, -0.9, -0.3, -0.5, -0.4]);
const O1 = poseMul(toolPose(qL1).left, poseInv(graspPose(gL)));
const O2 = poseMul(toolPose(qL2).left, poseInv(graspPose(gL)));
const O3 = poseMul(poseMul(toolPose(qR2).right, poseInv(toolPose(qR1c).right)), O2); // carried rigidly by the right
const L = [{ arm: 'left', grasp: gL }];
const R = [{ arm: 'right', grasp: gR }];
const point = (positions, t, object, holding) => ({ positions, time_from_start: t, object, holding });
const planPoints = [
  point(q0.map((x, k) => (k === fingerOf('left') ? 0.04 : x)), 0, O1, []),
  point(qL1, 1.0, O1, []),
  point(withArm(qL1, 'left', [0.6, 0.1, 0, -1.2, 0, -0.8, 0], 0.0), 1.3, O1, L), // 2: the left closes: switch
  point(qL2, 2.3, O2, L),
  point(qR1, 3.3, O2, L),
  point(qR1c, 3.6, O2, [...L, ...R]), // 5: both hold: switch (right)
  point(withArm(qR1c, 'left', [0.3, 0.3, 0.2, -1.0, 0.3, -0.6, 0.4], 0.03), 3.9, O2, R), // the left lets go
  point(qL3, 4.9, O2, R),
  point(qR2, 5.9, O3, R),
];
const planFile = join(out, 'change_plan.json');
const planJson = {
  format: 'regrip-plan/2',
  problem: identity.problem,
  puzzle: identity.puzzle,
  robot: identity.robot,
  grasps: [planGrasp('left', gL), planGrasp('right', gR)],
  grasp_set_hash: identity.grasp_set_hash,
  joint_names: robot.joint_names,
  points: planPoints,
  segments: [
    { label: 'transit', arm: 'left', first: 0, last: 1 },
    { label: 'grasp', arm: 'left', first: 1, last: 2 },
    { label: 'transfer', arm: 'left', first: 2, last: 3 },
    { label: 'approach', arm: 'right', first: 3, last: 4 },
    { label: 'handoff', arm: 'right', first: 4, last: 6 },
    { label: 'retreat', arm: 'left', first: 6, last: 7 },
    { label: 'transfer', arm: 'right', first: 7, last: 8 },
  ],
  summary: {
    status: 'solved',
    puzzle_plan_s: 0.0123,
    grasp_selection_s: 0.0456,
    plan_extraction_s: 0.789,
    grasp_switches: 2,
    object_paths_tried: 3,
    dead_ends: 4,
    grasps_tested: 17,
  },
};
writeFileSync(planFile, JSON.stringify(planJson, null, 1));
const planPage = join(out, 'change_plan.html');
regripOk(['view', '--plan', planFile, '-o', planPage]);
pages.push({ name: 'change_plan', html: planPage, problem: 'change', plan: planFile });

// 6. A plan `regrip solve` finds for `flip` on the store (hand-offs included), and its page.
const solvedFile = join(out, 'flip_plan.json');
regripOk(['solve', '--store', store, '--problem', 'flip', '-o', solvedFile], { timeout: 170000 });
const solvedPage = join(out, 'flip_plan.html');
regripOk(['view', '--plan', solvedFile, '-o', solvedPage]);
pages.push({ name: 'flip_plan', html: solvedPage, problem: 'flip', plan: solvedFile });

writeFileSync(
  join(out, 'fixtures.json'),
  JSON.stringify({ pages, animated: 'change_full', plan: 'change_plan', solved: 'flip_plan', path_source: pathSource }, null, 2),
);
console.log(`viewer fixtures in ${out}: ${pages.length} pages, path from ${pathSource}`);
