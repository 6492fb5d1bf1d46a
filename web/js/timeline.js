// The timeline: scrubber, step field, buttons, play / pause, and every navigation action the keys
// and buttons run (docs/shortcuts.md). Typed moves (kind, reroute, breakpoint) ask the server.
import { api } from './api.js';

const $ = (id) => document.getElementById(id);
const SPEEDS = [1, 3, 10, 30, 100, 300, 1000, 3000, 10000, 30000];
const KIND_KEYS = {
  next_revision: ['next_kind', 'graph_revised'], previous_revision: ['previous_kind', 'graph_revised'],
  next_solution: ['next_kind', 'solution_improved'], previous_solution: ['previous_kind', 'solution_improved'],
  next_evaluation: ['next_kind', 'goal_edge_cost_updated'], previous_evaluation: ['previous_kind', 'goal_edge_cost_updated'],
};

export class Timeline {
  constructor(app, hooks) {
    this.app = app;
    this.hooks = hooks;
    this.speed = 4;  // index into SPEEDS
    this.playing = false;
    this.playTimer = null;
  }

  init() {
    const kinds = $('nav-kind');
    kinds.replaceChildren(...this.app.meta.eventKinds.map((k) => {
      const o = document.createElement('option');
      o.value = o.textContent = k;
      return o;
    }));
    kinds.value = 'graph_revised';
    $('scrubber').addEventListener('input', () => this.hooks.setStep(Number($('scrubber').value)));
    $('step').addEventListener('change', () => this.hooks.setStep(Number($('step').value)));
    $('step').addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); $('step').blur(); } });
    $('play').addEventListener('click', () => this.run('play'));
    for (const b of document.querySelectorAll('[data-nav]')) b.addEventListener('click', () => this.run(b.dataset.nav));
    this.showSpeed();
  }

  update() {
    const { events, view } = this.app;
    const s = $('scrubber');
    const max = String(Math.max(0, events - 1));
    // Only what changed: rewriting a range input's value under a dragging pointer ends the drag.
    if (s.max !== max) s.max = max;
    if (Number(s.value) !== view.step) s.value = String(view.step);
    if (document.activeElement !== $('step')) $('step').value = String(view.step);
    $('step').max = max;
    $('step-total').textContent = `/ ${max}`;
  }

  showSpeed() { $('speed').textContent = String(SPEEDS[this.speed]); }

  togglePlay() {
    this.playing = !this.playing;
    $('play').textContent = this.playing ? '‖' : '▶';
    if (!this.playing) {
      clearTimeout(this.playTimer);
      return;
    }
    let last = performance.now();
    const tick = () => {
      if (!this.playing) return;
      const now = performance.now();
      const advance = Math.max(1, Math.round((SPEEDS[this.speed] * (now - last)) / 1000));
      last = now;
      const { view, events } = this.app;
      if (view.step >= events - 1 && !this.app.growing) {
        this.togglePlay();
        return;
      }
      this.hooks.setStep(view.step + advance);
      this.playTimer = setTimeout(tick, 100);
    };
    tick();
  }

  // Moves to the event the server names for a typed move, or says there is none.
  async serverMove(op, params = {}) {
    const { view } = this.app;
    if (!view.trace || this.app.events === 0) return;
    try {
      const r = await api.navigate(view.trace, { from: view.step, op, ...params });
      if (r.event === null) this.hooks.status(`no ${op.replace(/_/g, ' ')}${params.kind ? ` (${params.kind})` : ''} from step ${view.step}`);
      else {
        this.hooks.setStep(r.event);
        if (r.description) this.hooks.status(`breakpoint: ${r.description} at ${r.event}`);
      }
    } catch (e) {
      this.hooks.status(e.message, true);
    }
  }

  run(action) {
    const app = this.app;
    const k = app.view.step;
    switch (action) {
      case 'next': return this.hooks.setStep(k + 1);
      case 'previous': return this.hooks.setStep(k - 1);
      case 'forward1000': return this.hooks.setStep(k + 1000);
      case 'back1000': return this.hooks.setStep(k - 1000);
      case 'first': return this.hooks.setStep(0);
      case 'last': return this.hooks.setStep(app.events - 1);
      case 'step_over': case 'step_over_back': case 'step_into': case 'step_out':
        return this.serverMove(action);
      case 'next_kind': case 'previous_kind':
        return this.serverMove(action, { kind: $('nav-kind').value });
      case 'next_breakpoint': case 'previous_breakpoint': {
        const list = app.breakpoints.filter((b) => b.enabled).map((b) => b.text);
        if (!list.length) return this.hooks.status('no breakpoints: add one in the Breakpoints tab, or F9 on a node');
        return this.serverMove(action, { breakpoints: list.join(';') });
      }
      case 'play': return this.togglePlay();
      case 'faster': this.speed = Math.min(SPEEDS.length - 1, this.speed + 1); return this.showSpeed();
      case 'slower': this.speed = Math.max(0, this.speed - 1); return this.showSpeed();
      case 'goto': $('step').focus(); $('step').select(); return undefined;
      case 'help': { const d = $('help'); if (d.open) d.close(); else d.showModal(); return undefined; }
      default:
        if (KIND_KEYS[action]) {
          const [op, kind] = KIND_KEYS[action];
          return this.serverMove(op, { kind });
        }
        return app.sidebarAction ? app.sidebarAction(action) : undefined;
    }
  }
}
