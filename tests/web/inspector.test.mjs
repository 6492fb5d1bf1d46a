// End-to-end test of the web inspector in headless Chromium against a running server
// (HYPOSCOPE_URL; tests/web/run.sh starts one on a free port): plan a demo problem in GEGRH, scrub
// to the end, step back, toggle layers, follow a copied link, and the key map of docs/shortcuts.md.
// Screenshots go to HYPOSCOPE_WEB_OUTPUT.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { launch, pixelHash, waitShown } from './browser.mjs';

const BASE = process.env.HYPOSCOPE_URL;
const OUT = process.env.HYPOSCOPE_WEB_OUTPUT || join(dirname(fileURLToPath(import.meta.url)), 'output');
const SOURCE = process.env.HYPOSCOPE_SOURCE_DIR || join(dirname(fileURLToPath(import.meta.url)), '..', '..');
assert.ok(BASE, 'HYPOSCOPE_URL must name the server to test');
mkdirSync(OUT, { recursive: true });

let browser;
const pageErrors = [];

before(async () => { browser = await launch(); });
after(async () => { if (browser) await browser.close(); });

async function openPage(url) {
  const page = await browser.context.newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(m.text()); });
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  return page;
}

const stepOf = (page) => page.$eval('#step', (e) => Number(e.value));
const lastStep = (page) => page.$eval('#scrubber', (e) => Number(e.max));

test('plan GEGRH, scrub, step back, toggle layers, follow the link', async () => {
  const page = await openPage(`${BASE}/`);
  await page.selectOption('#dataset', 'demo');
  await page.selectOption('#problem', 'demo-d00_c05');
  await page.selectOption('#mode', 'gegrh');
  await page.fill('#hypotheses', '2');
  await page.fill('#time-limit', '10');
  await page.click('#plan');
  // The plan runs on the server; the page polls until the trace has ended.
  await page.waitForSelector('body[data-trace="ended"]', { timeout: 60000 });
  assert.match(await page.textContent('#status'), /finished/);
  const last = await lastStep(page);
  assert.ok(last > 1000, `the trace has ${last + 1} events`);

  // Scrub: drag the scrubber's thumb from the start to past its right end.
  await page.keyboard.press('Home');
  await waitShown(page, 0);
  const first = await pixelHash(page);
  const box = await page.locator('#scrubber').boundingBox();
  await page.mouse.move(box.x + 4, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2, { steps: 5 });
  await page.mouse.move(box.x + box.width + 40, box.y + box.height / 2, { steps: 5 });
  await page.mouse.up();
  assert.equal(await stepOf(page), last);
  await waitShown(page, last);
  const end = await pixelHash(page);
  assert.notEqual(end, first, 'the last step looks different from the first');

  // The final path: the state says there is a solution, and hiding the solution layer changes
  // the picture (so it was drawn).
  await page.click('.tabs [data-tab="state"]');
  await page.waitForFunction(() => document.getElementById('state-summary').dataset.solution === 'yes', null, { timeout: 20000 });
  const summary = await page.textContent('#state-summary');
  assert.match(summary, /solution\s*cost/);
  await page.click('.tabs [data-tab="layers"]');
  await page.uncheck('#layer-toggles input[data-layer="solution"]');
  await page.waitForFunction(() => window.hyposcopeSnapshots.shown.includes('hidden=solution'), null, { timeout: 20000 });
  assert.notEqual(await pixelHash(page), end, 'hiding the solution changed the picture');
  await page.check('#layer-toggles input[data-layer="solution"]');
  await waitShown(page, last);
  assert.equal(await pixelHash(page), end);
  await page.click('.tabs [data-tab="state"]');
  await page.waitForFunction(() => document.getElementById('state-summary').dataset.solution === 'yes', null, { timeout: 20000 });
  await page.screenshot({ path: join(OUT, 'inspector_final.png') });
  // The picture fills the space above the timeline (up to the 32 px rounding and the padding).
  const fit = await page.evaluate(() => {
    const img = document.getElementById('snapshot').getBoundingClientRect();
    const view = document.getElementById('view').getBoundingClientRect();
    const timeline = document.getElementById('timeline').getBoundingClientRect();
    return { w: img.width, h: img.height, spaceW: view.width, spaceH: timeline.top - view.top };
  });
  assert.ok(fit.w > fit.spaceW - 56 && fit.h > fit.spaceH - 56, `the picture fills its space: ${JSON.stringify(fit)}`);
  await page.click('.tabs [data-tab="layers"]');

  // Step back with the key.
  await page.keyboard.press('ArrowLeft');
  assert.equal(await stepOf(page), last - 1);
  await waitShown(page, last - 1);

  // Toggle a layer: the search tree off.
  const beforeToggle = await pixelHash(page);
  await page.uncheck('#layer-toggles input[data-layer="expansions"]');
  await page.waitForFunction(() => window.hyposcopeSnapshots.shown.includes('hidden=expansions'), null, { timeout: 20000 });
  const toggled = await pixelHash(page);
  assert.notEqual(toggled, beforeToggle, 'hiding the search tree changed the picture');
  await page.screenshot({ path: join(OUT, 'inspector_gegrh.png') });

  // Copy the link and open it in a new page: the same view.
  await page.click('.tabs [data-tab="state"]');
  await page.click('#copy-link');
  const link = await page.inputValue('#share-link');
  assert.match(link, /trace=/);
  assert.match(link, /step=/);
  assert.match(link, /hidden=expansions/);
  const again = await openPage(link);
  await waitShown(again, last - 1);
  assert.equal(await stepOf(again), last - 1);
  assert.equal(await again.isChecked('#layer-toggles input[data-layer="expansions"]'), false);
  assert.equal(await again.isChecked('#layer-toggles input[data-layer="solution"]'), true);
  assert.equal(await pixelHash(again), toggled, 'the link shows the same picture');
  await again.screenshot({ path: join(OUT, 'inspector_link.png') });

  // Clicking the picture picks a node.
  await again.click('#snapshot', { position: { x: 300, y: 200 } });
  await again.waitForFunction(() => document.getElementById('node-details').children.length > 0, null, { timeout: 20000 });
  await again.close();
  await page.close();
  assert.deepEqual(pageErrors, []);
});

