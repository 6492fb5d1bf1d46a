#!/usr/bin/env bash
# Runs bench/bench_scrub.mjs (started by bench_server) with playwright-core installed from
# tests/web's lock file into NPM_DIR (beside the benchmark binaries, never the source tree).
#   bench_scrub.sh URL TRACE_ID NPM_DIR
set -euo pipefail
url=$1
trace=$2
npm_dir=$3
here="$(cd "$(dirname "$0")/.." && pwd)"
chromium=${HYPOSCOPE_CHROMIUM:-/usr/bin/chromium}
command -v node >/dev/null && command -v npm >/dev/null && [[ -x "$chromium" ]] ||
  { echo "  skipped: needs node, npm and $chromium (tools/install-deps.sh)"; exit 0; }
mkdir -p "$npm_dir"
cp "$here/tests/web/package.json" "$here/tests/web/package-lock.json" "$here/tests/web/fixtures/browser.mjs" \
   "$here/bench/bench_scrub.mjs" "$npm_dir/"
if ! cmp -s "$here/tests/web/package-lock.json" "$npm_dir/node_modules/.package-lock.json.installed" 2>/dev/null; then
  (cd "$npm_dir" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$here/tests/web/package-lock.json" "$npm_dir/node_modules/.package-lock.json.installed"
fi
cd "$npm_dir"
HYPOSCOPE_CHROMIUM="$chromium" node bench_scrub.mjs "$url" "$trace"
