// The robot and the grasp zones on the page (issue 5, item 9): the robot's
// collision bodies are all drawn (counted against the URDF's <collision> elements),
// toggling the robot changes the image, choosing another grasp recolours the
// roadmap, and the grasps listed as feasible at a vertex are the store's zones > 0
// (read with sqlite3). The pages come from make_fixtures.mjs (a store with zones).
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { canvasPixels, changedFraction, env, launchBrowser, openPage, requireEnv } from './lib.mjs';

requireEnv();
const fixtures = JSON.parse(readFileSync(join(env.fixtures, 'fixtures.json'), 'utf8'));
const full = fixtures.pages.find((x) => x.name === fixtures.animated);
const noRobot = fixtures.pages.find((x) => x.name === 'change_no_robot');
let browser;
let opened;
const viewer = (fn, arg) => opened.page.evaluate(fn, arg);
const frames = () => viewer(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));

function sqlite(sql) {
  const r = spawnSync('sqlite3', ['-separator', '|', full.store, sql], { encoding: 'utf8' });
  assert.equal(r.status, 0, r.stderr);
  return r.stdout
    .trim()
    .split('\n')
    .filter((l) => l)
    .map((l) => l.split('|'));
}

function assertClean({ errors, requests }, what) {
  assert.deepEqual(errors, [], `${what}: console errors`);
  assert.deepEqual(requests, [], `${what}: the page asked the network for something`);
}

before(async () => {
  browser = await launchBrowser();
  opened = await openPage(browser, full.html, '#at=0');
});
after(async () => {
  if (opened) assertClean(opened, full.name);
  await opened?.context.close();
  await browser?.close();
});

test('every collision body of the URDF is in the data and drawn, on the links that have them', async () => {
  const robot = await viewer(() => window.regripViewer.data.robot);
  assert.ok(robot, 'the page has no robot section');
  // An independent count: the <collision> elements of the URDF file itself.
  const urdf = readFileSync(robot.urdf, 'utf8');
  const collisions = urdf.match(/<collision[\s>]/g) ?? [];
  assert.ok(collisions.length > 10, `only ${collisions.length} <collision> elements in ${robot.urdf}`);
  const linksWithCollision = new Set();
  // <link name="x"/> (no geometry) or <link name="x"> ... </link>.
  for (const m of urdf.matchAll(/<link\s+name="([^"]+)"[^>]*?(\/>|>([\s\S]*?)<\/link>)/g)) if (/<collision[\s>]/.test(m[3] ?? '')) linksWithCollision.add(m[1]);
  assert.equal(robot.body_count, collisions.length);
  assert.equal(robot.links.reduce((n, l) => n + l.bodies.length, 0), collisions.length);
  assert.deepEqual(new Set(robot.links.map((l) => l.name)), linksWithCollision);
  const drawn = await viewer(() => window.regripViewer.counts());
  assert.equal(drawn.robotBodies, collisions.length);
  assert.equal(drawn.robotLinks, linksWithCollision.size);
  for (const link of robot.links) for (const b of link.bodies) assert.ok(['box', 'sphere', 'cylinder', 'mesh'].includes(b.kind));
  const panel = await opened.page.locator('td[data-key="robot"]').textContent();
  assert.equal(panel, `${robot.name} (${collisions.length} bodies)`);
  // One state at the arms' home (groups.yaml), the tool frames in front of the card's side.
  assert.equal(robot.states.length, 1);
  for (const arm of robot.arms) {
    assert.deepEqual(arm.variables.map((v) => robot.states[0].q[v]), arm.home.map((x) => Number(x.toPrecision(6))));
  }
});

test('the robot is drawn: hiding it changes the image, showing it again restores it', async () => {
  const { page } = opened;
  const box = page.locator('input[data-layer="robot"]');
  assert.equal(await box.isChecked(), true);
  const before = await canvasPixels(page);
  await box.uncheck();
  await frames();
  const hidden = await canvasPixels(page);
  const changed = changedFraction(before, hidden);
  assert.ok(changed > 0.01, `hiding the robot changed only ${(changed * 100).toFixed(3)}% of the pixels`);
  await box.check();
  await frames();
  const back = changedFraction(before, await canvasPixels(page));
  assert.ok(back < 0.001, `showing the robot again left ${(back * 100).toFixed(3)}% of the pixels different`);
});

test('--no-robot leaves the robot out of the data and the page', async () => {
  const other = await openPage(browser, noRobot.html, '#at=0');
  try {
    const r = await other.page.evaluate(() => ({ robot: window.regripViewer.data.robot, counts: window.regripViewer.counts() }));
    assert.equal(r.robot, null);
    assert.equal(r.counts.robotBodies, 0);
    assert.equal(await other.page.locator('input[data-layer="robot"]').count(), 0);
    assertClean(other, noRobot.name);
  } finally {
    await other.context.close();
  }
});

