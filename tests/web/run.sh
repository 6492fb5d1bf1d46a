#!/usr/bin/env bash
# The web inspector's end-to-end tests (ctest runs this): installs playwright-core from the
# committed lock file (npm ci), starts hyposcope-server on a free port with the demo dataset and a
# fresh traces folder, runs the tests in Debian's headless Chromium, and stops the server with
# SIGTERM (it must exit 0). Exit 77 (skipped) says why when node or chromium is missing.
#   run.sh SERVER_BINARY SOURCE_DIR OUTPUT_DIR
set -euo pipefail
server=$1
source_dir=$2
mkdir -p "$3"
output=$(cd "$3" && pwd)
here="$source_dir/tests/web"
chromium=${HYPOSCOPE_CHROMIUM:-/usr/bin/chromium}

command -v node >/dev/null || { echo "web tests skipped: node is not installed (tools/install-deps.sh)"; exit 77; }
command -v npm >/dev/null || { echo "web tests skipped: npm is not installed (tools/install-deps.sh)"; exit 77; }
[[ -x "$chromium" ]] || { echo "web tests skipped: no Chromium at $chromium (apt-get install chromium)"; exit 77; }

# npm ci into a copy inside the build folder, so the source tree gets no node_modules.
work="$output/npm"
mkdir -p "$work"
cp "$here/package.json" "$here/package-lock.json" "$here"/*.mjs "$here"/fixtures/*.mjs "$work/"
if ! cmp -s "$here/package-lock.json" "$work/node_modules/.package-lock.json.installed" 2>/dev/null; then
  (cd "$work" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$here/package-lock.json" "$work/node_modules/.package-lock.json.installed"
fi

traces=$(mktemp -d)
log="$output/server.log"
fifo="$traces/stdout"
mkfifo "$fifo"
# A recorded drive for the Drive tab: the small block scenario of the tests (a second or two).
"$(dirname "$server")/hyposcope" drive "$source_dir/tests/data/drives/block.json" --mode gegrh --hypotheses 2 --quiet \
  --out "$traces/drives/block-gegrh" >"$output/drive.log" 2>&1 || [[ $? == 3 ]] || { cat "$output/drive.log"; exit 1; }
"$server" --port 0 --data "$source_dir/datasets/demo" --traces "$traces/traces" --drives "$traces/drives" >"$fifo" 2>"$log" &
pid=$!
cleanup() {
  if kill -0 "$pid" 2>/dev/null; then kill -TERM "$pid"; wait "$pid" || true; fi
  rm -rf "$traces"
}
trap cleanup EXIT
exec 3<"$fifo"
read -r -t 60 line <&3 || { echo "the server did not start:"; cat "$log"; exit 1; }
url=$(sed -n 's|.*\(http://[0-9.]*:[0-9]*\)/.*|\1|p' <<<"$line")
[[ -n "$url" ]] || { echo "no URL in: $line"; exit 1; }
echo "server at $url; screenshots in $output"

status=0
(cd "$work" && HYPOSCOPE_URL="$url" HYPOSCOPE_WEB_OUTPUT="$output" HYPOSCOPE_CHROMIUM="$chromium" HYPOSCOPE_SOURCE_DIR="$source_dir" \
   node --test --test-reporter=spec inspector.test.mjs) || status=$?

kill -TERM "$pid"
server_status=0
wait "$pid" || server_status=$?
trap - EXIT
rm -rf "$traces"
[[ $server_status -eq 0 ]] || { echo "the server exited $server_status after SIGTERM"; cat "$log"; exit 1; }
exit $status
