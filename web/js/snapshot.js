// The picture of the current step: server-rendered PNGs, loaded latest-wins (while one loads, only
// the newest step asked for waits; the ones in between are skipped), so scrubbing never queues
// up renders. Every shown picture is recorded with the time from the request to the screen.

export class SnapshotView {
  constructor(img) {
    this.img = img;
    this.loading = null;   // url being fetched
    this.pending = null;   // newest url asked for meanwhile
    this.shown = null;     // url on screen
    this.timings = [];     // {url, step, askedAt, shownAt}
    this.listeners = [];
    window.hyposcopeSnapshots = this;  // for the end-to-end tests and bench/bench_scrub.mjs
  }

  onShown(fn) { this.listeners.push(fn); }

  show(url, step) {
    const askedAt = performance.now();
    if (url === this.shown && !this.loading) return;
    if (this.loading) {
      this.pending = { url, step, askedAt };
      return;
    }
    this.load({ url, step, askedAt });
  }

  load(job) {
    this.loading = job.url;
    const pre = new Image();
    // Until the picture is decoded on screen, `loading` stays set: nothing reads a half-shown state.
    const next = () => {
      this.loading = null;
      const pending = this.pending;
      this.pending = null;
      if (pending && pending.url !== this.shown) this.load(pending);
    };
    pre.onload = () => {
      this.img.src = job.url;
      const finish = () => {
        this.shown = job.url;
        const t = { url: job.url, step: job.step, askedAt: job.askedAt, shownAt: performance.now() };
        this.timings.push(t);
        if (this.timings.length > 500) this.timings.shift();
        for (const fn of [...this.listeners]) fn(t);
        next();
      };
      // The bytes are in the cache already; decode() resolves once they can be painted.
      this.img.decode().then(finish, finish);
    };
    pre.onerror = () => {
      for (const fn of [...this.listeners]) fn({ url: job.url, step: job.step, error: true });
      next();
    };
    pre.src = job.url;
  }

  clear() {
    this.img.removeAttribute('src');
    this.shown = null;
    this.pending = null;
  }

  // Pixel position in the image (natural size) of a click on the displayed image.
  imagePoint(event) {
    const r = this.img.getBoundingClientRect();
    const sx = this.img.naturalWidth / r.width;
    const sy = this.img.naturalHeight / r.height;
    return { px: (event.clientX - r.left) * sx, py: (event.clientY - r.top) * sy };
  }
}
