// `regrip view` from the outside: bad input gives one line naming the file and the
// field and exit status 2; files are written whole; --png takes a real screenshot
// in headless Chromium (decoded here, pixel statistics checked).
import assert from 'node:assert/strict';
import { existsSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { test } from 'node:test';
import { changedFraction, decodePng, env, imageStats, regrip, requireEnv } from './lib.mjs';

requireEnv();
const fixtures = JSON.parse(readFileSync(join(env.fixtures, 'fixtures.json'), 'utf8'));
const full = fixtures.pages.find((p) => p.name === fixtures.animated);
const work = join(env.fixtures, 'cli');
rmSync(work, { recursive: true, force: true });
mkdirSync(work, { recursive: true });

function expectInputError(args, ...patterns) {
  const r = regrip(args);
  assert.equal(r.status, 2, `regrip ${args.join(' ')}: exit ${r.status}\n${r.stdout}${r.stderr}`);
  const lines = r.stderr.trim().split('\n');
  assert.equal(lines.length, 1, `one line of error, got:\n${r.stderr}`);
  for (const p of patterns) assert.match(lines[0], p);
}

test('a missing --path file is an error naming the file', () => {
  const missing = join(work, 'no_such_path.json');
  expectInputError(['view', '--path', missing, '-o', join(work, 'x.html')], new RegExp(missing.replace(/[.]/g, '\\.')));
  assert.equal(existsSync(join(work, 'x.html')), false);
});

test('a malformed --path names the file and the field', () => {
  const cases = [
    ['not_json.json', '{"path": [', /not valid JSON/],
    ['no_path.json', '{"status": "solved"}', /field 'path'.*missing/],
    ['empty.json', '{"status": "goal_not_connected", "path": []}', /field 'path'.*empty.*goal_not_connected/],
    ['bad_q.json', '{"path": [{"p": [0,0,0.2], "q": [1,0,0,0]}, {"p": [0,0,0.2], "q": [2,0,0,0]}]}', /field 'path\[1\]\.q'.*unit quaternion/],
    ['short_p.json', '{"path": [{"p": [0,0], "q": [1,0,0,0]}]}', /field 'path\[0\]\.p'.*3 numbers/],
    ['nan_p.json', '{"path": [{"p": [0,"x",0], "q": [1,0,0,0]}]}', /field 'path\[0\]\.p'.*not a finite number/],
  ];
  for (const [name, text, pattern] of cases) {
    const file = join(work, name);
    writeFileSync(file, text);
    expectInputError(['view', '--path', file, '-o', join(work, 'x.html')], new RegExp(name.replace('.', '\\.')), pattern);
  }
  assert.equal(existsSync(join(work, 'x.html')), false);
});

test('a missing or foreign --store is an error naming the file', () => {
  const missing = join(work, 'no_such_store.db');
  expectInputError(['view', '--store', missing, '-o', join(work, 'x.html')], /no_such_store\.db/, /not found/);
  const text = join(work, 'not_a_store.db');
  writeFileSync(text, 'this is not SQLite\n'.repeat(100));
  expectInputError(['view', '--store', text, '-o', join(work, 'x.html')], /not_a_store\.db/);
});

test('an unknown --problem, a bad --at and no output are errors', () => {
  expectInputError(['view', '--problem', 'no_such_problem', '-o', join(work, 'x.html')], /no_such_problem/);
  expectInputError(['view', '--png', join(work, 'x.png'), '--at', 'middle'], /--at/);
  expectInputError(['view'], /-o/);
});

test('the page is written whole, with the data embedded and nothing loaded from elsewhere', () => {
  const out = join(work, 'page.html');
  const r = regrip(['view', '--store', full.store, '--path', full.path, '-o', out]);
  assert.equal(r.status, 0, r.stderr);
  const html = readFileSync(out, 'utf8');
  assert.ok(html.trimEnd().endsWith('</html>'));
  assert.doesNotMatch(html, /REGRIP_VIEW_DATA/, 'the data placeholder is still there');
  assert.doesNotMatch(html, /<script[^>]+src=|<link[^>]+href=/i, 'the page refers to outside files');
  const data = JSON.parse(html.match(/<script id="regrip-data" type="application\/json">([\s\S]*?)<\/script>/)[1]);
  assert.equal(data.format, 'regrip-view/1');
  assert.equal(data.problem.name, 'change', 'the problem comes from the path file');
  assert.ok(data.path.waypoints.length > 1);
  assert.equal(data.path.times.length, data.path.waypoints.length);
  assert.deepEqual(readdirSync(work).filter((f) => f.startsWith('.')), [], 'a temporary file was left behind');
});

test('--png writes a screenshot of the requested size that is not blank, and --at moves the object', () => {
  const start = join(work, 'start.png');
  const goal = join(work, 'goal.png');
  for (const [file, at] of [[start, 'start'], [goal, 'goal']]) {
    const r = regrip(['view', '--store', full.store, '--path', full.path, '--png', file, '--at', at, '--width', '640', '--height', '480']);
    assert.equal(r.status, 0, `${r.stdout}\n${r.stderr}`);
  }
  const a = decodePng(start);
  const b = decodePng(goal);
  assert.equal(a.width, 640);
  assert.equal(a.height, 480);
  const stats = imageStats(a);
  assert.ok(stats.std > 10, `luminance std ${stats.std.toFixed(2)}: blank screenshot?`);
  assert.ok(stats.colours > 50, `only ${stats.colours} colours`);
  const changed = changedFraction(a, b);
  assert.ok(changed > 0.002, `start and goal screenshots differ in only ${(changed * 100).toFixed(3)}% of the pixels`);
  assert.deepEqual(readdirSync(work).filter((f) => f.startsWith('.')), [], 'a temporary file was left behind');
});

function pageData(file) {
  const html = readFileSync(file, 'utf8');
  return JSON.parse(html.match(/<script id="regrip-data" type="application\/json">([\s\S]*?)<\/script>/)[1]);
}

test('--joints: bad items are errors naming the item (exit 2, no file written)', () => {
  const out = join(work, 'j.html');
  expectInputError(['view', '--joints', 'middle=0,0,0,0,0,0,0', '-o', out], /--joints/, /middle.*neither an arm/);
  expectInputError(['view', '--joints', 'left=0,0,0', '-o', out], /--joints/, /arm left has 7 joints, 3 values/);
  expectInputError(['view', '--joints', 'left=0,0,0,0,0,0,x', '-o', out], /--joints/, /not a finite number/);
  expectInputError(['view', '--joints', 'left=0,0,0,5,0,0,0', '-o', out], /--joints/, /outside its limits/);
  expectInputError(['view', '--joints', 'left', '-o', out], /--joints/, /ARM=q1/);
  expectInputError(['view', '--no-robot', '--joints', 'left=0,0,0,0,0,0,0', '-o', out], /--joints/, /needs the robot/);
  expectInputError(['view', '--robot', '--no-robot', '-o', out], /--robot/);
  expectInputError(['view', '--zone', 'left/aligned_025', '-o', out], /--zone/, /--store/);
  expectInputError(['view', '--store', full.store, '--zone', 'left/no_such_grasp', '-o', out], /--zone/, /left\/no_such_grasp/);
  assert.equal(existsSync(out), false);
});

test('--joints moves that arm\'s links and no others; the default is the home configuration', () => {
  const home = join(work, 'home.html');
  const moved = join(work, 'moved.html');
  assert.equal(regrip(['view', '-o', home]).status, 0);
  const r = regrip(['view', '--joints', 'left=0.5,0.2,0,-1.2,0,-0.6,0', '--joints', 'r_shoulder_pan_joint=-1.0', '-o', moved]);
  assert.equal(r.status, 0, r.stderr);
  const a = pageData(home).robot;
  const b = pageData(moved).robot;
  assert.equal(a.body_count, b.body_count);
  const q = (robot, name) => robot.states[0].q[robot.joint_names.indexOf(name)];
  assert.equal(q(a, 'l_shoulder_pan_joint'), 1.5, 'home from groups.yaml');
  assert.equal(q(b, 'l_shoulder_pan_joint'), 0.5);
  assert.equal(q(b, 'l_elbow_flex_joint'), -1.2);
  assert.equal(q(b, 'r_shoulder_pan_joint'), -1.0);
  const pose = (robot, link) => robot.states[0].poses[robot.links.findIndex((l) => l.name === link)];
  assert.notDeepEqual(pose(a, 'l_forearm_link').p, pose(b, 'l_forearm_link').p, 'the left forearm did not move');
  for (const link of ['base_link', 'torso_lift_link', 'head_link']) {
    if (a.links.some((l) => l.name === link)) assert.deepEqual(pose(a, link), pose(b, link), `${link} moved`);
  }
});
