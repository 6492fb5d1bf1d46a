// The inspector's controller: what is open (a trace, its step, the view), planning and polling a
// live plan, and the one place that turns the view into a snapshot URL. The other modules read
// and change `app` through the functions exported here.
import { api, query, enc } from './api.js';
import { readUrlState, writeUrlState, urlFor } from './url_state.js';
import { installKeys, fillHelp } from './keys.js';
import { SnapshotView } from './snapshot.js';
import { MapView } from './map_view.js';
import { Sidebar } from './sidebar.js';
import { Timeline } from './timeline.js';
import { setupCompare } from './compare.js';
import { setupBench } from './bench.js';
import { setupDrive } from './drive.js';

const $ = (id) => document.getElementById(id);

export const app = {
  meta: null,
  datasets: [],
  view: { dataset: '', problem: '', mode: 'gegrh', hypotheses: '2', trace: '', step: 0, panels: '', hidden: [],
          layers: [], region: '', palette: 'paper', drive: '', cycle: '' },
  info: null,          // GET /traces/{id}
  events: 0,           // events in the open trace so far
  growing: false,
  following: false,    // the step follows the newest event while a plan runs
  finalRegion: '',     // the whole search's region, once the trace has ended
  selected: null,      // {node, context} picked in the picture
  width: 1024,
  height: 768,
};

let snapshot, mapView, sidebar, timeline, drive, pollTimer = null, openToken = 0;

export function status(message, error = false) {
  const s = $('status');
  s.textContent = message;
  s.classList.toggle('error', error);
}

function fail(e) { status(e.message || String(e), true); }

// ---- the view as a snapshot URL

export function viewParams(extra = {}) {
  const v = app.view;
  return { ...sizeParams(), panels: v.panels, hidden: v.hidden.join(','), layers: v.layers.join(','),
           region: v.region || app.finalRegion, palette: v.palette === 'paper' ? '' : v.palette, ...extra };
}

export function snapshotUrl(step, format = 'png', extra = {}) {
  return `/api/v1/traces/${enc(app.view.trace)}/snapshot.${format}${query({ step, ...viewParams(extra) })}`;
}

// The picture fills the view above the timeline: asked for at that size with fit=fill, the server
// widens the region to the area's shape instead of centring the maps in it.
export function sizeParams() {
  return { size: `${app.width}x${app.height}`, fit: 'fill' };
}

function measureSize() {
  const wrap = $('snapshot-wrap');
  const view = $('view');
  const pad = 16;  // the wrap's padding, 0.5rem each side
  const cssW = Math.max(320, wrap.clientWidth - pad);
  const cssH = Math.max(192, view.clientHeight - $('timeline').offsetHeight - pad);
  // Rounded to 32 px so that small resizes keep hitting the cache.
  const cap = app.meta ? app.meta.limits.maxImageSide : 2048;
  app.width = Math.min(cap, Math.max(256, Math.floor(cssW / 32) * 32));
  app.height = Math.min(cap, Math.max(160, Math.floor(cssH / 32) * 32));
  wrap.style.height = `${app.height + pad}px`;
}

// ---- showing a step

export function refresh() {
  const v = app.view;
  const url = writeUrlState(v);
  $('share-link').value = url;
  if (!v.trace || app.events === 0 || !app.info || !app.info.canRender) {
    snapshot.clear();
  } else {
    snapshot.show(snapshotUrl(v.step), v.step);
    $('download-png').href = snapshotUrl(v.step, 'png');
    $('download-svg').href = snapshotUrl(v.step, 'svg');
  }
  $('download-trace').href = v.trace ? `/api/v1/traces/${enc(v.trace)}/file` : '';
  timeline.update();
  sidebar.stepChanged();
}

export function setStep(k, { user = true } = {}) {
  if (app.events === 0) return;
  const step = Math.max(0, Math.min(app.events - 1, Math.round(k)));
  if (user && app.growing) app.following = step === app.events - 1;
  app.view.step = step;
  refresh();
}

// Pan and zoom: the new region, and the URL of the picture that will show it (null when no
// picture will come).
function setRegion(region) {
  if (!app.view.trace || app.events === 0) return null;
  app.view.region = region;
  refresh();
  const url = snapshotUrl(app.view.step);
  return url === snapshot.shown ? null : url;
}

export function setView(changes) {
  Object.assign(app.view, changes);
  refresh();
}

