// Browser tests of the page `regrip view` writes (issue 4, item 5), in Debian's
// headless Chromium through playwright-core. The pages come from the CTest fixture
// viewer.fixtures (make_fixtures.mjs); fixtures.json says what is in them.
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { after, before, test } from 'node:test';
import { canvasPixels, changedFraction, env, imageStats, launchBrowser, openPage, requireEnv } from './lib.mjs';

requireEnv();
const fixtures = JSON.parse(readFileSync(join(env.fixtures, 'fixtures.json'), 'utf8'));
let browser;

before(async () => {
  browser = await launchBrowser();
});
after(async () => {
  await browser?.close();
});

async function withPage(file, hash, fn) {
  const opened = await openPage(browser, file, hash);
  try {
    return await fn(opened);
  } finally {
    await opened.context.close();
  }
}

function assertClean({ errors, requests }, what) {
  assert.deepEqual(errors, [], `${what}: console errors`);
  assert.deepEqual(requests, [], `${what}: the page asked the network for something`);
}

test('every page loads from file:// with no console errors, no network request, and draws a non-blank canvas', async () => {
  for (const p of fixtures.pages) {
    await withPage(p.html, '#at=0', async (opened) => {
      const ready = await opened.page.evaluate(() => window.regripViewer?.ready === true);
      assert.equal(ready, true, `${p.name}: the viewer did not start`);
      const stats = imageStats(await canvasPixels(opened.page));
      // A blank canvas is one colour (std 0); the scene gives a std well above 10.
      assert.ok(stats.std > 10, `${p.name}: luminance std ${stats.std.toFixed(2)} <= 10 (blank canvas?)`);
      assert.ok(stats.colours > 50, `${p.name}: only ${stats.colours} colours`);
      assertClean(opened, p.name);
    });
  }
});

// The page with a roadmap and a path, opened once for the tests below (in order).
const full = fixtures.pages.find((x) => x.name === fixtures.animated);
let opened;
const viewer = (fn, arg) => opened.page.evaluate(fn, arg);

test('open the page with a roadmap and a path', async () => {
  opened = await openPage(browser, full.html, '#at=0');
  assertClean(opened, full.name);
});

test('the embedded vertex count equals the store\'s, and the page draws every vertex', async () => {
  const count = (sql) => {
    const r = spawnSync('sqlite3', [full.store, sql], { encoding: 'utf8' });
    assert.equal(r.status, 0, r.stderr);
    return Number(r.stdout.trim());
  };
  const vertices = count('select count(*) from vertices');
  const edges = count('select count(*) from edges');
  assert.ok(vertices > 0, 'the fixture store is empty');
  const info = await viewer(() => ({
    count: window.regripViewer.data.roadmap.vertex_count,
    edgeCount: window.regripViewer.data.roadmap.edge_count,
    drawn: window.regripViewer.counts(),
    panel: document.querySelector('td[data-key="vertices"]').textContent,
  }));
  assert.equal(info.count, vertices);
  assert.equal(info.drawn.roadmapPoints, vertices);
  assert.equal(info.panel, String(vertices));
  assert.equal(info.edgeCount, edges);
  assert.equal(info.drawn.roadmapEdges, edges);
});

test('the panel names the problem and the path length; the legend shows the cost scale', async () => {
  const { page } = opened;
  const text = (key) => page.locator(`td[data-key="${key}"]`).textContent();
  assert.equal(await text('problem'), full.problem);
  const length = await viewer(() => window.regripViewer.data.path.length);
  assert.ok(length > 0);
  assert.equal(await text('path length'), `${length.toFixed(3)} (metric)`);
  assert.equal(await page.locator('#legend').isVisible(), true);
  const ticks = await page.locator('#legend-ticks span').allTextContents();
  const [lo, hi] = await viewer(() => [window.regripViewer.data.roadmap.cost_min, window.regripViewer.data.roadmap.cost_max]);
  assert.ok(hi > lo, 'the fixture store should have varied costs');
  assert.equal(Number(ticks[0]), Number(lo.toPrecision(3)));
  assert.equal(Number(ticks[ticks.length - 1]), Number(hi.toPrecision(3)));
});

