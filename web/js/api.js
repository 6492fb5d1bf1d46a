// The server's JSON API (docs/server.md). Every call rejects with an Error whose message is the
// server's, and whose `status` and `parameter` say what was refused.

export class ApiError extends Error {
  constructor(status, message, parameter) {
    super(message);
    this.status = status;
    this.parameter = parameter;
  }
}

async function parse(res) {
  const text = await res.text();
  let body = null;
  try { body = text ? JSON.parse(text) : null; } catch { body = null; }
  if (!res.ok) {
    const e = body && body.error;
    throw new ApiError(res.status, e ? e.message : `${res.status} ${res.statusText}`, e ? e.parameter : null);
  }
  return body;
}

export function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) {
    if (v === undefined || v === null || v === '') continue;
    q.set(k, String(v));
  }
  const s = q.toString();
  return s ? `?${s}` : '';
}

export async function get(path, params = {}) {
  return parse(await fetch(`/api/v1${path}${query(params)}`));
}

export async function post(path, body, params = {}) {
  const init = { method: 'POST' };
  if (body instanceof Blob) {
    init.body = body;
    init.headers = { 'Content-Type': 'application/octet-stream' };
  } else {
    init.body = JSON.stringify(body ?? {});
    init.headers = { 'Content-Type': 'application/json' };
  }
  return parse(await fetch(`/api/v1${path}${query(params)}`, init));
}

export const api = {
  meta: () => get('/meta'),
  datasets: () => get('/datasets'),
  problem: (d, p) => get(`/datasets/${enc(d)}/problems/${enc(p)}`),
  traces: () => get('/traces'),
  trace: (id) => get(`/traces/${enc(id)}`),
  plan: (body) => post('/plans', body),
  cancel: (id) => post(`/traces/${enc(id)}/cancel`, {}),
  upload: (file) => post('/traces', file, { name: file.name.replace(/\.hpstrace$/, '') }),
  state: (id, step) => get(`/traces/${enc(id)}/state`, { step, open: 20 }),
  events: (id, params) => get(`/traces/${enc(id)}/events`, params),
  navigate: (id, params) => get(`/traces/${enc(id)}/navigate`, params),
  pick: (id, params) => get(`/traces/${enc(id)}/pick`, params),
  layout: (id, params) => get(`/traces/${enc(id)}/layout`, params),
  bookmark: (id, name, event) => post(`/traces/${enc(id)}/bookmarks`, { name, event }),
  diff: (a, b) => get('/diff', { a, b }),
  bench: (d) => get(`/datasets/${enc(d)}/bench`),
  runBench: (d, body) => post(`/datasets/${enc(d)}/bench`, body),
  drives: () => get('/drives'),
  drive: (id) => get(`/drives/${enc(id)}`),
};

export function enc(s) { return encodeURIComponent(s); }

// Resolves when the image at `url` has loaded into a fresh Image (used to preload).
export function loadImage(url) {
  return new Promise((resolve, reject) => {
    const img = new Image();
    img.onload = () => resolve(img);
    img.onerror = () => reject(new Error(`cannot load ${url}`));
    img.src = url;
  });
}
