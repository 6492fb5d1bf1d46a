// The view lives in the page's URL (?dataset=..&problem=..&mode=..&trace=..&step=..&layers=..),
// so a copied link opens the same view. Only what differs from the defaults is written.

const KEYS = ['dataset', 'problem', 'mode', 'hypotheses', 'trace', 'step', 'panels', 'hidden', 'layers', 'region', 'palette', 'drive', 'cycle'];

export function readUrlState(search = window.location.search) {
  const q = new URLSearchParams(search);
  const s = {};
  for (const k of KEYS) {
    if (q.has(k)) s[k] = q.get(k);
  }
  if (s.step !== undefined) {
    const n = Number(s.step);
    s.step = Number.isInteger(n) && n >= 0 ? n : undefined;
  }
  s.hidden = s.hidden ? s.hidden.split(',').filter(Boolean) : [];
  s.layers = s.layers ? s.layers.split(',').filter(Boolean) : [];
  return s;
}

export function urlFor(view) {
  const q = new URLSearchParams();
  for (const k of KEYS) {
    let v = view[k];
    if (Array.isArray(v)) v = v.join(',');
    if (v === undefined || v === null || v === '') continue;
    if (k === 'palette' && v === 'paper') continue;
    q.set(k, String(v));
  }
  const s = q.toString();
  return `${window.location.origin}${window.location.pathname}${s ? `?${s}` : ''}`;
}

let pending = null;
// Writes the view into the address bar (coalesced: scrubbing writes at most every 150 ms).
export function writeUrlState(view) {
  const url = urlFor(view);
  if (pending) clearTimeout(pending);
  pending = setTimeout(() => {
    pending = null;
    if (url !== window.location.href) window.history.replaceState(null, '', url);
  }, 150);
  return url;
}
