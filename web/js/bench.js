// The benchmark of the chosen dataset: its box plots (path duration, planning time) from the
// latest results, and a small run on request.
import { api, enc } from './api.js';

const $ = (id) => document.getElementById(id);

export function setupBench(app, { status }) {
  let timer = null;
  const show = async () => {
    clearTimeout(timer);
    const d = app.view.dataset;
    if (!d) return;
    try {
      const b = await api.bench(d);
      const line = $('bench-status');
      if (b.running) {
        line.textContent = `benchmark of ${d} running: ${b.progress.runsDone} of ${b.progress.runsTotal} runs`;
        timer = setTimeout(show, 1000);
      } else if (b.results) {
        line.textContent = `${d}: ${b.results.runs} runs (${b.results.modes.join(', ')}; ${b.results.timeLimit} s each), ${b.results.date}`;
      } else {
        line.textContent = `no benchmark results for ${d} yet${b.lastError ? ` (${b.lastError})` : ''}`;
      }
      const shown = !!(b.results && !b.running);
      $('bench-results').classList.toggle('hidden', !shown);
      if (shown) {
        $('compare-results').classList.add('hidden');
        $('bench-results').scrollIntoView({ block: 'nearest' });
      }
      $('bench-title').textContent = b.results ? `${d}, ${b.results.runs} runs` : '';
      $('bench-plots').replaceChildren(...(b.results && !b.running ? Object.entries(b.plots).map(([name, url]) => {
        const img = document.createElement('img');
        img.src = url;
        img.alt = `box plot of ${name}`;
        return img;
      }) : []));
    } catch (e) {
      status(e.message, true);
    }
  };
  document.querySelector('[data-tab="bench"]').addEventListener('click', show);
  $('dataset').addEventListener('change', show);
  $('bench-form').addEventListener('submit', async (event) => {
    event.preventDefault();
    try {
      await api.runBench(app.view.dataset, { problems: Number($('bench-problems').value), modes: $('bench-modes').value,
                                             timeLimit: Number($('bench-time').value) });
      show();
    } catch (e) {
      status(e.message, true);
    }
  });
  return { show, url: (d) => `/api/v1/datasets/${enc(d)}/bench` };
}
