#!/usr/bin/env bash
# `make serve` (after deps and build): the web inspector on the bundled datasets, datasets/demo and
# datasets/field221, and two recorded demo drives. The server prints the URL to open; Ctrl+C stops it
# (plans are cancelled, the traces written so far stay in BUILD/traces). PORT (default 8080; 0 picks
# a free one) and HOST (default 127.0.0.1: this machine only) choose where it listens.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
bin="$build/bin/hyposcope"
[[ -x "$bin" && -x "$build/bin/hyposcope-server" ]] || { echo "serve: $bin or hyposcope-server not built; run make" >&2; exit 1; }
port=${PORT:-8080}
host=${HOST:-127.0.0.1}
# Recorded closed-loop drives for the Drive tab, made once (under a minute): the first 12 s of
# drive 7 of the demo scenario in SH and in GEGRH (docs/drives.md shows their plans), about
# 25 cycles each (a whole GEGRH drive records a few hundred MB of traces).
for mode in sh gegrh; do
  drive="$build/drives/demo-field-7-$mode"
  if [[ ! -f "$drive/drive.json" ]]; then
    echo "serve: recording a demo drive into $drive (once)"
    "$bin" drive datasets/drives/demo_field.json --index 7 --mode "$mode" --hypotheses 3 --time-cap 12 --quiet --out "$drive" >/dev/null \
      || [[ $? == 3 ]]
  fi
done
echo "serve: the web inspector on datasets/demo and datasets/field221; open the URL below (Ctrl+C stops it)"
exec "$bin" serve --port "$port" --host "$host" --data datasets/demo --data datasets/field221 --traces "$build/traces" \
  --drives "$build/drives"
