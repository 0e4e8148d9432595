// Tracking time per frame in the browser build against the native build, on
// the same synthetic frames and settings, measured in one run: native
// `thirdeye bench --case tracking`, then bench.html's identical spec in
// headless Chromium for each variant (simd-mt on a COOP/COEP server, plain
// forced with ?variant=plain). Prints the medians, the WASM/native ratios
// and the site size (total and per variant, raw and gzipped); --json writes
// everything as one document.
//
//   node bench/web/tracking-ratio.mjs --site out/web \
//     --native build/release/apps/thirdeye/thirdeye --sizes 1280x720,1920x1080
//
// The Tracking case tracks the same frame every frame (no decoding), so the
// "tracking" stage is the detector and pose alone. Each configuration runs
// `--rounds` times, alternating native and WASM so load changes on a shared
// machine hit both; the figure quoted is the median of the per-round medians.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { launch, openPage } from '../../tests/web/chromium.mjs';
import { serve } from '../../tests/web/serve.mjs';

const usage = `usage: node bench/web/tracking-ratio.mjs [options]
  --site DIR        the built site (default out/web)
  --native PATH     the native thirdeye (default build/release/apps/thirdeye/thirdeye)
  --sizes LIST      WIDTHxHEIGHT,... (default 1280x720,1920x1080)
  --variants LIST   simd-mt,plain (default both)
  --frames N        measured frames per run (default 30)
  --warmup N        frames before measuring (default 60: V8 optimises the
                    wasm while the first frames run)
  --objects N       cubes rendered (default 1; tracking does not depend on it)
  --rounds N        repetitions of every configuration (default 3)
  --pixelformat F   input.pixelformat of the synthetic frames (default: the
                    configuration's, bgr; gray is what the page's camera path
                    hands the tracker, read back from the GPU)
  --js-flags F      V8 flags for Chromium, e.g. '--no-liftoff' (wasm optimised
                    before the first frame instead of tiered up while it runs)
  --timeout S       seconds a page run may take (default 600)
  --json FILE       also write the results as JSON`;

function parseArgs(argv) {
  const o = {
    site: 'out/web', native: 'build/release/apps/thirdeye/thirdeye',
    sizes: '1280x720,1920x1080', variants: 'simd-mt,plain', frames: 30, warmup: 60, objects: 1,
    rounds: 3, timeout: 600, json: null, pixelformat: '', 'js-flags': '',
  };
  for (let i = 0; i < argv.length; ++i) {
    const key = argv[i].replace(/^--/, '');
    if (key === 'help' || key === 'h') { console.log(usage); process.exit(0); }
    if (!(key in o) || i + 1 >= argv.length) { console.error(`unknown or incomplete option ${argv[i]}\n${usage}`); process.exit(2); }
    const v = argv[++i];
    o[key] = typeof o[key] === 'number' ? Number(v) : v;
    if (typeof o[key] === 'number' && !(Number.isInteger(o[key]) && o[key] >= (key === 'warmup' ? 0 : 1))) {
      console.error(`--${key} ${v}: give a whole number`); process.exit(2);
    }
  }
  o.sizes = o.sizes.split(',').map((s) => {
    const m = /^(\d+)x(\d+)$/.exec(s.trim());
    if (!m) { console.error(`--sizes: '${s}' is not WIDTHxHEIGHT`); process.exit(2); }
    return [Number(m[1]), Number(m[2])];
  });
  o.variants = o.variants.split(',').map((v) => v.trim());
  for (const v of o.variants)
    if (v !== 'simd-mt' && v !== 'plain') { console.error(`--variants: unknown '${v}'`); process.exit(2); }
  return o;
}

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  const n = s.length;
  return n === 0 ? NaN : n % 2 ? s[(n - 1) / 2] : (s[n / 2 - 1] + s[n / 2]) / 2;
};