test('the help lists exactly the key map of docs/shortcuts.md, and keys move', async () => {
  const doc = readFileSync(join(SOURCE, 'docs', 'shortcuts.md'), 'utf8');
  const clean = (s) => s.replace(/`/g, '').trim();
  const expected = doc.split('\n').filter((l) => l.startsWith('| `'))
    .map((l) => l.split('|').slice(1, 3).map(clean));
  assert.ok(expected.length >= 20);
  const page = await openPage(`${BASE}/`);
  const rows = await page.$$eval('#help-keys tr', (trs) => trs.map((tr) => [...tr.children].map((td) => td.textContent)));
  assert.deepEqual(rows, expected);

  // Open the plan made above and move with the keys.
  const trace = await page.$eval('#trace', (s) => [...s.options].map((o) => o.value).find((v) => v.includes('gegrh')));
  assert.ok(trace, 'the GEGRH trace is listed');
  await page.selectOption('#trace', trace);
  await page.waitForSelector('body[data-trace="ended"]', { timeout: 30000 });
  await waitShown(page, 0);
  const last = await lastStep(page);
  await page.keyboard.press('End');
  assert.equal(await stepOf(page), last);
  await page.keyboard.press('Home');
  assert.equal(await stepOf(page), 0);
  await page.keyboard.press('PageDown');
  assert.equal(await stepOf(page), 1000);
  // S / Shift+S: the next / previous solution, as the server's event list has them.
  const from = await stepOf(page);
  const next = await (await fetch(`${BASE}/api/v1/traces/${trace}/events?from=${from + 1}&kinds=solution_improved&limit=2`)).json();
  assert.equal(next.events.length, 2, 'two solutions come after step 1000');
  const [s1, s2] = next.events.map((e) => e.index);
  const stepIs = (k) => page.waitForFunction((x) => Number(document.getElementById('step').value) === x, k, { timeout: 10000 });
  await page.keyboard.press('s');
  await stepIs(s1);
  await page.keyboard.press('s');
  await stepIs(s2);
  await page.keyboard.press('Shift+S');
  await stepIs(s1);
  await page.keyboard.press('?');
  assert.equal(await page.$eval('#help', (d) => d.open), true);
  await page.screenshot({ path: join(OUT, 'inspector_help.png') });
  await page.keyboard.press('Escape');
  await page.close();
  assert.deepEqual(pageErrors, []);
});

// Waits until the URL's region differs from `previous` and the picture of that region is on
// screen with no preview transform left.
function waitRegionShown(page, previous) {
  return page.waitForFunction((prev) => {
    const r = new URL(document.getElementById('share-link').value).searchParams.get('region');
    const s = window.hyposcopeSnapshots;
    const q = `region=${encodeURIComponent(r)}`;
    return r && r !== prev && s.shown && (s.shown.includes(`${q}&`) || s.shown.endsWith(q)) && !s.loading
      && document.getElementById('snapshot').style.transform === '';
  }, previous, { timeout: 20000 });
}

test('the wheel zooms around the pointer, a drag pans, and the link keeps the region', async () => {
  const page = await openPage(`${BASE}/`);
  const trace = await page.$eval('#trace', (s) => [...s.options].map((o) => o.value).find((v) => v.includes('gegrh')));
  await page.selectOption('#trace', trace);
  await page.waitForSelector('body[data-trace="ended"]', { timeout: 30000 });
  await page.keyboard.press('End');
  const last = await lastStep(page);
  await waitShown(page, last);
  const whole = await pixelHash(page);
  const regionOf = async () => new URL(await page.inputValue('#share-link')).searchParams.get('region');
  const box = await page.locator('#snapshot').boundingBox();
  const spanOf = (r) => { const [x0, , x1] = r.split(',').map(Number); return x1 - x0; };
  // The layout of the picture on screen: its URL with snapshot.png replaced by layout.
  const shownLayout = () => page.evaluate(async () => {
    const res = await fetch(window.hyposcopeSnapshots.shown.replace('/snapshot.png', '/layout'));
    return (await res.json()).panels[0];
  });
  const wholePanel = await shownLayout();

  // Zoom in: three notches up over the first panel.
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height * 0.5);
  for (let i = 0; i < 3; i += 1) await page.mouse.wheel(0, -100);
  await waitRegionShown(page, null);
  const zoomed = await regionOf();
  assert.ok(zoomed, 'the link holds the zoomed region');
  const wholeSpan = wholePanel.region[2] - wholePanel.region[0];
  assert.ok(Math.abs(spanOf(zoomed) - wholeSpan / 1.25 ** 3) < 0.02 * wholeSpan, `three notches in: ${wholeSpan} m -> ${zoomed}`);
  assert.notEqual(await pixelHash(page), whole, 'zooming changed the picture');
  await page.screenshot({ path: join(OUT, 'inspector_zoomed.png') });

  // Pan: a drag to the right moves the region to the left by the dragged distance, same span.
  const before = await pixelHash(page);
  const zoomedPanel = await shownLayout();
  const cssToImage = await page.$eval('#snapshot', (i) => i.naturalWidth / i.getBoundingClientRect().width);
  await page.mouse.move(box.x + box.width * 0.25, box.y + box.height * 0.5);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width * 0.25 + 120, box.y + box.height * 0.5, { steps: 6 });
  await page.mouse.up();
  await waitRegionShown(page, zoomed);
  const panned = await regionOf();
  assert.ok(Math.abs(spanOf(panned) - spanOf(zoomed)) < 1e-2 * spanOf(zoomed), `a pan keeps the scale: ${zoomed} -> ${panned}`);
  const shift = Number(zoomed.split(',')[0]) - Number(panned.split(',')[0]);
  const expected = (120 * cssToImage) / zoomedPanel.scale;
  assert.ok(Math.abs(shift - expected) < 0.05 * expected, `a 120 px drag to the right moves the region ${expected} m left: ${shift} m`);
  assert.notEqual(await pixelHash(page), before, 'panning changed the picture');
  const node = await page.$eval('#node-details', (d) => d.children.length);
  assert.equal(node, 0, 'a drag is not a click on a node');

  // The link reproduces the zoomed and panned view.
  const again = await openPage(await page.inputValue('#share-link'));
  await waitShown(again, last);
  const chrome = (p) => p.evaluate(() => ['top', 'view', 'timeline'].map((id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return `${id} ${r.width}x${r.height}`;
  }).join(', '));
  assert.equal(await pixelHash(again), await pixelHash(page), `${await chrome(page)} / ${await chrome(again)}`);
  await again.close();
  await page.close();
  assert.deepEqual(pageErrors, []);
});

