// Helpers of the viewer tests: run the regrip binary, start Debian's Chromium through
// playwright-core (no browser download), open a page with every network request
// refused and recorded, read the canvas back, decode PNG files.
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { inflateSync } from 'node:zlib';

// playwright-core is installed in viewer/node_modules (viewer/package-lock.json).
const sourceDir = resolve(new URL('../..', import.meta.url).pathname);
const require = createRequire(join(sourceDir, 'viewer', 'package.json'));
const { chromium } = require('playwright-core');

export const env = {
  regrip: process.env.REGRIP_BINARY,
  fixtures: process.env.REGRIP_VIEWER_FIXTURES,
  chromium: process.env.REGRIP_CHROMIUM || '/usr/bin/chromium',
  sourceDir,
};

export function requireEnv() {
  for (const k of ['regrip', 'fixtures']) {
    if (!env[k]) throw new Error(`set REGRIP_BINARY and REGRIP_VIEWER_FIXTURES (CTest does: cmake/viewer.cmake)`);
  }
}

/// Runs regrip with args; returns {status, stdout, stderr}.
export function regrip(args, options = {}) {
  const r = spawnSync(env.regrip, args, { encoding: 'utf8', timeout: options.timeout ?? 120000 });
  if (r.error) throw r.error;
  return { status: r.status, stdout: r.stdout, stderr: r.stderr };
}

/// Runs regrip and throws with its output unless it exits 0.
export function regripOk(args, options) {
  const r = regrip(args, options);
  if (r.status !== 0) throw new Error(`regrip ${args.join(' ')} exited ${r.status}:\n${r.stdout}\n${r.stderr}`);
  return r;
}

// The flags this machine needs (no network, no first-run work, software GL); playwright
// adds --no-sandbox itself (chromiumSandbox: false) and a fresh temporary profile.
export const CHROMIUM_ARGS = [
  '--disable-gpu',
  '--enable-unsafe-swiftshader',
  '--disable-quic',
  '--no-first-run',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--disable-extensions',
];

export async function launchBrowser() {
  return chromium.launch({ executablePath: env.chromium, headless: true, chromiumSandbox: false, args: CHROMIUM_ARGS });
}

