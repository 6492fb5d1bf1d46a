// The side panel: the state of the step, bookmarks, layer and panel choices, the event list with
// its filters, the picked node, and breakpoints; and the keys that act on them (F, 0-3, O, B,
// F9, Esc).
import { api } from './api.js';

const $ = (id) => document.getElementById(id);

function el(tag, props = {}, ...children) {
  const e = document.createElement(tag);
  Object.assign(e, props);
  e.append(...children);
  return e;
}

function fillDl(dl, rows) {
  dl.replaceChildren(...rows.flatMap(([k, v]) => [el('dt', { textContent: k }), el('dd', { textContent: v })]));
}

const fmt = (x, d = 3) => (typeof x === 'number' ? (Number.isInteger(x) ? String(x) : x.toFixed(d)) : String(x ?? '—'));

function debounce(fn, ms) {
  let t = null;
  return (...a) => { clearTimeout(t); t = setTimeout(() => fn(...a), ms); };
}

export class Sidebar {
  constructor(app, hooks) {
    this.app = app;
    this.hooks = hooks;
    this.tab = 'state';
    this.kindFilter = null;  // null: every kind
    this.loadStep = debounce(() => this.loadStepDetails(), 120);
    app.breakpoints = [];
    app.sidebarAction = (a) => this.action(a);
  }

  init() {
    for (const b of document.querySelectorAll('.tabs button')) b.addEventListener('click', () => this.showTab(b.dataset.tab));
    this.buildLayerToggles();
    this.buildEventFilters();
    $('panels').addEventListener('change', () => this.hooks.setView({ panels: $('panels').value }));
    $('palette').value = this.app.view.palette;
    $('palette').addEventListener('change', () => this.hooks.setView({ palette: $('palette').value }));
    $('fit').addEventListener('click', () => this.action('fit'));
    $('reset-view').addEventListener('click', () => this.hooks.setView({ region: '' }));
    $('breakpoint-form').addEventListener('submit', (e) => {
      e.preventDefault();
      const text = $('breakpoint-text').value.trim();
      if (text) this.addBreakpoint(text);
      $('breakpoint-text').value = '';
    });
    this.hooks.snapshot.img.addEventListener('click', (e) => { if (!this.hooks.wasDrag()) this.pick(e); });
  }

  showTab(name) {
    this.tab = name;
    for (const b of document.querySelectorAll('.tabs button')) b.classList.toggle('active', b.dataset.tab === name);
    for (const t of document.querySelectorAll('.tab')) t.classList.toggle('hidden', t.id !== `tab-${name}`);
    this.loadStepDetails();
  }

  // ---- layers and panels

  buildLayerToggles() {
    const box = $('layer-toggles');
    const { meta, view } = this.app;
    const rows = meta.layers.map((l) => ({ name: l.name, title: l.description, kind: true }))
      .concat(meta.sceneExtras.map((x) => ({ name: x, title: x.replace('_', ' '), kind: false })));
    for (const r of rows) {
      const cb = el('input', { type: 'checkbox', name: r.name, checked: true });
      cb.dataset.layer = r.name;
      cb.addEventListener('change', () => this.layerToggled());
      box.append(el('label', { title: r.title }, cb, ` ${r.name.replace('_', ' ')}`));
    }
    this.syncLayerToggles(view);
  }

  syncLayerToggles(view) {
    const drawn = view.layers.length ? new Set(view.layers) : null;
    for (const cb of document.querySelectorAll('#layer-toggles input')) {
      const n = cb.dataset.layer;
      cb.checked = !view.hidden.includes(n) && (!drawn || drawn.has(n));
    }
  }

  layerToggled() {
    const kinds = new Set(this.app.meta.layers.map((l) => l.name));
    const hidden = [];
    const extrasOff = [];
    for (const cb of document.querySelectorAll('#layer-toggles input')) {
      if (cb.checked) continue;
      (kinds.has(cb.dataset.layer) ? hidden : extrasOff).push(cb.dataset.layer);
    }
    // Kinds are hidden (no scene rebuild); the scale bar and legend are left out of `layers`.
    const all = [...kinds, ...this.app.meta.sceneExtras];
    const layers = extrasOff.length ? all.filter((n) => !extrasOff.includes(n)) : [];
    this.hooks.setView({ hidden, layers });
  }

  fillPanels(info) {
    const h = info.hypotheses || 1;
    const opts = [['', `default (${info.defaultPanels || '0'})`], ['0', 'primary only']];
    if (h >= 2) {
      const all = [...Array(Math.min(h, 3)).keys()];
      opts.push([all.join(','), 'side by side'], [all.join('+'), 'overlaid']);
      for (const i of all.slice(1)) opts.push([String(i), `hypothesis ${i} only`]);
    }
    $('panels').replaceChildren(...opts.map(([v, t]) => el('option', { value: v, textContent: t })));
    if (!opts.some(([v]) => v === this.app.view.panels)) {
      $('panels').append(el('option', { value: this.app.view.panels, textContent: this.app.view.panels }));
    }
    $('panels').value = this.app.view.panels;
  }