// ---- opening traces and planning

export async function openTrace(id, { step, follow = false } = {}) {
  const token = ++openToken;
  stopPolling();
  app.view.trace = id;
  app.finalRegion = '';
  app.selected = null;
  document.body.dataset.trace = 'opening';
  let info;
  try {
    info = await api.trace(id);
  } catch (e) {
    fail(e);
    return;
  }
  if (token !== openToken) return;
  applyInfo(info);
  app.following = follow || step === undefined;
  // A step past the trace's end (a drive's next cycle, an old link) lands on its last event.
  app.view.step = step !== undefined ? Math.min(step, Math.max(0, app.events - 1)) : Math.max(0, app.events - 1);
  if (info.plan !== undefined || info.dataset) syncPlanForm(info);
  await sidebar.traceOpened(info);
  if (app.growing) startPolling(token);
  else await traceEnded(token);
  if (token !== openToken) return;
  selectTraceOption(id);
  refresh();
  document.body.dataset.trace = app.growing ? 'growing' : 'ended';
}

function applyInfo(info) {
  app.info = info;
  app.events = info.events || 0;
  app.growing = !!info.growing;
  $('cancel').disabled = !(info.source === 'plan' && app.growing);
  const phase = info.phase && info.phase !== 'none' ? `${info.phase}, ` : '';
  const result = info.result ? `, ${info.result.status}` : '';
  const problem = info.problemError ? ` (no pictures: ${info.problemError})` : '';
  status(`${info.id}: ${phase}${app.events} events${result}${problem}`);
}

async function traceEnded(token) {
  // The whole search's region: scrubbing then keeps one scale from the first step to the last.
  if (!app.info || !app.info.canRender || app.events === 0) return;
  try {
    const v = app.view;
    const layout = await api.layout(v.trace, { step: app.events - 1, width: app.width, panels: v.panels,
                                               layers: v.layers.join(','), palette: v.palette === 'paper' ? '' : v.palette });
    if (token !== openToken || !layout.panels.length) return;
    app.finalRegion = layout.panels[0].region.map((x) => +x.toFixed(3)).join(',');
  } catch (e) {
    fail(e);
  }
}

function stopPolling() {
  if (pollTimer) clearTimeout(pollTimer);
  pollTimer = null;
}

function startPolling(token) {
  const tick = async () => {
    if (token !== openToken) return;
    try {
      const info = await api.trace(app.view.trace);
      if (token !== openToken) return;
      applyInfo(info);
      if (app.following && app.events > 0) app.view.step = app.events - 1;
      refresh();
      if (!app.growing) {
        await traceEnded(token);
        await refreshTraceList();
        selectTraceOption(app.view.trace);
        await sidebar.traceOpened(info);
        refresh();
        document.body.dataset.trace = 'ended';
        return;
      }
    } catch (e) {
      fail(e);
    }
    pollTimer = setTimeout(tick, 300);
  };
  pollTimer = setTimeout(tick, 200);
}

async function plan(event) {
  event.preventDefault();
  const v = app.view;
  const h = Number($('hypotheses').value);
  const body = { dataset: v.dataset, problem: v.problem, mode: v.mode, hypotheses: h };
  body.timeLimit = Number($('time-limit').value);
  try {
    const r = await api.plan(body);
    status(`planning ${r.id}…`);
    v.hypotheses = String(h);
    await refreshTraceList();
    await openTrace(r.id, { follow: true });
  } catch (e) {
    fail(e);
  }
}

// ---- the header's selects

function option(value, text) {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = text ?? value;
  return o;
}

function fillProblems() {
  const d = app.datasets.find((x) => x.id === app.view.dataset) || app.datasets[0];
  const sel = $('problem');
  sel.replaceChildren(...(d ? d.problems.map((p) => option(p)) : []));
  if (d && !d.problems.includes(app.view.problem)) app.view.problem = d.problems[0] || '';
  sel.value = app.view.problem;
}

async function refreshTraceList() {
  const { traces } = await api.traces();
  const sel = $('trace');
  sel.replaceChildren(option('', '(open a stored trace)'),
    ...traces.filter((t) => t.source !== 'drive' || t.id === app.view.trace)  // a drive's cycles: the Drive tab
      .map((t) => option(t.id, `${t.id} (${t.mode ?? '?'}, ${t.events ?? 0} events${t.phase === 'none' ? '' : `, ${t.phase}`})`)));
  sel.value = app.view.trace || '';
}