/// Opens `file` (with an optional #hash) in a fresh context. Every request that is
/// not for the page's own file:// URL is aborted and recorded in `requests`; console
/// errors and uncaught exceptions go to `errors`.
export async function openPage(browser, file, hash = '', viewport = { width: 800, height: 600 }) {
  const context = await browser.newContext({ viewport, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const pageUrl = pathToFileURL(file).href;
  const errors = [];
  const requests = [];
  page.on('console', (msg) => {
    if (msg.type() === 'error') errors.push(`console.error: ${msg.text()}`);
  });
  page.on('pageerror', (e) => errors.push(`uncaught: ${e.message}`));
  page.on('request', (req) => {
    if (req.url().split('#')[0] !== pageUrl) requests.push(req.url());
  });
  await context.route('**/*', (route) => {
    if (route.request().url().split('#')[0] === pageUrl) return route.continue();
    requests.push(route.request().url());
    return route.abort();
  });
  await page.goto(pageUrl + hash, { waitUntil: 'load' });
  await page.waitForFunction(() => window.regripViewer?.ready || getComputedStyle(document.getElementById('error')).display !== 'none', null, {
    timeout: 30000,
  });
  // Two animation frames: whatever the page draws on its own is on the canvas.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return { context, page, errors, requests };
}

/// The WebGL canvas read back at its own size: {width, height, rgba (Uint8Array)}.
export async function canvasPixels(page) {
  const { width, height, b64 } = await page.evaluate(() => {
    const src = document.querySelector('#view canvas');
    const c = document.createElement('canvas');
    c.width = src.width;
    c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const data = ctx.getImageData(0, 0, c.width, c.height).data;
    let s = '';
    for (let i = 0; i < data.length; i += 0x8000) s += String.fromCharCode.apply(null, data.subarray(i, i + 0x8000));
    return { width: c.width, height: c.height, b64: btoa(s) };
  });
  return { width, height, rgba: new Uint8Array(Buffer.from(b64, 'base64')) };
}

/// Standard deviation of the luminance (0..255) and the number of distinct colours.
export function imageStats({ rgba }) {
  let sum = 0;
  let sum2 = 0;
  const colours = new Set();
  const n = rgba.length / 4;
  for (let i = 0; i < rgba.length; i += 4) {
    const y = 0.2126 * rgba[i] + 0.7152 * rgba[i + 1] + 0.0722 * rgba[i + 2];
    sum += y;
    sum2 += y * y;
    if (colours.size < 100000) colours.add((rgba[i] << 16) | (rgba[i + 1] << 8) | rgba[i + 2]);
  }
  const mean = sum / n;
  return { mean, std: Math.sqrt(Math.max(0, sum2 / n - mean * mean)), colours: colours.size };
}

/// Fraction of pixels whose colour differs by more than `tol` in some channel.
export function changedFraction(a, b, tol = 8) {
  if (a.width !== b.width || a.height !== b.height) throw new Error('images differ in size');
  let changed = 0;
  for (let i = 0; i < a.rgba.length; i += 4) {
    if (Math.abs(a.rgba[i] - b.rgba[i]) > tol || Math.abs(a.rgba[i + 1] - b.rgba[i + 1]) > tol || Math.abs(a.rgba[i + 2] - b.rgba[i + 2]) > tol) {
      ++changed;
    }
  }
  return changed / (a.rgba.length / 4);
}

/// Decodes an 8-bit RGB or RGBA, non-interlaced PNG (what Chromium writes).
export function decodePng(file) {
  const buf = readFileSync(file);
  const signature = '89504e470d0a1a0a';
  if (buf.subarray(0, 8).toString('hex') !== signature) throw new Error(`${file}: not a PNG`);
  let pos = 8;
  let width = 0;
  let height = 0;
  let colorType = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('ascii', pos + 4, pos + 8);
    const body = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = body.readUInt32BE(0);
      height = body.readUInt32BE(4);
      const depth = body[8];
      colorType = body[9];
      if (depth !== 8 || (colorType !== 2 && colorType !== 6) || body[12] !== 0) {
        throw new Error(`${file}: unsupported PNG (depth ${depth}, colour type ${colorType}, interlace ${body[12]})`);
      }
    } else if (type === 'IDAT') {
      idat.push(body);
    } else if (type === 'IEND') {
      break;
    }
    pos += 12 + len;
  }
  const channels = colorType === 6 ? 4 : 3;
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const out = new Uint8Array(width * height * 4);
  let prev = new Uint8Array(stride);
  for (let y = 0; y < height; ++y) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const cur = new Uint8Array(stride);
    for (let i = 0; i < stride; ++i) {
      const a = i >= channels ? cur[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let pred = 0;
      if (filter === 1) pred = a;
      else if (filter === 2) pred = b;
      else if (filter === 3) pred = (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a);
        const pb = Math.abs(p - b);
        const pc = Math.abs(p - c);
        pred = pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      }
      cur[i] = (line[i] + pred) & 0xff;
    }
    for (let x = 0; x < width; ++x) {
      out[4 * (y * width + x)] = cur[x * channels];
      out[4 * (y * width + x) + 1] = cur[x * channels + 1];
      out[4 * (y * width + x) + 2] = cur[x * channels + 2];
      out[4 * (y * width + x) + 3] = channels === 4 ? cur[x * channels + 3] : 255;
    }
    prev = cur;
  }
  return { width, height, rgba: out };
}

/// The data a page embeds (the JSON of <script id="regrip-data">).
export function pageData(file) {
  const html = readFileSync(file, 'utf8');
  const m = html.match(/<script id="regrip-data" type="application\/json">([\s\S]*?)<\/script>/);
  if (!m) throw new Error(`${file}: no embedded data`);
  return JSON.parse(m[1]);
}

// Rigid poses {p: [x, y, z], q: [w, x, y, z]}, composed as regrip does (X_AC = X_AB · X_BC).
function quatMul(a, b) {
  return [
    a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
    a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
    a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
    a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
  ];
}
function rotate(q, v) {
  const r = quatMul(quatMul(q, [0, ...v]), [q[0], -q[1], -q[2], -q[3]]);
  return [r[1], r[2], r[3]];
}
export function poseMul(a, b) {
  const n = Math.hypot(...a.q);
  const qa = a.q.map((x) => x / n);
  const rb = rotate(qa, b.p);
  const q = quatMul(qa, b.q);
  const m = Math.hypot(...q);
  return { p: [a.p[0] + rb[0], a.p[1] + rb[1], a.p[2] + rb[2]], q: q.map((x) => x / m) };
}
export function poseInv(a) {
  const n = Math.hypot(...a.q);
  const qi = [a.q[0] / n, -a.q[1] / n, -a.q[2] / n, -a.q[3] / n];
  const p = rotate(qi, a.p);
  return { p: [-p[0], -p[1], -p[2]], q: qi };
}
/// Largest difference of a position coordinate [m] and of a quaternion entry (q and
/// -q are the same rotation) between two poses.
export function poseDistance(a, b) {
  const dp = Math.max(...a.p.map((x, k) => Math.abs(x - b.p[k])));
  const sign = a.q.reduce((s, x, k) => s + x * b.q[k], 0) < 0 ? -1 : 1;
  const dq = Math.max(...a.q.map((x, k) => Math.abs(x - sign * b.q[k])));
  return { dp, dq };
}
