// Pan and zoom on the picture: the mouse wheel zooms around the pointer, a drag pans. Both change
// the view's `region` (metres), so the server draws the new region sharply and the URL keeps it.
// While the new picture is on its way, the old one is moved or scaled with a CSS transform, so the
// picture follows the hand at once; one region is asked for per gesture, not per wheel notch.
import { api } from './api.js';

const ZOOM_PER_NOTCH = 1.25;
const WHEEL_SETTLE_MS = 140;  // a wheel gesture ends after this long without a notch
const DRAG_THRESHOLD_PX = 4;  // less than this between press and release is a click (a pick)

export class MapView {
  // hooks: { view() -> {trace, step, params}, setRegion(text), snapshot }
  constructor(img, hooks) {
    this.img = img;
    this.hooks = hooks;
    this.layout = null;      // {key, panels} of the picture on screen
    this.gesture = null;     // the wheel or drag under way
    this.target = null;      // snapshot URL whose arrival ends the preview transform
    this.dragged = false;    // the last press moved: its click is not a pick
    img.addEventListener('wheel', (e) => this.wheel(e), { passive: false });
    img.addEventListener('pointerdown', (e) => this.press(e));
    img.addEventListener('dragstart', (e) => e.preventDefault());
    hooks.snapshot.onShown((t) => { if (t.url === this.target) this.clearPreview(); });
  }

  // True once after a press that panned: the picture's click handler skips picking then.
  consumeDrag() {
    const d = this.dragged;
    this.dragged = false;
    return d;
  }

  // The layout of the picture as the view stands (fetched once per view, region and step).
  async currentLayout() {
    const { trace, step, params } = this.hooks.view();
    const key = JSON.stringify([trace, params, params.region ? '' : step]);
    if (this.layout && this.layout.key === key) return this.layout;
    const l = await api.layout(trace, { step, ...params });
    this.layout = { key, panels: l.panels, width: l.width, height: l.height };
    return this.layout;
  }

  // Image pixel (natural size) under a pointer event, and the CSS pixel within the element, as the
  // picture lies without the preview transform (which moves its bounding box).
  points(event) {
    if (!this.img.style.transform || !this.rect) this.rect = this.img.getBoundingClientRect();
    const r = this.rect;
    const css = { x: event.clientX - r.left, y: event.clientY - r.top };
    return { css, px: (css.x * this.img.naturalWidth) / r.width, py: (css.y * this.img.naturalHeight) / r.height };
  }

  static panelAt(layout, px, py) {
    return layout.panels.find((p) => {
      const [x, y, w, h] = p.viewport;
      return px >= x && px < x + w && py >= y && py < y + h;
    }) || layout.panels[0];
  }

  wheel(event) {
    if (!this.img.naturalWidth) return;
    event.preventDefault();
    const at = this.points(event);
    const notches = Math.max(-5, Math.min(5, event.deltaY / (event.deltaMode === 1 ? 3 : 100)));
    if (!this.gesture || this.gesture.kind !== 'zoom') this.gesture = { kind: 'zoom', factor: 1, at };
    const g = this.gesture;
    g.factor *= ZOOM_PER_NOTCH ** notches;  // > 1 zooms out
    g.at = at;
    this.preview(`scale(${1 / g.factor})`, at.css);
    clearTimeout(g.timer);
    g.timer = setTimeout(() => this.finishZoom(g), WHEEL_SETTLE_MS);
  }

  async finishZoom(g) {
    if (this.gesture !== g) return;
    this.gesture = null;
    try {
      const layout = await this.currentLayout();
      const panel = MapView.panelAt(layout, g.at.px, g.at.py);
      const [x0, y0, x1, y1] = panel.region;
      const w = toWorld(panel, g.at.px, g.at.py);
      this.setRegion([w.x + (x0 - w.x) * g.factor, w.y + (y0 - w.y) * g.factor,
                      w.x + (x1 - w.x) * g.factor, w.y + (y1 - w.y) * g.factor]);
    } catch {
      this.clearPreview();
    }
  }

  press(event) {
    if (event.button !== 0 || !this.img.naturalWidth) return;
    const start = this.points(event);
    const layoutPromise = this.currentLayout().catch(() => null);
    let moved = false;
    const move = (e) => {
      const p = this.points(e);
      const dx = p.css.x - start.css.x, dy = p.css.y - start.css.y;
      if (!moved && Math.hypot(dx, dy) < DRAG_THRESHOLD_PX) return;
      moved = true;
      this.img.style.cursor = 'grabbing';
      this.preview(`translate(${dx}px, ${dy}px)`, start.css);
    };
    const up = async (e) => {
      window.removeEventListener('pointermove', move);
      window.removeEventListener('pointerup', up);
      this.img.style.cursor = '';
      if (!moved) return;
      this.dragged = true;
      const p = this.points(e);
      const layout = await layoutPromise;
      if (!layout) return this.clearPreview();
      const panel = MapView.panelAt(layout, start.px, start.py);
      const dxw = (p.px - start.px) / panel.scale, dyw = (p.py - start.py) / panel.scale;
      const [x0, y0, x1, y1] = panel.region;
      this.setRegion([x0 - dxw, y0 + dyw, x1 - dxw, y1 + dyw]);
    };
    window.addEventListener('pointermove', move);
    window.addEventListener('pointerup', up);
  }

  setRegion(r) {
    const text = r.map((v) => +v.toFixed(3)).join(',');
    this.target = this.hooks.setRegion(text);
    if (!this.target) this.clearPreview();
  }

  preview(transform, origin) {
    this.img.style.transformOrigin = `${origin.x}px ${origin.y}px`;
    this.img.style.transform = transform;
  }

  clearPreview() {
    this.target = null;
    this.img.style.transform = '';
  }
}

function toWorld(panel, px, py) {
  return { x: (px - panel.offset[0]) / panel.scale, y: (panel.offset[1] - py) / panel.scale };
}