test('compare two modes, and the benchmark box plots', async () => {
  const page = await openPage(`${BASE}/?dataset=demo&problem=demo-d00_c02&hypotheses=2`);
  await page.click('.tabs [data-tab="compare"]');
  await page.selectOption('#compare-a', 'sh');
  await page.selectOption('#compare-b', 'gegrh');
  await page.click('#compare-form button[type="submit"]');
  await page.waitForFunction(() => document.getElementById('compare-diff').children.length > 0, null, { timeout: 60000 });
  const diff = await page.textContent('#compare-diff');
  assert.match(diff, /expansions/);
  await page.waitForFunction(() => {
    const imgs = [...document.querySelectorAll('#compare-images img'), document.getElementById('compare-figure')];
    return imgs.length === 3 && imgs.every((i) => i.complete && i.naturalWidth > 0);
  }, null, { timeout: 60000 });
  await page.screenshot({ path: join(OUT, 'inspector_compare.png') });

  await page.click('.tabs [data-tab="bench"]');
  await page.fill('#bench-problems', '2');
  await page.fill('#bench-modes', 'sh,gegrh');
  await page.fill('#bench-time', '0.2');
  await page.click('#bench-form button[type="submit"]');
  await page.waitForFunction(() => {
    const imgs = [...document.querySelectorAll('#bench-plots img')];
    return imgs.length === 2 && imgs.every((i) => i.complete && i.naturalWidth > 0);
  }, null, { timeout: 120000 });
  assert.match(await page.textContent('#bench-status'), /runs/);
  await page.screenshot({ path: join(OUT, 'inspector_bench.png') });
  await page.close();
  assert.deepEqual(pageErrors, []);
});

