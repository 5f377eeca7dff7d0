// A plan found by `regrip solve` (make_fixtures.mjs, section 6: `flip`, with a hand-off)
// on the page: the plan passes the independent validator, the timeline's marks are its
// grasp switches (recomputed here from the file's `holding`), and the links drawn at a
// few plan points are forward kinematics of its joints (a `regrip view --joints` page).
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { env, launchBrowser, openPage, pageData, poseDistance, regrip, regripOk, requireEnv } from './lib.mjs';

requireEnv();
const fixtures = JSON.parse(readFileSync(join(env.fixtures, 'fixtures.json'), 'utf8'));
const page = fixtures.pages.find((x) => x.name === fixtures.solved);
const plan = JSON.parse(readFileSync(page.plan, 'utf8'));
const work = join(env.fixtures, 'solved');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });
let browser;
let opened;
const viewer = (fn, arg) => opened.page.evaluate(fn, arg);

before(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, page.html, '#at=0');
});
after(async () => {
  if (opened) assert.deepEqual(opened.errors, [], 'console errors');
  await opened?.context.close();
  await browser?.close();
});

test('the solved plan passes regrip plan validate', () => {
  const r = regrip(['plan', 'validate', page.plan]);
  assert.equal(r.status, 0, r.stdout + r.stderr);
});

test('the timeline marks the solved plan\'s grasp switches', async () => {
  const expected = [];
  plan.points.forEach((p, i) => {
    const before = new Set(i > 0 ? plan.points[i - 1].holding.map((h) => h.arm) : []);
    for (const h of p.holding) if (!before.has(h.arm)) expected.push(p.time_from_start);
  });
  assert.ok(expected.length >= 2, 'flip needs a hand-off');
  assert.equal(expected.length, plan.summary.grasp_switches);
  const marks = await viewer(() => window.regripViewer.timeline.markers.map((m) => m.t));
  assert.equal(marks.length, expected.length);
  expected.forEach((t, k) => assert.ok(Math.abs(marks[k] - t) < 1e-6, `switch ${k} at ${marks[k]}, expected ${t}`));
});

test('the links drawn at plan points are forward kinematics of their joints', async () => {
  const n = plan.points.length;
  for (const i of [0, Math.floor(n / 3), Math.floor((2 * n) / 3), n - 1]) {
    const p = plan.points[i];
    const html = join(work, `joints_${i}.html`);
    regripOk(['view', '--problem', plan.problem, ...plan.joint_names.map((name, j) => `--joints=${name}=${p.positions[j]}`), '-o', html]);
    const robot = pageData(html).robot;
    const want = robot.links.map((l, k) => ({ name: l.name, ...robot.states[0].poses[k] }));
    const got = await viewer((t) => {
      window.regripViewer.setTime(t);
      return window.regripViewer.linkPoses();
    }, p.time_from_start);
    assert.deepEqual(
      got.map((l) => l.name),
      want.map((l) => l.name),
    );
    for (let k = 0; k < got.length; ++k) {
      const { dp, dq } = poseDistance(got[k], want[k]);
      assert.ok(dp < 1e-5 && dq < 1e-5, `point ${i}, link ${got[k].name}: position off by ${dp}, quaternion by ${dq}`);
    }
  }
});
