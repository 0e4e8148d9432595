// A static file server for the e2e tests: serves a folder on 127.0.0.1 with
// the headers WASM threads need (COOP/COEP make the page crossOriginIsolated),
// or without them (`isolate: false`) to test the plain fallback; `files`
// adds files that are not in the folder ({'/x/bad.yml': 'text'}). Also runs
// alone: `node serve.mjs out/web [port]`.
import { createServer } from 'node:http';
import { readFile, stat } from 'node:fs/promises';
import { extname, join, normalize, resolve, sep } from 'node:path';
import { pathToFileURL } from 'node:url';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.wasm': 'application/wasm',
  '.png': 'image/png',
  '.svg': 'image/svg+xml',
  '.plf': 'text/plain; charset=utf-8',
  '.yml': 'text/plain; charset=utf-8',
  '.yaml': 'text/plain; charset=utf-8',
  '.xml': 'text/xml; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

export function serve(root, { port = 0, isolate = true, log = null, files = {} } = {}) {
  const base = resolve(root);
  const server = createServer(async (req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let path = normalize(join(base, decodeURIComponent(url.pathname)));
    if (path !== base && !path.startsWith(base + sep)) {
      res.writeHead(403).end();
      return;
    }
    const headers = { 'Cache-Control': 'no-store', 'Cross-Origin-Resource-Policy': 'same-origin' };
    if (isolate) {
      headers['Cross-Origin-Opener-Policy'] = 'same-origin';
      headers['Cross-Origin-Embedder-Policy'] = 'require-corp';
    }
    if (Object.hasOwn(files, url.pathname)) {
      headers['Content-Type'] = TYPES[extname(url.pathname).toLowerCase()] ?? 'application/octet-stream';
      res.writeHead(200, headers).end(files[url.pathname]);
      return;
    }
    try {
      if ((await stat(path)).isDirectory()) path = join(path, 'index.html');
      const body = await readFile(path);
      headers['Content-Type'] = TYPES[extname(path).toLowerCase()] ?? 'application/octet-stream';
      res.writeHead(200, headers).end(body);
      log?.(`200 ${url.pathname}`);
    } catch {
      if (url.pathname === '/favicon.ico') { // the browser asks, the site need not have one
        res.writeHead(204, headers).end();
        return;
      }
      res.writeHead(404, { ...headers, 'Content-Type': 'text/plain' }).end('not found\n');
      log?.(`404 ${url.pathname}`);
    }
  });
  return new Promise((ok, fail) => {
    server.once('error', fail);
    server.listen(port, '127.0.0.1', () => {
      ok({ url: `http://127.0.0.1:${server.address().port}/`, close: () => new Promise((c) => server.close(c)) });
    });
  });
}

if (import.meta.url === pathToFileURL(process.argv[1]).href) {
  const s = await serve(process.argv[2] ?? '.', { port: Number(process.argv[3] ?? 8080), log: console.log });
  console.log(`serving ${resolve(process.argv[2] ?? '.')} at ${s.url} (COOP/COEP set)`);
}
