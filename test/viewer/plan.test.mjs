// A whole two-arm plan on the page (issue 9, item 7): the page of
// `regrip view --plan` (the hand-made plan of make_fixtures.mjs) poses every robot
// link as forward kinematics of the plan's joints says — the expected poses come from
// `regrip view --joints` pages (the robot page: FK in C++ through robotJson, not the
// plan data) —, carries the ring with the plan's object pose, marks the timeline at
// the grasp switches (recomputed here from the plan file's `holding`), and shows the
// segment and who holds the object with which grasp.
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { canvasPixels, changedFraction, decodePng, env, launchBrowser, openPage, pageData, poseDistance, regrip, regripOk, requireEnv } from './lib.mjs';

requireEnv();
const fixtures = JSON.parse(readFileSync(join(env.fixtures, 'fixtures.json'), 'utf8'));
const page = fixtures.pages.find((x) => x.name === fixtures.plan);
const plan = JSON.parse(readFileSync(page.plan, 'utf8'));
const work = join(env.fixtures, 'plan');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
let browser;
let opened;
const viewer = (fn, arg) => opened.page.evaluate(fn, arg);
const frames = () => viewer(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

before(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, page.html, '#at=0');
});
after(async () => {
  if (opened) {
    assert.deepEqual(opened.errors, [], 'console errors');
    assert.deepEqual(opened.requests, [], 'the page asked the network for something');
  }
  await opened?.context.close();
  await browser?.close();
});

/// Link poses of the robot page at joint vector q (`regrip view --joints`, every joint by name).
function robotPagePoses(q, k) {
  const html = join(work, `joints_${k}.html`);
  regripOk(['view', '--problem', plan.problem, ...plan.joint_names.map((n, j) => `--joints=${n}=${q[j]}`), '-o', html]);
  const robot = pageData(html).robot;
  return robot.links.map((l, i) => ({ name: l.name, ...robot.states[0].poses[i] }));
}

test('the links drawn at a point are forward kinematics of its joints (within 1e-5)', async () => {
  assert.equal(await viewer(() => window.regripViewer.counts().planPoints), plan.points.length);
  const moved = new Set();
  let start = null;
  for (const i of [0, 3, 5, 8]) {
    const expected = robotPagePoses(plan.points[i].positions, i);
    const drawn = await viewer((t) => {
      window.regripViewer.setTime(t);
      return window.regripViewer.linkPoses();
    }, plan.points[i].time_from_start);
    assert.deepEqual(
      drawn.map((l) => l.name),
      expected.map((l) => l.name),
    );
    for (let k = 0; k < drawn.length; ++k) {
      const { dp, dq } = poseDistance(drawn[k], expected[k]);
      assert.ok(dp < 1e-5 && dq < 1e-5, `point ${i}, link ${drawn[k].name}: position off by ${dp}, quaternion by ${dq}`);
      if (start) {
        const d = poseDistance(drawn[k], start[k]);
        if (Math.max(d.dp, d.dq) > 1e-3) moved.add(drawn[k].name);
      }
    }
    start ??= drawn;
  }
  // Not a robot standing still: both arms' links and both grippers moved.
  for (const link of ['l_forearm_link', 'r_forearm_link', 'l_gripper_l_finger_link', 'r_gripper_l_finger_link'])
    assert.ok(moved.has(link), `${link} did not move (moved: ${[...moved].join(', ')})`);
  assert.ok(!moved.has('base_link'), 'the base moved');
});

test('the ring follows the plan object pose', async () => {
  for (const i of [0, 3, 6, 8]) {
    const pose = await viewer((t) => {
      window.regripViewer.setTime(t);
      return window.regripViewer.movablePose();
    }, plan.points[i].time_from_start);
    assert.ok(pose, 'the ring is hidden');
    const { dp, dq } = poseDistance(pose, plan.points[i].object);
    assert.ok(dp < 1e-5 && dq < 1e-5, `point ${i}: ring off by ${dp} m, ${dq} in q`);
  }
});

