// Opens a site from file:// (no server) in headless Chromium, with the given extra Chromium flags:
//   node tests/web/file_url.mjs SITE_DIR [--flag=...]...
// Prints one JSON line {ready, level, first_frame_ms, errors, requests (non-file URLs)}; exit 0.
import path from 'node:path';
import { pathToFileURL } from 'node:url';

import { launch } from './_browser.mjs';

const [siteDir, ...flags] = process.argv.slice(2);
const url = pathToFileURL(path.join(path.resolve(siteDir), 'index.html')).href;
const browser = await launch(960, 600, flags);
const out = { url, flags, errors: [], requests: [] };
try {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error') out.errors.push(m.text()); });
  page.on('pageerror', (e) => out.errors.push(String(e)));
  page.on('request', (r) => { if (!r.url().startsWith('file:') && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) out.requests.push(r.url()); });
  await page.goto(url, { waitUntil: 'load' });
  try {
    await page.waitForFunction('window.reliquary && window.reliquary.state.ready', { timeout: 60000 });
    out.ready = true;
  } catch (e) {
    out.ready = false;
  }
  const levels = await page.evaluate('window.reliquary ? window.reliquary.site.levels.length : 0');
  if (out.ready && levels > 1) {
    try { await page.waitForFunction('window.reliquary.state.level === "full"', { timeout: 60000 }); } catch (e) { /* reported below */ }
  }
  out.level = await page.evaluate('window.reliquary ? window.reliquary.state.level : null');
  out.first_frame_ms = await page.evaluate('window.reliquary ? window.reliquary.state.firstFrameMs : null');
  out.page_errors = await page.evaluate('window.reliquary ? window.reliquary.state.errors : null');
} finally {
  await browser.close();
}
console.log(JSON.stringify(out));
