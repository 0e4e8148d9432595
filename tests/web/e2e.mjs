// End-to-end tests of the browser build (out/web) in headless Chromium.
//
//   node tests/web/e2e.mjs --thirdeye build/release/apps/thirdeye/thirdeye \
//       --truth build/release/tests/web/te_web_truth [--site out/web] \
//       [--case camera] [--screenshots docs/images] [--keep]
//
// The desktop build makes the fixtures in a temporary folder: the fake
// camera file (cam.y4m, `thirdeye run ... --output cam.y4m` on the synthetic
// table with a static camera, through the .y4m sink), the scene's ground
// truth for it (te_web_truth) and the desktop render of the shadow demo on
// the same frame (desk.png). Then each case opens a page of the site served
// on 127.0.0.1 with COOP/COEP and checks what the page reports through
// window.thirdeye (ready, markers(), stats(), error) and shows (#error, the
// canvas). Prints "ok - <case>" / "not ok - <case>: <why>"; exits 1 when a
// case failed. --screenshots writes the pages' pictures for the docs.
import { execFileSync } from 'node:child_process';
import { closeSync, existsSync, mkdirSync, mkdtempSync, openSync, readFileSync, readSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { launch, openPage } from './chromium.mjs';
import { serve } from './serve.mjs';

const ROOT = resolve(dirname(fileURLToPath(import.meta.url)), '../..');

// ---- arguments ---------------------------------------------------------
const opt = { site: join(ROOT, 'out/web'), cases: [], screenshots: null, keep: false,
  thirdeye: process.env.THIRDEYE_CLI ?? join(ROOT, 'build/release/apps/thirdeye/thirdeye'),
  truth: process.env.THIRDEYE_WEB_TRUTH ?? join(ROOT, 'build/release/tests/web/te_web_truth') };
for (let i = 2; i < process.argv.length; ++i) {
  const a = process.argv[i], v = () => process.argv[++i];
  if (a === '--site') opt.site = resolve(v());
  else if (a === '--thirdeye') opt.thirdeye = resolve(v());
  else if (a === '--truth') opt.truth = resolve(v());
  else if (a === '--case') opt.cases.push(v());
  else if (a === '--screenshots') opt.screenshots = resolve(v());
  else if (a === '--keep') opt.keep = true;
  else if (a === '--fixtures') opt.fixtures = resolve(v());
  else if (a === '--make-fixtures') { opt.fixtures = resolve(v()); opt.makeOnly = true; }
  else { console.error(`e2e.mjs: unknown argument '${a}'`); process.exit(2); }
}
for (const [what, path] of [['the site (make web)', join(opt.site, 'index.html')],
  ['the desktop thirdeye (make build)', opt.thirdeye], ['te_web_truth (make build)', opt.truth]]) {
  if (!existsSync(path)) { console.error(`e2e.mjs: ${what} not found: ${path}`); process.exit(2); }
}

// ---- the scene every case uses ------------------------------------------
// The shadow demo's table (configs/shadow.plf's input is configs/simple.plf's
// plus an orbit): a static camera, so every frame of the fake camera shows
// the same geometry and one ground truth holds for whatever frame the page
// is at; no spin and no light estimate, so desktop and page draw the same.
const STATIC = 'input.synthetic.trajectory.mode=static';
// (The desktop shows no panel headless; the page would, over the picture.)
const SAME_DRAWING = ['scene.spin=0', 'light.estimate=false', 'ui.panel=false'];
const TIMEOUT = 90000; // ms per wait: the WASM tracker on SwiftShader is slow to start

// --make-fixtures DIR writes them there and stops; --fixtures DIR uses them
// (CTest's web.fixtures makes them once for every case); else a temporary folder.
if (opt.fixtures) mkdirSync(opt.fixtures, { recursive: true });
const work = opt.fixtures ?? mkdtempSync(join(tmpdir(), 'thirdeye-web-e2e-'));
const F = (name) => join(work, name);

function thirdeye(args) {
  return execFileSync(opt.thirdeye, args, { cwd: ROOT, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

// The error text `thirdeye run` prints for `--set kv` (its last line, less
// the program's prefix): what the page must show for `?set=kv`.
function desktopError(kv) {
  try {
    thirdeye(['run', 'configs/shadow.plf', '--headless', '--frames', '1', '--set', kv]);
  } catch (e) {
    const lines = String(e.stderr).trim().split('\n').filter(Boolean);
    return lines[lines.length - 1].replace(/^thirdeye( \w+)?: error: /, '');
  }
  throw new Error(`thirdeye run --set ${kv} did not fail`);
}

function makeFixtures() {
  if (opt.fixtures && !opt.makeOnly) {
    for (const f of ['cam.y4m', 'raw.png', 'desk.png', 'truth.json'])
      if (!existsSync(F(f))) throw new Error(`${F(f)} is missing (run e2e.mjs --make-fixtures ${work})`);
    return JSON.parse(readFileSync(F('truth.json'), 'utf8'));
  }
  // 30 frames (1 s) of the table, nothing drawn on it: the simple demo draws
  // only on markers found, and the tracker is told to report an id the
  // scene does not have.
  thirdeye(['run', 'configs/simple.plf', '--headless', '--frames', '30', '--set', STATIC,
    '--set', 'tracker.ids=[249]', '--output', F('cam.y4m')]);
  const truth = JSON.parse(execFileSync(opt.truth,
    ['configs/shadow.plf', STATIC, '--frame', '0', '--png', F('raw.png')], { cwd: ROOT, encoding: 'utf8' }));
  thirdeye(['run', 'configs/shadow.plf', '--headless', '--frames', '1', '--set', STATIC,
    ...SAME_DRAWING.flatMap((s) => ['--set', s]), '--output', F('desk.png')]);
  writeFileSync(F('truth.json'), JSON.stringify(truth));
  checkCameraFile(truth);
  return truth;
}

// The camera file's first frame is the frame the truth describes: its Y
// plane is raw.png's BT.709 limited-range luma, to within rounding.
function checkCameraFile(truth) {
  const fd = openSync(F('cam.y4m'), 'r');
  const head = Buffer.alloc(256);
  readSync(fd, head, 0, head.length, 0);
  const line = head.toString('latin1').split('\n')[0];
  const want = `YUV4MPEG2 W${truth.width} H${truth.height} `;
  if (!line.startsWith(want) || !line.includes(' C420jpeg')) throw new Error(`cam.y4m starts "${line}"`);
  const y = Buffer.alloc(truth.width * truth.height);
  readSync(fd, y, 0, y.length, line.length + 1 + 'FRAME\n'.length);
  closeSync(fd);
  const raw = pngFile(F('raw.png'));
  let worst = 0;
  for (let i = 0; i < y.length; ++i) {
    const [r, g, b] = [raw.data[4 * i], raw.data[4 * i + 1], raw.data[4 * i + 2]];
    worst = Math.max(worst, Math.abs(y[i] - (16 + (219 / 255) * (0.2126 * r + 0.7152 * g + 0.0722 * b))));
  }
  if (worst > 1) throw new Error(`cam.y4m's first frame is not raw.png (a Y differs by ${worst.toFixed(1)})`);
}

// ---- images --------------------------------------------------------------
const readPng = (buf) => PNG.sync.read(buf);
function pngFile(path) { return readPng(readFileSync(path)); }

// Per-pixel largest channel difference of two same-size RGBA images.
function diff(a, b) {
  if (a.width !== b.width || a.height !== b.height)
    throw new Error(`images differ in size: ${a.width}x${a.height} and ${b.width}x${b.height}`);
  const d = new Uint8Array(a.width * a.height);
  for (let i = 0; i < d.length; ++i) {
    const j = 4 * i;
    d[i] = Math.max(Math.abs(a.data[j] - b.data[j]), Math.abs(a.data[j + 1] - b.data[j + 1]),
      Math.abs(a.data[j + 2] - b.data[j + 2]));
  }
  return d;
}
function greyStd(img) {
  let s = 0, s2 = 0; const n = img.width * img.height;
  for (let i = 0; i < n; ++i) { const g = img.data[4 * i + 1]; s += g; s2 += g * g; }
  return Math.sqrt(Math.max(0, s2 / n - (s / n) ** 2));
}

// The canvas as drawn, one screenshot pixel per canvas pixel: the canvas is
// laid out at its own size in the top-left corner (a style added for the
// capture only), so the clip needs no scaling.
async function canvasShot(page) {
  const size = await page.evaluate(() => {
    const c = document.getElementById('canvas');
    if (!document.getElementById('te-capture')) {
      const st = document.createElement('style');
      st.id = 'te-capture';
      document.head.appendChild(st);
    }
    document.getElementById('te-capture').textContent = `#canvas { position: fixed !important;
      left: 0 !important; top: 0 !important; margin: 0 !important; border: 0 !important;
      width: ${c.width}px !important; height: ${c.height}px !important; aspect-ratio: auto !important;
      max-width: none !important; max-height: none !important; z-index: 2147483647 !important; }`;
    return [c.width, c.height];
  });
  await sleep(500); // a few frames at the new layout
  const buf = await page.screenshot({ type: 'png', clip: { x: 0, y: 0, width: size[0], height: size[1] } });
  await page.evaluate(() => { document.getElementById('te-capture').textContent = ''; });
  return { img: readPng(buf), buf, canvas: size };
}

// The page sizes the canvas's drawing buffer to its CSS size (x DPR 1):
// grow or shrink the viewport until the canvas is laid out at w x h and the
// program has followed (a window resize), so it draws what the desktop drew.
async function fitCanvas(page, w, h) {
  for (let i = 0; i < 4; ++i) {
    const r = await page.evaluate(() => {
      const b = document.getElementById('canvas').getBoundingClientRect();
      return { w: b.width, h: b.height, vw: innerWidth, vh: innerHeight };
    });
    if (Math.round(r.w) === w && Math.round(r.h) === h) break;
    await page.setViewport({ width: Math.round(r.vw + w - r.w), height: Math.max(r.vh, Math.ceil(h / 0.85) + 200) });
    await sleep(300);
  }
  await until(`a ${w}x${h} drawing buffer`, () => page.evaluate(([w, h]) => {
    const c = document.getElementById('canvas');
    return c.width === w && c.height === h;
  }, [w, h]), 20000).catch(async (e) => {
    const got = await page.evaluate(() => { const c = document.getElementById('canvas'); return `${c.width}x${c.height}`; });
    throw new Error(`${e.message}: the canvas is ${got}`);
  });
}

// ---- page helpers -------------------------------------------------------
// Records every camera stream the page opens, so a case can stop it.
const HOOK = () => {
  window.__teStreams = [];
  const md = navigator.mediaDevices;
  if (md && md.getUserMedia) {
    const real = md.getUserMedia.bind(md);
    md.getUserMedia = async (c) => { const s = await real(c); window.__teStreams.push(s); return s; };
  }
};

// `before`: a function run in the page before its scripts, after HOOK.
async function open(browser, path, o = {}) {
  const { before, ...rest } = o;
  const beforeLoad = before ? `(${HOOK})(); (${before})();` : HOOK;
  const r = await openPage(browser, server.url + path, { ...rest, beforeLoad });
  return r;
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
async function until(what, fn, timeout = TIMEOUT) {
  const t0 = Date.now();
  let last;
  while (Date.now() - t0 < timeout) {
    try { last = await fn(); if (last) return last; } catch (e) { last = e; }
    await sleep(250);
  }
  throw new Error(`timed out after ${timeout / 1000} s waiting for ${what}${last instanceof Error ? ` (${last.message})` : ''}`);
}
// The error box (#error, also thirdeye.error) and the notice box (#notice:
// the camera's problems, with the synthetic-input button).
const errorText = (page) => page.evaluate(() =>
  (document.getElementById('error')?.textContent ?? '').trim() || (window.thirdeye?.error ?? ''));
const noticeText = (page) => page.evaluate(() => (document.getElementById('notice')?.textContent ?? '').trim());
const ready = (page) => page.evaluate(() => Promise.race([
  window.thirdeye.ready.then(() => 'ready', (e) => `rejected: ${e?.message ?? e}`),
  new Promise((r) => setTimeout(() => r('pending'), 1000))]));
async function waitReady(page) {
  await until('window.thirdeye', () => page.evaluate(() => !!window.thirdeye));
  return until('thirdeye.ready', async () => { const r = await ready(page); return r === 'pending' ? null : r; });
}
const markers = (page) => page.evaluate(() => window.thirdeye.markers());
const frames = (page) => page.evaluate(() => {
  const s = window.thirdeye.stats();
  return s.frames ?? s.frameCount ?? null;
});

// Every marker of the truth found, each corner within `tol` px.
function compareMarkers(found, truth, tol = 1) {
  const problems = [];
  const ids = truth.markers.map((m) => m.id).sort();
  const got = found.map((m) => m.id).sort();
  if (JSON.stringify(ids) !== JSON.stringify(got)) problems.push(`ids ${JSON.stringify(got)}, truth ${JSON.stringify(ids)}`);
  let worst = 0;
  for (const t of truth.markers) {
    const m = found.find((f) => f.id === t.id);
    if (!m) continue;
    t.corners.forEach(([x, y], k) => {
      const e = Math.hypot(m.corners[k][0] - x, m.corners[k][1] - y);
      worst = Math.max(worst, e);
      if (!(e <= tol)) problems.push(`marker ${t.id} corner ${k}: (${m.corners[k]}) is ${e.toFixed(2)} px from (${x.toFixed(2)},${y.toFixed(2)})`);
    });
  }
  return { problems, worst };
}

async function shot(page, name) {
  if (!opt.screenshots) return;
  mkdirSync(opt.screenshots, { recursive: true });
  // .jpg for the camera pictures (a PNG of them is a megabyte), .png for the rest.
  const jpeg = name.endsWith('.jpg');
  await page.screenshot({ path: join(opt.screenshots, name), type: jpeg ? 'jpeg' : 'png', ...(jpeg ? { quality: 85 } : {}) });
  console.log(`# wrote ${join(opt.screenshots, name)}`);
}

function noConsoleErrors(log, allowed = []) {
  const bad = log.errors.filter((e) => !allowed.some((re) => re.test(e)));
  if (bad.length) throw new Error(`console errors: ${JSON.stringify(bad)}`);
}

const q = (sets, extra = '') => sets.map((s) => `&set=${encodeURIComponent(s)}`).join('') + extra;

// ---- cases --------------------------------------------------------------
let truth, server;
// Served beside the site by the test server: a camera file that is not one.
const BAD_CALIBRATION = '__test/malformed-calibration.yml';
const TEST_FILES = { [`/${BAD_CALIBRATION}`]: '%YAML:1.0\ncamera_matrix: [1, 2\n' };
const CASES = {
  // (a) the shadow demo on the fake camera: ground-truth markers, the object
  // and its shadow drawn as the desktop draws them, no console error; then
  // a hidden tab comes back and goes on, and a camera that ends keeps the
  // last frame with a message.
  async camera() {
    const { browser, close } = await launch({ camera: F('cam.y4m') });
    try {
      const { page, log } = await open(browser, `demo.html?demo=shadow${q(['input.mode=camera', ...SAME_DRAWING])}`);
      const r = await waitReady(page);
      if (r !== 'ready') throw new Error(`thirdeye.ready: ${r}; #error: ${await errorText(page)}`);
      const variant = await page.evaluate(() => window.thirdeye.variant);
      if (variant !== 'simd-mt') throw new Error(`served with COOP/COEP the page runs the ${variant} build, not simd-mt`);
      // Markers of a few consecutive frames, all within 1 px of the truth
      // (from the 10th frame on: the first frames of a camera may be blank).
      let cmp;
      await until('10 frames', async () => (await frames(page)) >= 10);
      await until('the ground-truth markers', async () => {
        cmp = compareMarkers(await markers(page), truth);
        return cmp.problems.length === 0;
      }).catch((e) => { throw new Error(`${e.message}: ${cmp?.problems.join('; ')}`); });
      for (let i = 0; i < 5; ++i) {
        await sleep(300);
        const c = compareMarkers(await markers(page), truth);
        if (c.problems.length) throw new Error(`later frame: ${c.problems.join('; ')}`);
        cmp.worst = Math.max(cmp.worst, c.worst);
      }
      console.log(`# markers: ${truth.markers.length}, worst corner ${cmp.worst.toFixed(3)} px`);
      // The page's own JavaScript time per camera frame (the upload of the
      // video to a texture and the frame callback), sampled over frames; on
      // this machine the GPU is SwiftShader, so it is a software GPU's figure.
      const js = [];
      for (let i = 0; i < 20; ++i) {
        const j = await page.evaluate(() => window.thirdeye.stats().js);
        if (j) js.push(j);
        await sleep(100);
      }
      if (js.length) {
        const med = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
        console.log(`# JS per camera frame at ${truth.width}x${truth.height}: median ` +
          `${med(js.map((j) => j.perCameraFrameMs)).toFixed(3)} ms, max ` +
          `${Math.max(...js.map((j) => j.perCameraFrameMs)).toFixed(3)} ms (upload median ` +
          `${med(js.map((j) => j.uploadMs)).toFixed(3)}, frame callback ${med(js.map((j) => j.callbackMs)).toFixed(3)}, ` +
          `bitmap handler ${med(js.map((j) => j.bitmapMs ?? 0)).toFixed(3)}; ` +
          `${js.length} samples; upload of the ${js.at(-1).upload ?? 'video'})`);
      }
      // The picture against the desktop render of the same frame.
      await fitCanvas(page, truth.width, truth.height);
      await sleep(1000);
      const { img, buf } = await canvasShot(page);
      writeFileSync(F('page.png'), buf);
      comparePictures(img);
      noConsoleErrors(log);
      await settingsPanel(browser, img);

      // Tab hidden and visible again: frames go on.
      const before = await frames(page);
      const other = await browser.newPage();
      await other.bringToFront();
      await sleep(1000);
      const hidden = await page.evaluate(() => document.visibilityState);
      await page.bringToFront();
      await other.close();
      if (hidden !== 'hidden') console.log(`# this Chromium did not hide the tab (${hidden})`);
      if (before !== null) {
        await until('frames after the tab came back', async () => (await frames(page)) > before + 5);
      } else {
        console.log('# stats() has no frame count: resumption checked through markers only');
      }
      const again = compareMarkers(await markers(page), truth);
      if (again.problems.length) throw new Error(`after the tab came back: ${again.problems.join('; ')}`);

      // The camera ends (unplugged, permission revoked): stop() the track and
      // fire 'ended' as a device that goes away does (stop() alone fires none).
      const last = (await canvasShot(page)).img;
      const stopped = await page.evaluate(() => {
        let n = 0;
        for (const s of window.__teStreams)
          for (const t of s.getVideoTracks()) { t.stop(); t.dispatchEvent(new Event('ended')); ++n; }
        return n;
      });
      if (!stopped) throw new Error('the page opened no camera stream (getUserMedia was not called)');
      const msg = await until('a message that the camera stopped', async () => {
        const t = `${await noticeText(page)} ${await errorText(page)}`.trim();
        return /camera/i.test(t) ? t : null;
      }, 20000);
      console.log(`# camera stopped: "${msg}"`);
      await sleep(1000);
      const afterShot = await canvasShot(page); // the page still answers
      writeFileSync(F('after-camera-stop.png'), afterShot.buf);
      const after = afterShot.img;
      const d = diff(last, after);
      const changed = d.filter((v) => v > 40).length / d.length;
      if (greyStd(after) < 10) {
        const st = await page.evaluate(() => [window.thirdeye.stats().frames, window.thirdeye.error, window.thirdeye.cameraError]);
        throw new Error(`the canvas went blank after the camera stopped (frames ${st[0]}, error ${st[1]}, cameraError ${st[2]})`);
      }
      if (changed > 0.05) throw new Error(`the last frame did not stay: ${(100 * changed).toFixed(1)}% of pixels changed`);
      await page.evaluate(() => window.thirdeye.stats());
      noConsoleErrors(log, [/camera/i]); // the message may also go to console.error
    } finally { await close(); }
  },

  // (a2) the camera frame's way to the GPU where the browser lacks a part:
  // a VideoFrame that cannot be made (the page then makes the bitmaps), no
  // createImageBitmap (the <video> is uploaded). Each must keep uploading
  // new frames and find the markers.
  async fallbacks() {
    const { browser, close } = await launch({ camera: F('cam.y4m') });
    const ways = [
      { want: 'bitmap', before: () => { window.VideoFrame = function () { throw new TypeError('test: no VideoFrame of a <video> here'); }; } },
      { want: 'video', before: () => { window.createImageBitmap = undefined; } },
    ];
    try {
      for (const w of ways) {
        const { page, log } = await open(browser, `demo.html?demo=simple${q(['input.mode=camera'])}`, { before: w.before });
        const r = await waitReady(page);
        if (r !== 'ready') throw new Error(`${w.want}: thirdeye.ready: ${r}; #error: ${await errorText(page)}`);
        let cmp;
        await until(`${w.want}: the ground-truth markers`, async () => {
          cmp = compareMarkers(await markers(page), truth);
          return cmp.problems.length === 0;
        }).catch((e) => { throw new Error(`${e.message}: ${cmp?.problems.join('; ')}`); });
        const js0 = await page.evaluate(() => window.thirdeye.stats().js);
        await sleep(2000);
        const js1 = await page.evaluate(() => window.thirdeye.stats().js);
        console.log(`# ${w.want}: upload of the ${js1.upload}, ${js1.uploads - js0.uploads} frames uploaded in 2 s, ` +
          `JS per camera frame ${js1.perCameraFrameMs.toFixed(3)} ms`);
        if (js1.upload !== w.want) throw new Error(`the page uploads the ${js1.upload}, not the ${w.want}`);
        if (js1.uploads - js0.uploads < 5) throw new Error(`${w.want}: ${js1.uploads - js0.uploads} camera frames uploaded in 2 s (the picture froze)`);
        noConsoleErrors(log);
        await page.close();
      }
    } finally { await close(); }
  },

  // (b) permission denied: the page says so and runs the synthetic table.
  async denied() {
    const { browser, close } = await launch({ camera: F('cam.y4m'), grant: false });
    try {
      const { page } = await open(browser, `demo.html?demo=shadow${q(['input.mode=camera'])}`, { denyCamera: true });
      await until('window.thirdeye', () => page.evaluate(() => !!window.thirdeye));
      const msg = await until('the permission message', async () => {
        const t = await errorText(page);
        return /denied|permission|not allowed|blocked/i.test(t) ? t : null;
      });
      console.log(`# denied: "${msg}"`);
      await shot(page, 'web-permission-denied.png');
      if (!/denied/i.test(await noticeText(page))) throw new Error(`the notice does not say denied: "${await noticeText(page)}"`);
      // The synthetic fallback the page offers (a button that reloads it on
      // input.mode = synthetic).
      await Promise.all([page.waitForNavigation({ waitUntil: 'load' }), page.click('#use-synthetic')]);
      const r = await waitReady(page);
      if (r !== 'ready') throw new Error(`thirdeye.ready after the fallback: ${r}`);
      const found = await until('markers on the synthetic table', async () => {
        const m = await markers(page);
        return m.length ? m : null;
      });
      console.log(`# fallback found ids ${found.map((m) => m.id)}`);
      const { img } = await canvasShot(page);
      if (greyStd(img) < 10) throw new Error('the synthetic fallback draws a blank canvas');
    } finally { await close(); }
  },

  // (c) bad ?set= values: the same text as `thirdeye run --set`, on the page.
  async badset() {
    const { browser, close } = await launch();
    try {
      for (const kv of ['shadow.opacity=7', 'shadow.nosuchkey=1', 'shadow.filter=blurry']) {
        const want = desktopError(kv);
        const { page } = await open(browser, `demo.html?demo=shadow${q([kv])}`);
        const got = await until(`the error for ${kv}`, () => errorText(page));
        if (!got.includes(want)) throw new Error(`?set=${kv}: the page shows "${got}", the desktop "${want}"`);
        console.log(`# ${kv}: "${want}"`);
        if (kv.startsWith('shadow.opacity')) await shot(page, 'web-bad-set.png');
        await page.close();
      }
    } finally { await close(); }
  },

  // (d) a calibration URL that 404s, and one that is malformed
  // (?calibration=): named in the error, the generic camera (tracker.fov)
  // used, the demo runs on.
  async calibration() {
    const { browser, close } = await launch({ camera: F('cam.y4m') });
    try {
      for (const [what, url] of [['404', 'no-such-calibration.yml'], ['malformed', BAD_CALIBRATION]]) {
        const { page } = await open(browser, `demo.html?demo=shadow${q(['input.mode=camera'], `&calibration=${url}`)}`);
        const name = url.split('/').pop();
        const msg = await until(`the ${what} calibration's error`, async () => {
          const t = await errorText(page);
          return t.includes(name) ? t : null;
        });
        console.log(`# calibration ${what}: "${msg}"`);
        const found = await until('markers with the generic camera', async () => {
          const m = await markers(page);
          return m.length ? m : null;
        });
        const c = compareMarkers(found, truth);
        if (c.problems.length) throw new Error(`${what}: ${c.problems.join('; ')}`);
        await page.close();
      }
    } finally { await close(); }
  },

  // Served without COOP/COEP (any static host): the page is not
  // cross-origin isolated, loads the plain build, and tracks as well.
  async plain() {
    const bare = await serve(opt.site, { isolate: false });
    const { browser, close } = await launch({ camera: F('cam.y4m') });
    try {
      const { page, log } = await openPage(browser, `${bare.url}demo.html?demo=shadow${q(['input.mode=camera', ...SAME_DRAWING])}`,
        { beforeLoad: HOOK });
      const r = await waitReady(page);
      if (r !== 'ready') throw new Error(`thirdeye.ready: ${r}; #error: ${await errorText(page)}`);
      const variant = await page.evaluate(() => [window.thirdeye.variant, window.crossOriginIsolated]);
      if (variant[0] !== 'plain' || variant[1]) throw new Error(`variant ${variant[0]}, crossOriginIsolated ${variant[1]}`);
      let cmp;
      await until('the ground-truth markers', async () => {
        cmp = compareMarkers(await markers(page), truth);
        return cmp.problems.length === 0;
      }).catch((e) => { throw new Error(`${e.message}: ${cmp?.problems.join('; ')}`); });
      console.log(`# plain build: worst corner ${cmp.worst.toFixed(3)} px`);
      noConsoleErrors(log);
    } finally { await close(); await bare.close(); }
  },

  // Screenshots of the pages that need no check beyond loading cleanly.
  async pages() {
    const { browser, close } = await launch();
    try {
      const { page, log } = await open(browser, '');
      const hrefs = () => page.evaluate(() => [...document.querySelectorAll('a')].map((a) => a.getAttribute('href') ?? ''));
      const links = await until('the demo links', async () => {
        const h = await hrefs();
        return ['shadow', 'light', 'model', 'simple'].every((d) => h.some((x) => x.includes(`demo=${d}`))) ? h : null;
      }, 20000);
      console.log(`# index links: ${links.filter((h) => h.includes('demo=')).length}`);
      await shot(page, 'web-index.png');
      noConsoleErrors(log);
      if (existsSync(join(opt.site, 'bench.html'))) {
        const b = await open(browser, 'bench.html');
        await sleep(3000);
        await shot(b.page, 'web-bench.png');
        noConsoleErrors(b.log);
      }
    } finally { await close(); }
  },
};

// The settings panel (the effects' ImGui panel, ui.panel = true by default)
// draws over the picture in the page, and Tab hides it. `plain` is the
// canvas without it.
async function settingsPanel(browser, plain) {
  const sets = ['input.mode=camera', ...SAME_DRAWING.filter((s) => !s.startsWith('ui.panel'))];
  const { page, log } = await open(browser, `demo.html?demo=shadow${q(sets)}`);
  const r = await waitReady(page);
  if (r !== 'ready') throw new Error(`with the panel: thirdeye.ready: ${r}`);
  await until('10 frames', async () => (await frames(page)) >= 10);
  await fitCanvas(page, truth.width, truth.height);
  await sleep(1000);
  const changed = (img) => diff(img, plain).filter((v) => v > 40).length / (img.width * img.height);
  const shown = changed((await canvasShot(page)).img);
  console.log(`# settings panel: ${(100 * shown).toFixed(1)}% of the canvas`);
  if (shown < 0.05) throw new Error('the settings panel is not drawn (ui.panel = true)');
  await shot(page, 'web-shadow-camera.jpg');
  await page.focus('#canvas');
  await page.keyboard.press('Tab');
  await sleep(1500);
  const hidden = changed((await canvasShot(page)).img);
  console.log(`# after Tab: ${(100 * hidden).toFixed(1)}% of the canvas differs from the picture without the panel`);
  if (hidden > shown / 4) throw new Error('Tab did not hide the settings panel');
  noConsoleErrors(log);
  await page.close();
}

// Desktop render vs page render of the same frame. The object and its
// shadow: where the desktop render differs from the camera image by more
// than 40 levels. Tolerances (SwiftShader vs llvmpipe, the camera file's
// 4:2:0 chroma and limited range, the noise of another frame): >= 90% of
// that region also differs in the page by > 20 levels, and over the image
// the page is within 40 levels of the desktop at >= 97% of pixels; where
// the desktop draws nothing, the page's camera image is within 6 levels of
// the frame on average.
function comparePictures(page) {
  const desk = pngFile(F('desk.png')), raw = pngFile(F('raw.png'));
  if (page.width !== desk.width || page.height !== desk.height)
    throw new Error(`the canvas is ${page.width}x${page.height}, the desktop render ${desk.width}x${desk.height}`);
  if (greyStd(page) < 10) throw new Error('the canvas is blank');
  const drawn = diff(desk, raw), pageVsRaw = diff(page, raw), pageVsDesk = diff(page, desk);
  let region = 0, shown = 0, close = 0, rest = 0, restDiff = 0;
  for (let i = 0; i < drawn.length; ++i) {
    if (drawn[i] > 40) { ++region; if (pageVsRaw[i] > 20) ++shown; }
    if (drawn[i] <= 4) { ++rest; restDiff += pageVsRaw[i]; } // the camera image, untouched
    if (pageVsDesk[i] <= 40) ++close;
  }
  // Where nothing is drawn the page shows the camera image: the .y4m's
  // colours arrive (limited range, BT.709) within the noise of another frame.
  const restMean = restDiff / Math.max(1, rest);
  console.log(`# camera image where nothing is drawn: mean difference ${restMean.toFixed(2)} levels`);
  if (restMean > 6) throw new Error(`the camera image differs from the frame written by ${restMean.toFixed(1)} levels on average (> 6)`);
  const share = region / drawn.length;
  if (share < 0.005) throw new Error(`the desktop render shows almost no object (${(100 * share).toFixed(2)}%)`);
  console.log(`# object+shadow: ${(100 * share).toFixed(1)}% of the image; page shows ${(100 * shown / region).toFixed(1)}% of it; ` +
    `${(100 * close / drawn.length).toFixed(1)}% of pixels within 40 levels of the desktop`);
  if (shown / region < 0.9) throw new Error(`the page draws ${(100 * shown / region).toFixed(1)}% of the object and shadow (< 90%)`);
  if (close / drawn.length < 0.97) throw new Error(`only ${(100 * close / drawn.length).toFixed(1)}% of pixels match the desktop (< 97%)`);
}

// ---- main ---------------------------------------------------------------
const wanted = opt.cases.length ? opt.cases : Object.keys(CASES);
for (const c of wanted) if (!CASES[c]) { console.error(`e2e.mjs: no case '${c}' (${Object.keys(CASES)})`); process.exit(2); }
let failed = 0;
try {
  truth = makeFixtures();
  console.log(`# fixtures in ${work}: ${truth.width}x${truth.height}, markers ${truth.markers.map((m) => m.id)}`);
  if (opt.makeOnly) process.exit(0);
  server = await serve(opt.site, { files: TEST_FILES });
  for (const c of wanted) {
    const t0 = Date.now();
    try {
      await CASES[c]();
      console.log(`ok - ${c} (${((Date.now() - t0) / 1000).toFixed(1)} s)`);
    } catch (e) {
      ++failed;
      console.log(`not ok - ${c}: ${e.message}`);
    }
  }
} catch (e) {
  ++failed;
  console.log(`not ok - fixtures: ${e.message}${e.stderr ? `\n${e.stderr}` : ''}`);
} finally {
  await server?.close();
  if (opt.fixtures) { /* the caller's folder */ } else if (opt.keep || failed) console.log(`# kept ${work}`);
  else rmSync(work, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
