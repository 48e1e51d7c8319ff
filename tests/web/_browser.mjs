// Shared by the web tests and benchmarks: a loopback static server for one site folder and a
// headless Chromium (software GL: SwiftShader through ANGLE) driven by puppeteer-core.
import { createRequire } from 'node:module';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
export const webDir = path.resolve(here, '../../addon/reliquary/web');
export const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

const types = { '.html': 'text/html', '.js': 'text/javascript', '.json': 'application/json', '.glb': 'model/gltf-binary' };

export async function serve(siteDir) {
  siteDir = path.resolve(siteDir);
  const server = http.createServer((req, res) => {
    const rel = decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/^\/+/, '') || 'index.html';
    const file = path.join(siteDir, rel);
    if (!file.startsWith(siteDir) || !fs.existsSync(file) || !fs.statSync(file).isFile()) { res.writeHead(404); res.end(); return; }
    res.writeHead(200, { 'Content-Type': types[path.extname(file)] || 'application/octet-stream', 'Content-Length': fs.statSync(file).size });
    fs.createReadStream(file).pipe(res);
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  return { server, origin: `http://127.0.0.1:${server.address().port}/` };
}

export async function launch(width = 1280, height = 800, extraArgs = []) {
  const require = createRequire(path.join(webDir, 'package.json'));
  const puppeteer = require('puppeteer-core');
  return puppeteer.launch({
    executablePath: chromiumPath,
    headless: true,
    protocolTimeout: 1800000,  // frames of a 2.5 M-triangle model in software GL take seconds
    args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
      '--disable-background-networking', '--disable-component-update', '--no-first-run', '--mute-audio',
      `--window-size=${width},${height}`, ...extraArgs],
  });
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
