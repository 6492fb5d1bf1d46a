#!/usr/bin/env bash
# The main job on the bundled demo dataset. Until the web inspector exists (no server yet), it
# plans every demo problem in every mode with 3 maps and prints the results side by side.
set -euo pipefail
build=${1:-build}
bin="$build/bin/hyposcope"
[[ -x "$bin" ]] || { echo "serve: $bin not built; run make" >&2; exit 1; }
cd "$(dirname "$0")/.."
shopt -s nullglob
problems=(datasets/demo/demo-*.json)
[[ ${#problems[@]} -gt 0 ]] || { echo "serve: no problems in datasets/demo" >&2; exit 1; }
echo "hyposcope: the web inspector is not built yet; planning the demo dataset instead."
for p in "${problems[@]}"; do
  for mode in sh veh peh geh gegrh; do
    echo "== $p --mode $mode"
    "$bin" plan "$p" --mode "$mode" || true
  done
done
