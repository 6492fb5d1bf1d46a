// Debian's Chromium, headless, driven by playwright-core: shared by the end-to-end tests and
// bench/bench_scrub.mjs. Without the background-networking flags Chromium tries to reach Google's
// services, and a closed network refuses it.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.HYPOSCOPE_CHROMIUM || '/usr/bin/chromium';

export const CHROMIUM_ARGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
];

// A browser context with a fresh profile folder; close() removes the folder too.
export async function launch() {
  const profile = mkdtempSync(join(tmpdir(), 'hyposcope-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: CHROMIUM_ARGS,
    viewport: { width: 1400, height: 900 },
  });
  return {
    context,
    async close() {
      await context.close();
      rmSync(profile, { recursive: true, force: true });
    },
  };
}

// Waits until the page's snapshot view shows a picture whose URL holds `step=K&`.
export async function waitShown(page, step, timeout = 30000) {
  await page.waitForFunction((k) => {
    const s = window.hyposcopeSnapshots;
    return s && s.shown && s.shown.includes(`step=${k}&`) && !s.loading;
  }, step, { timeout });
}

// A hash of the pixels on screen in the snapshot image (same origin, so the canvas is readable).
export async function pixelHash(page) {
  return page.evaluate(() => {
    const img = document.getElementById('snapshot');
    const c = document.createElement('canvas');
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const data = g.getImageData(0, 0, c.width, c.height).data;
    let h = 2166136261;
    for (let i = 0; i < data.length; i += 1) {
      h ^= data[i];
      h = Math.imul(h, 16777619) >>> 0;
    }
    return `${c.width}x${c.height}:${h.toString(16)}`;
  });
}
