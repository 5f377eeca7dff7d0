// CTest fixture of the viewer tests (viewer.fixtures): a real roadmap store grown
// from the bundled operator queries, with its grasp zones (`regrip zones build`),
// the object path `regrip plan object --json` finds for `change` on it, and the
// pages `regrip view` writes from them, in $REGRIP_VIEWER_FIXTURES; fixtures.json
// lists them for the tests.
import { spawnSync } from 'node:child_process';
import { mkdirSync, rmSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { env, regripOk, requireEnv } from './lib.mjs';

requireEnv();
const out = env.fixtures;
rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });

// 1. A real store, written by regrip itself; then varied vertex costs (as learning
//    leaves them), so the colour scale has a range to show.
const store = join(out, 'roadmap.db');
regripOk(['roadmap', 'build', '--seed', '1', '--store', store]);
// Store format 2 (docs/formats.md): learned costs in their own table, a missing row = 0.
const sql = spawnSync(
  'sqlite3',
  [store, "insert or replace into costs(kind, id, cost) select 'vertex', id, (id % 7) * 0.25 + id * 0.01 from vertices where id > 0"],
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
writeFileSync(join(out, 'fixtures.json'), JSON.stringify({ pages, animated: 'change_full', path_source: pathSource }, null, 2));
console.log(`viewer fixtures in ${out}: ${pages.length} pages, path from ${pathSource}`);
