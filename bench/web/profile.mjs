// A quick CPU profile of bench.html's page thread (where the Tracking case
// tracks: app.pipeline is off in the page's bench runs): self time per
// function, top N. WASM functions have names only in a build linked with
// --profiling-funcs (otherwise "wasm-function[123]").
//
//   node bench/web/profile.mjs --site out/web --variant simd-mt --size 1280x720 \
//     --under 'Tracker.*::track' [--pixelformat gray] [--warmup 60] [--frames 30]
import { resolve } from 'node:path';
import { launch, openPage } from '../../tests/web/chromium.mjs';
import { serve } from '../../tests/web/serve.mjs';

const o = { site: 'out/web', variant: 'simd-mt', size: '1280x720', frames: '30', top: '30',
  warmup: '60', pixelformat: '' };
for (let i = 2; i + 1 < process.argv.length; i += 2) o[process.argv[i].replace(/^--/, '')] = process.argv[i + 1];
const [w, h] = o.size.split('x');
const spec = `cases=tracking&objects=1&frames=${o.frames}&warmup=${o.warmup}&width=${w}&height=${h}` +
  (o.pixelformat ? `&pixelformat=${o.pixelformat}` : '');

const server = await serve(resolve(o.site));
const { browser, close } = await launch();
try {
  const { page } = await openPage(browser, `${server.url}bench.html?variant=${o.variant}&spec=${encodeURIComponent(spec)}`);
  await page.waitForFunction(() => !document.getElementById('start').disabled, { timeout: 120000 });
  const cdp = await page.createCDPSession();
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 200 });
  await cdp.send('Profiler.start');
  await page.click('#start');
  const doc = await page.evaluate(() => window.thirdeye.bench);
  const { profile } = await cdp.send('Profiler.stop');
  const dt = [0, ...profile.timeDeltas.slice(1)];
  const self = new Map();
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const parent = new Map();
  for (const n of profile.nodes) for (const c of n.children ?? []) parent.set(c, n.id);
  // --under REGEX: only samples with a caller whose name matches (e.g. the
  // tracker's track(), to leave out input synthesis and rendering).
  const under = o.under ? new RegExp(o.under) : null;
  const inside = (id) => {
    for (let n = id; n !== undefined; n = parent.get(n)) if (under.test(byId.get(n).callFrame.functionName)) return true;
    return false;
  };
  let total = 0;
  profile.samples.forEach((id, i) => {
    if (under && !inside(id)) return;
    const f = byId.get(id).callFrame;
    const key = `${f.functionName || '(anonymous)'} ${f.url ? f.url.split('/').slice(-2).join('/') : ''}`;
    self.set(key, (self.get(key) ?? 0) + dt[i] / 1000);
    total += dt[i] / 1000;
  });
  const run = doc.runs.find((r) => r.case === 'tracking');
  console.log(`${o.variant} ${o.size}: tracking median ${run.stages.tracking.median_ms.toFixed(2)} ms; profile ${total.toFixed(0)} ms on the page thread${under ? ' under /' + o.under + '/' : ''}`);
  for (const [k, ms] of [...self].sort((a, b) => b[1] - a[1]).slice(0, Number(o.top)))
    console.log(`${ms.toFixed(1).padStart(9)} ms ${(100 * ms / total).toFixed(1).padStart(5)}%  ${k}`);
  // Emscripten's JavaScript exceptions (-fexceptions) route every call that
  // may throw out of a function with a cleanup through an invoke_* function
  // in JavaScript and back: most wasm<->JS transitions inside track() are
  // these (the rest: the clock), the price of catchable C++ exceptions.
  const trampoline = /^(invoke_|js-to-wasm|wasm-to-js|stackSave|stackRestore|getWasmTableEntry|setThrew)/;
  let via = 0;
  for (const [k, ms] of self) if (trampoline.test(k)) via += ms;
  console.log(`wasm<->JS transitions (invoke_*, js-to-wasm, wasm-to-js, stackSave/Restore, getWasmTableEntry): ${via.toFixed(1)} ms, ${(100 * via / total).toFixed(1)}%`);
} finally {
  await close();
  await server.close();
}
