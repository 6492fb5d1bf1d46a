// The compare view: the open problem planned in two modes, their final pictures side by side,
// what the two searches did differently (GET /diff), and the paper's figure of both paths.
import { api, query, enc } from './api.js';

const $ = (id) => document.getElementById(id);

async function planAndWait(body, onProgress) {
  const r = await api.plan(body);
  for (;;) {
    const info = await api.trace(r.id);
    onProgress(info);
    if (!info.growing) return info;
    await new Promise((res) => setTimeout(res, 300));
  }
}

export function setupCompare(app, { status }) {
  for (const [id, mode] of [['compare-a', 'sh'], ['compare-b', 'gegrh']]) {
    const sel = $(id);
    sel.replaceChildren(...app.meta.modes.map((m) => {
      const o = document.createElement('option');
      o.value = m.name;
      o.textContent = m.name.toUpperCase();
      return o;
    }));
    sel.value = mode;
  }
  $('compare-form').addEventListener('submit', async (event) => {
    event.preventDefault();
    const { dataset, problem } = app.view;
    const modes = [$('compare-a').value, $('compare-b').value];
    const hypotheses = Number(document.getElementById('hypotheses').value);
    const timeLimit = Number(document.getElementById('time-limit').value);
    const line = $('compare-status');
    line.textContent = `planning ${problem} in ${modes.join(' and ')}…`;
    try {
      const infos = await Promise.all(modes.map((mode) => planAndWait(
        { dataset, problem, mode, timeLimit, hypotheses },
        (i) => { line.textContent = `${i.id}: ${i.phase}, ${i.events} events`; })));
      line.textContent = `${infos[0].id} and ${infos[1].id}`;
      $('compare-results').classList.remove('hidden');
      $('bench-results').classList.add('hidden');
      $('compare-title').textContent = `${problem}: ${modes.map((m) => m.toUpperCase()).join(' and ')}, ${hypotheses} maps`;
      $('compare-images').replaceChildren(...infos.map((info, i) => {
        const fig = document.createElement('figure');
        const img = document.createElement('img');
        img.src = `/api/v1/traces/${enc(info.id)}/snapshot.png${query({ step: Math.max(0, info.events - 1), width: 960, panels: '0' })}`;
        img.alt = `${modes[i]} at its last step`;
        const cap = document.createElement('figcaption');
        cap.textContent = `${modes[i].toUpperCase()}: ${info.result ? info.result.status : info.phase}`;
        fig.append(img, cap);
        return fig;
      }));
      const d = await api.diff(infos[0].id, infos[1].id);
      const rows = [
        ['expansions', `${d.a.expansions} / ${d.b.expansions}`],
        ['distinct states', `${d.a.distinctExpanded} / ${d.b.distinctExpanded} (${d.commonExpanded} common)`],
        ['only in one', `${d.a.onlyHere} / ${d.b.onlyHere}`],
        ['first divergence', d.firstDivergingExpansion === null ? 'none' : `expansion ${d.firstDivergingExpansion}`],
        ['path', d.sameSolutionPath ? 'the same' : 'different'],
        ['drive time', `${d.a.solution ? d.a.solution.primaryDuration.toFixed(2) : '—'} / ${d.b.solution ? d.b.solution.primaryDuration.toFixed(2) : '—'} s`],
      ];
      $('compare-diff').replaceChildren(...rows.flatMap(([k, v]) => {
        const dt = document.createElement('dt');
        dt.textContent = k;
        const dd = document.createElement('dd');
        dd.textContent = v;
        return [dt, dd];
      }));
      $('compare-figure').src = `/api/v1/datasets/${enc(dataset)}/problems/${enc(problem)}/figure.png${query({
        modes: modes.join(','), hypotheses, timeLimit: Math.min(timeLimit, 5), width: 1600 })}`;
    } catch (e) {
      line.textContent = '';
      status(e.message, true);
    }
  });
}
