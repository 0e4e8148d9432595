// Launches Debian's headless Chromium through puppeteer-core with the flags
// docs/platform-notes.md measured (WebGL2 on SwiftShader, no network
// services, a fresh profile) and, when asked, a fake camera playing a .y4m.
import puppeteer from 'puppeteer-core';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

export const CHROMIUM = process.env.THIRDEYE_CHROMIUM ?? '/usr/bin/chromium';

// camera: path of a .y4m the fake device plays; grant: whether the camera
// permission prompt is answered yes (--use-fake-ui-for-media-stream) or the
// permission is denied through the DevTools protocol. jsFlags: V8's flags
// (--js-flags), e.g. '--no-liftoff' to run optimised wasm from the start.
export async function launch({ camera = null, grant = true, width = 1280, height = 800,
  jsFlags = '' } = {}) {
  const profile = mkdtempSync(join(tmpdir(), 'thirdeye-chromium-'));
  const args = [
    '--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--no-first-run', '--disable-quic', `--user-data-dir=${profile}`,
    `--window-size=${width},${height}`,
    // Hidden tabs keep their timers and frames (a test hides one on purpose).
    '--disable-background-timer-throttling', '--disable-renderer-backgrounding',
  ];
  if (jsFlags) args.push(`--js-flags=${jsFlags}`);
  if (camera) {
    args.push('--use-fake-device-for-media-stream', `--use-file-for-fake-video-capture=${camera}`);
    if (grant) args.push('--use-fake-ui-for-media-stream');
  }
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM, headless: true, args, defaultViewport: { width, height },
    userDataDir: profile, protocolTimeout: 120000,
  });
  const close = async () => {
    await browser.close().catch(() => {});
    rmSync(profile, { recursive: true, force: true });
  };
  return { browser, close };
}

// A page that records console errors, page errors and failed requests;
// `beforeLoad` runs in the page before its own scripts.
export async function openPage(browser, url, { denyCamera = false, beforeLoad = null } = {}) {
  if (denyCamera) {
    // Permissions not listed are denied: the camera prompt answers "block".
    await browser.defaultBrowserContext().overridePermissions(new URL(url).origin, []);
  }
  const page = await browser.newPage();
  const log = { errors: [], messages: [], failed: [] };
  page.on('console', (m) => {
    log.messages.push(`${m.type()}: ${m.text()}`);
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => log.failed.push(r.url()));
  page.on('response', (r) => { if (r.status() >= 400) log.failed.push(`${r.status()} ${r.url()}`); });
  if (beforeLoad) await page.evaluateOnNewDocument(beforeLoad);
  await page.goto(url, { waitUntil: 'load' });
  return { page, log };
}