function selectTraceOption(id) {
  const sel = $('trace');
  if ([...sel.options].some((o) => o.value === id)) sel.value = id;
}

function syncPlanForm(info) {
  if (info.dataset) app.view.dataset = info.dataset;
  if (info.problemId) app.view.problem = info.problemId;
  if (info.mode) app.view.mode = info.mode;
  if (info.hypotheses) app.view.hypotheses = String(info.hypotheses);
  $('dataset').value = app.view.dataset;
  fillProblems();
  $('mode').value = app.view.mode;
  $('hypotheses').value = app.view.hypotheses;
}

async function init() {
  snapshot = new SnapshotView($('snapshot'));
  timeline = new Timeline(app, { setStep, refresh, status, openTrace });
  sidebar = new Sidebar(app, { setStep, setView, refresh, status, snapshot, sizeParams,
                                 wasDrag: () => mapView.consumeDrag() });
  mapView = new MapView($('snapshot'), { snapshot, view: () => ({ trace: app.view.trace, step: app.view.step, params: viewParams() }),
                                         setRegion });
  fillHelp($('help-keys'));
  try {
    app.meta = await api.meta();
    app.datasets = (await api.datasets()).datasets;
  } catch (e) {
    fail(e);
    return;
  }
  measureSize();
  const url = readUrlState();
  Object.assign(app.view, Object.fromEntries(Object.entries(url).filter(([, v]) => v !== undefined)));
  if (!app.view.dataset && app.datasets.length) app.view.dataset = app.datasets[0].id;
  $('dataset').replaceChildren(...app.datasets.map((d) => option(d.id, `${d.id} (${d.problemCount})`)));
  $('dataset').value = app.view.dataset;
  fillProblems();
  $('mode').replaceChildren(...app.meta.modes.map((m) => option(m.name, m.name.toUpperCase())));
  $('mode').value = app.view.mode;
  $('hypotheses').value = app.view.hypotheses;
  $('hypotheses').max = String(app.meta.limits.maxHypotheses);
  $('time-limit').max = String(app.meta.limits.maxPlanSeconds);
  sidebar.init();
  timeline.init();
  setupCompare(app, { status, snapshotUrlFor: snapshotUrl });
  setupBench(app, { status });
  drive = setupDrive(app, { openTrace, setView, status });

  $('dataset').addEventListener('change', () => { app.view.dataset = $('dataset').value; fillProblems(); refresh(); });
  $('problem').addEventListener('change', () => { app.view.problem = $('problem').value; refresh(); });
  $('mode').addEventListener('change', () => { app.view.mode = $('mode').value; refresh(); });
  $('plan-form').addEventListener('submit', plan);
  $('cancel').addEventListener('click', () => api.cancel(app.view.trace).then(() => status('cancelling…'), fail));
  $('trace').addEventListener('change', () => { if ($('trace').value) openTrace($('trace').value, { step: 0 }); });
  $('upload').addEventListener('change', async () => {
    const file = $('upload').files[0];
    if (!file) return;
    try {
      const t = await api.upload(file);
      await refreshTraceList();
      await openTrace(t.id, { step: 0 });
    } catch (e) { fail(e); }
  });
  $('help-button').addEventListener('click', () => $('help').showModal());
  $('copy-link').addEventListener('click', async () => {
    const link = urlFor(app.view);
    $('share-link').value = link;
    $('share-link').select();
    try { await navigator.clipboard.writeText(link); status('link copied'); } catch { status('link selected: copy it with Ctrl+C'); }
  });
  // The space left by the header and the timeline sizes the picture; both change height as their
  // rows wrap and their lists fill in (the trace list arrives after the first measure).
  const remeasure = () => {
    const before = sizeParams().size;
    measureSize();
    if (before !== sizeParams().size) refresh();
  };
  const observer = new ResizeObserver(remeasure);
  observer.observe($('view'));
  observer.observe($('timeline'));
  installKeys((action) => {
    if (action === 'next_cycle' || action === 'previous_cycle') drive.step(action === 'next_cycle' ? 1 : -1);
    else timeline.run(action);
  });

  await refreshTraceList().catch(fail);
  if (app.view.trace) await openTrace(app.view.trace, { step: url.step });
  else refresh();
  await drive.init();
  document.body.dataset.ready = 'true';
}

init();
