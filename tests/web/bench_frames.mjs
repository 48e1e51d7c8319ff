// Loads a site in headless Chromium (software GL) at 1280x800 and prints JSON: time to the first
// frame and to the full model since navigation start (ms), and the median frame time over
// FRAMES animation frames of each level alone (?level=) while the view turns.
//   node tests/web/bench_frames.mjs SITE_DIR [--frames 60]
import path from 'node:path';

import { launch, serve } from './_browser.mjs';

const args = process.argv.slice(2);
const siteDir = path.resolve(args[0]);
const frames = Number(args[args.indexOf('--frames') + 1] || 60) || 60;
const { server, origin } = await serve(siteDir);
const browser = await launch(1280, 800);
const out = {};
async function median(page) {
  return page.evaluate(async (n) => {
    const r = window.reliquary;
    const eye = r.eye();
    const times = [];
    let last = performance.now();
    for (let i = 0; i < n; i++) {
      const a = 2 * Math.PI * i / n;
      r.setView(eye, [Math.cos(a), -0.1, Math.sin(a)]);
      await new Promise((res) => requestAnimationFrame(res));
      const now = performance.now(); times.push(now - last); last = now;
    }
    times.sort((x, y) => x - y);
    return { median_frame_ms: times[Math.floor(n / 2)], triangles: r.state.triangles, level: r.state.level };
  }, frames);
}
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  await page.goto(origin + 'index.html');  // as a visitor: first level, then the full model
  await page.waitForFunction('window.reliquary && window.reliquary.state.ready', { timeout: 600000, polling: 20 });
  out.first_frame_ms = await page.evaluate('window.reliquary.state.firstFrameMs');
  const nLevels = await page.evaluate('window.reliquary.site.levels.length');
  if (nLevels > 1) {
    await page.waitForFunction('window.reliquary.state.level === "full"', { timeout: 1200000, polling: 50 });
    out.full_ms = await page.evaluate('window.reliquary.state.fullMs');
  }
  out.levels = [];
  for (const level of nLevels > 1 ? ['web', 'full'] : ['full']) {  // each level alone: no loading in the frames
    await page.goto(origin + 'index.html?level=' + level);
    await page.waitForFunction('window.reliquary && window.reliquary.state.ready', { timeout: 1200000, polling: 50 });
    out.levels.push(await median(page));
  }
} finally {
  await browser.close();
  server.close();
}
console.log(JSON.stringify(out));
