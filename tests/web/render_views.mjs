// Renders a site from given views (headless Chromium, software GL) and writes each frame's raw
// RGBA (bottom row first) for image comparisons:
//   node tests/web/render_views.mjs SITE_DIR VIEWS.json OUT_PREFIX [--level web|full] [--size 960x600]
// VIEWS.json: [{eye: [x, y, z], direction: [x, y, z]}] in the site's glTF frame; writes
// OUT_PREFIX_<i>.rgba and prints JSON {width, height, views}.
import fs from 'node:fs';
import path from 'node:path';

import { launch, serve } from './_browser.mjs';

const args = process.argv.slice(2);
const [siteDir, viewsPath, prefix] = args;
const opt = (n, d) => { const i = args.indexOf(n); return i >= 0 ? args[i + 1] : d; };
const level = opt('--level', null);
const [w, h] = opt('--size', '960x600').split('x').map(Number);
const views = JSON.parse(fs.readFileSync(viewsPath, 'utf8'));
const { server, origin } = await serve(path.resolve(siteDir));
const browser = await launch(w, h);
let out = {};
try {
  const page = await browser.newPage();
  await page.setViewport({ width: w, height: h });
  await page.goto(origin + 'index.html' + (level ? '?level=' + level : ''));
  await page.waitForFunction('window.reliquary && window.reliquary.state.ready', { timeout: 300000 });
  for (let i = 0; i < views.length; i++) {
    const px = await page.evaluate((v) => { window.reliquary.setView(v.eye, v.direction); return window.reliquary.pixels(); }, views[i]);
    fs.writeFileSync(`${prefix}_${i}.rgba`, Buffer.from(px.rgba, 'base64'));
    out = { width: px.width, height: px.height, views: views.length, level: await page.evaluate('window.reliquary.state.level') };
  }
} finally {
  await browser.close();
  server.close();
}
console.log(JSON.stringify(out));