test('edges are coloured by their own learned cost, on the scale of the vertices', async () => {
  // The fixture store: edge e costs (e % 3) * 0.5, vertex 0 costs 0 (make_fixtures.mjs).
  const rm = await viewer(() => window.regripViewer.data.roadmap);
  assert.equal(rm.edge_costs.length, rm.edge_count);
  rm.edge_costs.forEach((c, e) => assert.equal(c, (e % 3) * 0.5, `edge ${e}`));
  assert.ok(rm.cost_max >= 1.0 && rm.cost_min === 0, 'the scale covers the edge costs');
  const ec = await viewer(() => window.regripViewer.edgeColors());
  const vc = await viewer(() => window.regripViewer.vertexColors());
  assert.equal(ec.length, 6 * rm.edge_count);
  const end = (e, k) => ec.slice(6 * e + 3 * k, 6 * e + 3 * k + 3).map((x) => x.toFixed(5)).join(',');
  const byCost = new Map();
  for (let e = 0; e < rm.edge_count; ++e) {
    assert.equal(end(e, 0), end(e, 1), `edge ${e}: both ends one colour`);
    const c = rm.edge_costs[e];
    if (!byCost.has(c)) byCost.set(c, end(e, 0));
    assert.equal(end(e, 0), byCost.get(c), `edges of cost ${c} drawn alike`);
  }
  assert.equal(new Set(byCost.values()).size, 3, 'three edge costs, three colours');
  // Cost 0 is the bottom of the one scale: edge 0 has vertex 0's colour.
  assert.equal(end(0, 0), vc.slice(0, 3).map((x) => x.toFixed(5)).join(','));
});

test('moving the time slider moves the object and changes the image', async () => {
  const { page } = opened;
  const before = await canvasPixels(page);
  const poseBefore = await viewer(() => window.regripViewer.movablePose());
  const slider = page.locator('#time');
  assert.equal(Number(await slider.inputValue()), 0);
  const box = await slider.boundingBox();
  // A real click on the slider's track, 60% along.
  await page.mouse.click(box.x + 0.6 * box.width, box.y + box.height / 2);
  await viewer(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const t = Number(await slider.inputValue());
  const duration = await viewer(() => window.regripViewer.timeline.duration);
  assert.ok(duration > 0, 'the path has no duration');
  assert.ok(t > 0.3 * duration && t < 0.9 * duration, `slider at ${t} of ${duration} after a click at 60%`);
  assert.match(await page.locator('#clock').textContent(), new RegExp(`^${t.toFixed(2)} / `));
  const poseAfter = await viewer(() => window.regripViewer.movablePose());
  assert.notDeepEqual(poseAfter.p, poseBefore.p, 'the object did not move');
  const changed = changedFraction(before, await canvasPixels(page));
  assert.ok(changed > 0.002, `only ${(changed * 100).toFixed(3)}% of the pixels changed`);
});

test('Play advances the clock; #at=start and #at=goal put the object at the start and the goal', async () => {
  const { page } = opened;
  const t0 = await viewer(() => window.regripViewer.timeline.t);
  await page.locator('#play').click();
  await page.waitForFunction((t) => window.regripViewer.timeline.t > t + 0.05, t0, { timeout: 20000 });
  await page.locator('#play').click();
  assert.equal(await viewer(() => window.regripViewer.timeline.playing), false);
  const near = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < 1e-6;
  for (const which of ['goal', 'start']) {
    await viewer((w) => {
      window.location.hash = `at=${w}`;
    }, which);
    await page.waitForFunction((w) => window.regripViewer.movablePose() && window.location.hash === `#at=${w}`, which);
    await viewer(() => new Promise((r) => setTimeout(r, 50)));
    const s = await viewer(() => ({ pose: window.regripViewer.movablePose(), t: window.regripViewer.timeline.t, d: window.regripViewer.timeline.duration }));
    const want = await viewer((w) => window.regripViewer.data.path.waypoints[w === 'goal' ? window.regripViewer.data.path.waypoints.length - 1 : 0].p, which);
    assert.equal(s.t, which === 'goal' ? s.d : 0);
    assert.ok(near(s.pose.p, want), `${which}: object at ${s.pose.p}, want ${want}`);
  }
  assertClean(opened, full.name);
  await opened.context.close();
});

test('a page of another data format version shows an error instead of a scene', async () => {
  const p = fixtures.pages[0];
  const html = readFileSync(p.html, 'utf8').replace('"format":"regrip-view/1"', '"format":"regrip-view/99"');
  assert.ok(html.includes('regrip-view/99'), 'could not rewrite the format field');
  const file = join(env.fixtures, 'wrong_version.html');
  writeFileSync(file, html);
  await withPage(file, '', async ({ page, errors, requests }) => {
    assert.equal(await page.locator('#error').isVisible(), true);
    assert.match(await page.locator('#error').textContent(), /regrip-view\/99.*regrip-view\/1/);
    assert.equal(errors.length, 1, 'the page reports the error once on the console');
    assert.deepEqual(requests, []);
  });
});