test('the timeline spans the plan and is marked at each grasp switch; the segments are drawn along it', async () => {
  // Switches from the file: a point where the set of holding arms gains one.
  const expected = [];
  plan.points.forEach((p, i) => {
    const before = new Set(i > 0 ? plan.points[i - 1].holding.map((h) => h.arm) : []);
    for (const h of p.holding) if (!before.has(h.arm)) expected.push({ t: p.time_from_start, arm: h.arm, grasp: h.grasp });
  });
  assert.equal(expected.length, 2);
  assert.equal(expected.length, plan.summary.grasp_switches);
  const duration = plan.points[plan.points.length - 1].time_from_start;
  const ui = await viewer(() => {
    const tl = window.regripViewer.timeline;
    return {
      duration: tl.duration,
      max: Number(document.getElementById('time').max),
      markers: tl.markers.map((m) => ({ t: m.t, label: m.label })),
      ticks: [...document.querySelectorAll('#markers .marker')].map((el) => parseFloat(el.style.left)),
      bands: [...document.querySelectorAll('#bands .band')].map((el) => ({ text: el.textContent, left: parseFloat(el.style.left), width: parseFloat(el.style.width) })),
    };
  });
  assert.equal(ui.duration, duration);
  assert.equal(ui.max, duration);
  assert.equal(ui.markers.length, expected.length);
  assert.equal(ui.ticks.length, expected.length);
  expected.forEach((e, k) => {
    assert.ok(Math.abs(ui.markers[k].t - e.t) < 1e-6, `switch ${k} at ${ui.markers[k].t}, expected ${e.t}`);
    assert.ok(Math.abs(ui.ticks[k] - (100 * e.t) / duration) < 1e-3, `tick ${k} at ${ui.ticks[k]} %`); // CSS keeps ~6 digits
    assert.match(ui.markers[k].label, new RegExp(`${e.arm} takes ${e.grasp}`));
  });
  assert.deepEqual(
    ui.bands.map((b) => b.text),
    plan.segments.map((s) => s.label),
  );
  plan.segments.forEach((s, k) => {
    const t0 = plan.points[s.first].time_from_start;
    const t1 = plan.points[s.last].time_from_start;
    assert.ok(Math.abs(ui.bands[k].left - (100 * t0) / duration) < 1e-3, `band ${k} at ${ui.bands[k].left} %`);
    assert.ok(Math.abs(ui.bands[k].width - (100 * (t1 - t0)) / duration) < 1e-3, `band ${k} ${ui.bands[k].width} % wide`);
  });
});

test('the panel shows the segment, the holder and its grasp, and the plan summary', async () => {
  const panel = async (t) => {
    await viewer((x) => window.regripViewer.setTime(x), t);
    return viewer(() => Object.fromEntries([...document.querySelectorAll('#info td[data-key]')].map((td) => [td.dataset.key, td.textContent])));
  };
  const gL = plan.points[2].holding[0].grasp;
  const gR = plan.points[8].holding[0].grasp;
  // Inside the left arm's transfer (points 2..3), inside the hand-off (both hold, 5..6),
  // inside the right arm's transfer (7..8), before anyone holds.
  const mid = (i) => (plan.points[i].time_from_start + plan.points[i + 1].time_from_start) / 2;
  let p = await panel(mid(2));
  assert.equal(p.segment, 'transfer (left)');
  assert.equal(p.holding, `left (${gL})`);
  p = await panel(plan.points[5].time_from_start + 0.01);
  assert.equal(p.segment, 'handoff (right)');
  assert.equal(p.holding, `left (${gL}), right (${gR})`);
  p = await panel(mid(7));
  assert.equal(p.segment, 'transfer (right)');
  assert.equal(p.holding, `right (${gR})`);
  p = await panel(mid(0));
  assert.equal(p.segment, 'transit (left)');
  assert.equal(p.holding, 'nobody');
  const s = plan.summary;
  assert.equal(p['plan status'], s.status);
  assert.equal(p['grasp switches'], String(s.grasp_switches));
  assert.equal(p['object paths tried'], String(s.object_paths_tried));
  assert.equal(p['dead ends'], String(s.dead_ends));
  assert.equal(p['grasps tested'], String(s.grasps_tested));
  assert.equal(p['stage times'], `puzzle ${s.puzzle_plan_s.toFixed(2)} s · grasps ${s.grasp_selection_s.toFixed(2)} s · extraction ${s.plan_extraction_s.toFixed(2)} s`);
  assert.equal(p.problem, plan.problem);
});