// The one run a bench.json holds: its tracking median and marker count.
function trackingOf(doc, where) {
  const run = (doc.runs ?? []).find((r) => r.case === 'tracking');
  const t = run?.stages?.tracking;
  if (!t) throw new Error(`${where}: no tracking stage in the result`);
  return { median_ms: t.median_ms, p95_ms: t.p95_ms, samples: t.samples, markers: run.markers_per_frame };
}

function runNative(o, [w, h]) {
  const out = mkdtempSync(join(tmpdir(), 'thirdeye-bench-'));
  try {
    execFileSync(o.native, ['bench', '--case', 'tracking', '--objects', String(o.objects),
      '--frames', String(o.frames), '--warmup', String(o.warmup), '--size', `${w}x${h}`,
      '--no-pipeline', '--no-conversion', '--no-tracking', '--out', out,
      ...(o.pixelformat ? ['--set', `input.pixelformat=${o.pixelformat}`] : [])],
    { stdio: ['ignore', 'ignore', 'pipe'] });
    return trackingOf(JSON.parse(readFileSync(join(out, 'bench.json'), 'utf8')), `native ${w}x${h}`);
  } finally {
    rmSync(out, { recursive: true, force: true });
  }
}

async function runPage(o, browser, base, variant, [w, h]) {
  const spec = `cases=tracking&objects=${o.objects}&frames=${o.frames}&warmup=${o.warmup}&width=${w}&height=${h}` +
    (o.pixelformat ? `&pixelformat=${o.pixelformat}` : '');
  const url = `${base}bench.html?variant=${variant}&autostart&spec=${encodeURIComponent(spec)}`;
  const { page, log } = await openPage(browser, url);
  // Cleared when the run ends: a pending timer would keep node running for
  // --timeout seconds after the results are printed.
  let timer;
  try {
    const doc = await Promise.race([
      page.evaluate(async () => {
        while (!window.thirdeye?.bench) await new Promise((r) => setTimeout(r, 50));
        return window.thirdeye.bench;
      }),
      page.waitForFunction(() => window.thirdeye?.error, { timeout: 0, polling: 200 })
        .then(async () => { throw new Error(await page.evaluate(() => window.thirdeye.error)); }),
      new Promise((_, fail) => {
        timer = setTimeout(() => fail(new Error(`no result after ${o.timeout} s`)), o.timeout * 1000);
      }),
    ]);
    if (doc.variant !== variant) throw new Error(`asked for ${variant}, the page ran ${doc.variant} (is the server COOP/COEP?)`);
    return trackingOf(doc, `${variant} ${w}x${h}`);
  } catch (e) {
    throw new Error(`${variant} ${w}x${h}: ${e.message}\n  console: ${log.errors.join('\n  ') || '(no errors)'}`);
  } finally {
    clearTimeout(timer);
    await page.close().catch(() => {});
  }
}

// Every file of the site: bytes and gzip -9 bytes, grouped by variant
// folder ("shared" for the pages, scripts and configs both use).
function siteSize(root) {
  const groups = {};
  const walk = (dir) => {
    for (const name of readdirSync(dir)) {
      const p = join(dir, name);
      if (statSync(p).isDirectory()) { walk(p); continue; }
      const top = relative(root, p).split(/[\\/]/)[0];
      const group = top === 'simd-mt' || top === 'plain' ? top : 'shared';
      const body = readFileSync(p);
      const g = (groups[group] ??= { bytes: 0, gzip: 0, files: {} });
      const z = gzipSync(body, { level: 9 }).length;
      g.bytes += body.length;
      g.gzip += z;
      if (group !== 'shared') g.files[name] = { bytes: body.length, gzip: z };
    }
  };
  walk(root);
  const total = Object.values(groups).reduce((a, g) => ({ bytes: a.bytes + g.bytes, gzip: a.gzip + g.gzip }), { bytes: 0, gzip: 0 });
  return { total, groups };
}

const mb = (n) => (n / 1048576).toFixed(2) + ' MiB';
const pad = (s, n) => String(s).padEnd(n);
const lpad = (s, n) => String(s).padStart(n);

