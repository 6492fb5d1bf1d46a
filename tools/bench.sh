#!/usr/bin/env bash
# Runs every benchmark under bench/ (each prints its own side-by-side ratios).
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
shopt -s nullglob
ran=0
for b in "$build"/bench/bench_*; do
  [[ -x "$b" ]] || continue
  echo "== $(basename "$b")"
  "$b"
  ran=$((ran + 1))
done
[[ $ran -gt 0 ]] || { echo "bench: no benchmark binaries in $build/bench" >&2; exit 1; }