test('a recorded drive steps by cycle and by event, plays, and its link reopens the cycle', async () => {
  const page = await openPage(`${BASE}/`);
  await page.click('[data-tab="drive"]');
  const drives = await page.$$eval('#drive option', (os) => os.map((o) => o.value).filter(Boolean));
  assert.deepEqual(drives, ['block-gegrh'], 'run.sh recorded one drive');
  await page.selectOption('#drive', 'block-gegrh');
  await page.waitForSelector('body[data-cycle="0"]', { timeout: 30000 });
  await page.waitForSelector('body[data-trace="ended"]', { timeout: 30000 });
  assert.equal(await page.inputValue('#trace'), 'block-gegrh.c0000');
  const cycles = Number(await page.$eval('#drive-cycle', (e) => e.max)) + 1;
  assert.ok(cycles >= 4, `the drive has ${cycles} cycles`);
  // The header's trace list leaves the drive's cycles out, but for the open one.
  const listed = await page.$$eval('#trace option', (os) => os.map((o) => o.value).filter((v) => v.includes('.c0')));
  assert.deepEqual(listed, ['block-gegrh.c0000']);
  const playbackShown = (k) => page.waitForFunction((c) => {
    const img = document.getElementById('drive-playback');
    return img.complete && img.naturalWidth > 0 && img.src.includes(`/cycles/${c}/`);
  }, k, { timeout: 20000 });
  await playbackShown(0);

  // Step 40 of cycle 0, then ] : cycle 1's search at the same step (clamped to its events).
  await page.fill('#step', '40');
  await page.press('#step', 'Enter');
  await waitShown(page, 40);
  await page.evaluate(() => document.activeElement.blur());
  await page.keyboard.press(']');
  await page.waitForSelector('body[data-cycle="1"]', { timeout: 20000 });
  await page.waitForFunction(() => document.getElementById('trace').value === 'block-gegrh.c0001', null, { timeout: 20000 });
  const last1 = await lastStep(page);
  assert.equal(await stepOf(page), Math.min(40, last1));
  await playbackShown(1);
  assert.match(await page.textContent('#drive-cycle-text'), /^cycle 1 of \d+ · t = 0\.5 s/);
  await page.keyboard.press('[');
  await page.waitForSelector('body[data-cycle="0"]', { timeout: 20000 });

  // Play: the cycles advance on their own, one per cycle period; pause stops them.
  await page.click('#drive-play');
  await page.waitForFunction(() => Number(document.body.dataset.cycle) >= 3, null, { timeout: 30000 });
  await page.click('#drive-play');
  const paused = Number(await page.evaluate(() => document.body.dataset.cycle));
  await page.waitForTimeout(1500);
  assert.equal(Number(await page.evaluate(() => document.body.dataset.cycle)), paused, 'pause holds the cycle');
  await waitShown(page, await stepOf(page));
  await page.screenshot({ path: join(OUT, 'inspector_drive.png') });

  // The link names the drive, the cycle and the step.
  const link = await page.inputValue('#share-link');
  assert.match(link, new RegExp(`drive=block-gegrh.*cycle=${paused}`));
  const step = await stepOf(page);
  const again = await openPage(link);
  await again.waitForSelector(`body[data-cycle="${paused}"]`, { timeout: 30000 });
  await waitShown(again, step);
  assert.equal(await again.inputValue('#trace'), `block-gegrh.c${String(paused).padStart(4, '0')}`);
  await again.close();
  await page.close();
  assert.deepEqual(pageErrors, []);
});