  // ---- the step's details

  async traceOpened(info) {
    this.fillPanels(info);
    this.syncLayerToggles(this.app.view);
    this.showBookmarks(info.bookmarks || []);
    $('node-details').replaceChildren();
  }

  stepChanged() {
    const list = $('events');
    for (const li of list.children) li.classList.toggle('current', Number(li.dataset.index) === this.app.view.step);
    this.loadStep();
  }

  async loadStepDetails() {
    const { view, events } = this.app;
    if (!view.trace || events === 0) return;
    const step = view.step;
    try {
      if (this.tab === 'state' || this.tab === 'node') {
        const s = await api.state(view.trace, step);
        if (step !== this.app.view.step) return;
        this.showState(s);
      }
      if (this.tab === 'events') await this.loadEvents(step);
    } catch (e) {
      this.hooks.status(e.message, true);
    }
  }

  showState(s) {
    $('event-kind').textContent = `${s.event} · ε ${fmt(s.epsilon, 2)} · it ${s.iteration}`;
    const main = s.contexts[0];
    const rows = [['step', `${s.step} of ${s.events}${s.growing ? ' (growing)' : ''}`], ['event', s.event],
      ['mode', `${s.mode}, ${s.hypotheses} hypothes${s.hypotheses === 1 ? 'is' : 'es'}`],
      ['epsilon', fmt(s.epsilon, 2)], ['iteration', s.iteration], ['contexts', s.contextStack.join(' › ')],
      ['nodes', main ? main.nodes : 0], ['open', main ? main.openSize : 0],
      ['closed', main ? main.statusCounts.closed : 0]];
    if (s.bestSolution) {
      rows.push(['solution', `cost ${fmt(s.bestSolution.cost, 2)} s, drive ${fmt(s.bestSolution.primaryDuration, 2)} s, ` +
                             `${s.bestSolution.path.length} states (event ${s.bestSolution.event})`]);
    } else {
      rows.push(['solution', 'none yet']);
    }
    s.hypothesisPaths.forEach((p, h) => {
      if (p) rows.push([`h${h} path`, `${p.prefix.length} nodes${p.rerouted ? `, rerouted (${p.reroutePoses} poses)` : ''}${p.failed ? ', reroute failed' : ''}`]);
    });
    fillDl($('state-summary'), rows);
    $('state-summary').dataset.solution = s.bestSolution ? 'yes' : 'no';
  }

  buildEventFilters() {
    const box = $('event-filters');
    for (const k of this.app.meta.eventKinds) {
      const cb = el('input', { type: 'checkbox', checked: true });
      cb.dataset.kind = k;
      cb.addEventListener('change', () => {
        const on = [...box.querySelectorAll('input')].filter((c) => c.checked).map((c) => c.dataset.kind);
        this.kindFilter = on.length === this.app.meta.eventKinds.length ? null : on;
        this.loadEvents(this.app.view.step);
      });
      box.append(el('label', {}, cb, ` ${k}`));
    }
  }

  async loadEvents(step) {
    const { view } = this.app;
    if (this.kindFilter && this.kindFilter.length === 0) return $('events').replaceChildren();
    const kinds = this.kindFilter ? this.kindFilter.join(',') : '';
    const [before, after] = await Promise.all([
      api.events(view.trace, { to: step, limit: 15, order: 'desc', kinds }),
      api.events(view.trace, { from: step, limit: 25, kinds }),
    ]);
    if (step !== this.app.view.step) return;
    const rows = before.events.reverse().concat(after.events);
    $('events').replaceChildren(...rows.map((e) => {
      const li = el('li', { textContent: `${e.index}  ${e.kind}${e.context ? ` @${e.context}` : ''}  ${summary(e)}` });
      li.dataset.index = e.index;
      li.classList.toggle('current', e.index === step);
      li.addEventListener('click', () => this.hooks.setStep(e.index));
      return li;
    }));
  }

  // ---- picking, breakpoints, bookmarks