test('the store\'s zones are embedded: one value per (arm, grasp, vertex), equal to the store\'s', async () => {
  const zones = await viewer(() => window.regripViewer.data.roadmap.zones);
  assert.ok(zones, 'the page has no zones');
  const rows = sqlite('select vertex, arm, grasp, length from zones');
  assert.equal(zones.records, rows.length);
  assert.equal(zones.feasible, rows.filter((r) => Number(r[3]) > 0).length);
  assert.ok(zones.feasible > 0, 'no feasible zone in the fixture store');
  for (const [v, a, g, len] of rows) {
    const arm = zones.arms.find((x) => x.arm === Number(a));
    const k = arm.grasps.indexOf(Number(g));
    assert.ok(k >= 0, `grasp ${g} of arm ${a} missing`);
    const z = arm.values[k][Number(v)];
    assert.ok(Math.abs(z - Number(len)) <= 1e-5 * Math.max(1e-3, Number(len)), `z(${v}, ${a}/${g}) = ${z}, store ${len}`);
  }
});

test('choosing another grasp in the panel recolours the roadmap vertices and the image', async () => {
  const { page } = opened;
  const zones = await viewer(() => window.regripViewer.data.roadmap.zones);
  // Two grasps of one arm whose zone columns differ in which vertices are feasible.
  let pick = null;
  for (const arm of zones.arms) {
    const sig = arm.values.map((col) => col.map((z) => (z > 0 ? 1 : 0)).join(''));
    for (let i = 0; i < sig.length && !pick; ++i)
      for (let j = i + 1; j < sig.length && !pick; ++j) if (sig[i] !== sig[j]) pick = { arm: arm.name, a: arm.grasp_ids[i], b: arm.grasp_ids[j] };
    if (pick) break;
  }
  assert.ok(pick, 'every grasp has the same feasible vertices: nothing to compare');
  const costColours = await viewer(() => window.regripViewer.vertexColors());
  const edgeCostColours = await viewer(() => window.regripViewer.edgeColors());
  await page.locator('#zone-arm').selectOption(pick.arm);
  await page.locator('#zone-grasp').selectOption(pick.a);
  await frames();
  let s = await viewer(() => window.regripViewer.zoneState());
  assert.deepEqual([s.colourBy, s.arm, s.grasp], ['zone', pick.arm, pick.a]);
  const coloursA = await viewer(() => window.regripViewer.vertexColors());
  assert.notDeepEqual(coloursA, costColours, 'zone colours equal the cost colours');
  // Coloured by zone, each edge end takes its vertex's colour.
  const edgesA = await viewer(() => window.regripViewer.edgeColors());
  const ids = await viewer(() => window.regripViewer.data.roadmap.edges);
  ids.forEach((v, k) =>
    assert.deepEqual(edgesA.slice(3 * k, 3 * k + 3), coloursA.slice(3 * v, 3 * v + 3), `edge end ${k} (vertex ${v})`),
  );
  assert.match(await page.locator('#legend-title').textContent(), new RegExp(`zone.*${pick.arm}.*${pick.a}`));
  const imageA = await canvasPixels(page);
  await page.locator('#zone-grasp').selectOption(pick.b);
  await frames();
  s = await viewer(() => window.regripViewer.zoneState());
  assert.equal(s.grasp, pick.b);
  const coloursB = await viewer(() => window.regripViewer.vertexColors());
  assert.notDeepEqual(coloursB, coloursA, 'another grasp left the vertex colours unchanged');
  // The colours follow the zone values: infeasible vertices share one colour, unlike feasible ones.
  const col = zones.arms.find((x) => x.name === pick.arm).values[zones.arms.find((x) => x.name === pick.arm).grasp_ids.indexOf(pick.b)];
  const rgb = (c, v) => c.slice(3 * v, 3 * v + 3).map((x) => x.toFixed(4)).join(',');
  const infeasible = new Set(col.map((z, v) => (z === 0 ? rgb(coloursB, v) : null)).filter((x) => x));
  assert.ok(infeasible.size <= 1, 'infeasible vertices drawn in different colours');
  for (let v = 0; v < col.length; ++v) if (col[v] > 0) assert.ok(!infeasible.has(rgb(coloursB, v)), `feasible vertex ${v} drawn as infeasible`);
  const changed = changedFraction(imageA, await canvasPixels(page), 4);
  assert.ok(changed > 0.0002, `another grasp changed only ${(changed * 100).toFixed(4)}% of the pixels`);
  // Back to the cost colours, edges too.
  await page.locator('#colour-by').selectOption('cost');
  assert.deepEqual(await viewer(() => window.regripViewer.vertexColors()), costColours);
  assert.deepEqual(await viewer(() => window.regripViewer.edgeColors()), edgeCostColours);
});

