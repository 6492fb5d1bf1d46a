// The time from a scrub in the web inspector to the new picture on screen, in headless Chromium
// against a running server (bench_server starts one and runs this through bench_scrub.sh).
//   node bench_scrub.mjs URL TRACE_ID
// Three scrubs, each timed from the scrubber's input event to the picture decoded in the page:
//   - single moves to steps never shown before (the server renders each);
//   - single moves back to steps shown before (the browser's cache answers);
//   - a drag: an input event every 16 ms for 3 s; pictures shown per second during the drag (the
//     page skips the steps it cannot show in time), and the lag from the last move to its picture.
import { launch, waitShown } from './browser.mjs';

const [url, trace] = process.argv.slice(2);
if (!url || !trace) {
  console.error('usage: node bench_scrub.mjs URL TRACE_ID');
  process.exit(2);
}

const pct = (v, p) => {
  const s = [...v].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.max(0, Math.ceil((p / 100) * s.length) - 1))];
};
const line = (name, v) => console.log(`  ${name.padEnd(40)} ${String(v.length).padStart(4)} scrubs   p50 ${pct(v, 50).toFixed(1).padStart(7)} ms   p99 ${pct(v, 99).toFixed(1).padStart(7)} ms`);

// Moves the scrubber to k in the page and resolves with the ms until its picture is on screen.
function scrubTo(page, k) {
  return page.evaluate((step) => new Promise((resolve) => {
    const snap = window.hyposcopeSnapshots;
    const s = document.getElementById('scrubber');
    const t0 = performance.now();
    const done = (t) => {
      if (t.step !== step) return;
      snap.listeners.splice(snap.listeners.indexOf(done), 1);
      resolve(t.error ? -1 : t.shownAt - t0);
    };
    snap.onShown(done);
    s.value = String(step);
    s.dispatchEvent(new Event('input', { bubbles: true }));
  }), k);
}

const browser = await launch();
try {
  const page = await browser.context.newPage();
  await page.goto(`${url}/?trace=${encodeURIComponent(trace)}&step=0`);
  await page.waitForSelector('body[data-ready="true"]');
  await waitShown(page, 0);
  const width = await page.evaluate(() => document.getElementById('snapshot').naturalWidth);
  const height = await page.evaluate(() => document.getElementById('snapshot').naturalHeight);
  const last = await page.$eval('#scrubber', (e) => Number(e.max));
  console.log(`  page picture ${width}x${height} (the space above the timeline), trace of ${last + 1} events`);

  const fresh = [];
  const steps = [];
  for (let i = 1; i <= 30; i += 1) steps.push(Math.round((i * 7919 * 13) % last));
  for (const k of steps) fresh.push(await scrubTo(page, k));
  line('to a step not shown before (rendered)', fresh.filter((x) => x >= 0));
  const again = [];
  for (const k of steps.slice(0, 20)) again.push(await scrubTo(page, k));
  line('back to a step shown before (cached)', again.filter((x) => x >= 0));

  // The drag: input events at 60 Hz from one end of the trace towards the other.
  const drag = await page.evaluate(({ lastStep }) => new Promise((resolve) => {
    const snap = window.hyposcopeSnapshots;
    const s = document.getElementById('scrubber');
    const shownBefore = snap.timings.length;
    const t0 = performance.now();
    let i = 0;
    const moves = 180;
    const timer = setInterval(() => {
      i += 1;
      const k = Math.round((lastStep * i) / (moves + 7));
      s.value = String(k);
      s.dispatchEvent(new Event('input', { bubbles: true }));
      if (i < moves) return;
      clearInterval(timer);
      const lastMove = performance.now();
      const finalStep = k;
      const wait = () => {
        if (snap.shown && snap.shown.includes(`step=${finalStep}&`) && !snap.loading) {
          const shown = snap.timings.slice(shownBefore);
          const end = shown[shown.length - 1].shownAt;
          resolve({ pictures: shown.length, seconds: (lastMove - t0) / 1000, lag: end - lastMove });
        } else {
          setTimeout(wait, 2);
        }
      };
      wait();
    }, 16);
  }), { lastStep: last });
  console.log(`  drag, 180 moves in ${drag.seconds.toFixed(1)} s: ${drag.pictures} pictures shown ` +
              `(${(drag.pictures / drag.seconds).toFixed(1)} per second), the last ${drag.lag.toFixed(0)} ms after the last move`);
} finally {
  await browser.close();
}