  async pick(event) {
    const { view, events } = this.app;
    if (!view.trace || events === 0) return;
    const { px, py } = this.hooks.snapshot.imagePoint(event);
    const params = { step: view.step, px: px.toFixed(1), py: py.toFixed(1), ...this.hooks.sizeParams(), panels: view.panels,
                     hidden: view.hidden.join(','), layers: view.layers.join(','), region: view.region || this.app.finalRegion };
    try {
      const r = await api.pick(view.trace, params);
      this.showTab('node');
      if (!r.node) {
        this.app.selected = null;
        fillDl($('node-details'), [['world', r.world ? r.world.map((x) => x.toFixed(2)).join(', ') : 'outside the maps'],
          ['node', 'none within 12 px']]);
        return;
      }
      const n = r.node;
      this.app.selected = { node: n.id, context: n.context };
      fillDl($('node-details'), [['node', `${n.id} (context ${n.context})`], ['status', n.status],
        ['state', n.state ? `x ${n.state.x}, y ${n.state.y}, heading ${n.state.heading}, speed ${n.state.speed}` : '—'],
        ['g', fmt(n.g)], ['h', fmt(n.h)], ['f', fmt(n.f)], ['parent', fmt(n.parent)],
        ['path length', n.pathTo.length], ['created at', n.createdAt],
        ['previous event', fmt(n.previousEvent)], ['next event', fmt(n.nextEvent)],
        ['world', n.world ? n.world.map((x) => x.toFixed(2)).join(', ') : '—'], ['cell', r.cell ? r.cell.join(', ') : '—']]);
    } catch (e) {
      this.hooks.status(e.message, true);
    }
  }

  addBreakpoint(text) {
    if (this.app.breakpoints.some((b) => b.text === text)) return;
    this.app.breakpoints.push({ text, enabled: true });
    this.showBreakpoints();
  }

  showBreakpoints() {
    $('breakpoints').replaceChildren(...this.app.breakpoints.map((b, i) => {
      const cb = el('input', { type: 'checkbox', checked: b.enabled });
      cb.addEventListener('change', () => { b.enabled = cb.checked; });
      const rm = el('button', { type: 'button', textContent: '×', title: 'remove' });
      rm.addEventListener('click', () => { this.app.breakpoints.splice(i, 1); this.showBreakpoints(); });
      return el('li', {}, cb, ` ${b.text} `, rm);
    }));
  }

  showBookmarks(list) {
    $('bookmarks').replaceChildren(...list.map((b) => {
      const a = el('a', { textContent: `${b.name} (${b.event})` });
      a.addEventListener('click', () => this.hooks.setStep(b.event));
      return el('li', {}, a);
    }));
  }

  async action(a) {
    const app = this.app;
    const h = app.info ? app.info.hypotheses || 1 : 1;
    const all = [...Array(Math.min(h, 3)).keys()];
    switch (a) {
      case 'fit': {
        if (!app.view.trace || app.events === 0) return;
        const v = app.view;
        const layout = await api.layout(v.trace, { step: v.step, width: app.width, panels: v.panels });
        this.hooks.setView({ region: layout.panels[0].region.map((x) => +x.toFixed(3)).join(',') });
        return;
      }
      case 'panel1': case 'panel2': case 'panel3': {
        const i = Number(a.slice(-1)) - 1;
        if (i < h) this.hooks.setView({ panels: String(i) });
        return;
      }
      case 'panels_all': return this.hooks.setView({ panels: '' });
      case 'overlay': return this.hooks.setView({ panels: app.view.panels.includes('+') ? all.join(',') : all.join('+') });
      case 'clear_selection':
        app.selected = null;
        $('node-details').replaceChildren();
        return;
      case 'toggle_breakpoint': {
        if (!app.selected) return this.hooks.status('select a node first (click the picture)');
        const text = `node:${app.selected.node}@${app.selected.context}`;
        const i = app.breakpoints.findIndex((b) => b.text === text);
        if (i >= 0) app.breakpoints.splice(i, 1);
        else app.breakpoints.push({ text, enabled: true });
        this.showBreakpoints();
        return this.hooks.status(i >= 0 ? `breakpoint ${text} removed` : `breakpoint ${text} added`);
      }
      case 'bookmark': {
        if (!app.view.trace || app.events === 0) return;
        try {
          const r = await api.bookmark(app.view.trace, `step ${app.view.step}`, app.view.step);
          this.showBookmarks(r.bookmarks);
          this.hooks.status(`bookmarked step ${app.view.step}`);
        } catch (e) {
          this.hooks.status(e.message, true);
        }
        return;
      }
      default:
    }
  }
}

function summary(e) {
  const d = e.data || {};
  if (d.node !== undefined && d.g !== undefined) return `node ${d.node} g ${fmt(d.g, 2)}`;
  if (d.node !== undefined) return `node ${d.node}`;
  if (d.cost !== undefined) return `cost ${fmt(d.cost, 2)}`;
  if (d.epsilon !== undefined) return `ε ${fmt(d.epsilon, 2)}`;
  return '';
}
