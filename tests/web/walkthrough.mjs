// Drives a walkthrough site in headless Chromium (software GL: SwiftShader) through puppeteer-core.
//   node tests/web/walkthrough.mjs SITE_DIR CHECKS.json [--screenshots DIR]
// CHECKS.json (written by run_web_test.py) gives the known points in the site's frame (glTF, y up).
// Prints one JSON line of results; exits 1 when a check fails, 77 when chromium is missing.
import fs from 'node:fs';
import path from 'node:path';

import { chromiumPath, launch, serve, sleep } from './_browser.mjs';

const args = process.argv.slice(2);
const siteDir = path.resolve(args[0]);
const checks = JSON.parse(fs.readFileSync(args[1], 'utf8'));
const opt = (name) => { const i = args.indexOf(name); return i >= 0 ? args[i + 1] : null; };
const shotDir = opt('--screenshots');
if (!fs.existsSync(chromiumPath)) { console.log(JSON.stringify({ skipped: 'no chromium at ' + chromiumPath })); process.exit(77); }
const { server, origin } = await serve(siteDir);

const results = { checks: {} };
let failed = false;
function check(name, ok, detail) {
  results.checks[name] = { ok: !!ok, ...detail };
  if (!ok) failed = true;
}

const browser = await launch(1280, 800);
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const consoleErrors = [], offMachine = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') consoleErrors.push(m.text()); });
  page.on('pageerror', (e) => consoleErrors.push(String(e)));
  page.on('request', (r) => { requests.push(r.url()); if (!r.url().startsWith(origin) && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) offMachine.push(r.url()); });

  const t0 = Date.now();
  await page.goto(origin + 'index.html', { waitUntil: 'load' });
  await page.waitForFunction('window.reliquary && window.reliquary.state.ready', { timeout: 30000 });
  results.first_frame_ms = await page.evaluate('window.reliquary.state.firstFrameMs');  // since navigation start
  const levels = (await page.evaluate('window.reliquary.site.levels')).length;
  if (levels > 1) await page.waitForFunction('window.reliquary.state.level === "full"', { timeout: 60000 });
  results.full_ms = await page.evaluate('performance.now()');
  await sleep(300);
  const stats = await page.evaluate('window.reliquary.frameStats()');
  check('first_frame_not_blank', stats.colours >= 8 && stats.std > 5, stats);
  if (shotDir) await page.screenshot({ path: path.join(shotDir, 'walk.png') });

  // annotations: the one ahead shows, the one behind does not
  const shown = await page.evaluate(() => [...document.querySelectorAll('.hotspot')].map((e) => e.style.display !== 'none'));
  check('annotations_show', shown.length === checks.annotations_visible.length &&
    shown.every((s, i) => s === checks.annotations_visible[i]), { shown, expected: checks.annotations_visible });

  // measure between two known points on the wall ahead
  await page.keyboard.press('KeyM');
  for (const p of checks.measure) {
    const [x, y] = await page.evaluate((q) => window.reliquary.project(q), p);
    await page.mouse.click(x, y);
  }
  const measured = await page.evaluate('window.reliquary.state.lastMeasure');
  const text = await page.$eval('#measure-result', (e) => e.textContent);
  check('measure_within_1cm', measured !== null && Math.abs(measured - checks.measure_distance) < 0.01,
    { measured, expected: checks.measure_distance, text });
  if (shotDir) await page.screenshot({ path: path.join(shotDir, 'measure.png') });
  await page.keyboard.press('KeyM');

  // hold W: the view moves forward; keep holding: it stops at the wall. Waits count frames and
  // poll positions, not wall time: under load frames are slow and the walk's time step is capped.
  const frames = (n) => page.evaluate((k) => new Promise((res) => { let i = 0; const f = () => (++i >= k ? res() : requestAnimationFrame(f)); requestAnimationFrame(f); }), n);
  const fwd = checks.forward;
  const along = (a, b) => (b[0] - a[0]) * fwd[0] + (b[1] - a[1]) * fwd[1] + (b[2] - a[2]) * fwd[2];
  const start = await page.evaluate('window.reliquary.eye()');
  await page.keyboard.down('KeyW');
  let moving = start;
  for (let i = 0; i < 400 && along(start, moving) <= 0.3; i++) { await sleep(50); moving = await page.evaluate('window.reliquary.eye()'); }
  check('w_moves_view', along(start, moving) > 0.3, { start, moving, moved: along(start, moving) });
  let atWall = moving, still = moving;
  for (let i = 0; i < 200; i++) {  // until 10 frames pass without a millimetre of progress
    atWall = still;
    await frames(10);
    still = await page.evaluate('window.reliquary.eye()');
    if (along(start, still) > 1.0 && Math.abs(along(atWall, still)) < 0.001) break;
  }
  await page.keyboard.up('KeyW');
  results.eye_at_wall = still;
  check('wall_stops', Math.abs(along(atWall, still)) < 0.001 && checks.wall_limit[0] <= along(start, still) && along(start, still) <= checks.wall_limit[1],
    { travelled: along(start, still), limit: checks.wall_limit, last_10_frames: along(atWall, still) });
  check('eye_height_kept', Math.abs(still[1] - checks.eye_y) < 0.05, { eye_y: still[1], expected: checks.eye_y });
  if (shotDir) await page.screenshot({ path: path.join(shotDir, 'wall.png') });

  // click an annotation: fly to it
  const before = await page.evaluate('window.reliquary.eye()');
  await page.keyboard.down('KeyS');  // back off until 1 m from the wall (frames are slow under load)
  for (let i = 0; i < 200 && along(before, await page.evaluate('window.reliquary.eye()')) > -1.0; i++) await sleep(50);
  await page.keyboard.up('KeyS');
  const back = await page.evaluate('window.reliquary.eye()');
  const hs = await page.$('.hotspot[data-index="0"]');
  const box = hs ? await hs.boundingBox() : null;
  if (box) {
    await page.mouse.click(box.x, box.y);  // the dot is centred on the hotspot's anchor
    await sleep(200);
    for (let i = 0; i < 200 && (await page.evaluate('window.reliquary.state.flying')); i++) await sleep(50);
    await frames(5);
  }
  const flown = await page.evaluate('window.reliquary.eye()');
  const target = checks.annotation_position;
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  const note = await page.$eval('#note-title', (e) => e.textContent);
  // the flight stops short of the hotspot (horizontally: 1.2 m, less when it was nearer), at eye height
  const standOff = Math.hypot(Math.min(1.2, Math.max(0.3, dist(back, target) - 0.3)), target[1] - flown[1]);
  check('annotation_click_flies', box && Math.abs(dist(flown, target) - standOff) < 0.05 && dist(back, target) > standOff + 0.1 &&
    note === checks.annotation_label, { before: dist(back, target), after: dist(flown, target), expected: standOff, note });
  if (shotDir) await page.screenshot({ path: path.join(shotDir, 'annotation.png') });

  // touch: the left half of the screen is a joystick (drag up = forward)
  const dirNow = await page.evaluate('window.reliquary.direction()');
  const t0eye = await page.evaluate('window.reliquary.eye()');
  await page.touchscreen.touchStart(200, 600);
  await page.touchscreen.touchMove(200, 480);
  await sleep(500);
  await page.touchscreen.touchEnd();
  const t1eye = await page.evaluate('window.reliquary.eye()');
  const h = Math.hypot(dirNow[0], dirNow[2]);
  const ahead = ((t1eye[0] - t0eye[0]) * dirNow[0] + (t1eye[2] - t0eye[2]) * dirNow[2]) / h;
  check('touch_joystick_moves', ahead > 0.2, { moved: ahead });

  // orbit mode renders too
  await page.keyboard.press('KeyO');
  await page.mouse.move(640, 400); await page.mouse.down(); await page.mouse.move(500, 380, { steps: 5 }); await page.mouse.up();
  await sleep(300);
  const orbitStats = await page.evaluate('window.reliquary.frameStats()');
  check('orbit_renders', orbitStats.std > 5 && (await page.evaluate('window.reliquary.state.mode')) === 'orbit', orbitStats);
  if (shotDir) await page.screenshot({ path: path.join(shotDir, 'orbit.png') });

  check('no_console_errors', consoleErrors.length === 0, { errors: consoleErrors });
  check('no_off_machine_request', offMachine.length === 0 && requests.length > 0, { off_machine: offMachine, requests: requests.length });
  results.wall_seconds = (Date.now() - t0) / 1000;
} catch (err) {
  failed = true;
  results.error = String(err && err.stack ? err.stack : err);
} finally {
  await browser.close();
  server.close();
}
results.ok = !failed;
console.log(JSON.stringify(results));
process.exit(failed ? 1 : 0);