function storeFeasible(vertex, armNames, graspIds) {
  return sqlite(`select arm, grasp, length from zones where vertex = ${vertex} and length > 0 order by arm, grasp`).map(([a, g, len]) => ({
    arm: armNames[Number(a)],
    grasp: graspIds[Number(g)],
    value: Number(len),
  }));
}

async function listedFeasible(page) {
  return page.locator('#feasible li').evaluateAll((lis) => lis.map((li) => ({ arm: li.dataset.arm, grasp: li.dataset.grasp, value: Number(li.dataset.value) })));
}

function assertSameGrasps(listed, stored, what) {
  const key = (x) => `${x.arm}/${x.grasp}`;
  assert.deepEqual(listed.map(key).sort(), stored.map(key).sort(), `${what}: listed feasible grasps differ from the store's`);
  const byKey = new Map(stored.map((x) => [key(x), x.value]));
  for (const x of listed) {
    const want = byKey.get(key(x));
    assert.ok(Math.abs(x.value - want) <= 1e-5 * Math.max(1e-3, want), `${what}: ${key(x)} listed ${x.value}, store ${want}`);
  }
}

test('the grasps listed as feasible at a vertex are those with zone > 0 in the store, with their values', async () => {
  const { page } = opened;
  const names = await viewer(() => ({
    arms: window.regripViewer.data.robot.arms.map((a) => a.name),
    grasps: window.regripViewer.data.roadmap.zones.grasps.map((g) => g.id),
  }));
  // The vertex with the most feasible grasps, one with fewest (maybe none), and vertex 0.
  const counts = sqlite('select vertex, sum(length > 0) as n from zones group by vertex order by n desc, vertex');
  const vertices = [...new Set([Number(counts[0][0]), Number(counts[counts.length - 1][0]), 0])];
  assert.ok(Number(counts[0][1]) > 0);
  for (const v of vertices) {
    await page.locator('#vertex').fill(String(v));
    await page.locator('#vertex').dispatchEvent('change');
    await frames();
    assert.equal((await viewer(() => window.regripViewer.zoneState())).vertex, v);
    const stored = storeFeasible(v, names.arms, names.grasps);
    assertSameGrasps(await listedFeasible(page), stored, `vertex ${v}`);
    for (const arm of names.arms) {
      const n = stored.filter((x) => x.arm === arm).length;
      assert.match(await page.locator(`#feasible .arm[data-arm="${arm}"] .head`).textContent(), new RegExp(`^${arm}: ${n} of \\d+ grasps feasible`));
    }
    // Listed in descending zone value, per arm.
    const listed = await listedFeasible(page);
    for (let i = 1; i < listed.length; ++i) if (listed[i].arm === listed[i - 1].arm) assert.ok(listed[i].value <= listed[i - 1].value);
  }
});

test('a click on a vertex point chooses it; a listed grasp colours the roadmap and shows the gripper there', async () => {
  const { page } = opened;
  // A vertex with feasible grasps whose point is farthest on screen from any other.
  const feasible = sqlite('select distinct vertex from zones where length > 0').map((r) => Number(r[0]));
  const screen = await viewer(() => window.regripViewer.data.roadmap.positions.map((_, i, a) => i).filter((i) => i % 3 === 0).map((i) => window.regripViewer.screenOf(i / 3)));
  const isolation = (v) => Math.min(...screen.map((q, u) => (u === v ? Infinity : Math.hypot(q.x - screen[v].x, q.y - screen[v].y))));
  const target = feasible.filter((v) => screen[v].x > 270 && screen[v].x < 530 && screen[v].y > 10 && screen[v].y < 530).sort((a, b) => isolation(b) - isolation(a))[0];
  assert.ok(target !== undefined, 'no feasible vertex in the middle of the view');
  assert.ok(isolation(target) > 12, `vertex ${target} is within ${isolation(target).toFixed(1)} px of another: cannot click it alone`);
  await viewer(() => window.regripViewer.selectVertex(null));
  await page.mouse.click(screen[target].x, screen[target].y);
  await frames();
  const chosen = (await viewer(() => window.regripViewer.zoneState())).vertex;
  assert.equal(chosen, target, 'the click did not choose the vertex under it');
  const first = page.locator('#feasible li').first();
  assert.ok((await page.locator('#feasible li').count()) > 0, `no feasible grasp listed at vertex ${chosen}`);
  const before = await canvasPixels(page);
  const want = { arm: await first.getAttribute('data-arm'), grasp: await first.getAttribute('data-grasp') };
  await first.click();
  await frames();
  const s = await viewer(() => window.regripViewer.zoneState());
  assert.deepEqual({ colourBy: s.colourBy, arm: s.arm, grasp: s.grasp, vertex: s.vertex }, { colourBy: 'zone', ...want, vertex: chosen });
  assert.ok(changedFraction(before, await canvasPixels(page)) > 0.0005, 'choosing a grasp at the vertex changed nothing on the canvas');
});