test('playing moves the arms and the ring in the picture', async () => {
  await viewer(() => window.regripViewer.setTime(0));
  await frames();
  const a = await canvasPixels(opened.page);
  await viewer((t) => window.regripViewer.setTime(t), plan.points[3].time_from_start);
  await frames();
  const b = await canvasPixels(opened.page);
  assert.ok(changedFraction(a, b) > 0.005, `only ${changedFraction(a, b)} of the pixels changed`);
  await viewer(() => {
    window.regripViewer.setTime(0);
    document.getElementById('play').click();
  });
  await opened.page.waitForFunction(() => window.regripViewer.timeline.t > 0.2, null, { timeout: 10000 });
});

function expectInputError(args, ...patterns) {
  const r = regrip(args);
  assert.equal(r.status, 2, `regrip ${args.join(' ')}: exit ${r.status}\n${r.stdout}${r.stderr}`);
  const lines = r.stderr.trim().split('\n');
  assert.equal(lines.length, 1, `one line of error, got:\n${r.stderr}`);
  for (const p of patterns) assert.match(lines[0], p);
}

test('a bad --plan is one line naming the file and the field, exit 2, and no page', () => {
  const out = join(work, 'bad.html');
  const text = readFileSync(page.plan, 'utf8');
  const write = (name, json) => {
    const f = join(work, name);
    writeFileSync(f, typeof json === 'string' ? json : JSON.stringify(json));
    return f;
  };
  expectInputError(['view', '--plan', join(work, 'missing.json'), '-o', out], /missing\.json/);
  expectInputError(['view', '--plan', write('truncated.json', text.slice(0, text.length / 2)), '-o', out], /truncated\.json/);
  const decreasing = structuredClone(plan);
  decreasing.points[3].time_from_start = 0.5;
  expectInputError(['view', '--plan', write('decreasing.json', decreasing), '-o', out], /decreasing\.json/, /points\[3\]\.time_from_start/);
  const foreign = structuredClone(plan);
  foreign.puzzle.geometry_hash = '0123456789abcdef';
  expectInputError(['view', '--plan', write('foreign.json', foreign), '-o', out], /foreign\.json/, /field 'puzzle'/);
  const unknown = structuredClone(plan);
  unknown.problem = 'no_such_problem';
  expectInputError(['view', '--plan', write('unknown.json', unknown), '-o', out], /unknown\.json/, /field 'problem'/, /no_such_problem/);
  const robot = structuredClone(plan);
  robot.robot.name = 'another_robot';
  expectInputError(['view', '--plan', write('robot.json', robot), '-o', out], /robot\.json/, /field 'robot\.name'/);
  const placed = structuredClone(plan);
  placed.robot.base_pose.p[1] += 0.2;
  placed.robot.robot_file = 'robot_far.yaml';
  expectInputError(['view', '--plan', write('placed.json', placed), '-o', out], /placed\.json/, /field 'robot\.base_pose'/, /pass --robot robot_far\.yaml/);
  const grasp = structuredClone(plan);
  grasp.grasps[0].X_OT.p[0] += 0.001;
  expectInputError(['view', '--plan', write('grasp.json', grasp), '-o', out], /grasp\.json/, /field 'grasps\[0\]\.X_OT'/, /--grasps/);
  const old = structuredClone(plan);
  old.format = 'regrip-plan/1';
  expectInputError(['view', '--plan', write('old.json', old), '-o', out], /old\.json/, /field 'format'/, /regrip solve/);
  expectInputError(['view', '--plan', page.plan, '--no-robot', '-o', out], /change_plan\.json/, /robot/);
  expectInputError(['view', '--plan', page.plan, '--problem', 'flip', '-o', out], /field 'problem'/, /flip/);
  expectInputError(['view', '--plan', page.plan, '--path', page.plan, '-o', out], /--plan/);
  expectInputError(['view', '--plan', page.plan, '--joints', 'left=0,0,0,0,0,0,0', '-o', out], /--joints/, /--plan/);
  assert.equal(existsSync(out), false);
});

test('--png --at is a plan time: pictures at two times differ', () => {
  const a = join(work, 'at0.png');
  const b = join(work, 'at3.png');
  regripOk(['view', '--plan', page.plan, '--png', a, '--at', '0', '--width', '400', '--height', '300']);
  regripOk(['view', '--plan', page.plan, '--png', b, '--at', String(plan.points[3].time_from_start), '--width', '400', '--height', '300']);
  const pa = decodePng(a);
  const pb = decodePng(b);
  assert.equal(pa.width, 400);
  assert.ok(changedFraction(pa, pb) > 0.005, `only ${changedFraction(pa, pb)} of the pixels changed`);
});