async function main() {
  const o = parseArgs(process.argv.slice(2));
  const site = resolve(o.site);
  const need = (p, what) => { try { statSync(p); } catch { throw new Error(`${p} is missing: ${what}`); } };
  need(join(site, 'bench.html'), 'build the site first (make web), or give --site');
  need(o.native, 'build the native thirdeye first (make build), or give --native');
  const server = await serve(site, { isolate: true });
  const { browser, close } = await launch({ jsFlags: o['js-flags'] });
  const results = [];
  try {
    for (const size of o.sizes) {
      const per = { native: [] };
      for (const v of o.variants) per[v] = [];
      for (let r = 0; r < o.rounds; ++r) {
        per.native.push(runNative(o, size));
        for (const v of o.variants) per[v].push(await runPage(o, browser, server.url, v, size));
        process.stderr.write(`${size.join('x')} round ${r + 1}/${o.rounds}: ` +
          Object.entries(per).map(([k, xs]) => `${k} ${xs.at(-1).median_ms.toFixed(2)} ms`).join(', ') + '\n');
      }
      const row = { size, native: null, wasm: {} };
      const summarise = (xs) => ({ median_ms: median(xs.map((x) => x.median_ms)),
        round_medians_ms: xs.map((x) => x.median_ms), markers_per_frame: xs[0].markers });
      row.native = summarise(per.native);
      for (const v of o.variants) {
        row.wasm[v] = summarise(per[v]);
        row.wasm[v].ratio = row.wasm[v].median_ms / row.native.median_ms;
        if (row.wasm[v].markers_per_frame !== row.native.markers_per_frame)
          row.wasm[v].warning = `markers per frame ${row.wasm[v].markers_per_frame}, native ${row.native.markers_per_frame}`;
      }
      results.push(row);
    }
  } finally {
    await close();
    await server.close();
  }

  const size = siteSize(site);
  const version = execFileSync(o.native, ['--version'], { encoding: 'utf8' }).trim();
  console.log(`Tracking per frame (median of ${o.rounds} rounds of ${o.frames} frames each, ` +
    `warmup ${o.warmup}; bench case "tracking", ${o.objects} object(s)` +
    `${o.pixelformat ? `, input.pixelformat ${o.pixelformat}` : ''}); ${version}`);
  const head = ['size', 'native ms', ...o.variants.flatMap((v) => [`${v} ms`, `${v} ×`]), 'markers'];
  console.log('| ' + head.join(' | ') + ' |');
  console.log('|' + head.map(() => '---').join('|') + '|');
  for (const r of results) {
    const cells = [r.size.join('x'), r.native.median_ms.toFixed(2),
      ...o.variants.flatMap((v) => [r.wasm[v].median_ms.toFixed(2), r.wasm[v].ratio.toFixed(2) + '×']),
      r.native.markers_per_frame];
    console.log('| ' + cells.join(' | ') + ' |');
    for (const v of o.variants) if (r.wasm[v].warning) console.log(`  warning: ${v} ${r.size.join('x')}: ${r.wasm[v].warning}`);
  }
  console.log(`\nSite ${site}: ${mb(size.total.bytes)} (${mb(size.total.gzip)} gzipped)`);
  for (const [g, s] of Object.entries(size.groups)) {
    console.log(`  ${pad(g, 8)} ${lpad(mb(s.bytes), 10)} (${lpad(mb(s.gzip), 10)} gzipped)`);
    for (const [f, fs] of Object.entries(s.files))
      console.log(`    ${pad(f, 24)} ${lpad(mb(fs.bytes), 10)} (${lpad(mb(fs.gzip), 10)} gzipped)`);
  }
  if (o.json) {
    writeFileSync(o.json, JSON.stringify({ format: 'thirdeye-web-tracking-ratio 1', native_version: version,
      settings: { frames: o.frames, warmup: o.warmup, objects: o.objects, rounds: o.rounds,
        pixelformat: o.pixelformat || null },
      results, site: size }, null, 2) + '\n');
    console.log(`wrote ${o.json}`);
  }
}

main().catch((e) => { console.error(`tracking-ratio: ${e.message}`); process.exit(1); });
