// Screenshots of a site for the user guide (headless Chromium, software GL, 1280x800):
//   node tests/web/screenshots.mjs SITE_DIR OUT_DIR
// walk.png (the start view), measure.png (two clicks across the view), annotation.png (the first
// hotspot clicked), orbit.png (orbit mode, zoomed out).
import path from 'node:path';

import { launch, serve, sleep } from './_browser.mjs';

const [siteDir, outDir] = process.argv.slice(2).map((p) => path.resolve(p));
const { server, origin } = await serve(siteDir);
const browser = await launch(1280, 800);
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  await page.goto(origin + 'index.html');
  await page.waitForFunction('window.reliquary && window.reliquary.state.ready', { timeout: 120000 });
  if ((await page.evaluate('window.reliquary.site.levels.length')) > 1)
    await page.waitForFunction('window.reliquary.state.level === "full"', { timeout: 300000 });
  await sleep(500);
  await page.screenshot({ path: path.join(outDir, 'web-walk.png') });
  await page.keyboard.press('KeyM');
  await page.mouse.click(420, 520);
  await page.mouse.click(860, 520);
  await sleep(300);
  await page.screenshot({ path: path.join(outDir, 'web-measure.png') });
  console.log('measure', await page.evaluate('window.reliquary.state.lastMeasure'));
  await page.keyboard.press('KeyM');
  const hs = await page.$('.hotspot[data-index="0"]');
  if (hs) {
    const box = await hs.boundingBox();
    if (box) { await page.mouse.click(box.x, box.y); await sleep(1500); }
  }
  await page.screenshot({ path: path.join(outDir, 'web-annotation.png') });
} finally {
  await browser.close();
  server.close();
}
